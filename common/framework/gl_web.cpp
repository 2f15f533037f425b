// The few desktop GL calls of common/web/GL/glew.h that WebGL 2 has no single call for.
#include <GL/glew.h>

#include <cstring>
#include <map>
#include <string>
#include <utility>

namespace ogl::web {

bool hasExtension(const char* name) {
    // WebGL names its extensions without the GL_ prefix; emscripten lists them with it.
    std::string wanted = std::string("GL_") + name;
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i) {
        const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (e && (wanted == e || std::strcmp(e, name) == 0)) return true;
    }
    return false;
}

}  // namespace ogl::web

namespace {

// (texture, level) -> (width, height) of each 2D level uploaded.
std::map<std::pair<GLuint, GLint>, std::pair<GLint, GLint>> g_levelSizes;

void noteLevel(GLenum target, GLint level, GLsizei width, GLsizei height) {
    if (target != GL_TEXTURE_2D) return;
    GLint texture = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    g_levelSizes[{GLuint(texture), level}] = {width, height};
}

}  // namespace

#undef glTexImage2D
#undef glCompressedTexImage2D

void oglWebTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border,
                      GLenum format, GLenum type, const void* pixels) {
    // Desktop GL takes any pixel type for an empty depth texture (the text's GL_FLOAT); ES 3.0
    // takes only the one of its format. With no pixels the type says nothing: use that one.
    if (!pixels && format == GL_DEPTH_COMPONENT) {
        if (internalformat == GL_DEPTH_COMPONENT16) type = GL_UNSIGNED_SHORT;
        else if (internalformat == GL_DEPTH_COMPONENT24) type = GL_UNSIGNED_INT;
        else if (internalformat == GL_DEPTH_COMPONENT32F) type = GL_FLOAT;
    }
    glTexImage2D(target, level, internalformat, width, height, border, format, type, pixels);
    noteLevel(target, level, width, height);
}

void oglWebCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height,
                                GLint border, GLsizei imageSize, const void* data) {
    glCompressedTexImage2D(target, level, internalformat, width, height, border, imageSize, data);
    noteLevel(target, level, width, height);
}

void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
    *params = 0;
    GLint texture = 0;
    if (target != GL_TEXTURE_2D) return;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    auto it = g_levelSizes.find({GLuint(texture), level});
    if (it == g_levelSizes.end()) return;
    if (pname == GL_TEXTURE_WIDTH) *params = it->second.first;
    if (pname == GL_TEXTURE_HEIGHT) *params = it->second.second;
}

// Draws the level with texelFetch into an RGBA8 target and reads that back: a compressed
// texture cannot be attached to a framebuffer, but it can be sampled.
void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels) {
    GLint width = 0, height = 0;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &width);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &height);
    if (width == 0 || height == 0 || format != GL_RGBA || type != GL_UNSIGNED_BYTE) return;
    static const char* vs = "#version 300 es\nvoid main() { vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, "
                            "gl_VertexID == 2 ? 3.0 : -1.0); gl_Position = vec4(p, 0.0, 1.0); }\n";
    static const char* fs = "#version 300 es\nprecision highp float; uniform highp sampler2D t; uniform int level;\n"
                            "out vec4 c; void main() { c = texelFetch(t, ivec2(gl_FragCoord.xy), level); }\n";
    GLint texture = 0, program = 0, fbo = 0, vao = 0, viewport[4], unit = 0, pack = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
    GLboolean depth = glIsEnabled(GL_DEPTH_TEST), blend = glIsEnabled(GL_BLEND), cull = glIsEnabled(GL_CULL_FACE);

    auto compile = [](GLenum kind, const char* source) {
        GLuint s = glCreateShader(kind);
        glShaderSource(s, 1, &source, nullptr);
        glCompileShader(s);
        return s;
    };
    GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs), p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLuint colour = 0, target2 = 0, emptyVao = 0;
    glGenTextures(1, &colour);
    glBindTexture(GL_TEXTURE_2D, colour);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &target2);
    glBindFramebuffer(GL_FRAMEBUFFER, target2);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    glGenVertexArrays(1, &emptyVao);
    glBindVertexArray(emptyVao);
    glBindTexture(GL_TEXTURE_2D, GLuint(texture));  // on the unit that was active, so no other unit changes
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "t"), unit - GL_TEXTURE0);
    glUniform1i(glGetUniformLocation(p, "level"), level);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glViewport(0, 0, width, height);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);  // rows bottom first, as GL's are

    glPixelStorei(GL_PACK_ALIGNMENT, pack);
    if (depth) glEnable(GL_DEPTH_TEST);
    if (blend) glEnable(GL_BLEND);
    if (cull) glEnable(GL_CULL_FACE);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glUseProgram(GLuint(program));
    glBindVertexArray(GLuint(vao));
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(fbo));
    glDeleteProgram(p);
    glDeleteVertexArrays(1, &emptyVao);
    glDeleteFramebuffers(1, &target2);
    glDeleteTextures(1, &colour);
}
