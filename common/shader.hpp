// The text's shader loader (lesson 2), reading its files through the lesson's resource lookup.
#pragma once
#include <GL/glew.h>

#include <string>

// Compiles and links the two files. Returns the program, or 0 after printing why: the file
// that is missing (with the paths tried) or the driver's log, each line as `file:line: ...`.
// Never waits for input (the original calls getchar()).
GLuint LoadShaders(const char* vertex_file_path, const char* fragment_file_path);

namespace ogl {
// Turns a driver's info log into lines that start with `file:line:` where the driver names a
// line (Mesa "0:12(5): error", NVIDIA "0(12) : error", "ERROR: 0:12: ..."), `file:` otherwise.
std::string annotateShaderLog(const std::string& file, const std::string& log);
}  // namespace ogl
