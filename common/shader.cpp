#include "shader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <vector>

#include "framework/resources.hpp"

namespace ogl {

// Reads the driver's line number at s[pos...] for the common log formats; -1 if none.
static long lineNumberIn(const std::string& s, size_t& rest) {
    auto digits = [&](size_t& p) {
        size_t start = p;
        while (p < s.size() && std::isdigit(static_cast<unsigned char>(s[p]))) ++p;
        return p > start;
    };
    size_t p = 0;
    if (s.compare(0, 7, "ERROR: ") == 0 || s.compare(0, 9, "WARNING: ") == 0) p = s.find(' ') + 1;
    if (!digits(p)) return -1;  // the source-string number
    if (p < s.size() && (s[p] == ':' || s[p] == '(')) {
        char open = s[p++];
        size_t numStart = p;
        if (!digits(p)) return -1;
        long line = 0;  // from_chars, not stol: a log line with a 30-digit number must not throw (fuzz find)
        auto [end, ec] = std::from_chars(s.data() + numStart, s.data() + p, line);
        if (ec != std::errc() || end != s.data() + p) return -1;
        if (open == '(' && p < s.size() && s[p] == ')') ++p;  // NVIDIA "0(12)"
        if (open == ':' && p < s.size() && s[p] == '(') {     // Mesa "0:12(5)"
            while (p < s.size() && s[p] != ')') ++p;
            if (p < s.size()) ++p;
        }
        while (p < s.size() && (s[p] == ' ' || s[p] == ':')) ++p;
        rest = p;
        return line;
    }
    return -1;
}

std::string annotateShaderLog(const std::string& file, const std::string& log) {
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        size_t rest = 0;
        long n = lineNumberIn(line, rest);
        if (n >= 0) out += file + ":" + std::to_string(n) + ": " + line.substr(rest) + "\n";
        else out += file + ": " + line + "\n";
    }
    return out;
}

static std::string definesText(const Defines& defines, const char* separator) {
    std::string text;
    for (const auto& [name, value] : defines) text += (text.empty() ? "" : separator) + name + " " + std::to_string(value);
    return text;
}

std::string insertDefines(const std::string& source, const Defines& defines) {
    if (defines.empty()) return source;
    std::string lines;
    for (const auto& [name, value] : defines) lines += "#define " + name + " " + std::to_string(value) + "\n";
    // #version must come first; comments and blank lines may stand before it.
    size_t version = source.find("#version");
    if (version == std::string::npos) return lines + "#line 1\n" + source;
    size_t end = source.find('\n', version);
    if (end == std::string::npos) return source + "\n" + lines;
    long line = 1 + long(std::count(source.begin(), source.begin() + long(end), '\n'));
    // GLSL 3.30 #line N: the line after the directive is line N.
    return source.substr(0, end + 1) + lines + "#line " + std::to_string(line + 1) + "\n" + source.substr(end + 1);
}

std::string toGLSLES(const std::string& source) {
    size_t version = source.find("#version 330");
    if (version == std::string::npos) return source;
    size_t end = source.find('\n', version);
    long line = 1 + long(std::count(source.begin(), source.begin() + long(version), '\n'));
    // ES gives fragment shaders no default float precision, and no sampler but 2D and cube one.
    std::string precision = "precision highp float; precision highp int; precision highp sampler2D; "
                            "precision highp samplerCube; precision highp sampler3D; precision highp sampler2DArray; "
                            "precision highp sampler2DShadow; precision highp samplerCubeShadow; "
                            "precision highp sampler2DArrayShadow;";
    std::string head = source.substr(0, version) + "#version 300 es\n" + precision + "\n#line " +
                       std::to_string(line + 1) + "\n";
    return end == std::string::npos ? head : head + source.substr(end + 1);
}

ShaderVariants::ShaderVariants(std::string vertexFile, std::string fragmentFile)
    : vertexFile_(std::move(vertexFile)), fragmentFile_(std::move(fragmentFile)) {}

GLuint ShaderVariants::get(const Defines& defines) {
    std::string key = definesText(defines, " ");
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second;
    GLuint program = LoadShaders(vertexFile_.c_str(), fragmentFile_.c_str(), defines);
    if (program) programs_[key] = program;
    return program;
}

void ShaderVariants::deleteAll() {
    for (auto& [key, program] : programs_) glDeleteProgram(program);
    programs_.clear();
}

}  // namespace ogl

namespace {

std::string infoLog(GLuint object, bool program) {
    GLint length = 0;
    if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    if (length <= 1) return "";  // the text reads &v[0] of an empty vector here
    std::vector<char> message(size_t(length) + 1, '\0');
    if (program) glGetProgramInfoLog(object, length, nullptr, message.data());
    else glGetShaderInfoLog(object, length, nullptr, message.data());
    return message.data();
}

// Compiles one file into `shader`, specialised by `defines`; prints the log with the file name
// on failure.
bool compileFile(GLuint shader, const char* path, const ogl::Defines& defines) {
    std::string found = ogl::findResourceOrComplain(path ? path : "");
    if (found.empty()) return false;
    std::string code, error;
    if (!ogl::readFile(found, code, error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return false;
    }
    if (code.empty()) {
        std::fprintf(stderr, "%s: the shader file is empty\n", found.c_str());
        return false;
    }
    // The text prepends "\n" to each line it reads, which shifts the driver's line numbers
    // by one; the file goes in verbatim so that errors name the right line.
    if (defines.empty()) std::printf("Compiling shader : %s\n", path);
    else std::printf("Compiling shader : %s (%s)\n", path, ogl::definesText(defines, ", ").c_str());
#ifdef __EMSCRIPTEN__
    code = ogl::toGLSLES(code);  // the same file, in WebGL 2's dialect
#endif
    code = ogl::insertDefines(code, defines);
    const char* source = code.c_str();
    GLint length = GLint(code.size());
    glShaderSource(shader, 1, &source, &length);
    glCompileShader(shader);
    GLint result = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &result);
    std::string log = infoLog(shader, false);
    if (result != GL_TRUE) {
        std::fprintf(stderr, "%s: does not compile\n%s", found.c_str(),
                     ogl::annotateShaderLog(found, log.empty() ? "no log from the driver" : log).c_str());
        return false;
    }
    return true;
}

// Links `program` from its attached `shaders`, which are detached and deleted after, whatever
// happens; the program, or 0 after printing the log under `name` (and deleting it).
GLuint linkProgram(GLuint program, std::initializer_list<GLuint> shaders, const std::string& name) {
    std::printf("Linking program\n");
    glLinkProgram(program);
    GLint result = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &result);
    std::string log = infoLog(program, true);
    for (GLuint shader : shaders) {
        glDetachShader(program, shader);
        glDeleteShader(shader);
    }
    if (result != GL_TRUE) {
        std::fprintf(stderr, "%s: does not link\n%s", name.c_str(),
                     ogl::annotateShaderLog(name, log.empty() ? "no log from the driver" : log).c_str());
        glDeleteProgram(program);
        return 0;
    }
    return program;
}

}  // namespace

GLuint LoadShaders(const char* vertex_file_path, const char* fragment_file_path) {
    return LoadShaders(vertex_file_path, fragment_file_path, ogl::Defines());
}

GLuint LoadShaders(const char* vertex_file_path, const char* fragment_file_path, const ogl::Defines& defines) {
    GLuint VertexShaderID = glCreateShader(GL_VERTEX_SHADER);
    GLuint FragmentShaderID = glCreateShader(GL_FRAGMENT_SHADER);
    bool compiled = compileFile(VertexShaderID, vertex_file_path, defines);
    compiled = compileFile(FragmentShaderID, fragment_file_path, defines) && compiled;  // report both files
    if (!compiled) {
        glDeleteShader(VertexShaderID);
        glDeleteShader(FragmentShaderID);
        return 0;
    }

    GLuint ProgramID = glCreateProgram();
    glAttachShader(ProgramID, VertexShaderID);
    glAttachShader(ProgramID, FragmentShaderID);
    return linkProgram(ProgramID, {VertexShaderID, FragmentShaderID},
                       std::string(vertex_file_path) + " + " + fragment_file_path);
}

GLuint LoadTransformFeedbackShader(const char* vertex_file_path, const std::vector<const char*>& varyings,
                                   const ogl::Defines& defines) {
    GLuint VertexShaderID = glCreateShader(GL_VERTEX_SHADER);
    if (!compileFile(VertexShaderID, vertex_file_path, defines)) {
        glDeleteShader(VertexShaderID);
        return 0;
    }
    GLuint ProgramID = glCreateProgram();
    glAttachShader(ProgramID, VertexShaderID);
#ifdef __EMSCRIPTEN__
    // OpenGL ES links no program without a fragment shader, even one that only captures vertices.
    GLuint FragmentShaderID = glCreateShader(GL_FRAGMENT_SHADER);
    const char* nothing = "#version 300 es\nvoid main() {}\n";
    glShaderSource(FragmentShaderID, 1, &nothing, nullptr);
    glCompileShader(FragmentShaderID);
    glAttachShader(ProgramID, FragmentShaderID);
    glTransformFeedbackVaryings(ProgramID, GLsizei(varyings.size()), varyings.data(), GL_INTERLEAVED_ATTRIBS);
    return linkProgram(ProgramID, {VertexShaderID, FragmentShaderID}, vertex_file_path);
#endif
    // Before linking: the link decides where each captured output goes.
    glTransformFeedbackVaryings(ProgramID, GLsizei(varyings.size()), varyings.data(), GL_INTERLEAVED_ATTRIBS);
    return linkProgram(ProgramID, {VertexShaderID}, vertex_file_path);
}
