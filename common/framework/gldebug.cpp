#include "gldebug.hpp"

#include <cstdio>
#include <cstring>

namespace ogl {
namespace {

int g_frame = -1;
int g_errors = 0;
int g_errorsAtLastCheck = 0;
bool g_installed = false;
bool g_verbose = false;

void printFrame(FILE* out) {
    if (g_frame < 0) std::fprintf(out, "set-up");
    else std::fprintf(out, "frame %d", g_frame);
}

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei, const GLchar* message,
                             const void*) {
    // API errors are what glGetError would report; the shader compiler's complaints are
    // reported by LoadShaders with the file name, so they are not counted twice.
    if (type == GL_DEBUG_TYPE_ERROR && source == GL_DEBUG_SOURCE_API) {
        ++g_errors;
        std::fprintf(stderr, "GL error in ");
        printFrame(stderr);
        std::fprintf(stderr, ": %s (id %u)\n", message, id);
    } else if (g_verbose && severity != GL_DEBUG_SEVERITY_NOTIFICATION) {
        std::fprintf(stderr, "GL debug (");
        printFrame(stderr);
        std::fprintf(stderr, "): %s\n", message);
    }
}

}  // namespace

const char* glErrorName(GLenum error) {
    switch (error) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    }
    return "unknown GL error";
}

const char* glFramebufferStatusName(GLenum status) {
    switch (status) {
        case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
        case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
        case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
        case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
        case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
        case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
        case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
        case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS: return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    }
    return "unknown framebuffer status";
}

bool installGLDebugOutput(bool verbose) {
    g_verbose = verbose;
    if (!GLEW_KHR_debug || !glDebugMessageCallback) return g_installed = false;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the message arrives inside the call that caused it
    glDebugMessageCallback(onDebugMessage, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    return g_installed = true;
}

bool glDebugOutputInstalled() { return g_installed; }

void setGLErrorFrame(int frame) { g_frame = frame; }

void checkGLErrors() {
    bool callbackSawSome = g_errors > g_errorsAtLastCheck;
    for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
        if (g_installed && callbackSawSome) continue;  // already printed by the callback
        ++g_errors;
        std::fprintf(stderr, "GL error in ");
        printFrame(stderr);
        std::fprintf(stderr, ": %s (0x%04x)\n", glErrorName(e), e);
    }
    g_errorsAtLastCheck = g_errors;
}

int glErrorCount() { return g_errors; }

void resetGLErrorCount() { g_errors = g_errorsAtLastCheck = 0; }

}  // namespace ogl
