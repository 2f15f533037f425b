// The text's shader loader (lesson 2), reading its files through the lesson's resource lookup.
#pragma once
#include <GL/glew.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ogl {
// `#define NAME VALUE` lines a program is specialised with: a knob that picks a code path is
// compiled in or out (`#if FILTER == 2`) instead of being a uniform the shader branches on,
// which a software rasteriser pays for on every fragment even when the branch is never taken.
using Defines = std::vector<std::pair<std::string, int>>;
}  // namespace ogl

// Compiles and links the two files. Returns the program, or 0 after printing why: the file
// that is missing (with the paths tried) or the driver's log, each line as `file:line: ...`.
// Never waits for input (the original calls getchar()).
GLuint LoadShaders(const char* vertex_file_path, const char* fragment_file_path);
// The same, with the defines put in both files after their #version line (a #line directive
// keeps the driver's line numbers those of the files).
GLuint LoadShaders(const char* vertex_file_path, const char* fragment_file_path, const ogl::Defines& defines);

// A program of one vertex shader whose outputs `varyings` are captured by transform feedback,
// interleaved into one buffer (no fragment shader: it runs with GL_RASTERIZER_DISCARD). 0 after
// printing why, as LoadShaders.
GLuint LoadTransformFeedbackShader(const char* vertex_file_path, const std::vector<const char*>& varyings,
                                   const ogl::Defines& defines = ogl::Defines());

namespace ogl {
// Turns a driver's info log into lines that start with `file:line:` where the driver names a
// line (Mesa "0:12(5): error", NVIDIA "0(12) : error", "ERROR: 0:12: ..."), `file:` otherwise.
std::string annotateShaderLog(const std::string& file, const std::string& log);

// The source with the defines after its #version line (at the top without one) and a #line
// that gives the next line its number in the file.
std::string insertDefines(const std::string& source, const Defines& defines);

// The web build's shaders: GLSL 3.30 core as GLSL ES 3.00 (WebGL 2). `#version 330 core` becomes
// `#version 300 es` with a default precision (highp) for floats, ints and every sampler type ES
// gives none, and a #line that keeps the driver's line numbers those of the file. The rest of
// the language the lessons use is common to both. Source without `#version 330` is returned as is.
std::string toGLSLES(const std::string& source);

// The programs of one pair of files, one for each set of defines, each built the first time it
// is asked for and kept: a live knob change picks another (already built) program.
class ShaderVariants {
public:
    ShaderVariants(std::string vertexFile, std::string fragmentFile);
    // The program for these defines; 0 (the reason printed) if it does not build.
    GLuint get(const Defines& defines);
    size_t built() const { return programs_.size(); }
    // Deletes every program built (call in the lesson's clean-up, while the context lives).
    void deleteAll();

private:
    std::string vertexFile_, fragmentFile_;
    std::map<std::string, GLuint> programs_;  // by the defines' text
};
}  // namespace ogl
