#include "glnames.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <iterator>

namespace ogl {

static GLuint g_highest[int(GLNameKind::Count)];

static void note(GLNameKind kind, GLsizei n, const GLuint* names) {
    GLuint& highest = g_highest[int(kind)];
    for (GLsizei i = 0; names && i < n; ++i) highest = std::max(highest, names[i]);
}

GLuint highestGLName(GLNameKind kind) { return g_highest[int(kind)]; }

// GLEW's entry points are pointers: each is replaced by one that calls the real function and
// notes the names it returned.
static PFNGLGENBUFFERSPROC realGenBuffers;
static PFNGLGENVERTEXARRAYSPROC realGenVertexArrays;
static PFNGLGENFRAMEBUFFERSPROC realGenFramebuffers;
static PFNGLGENRENDERBUFFERSPROC realGenRenderbuffers;
static PFNGLGENSAMPLERSPROC realGenSamplers;
static PFNGLGENQUERIESPROC realGenQueries;
static PFNGLCREATEPROGRAMPROC realCreateProgram;
static PFNGLCREATESHADERPROC realCreateShader;

static void GLAPIENTRY genBuffers(GLsizei n, GLuint* names) {
    realGenBuffers(n, names);
    note(GLNameKind::Buffer, n, names);
}
static void GLAPIENTRY genVertexArrays(GLsizei n, GLuint* names) {
    realGenVertexArrays(n, names);
    note(GLNameKind::VertexArray, n, names);
}
static void GLAPIENTRY genFramebuffers(GLsizei n, GLuint* names) {
    realGenFramebuffers(n, names);
    note(GLNameKind::Framebuffer, n, names);
}
static void GLAPIENTRY genRenderbuffers(GLsizei n, GLuint* names) {
    realGenRenderbuffers(n, names);
    note(GLNameKind::Renderbuffer, n, names);
}
static void GLAPIENTRY genSamplers(GLsizei n, GLuint* names) {
    realGenSamplers(n, names);
    note(GLNameKind::Sampler, n, names);
}
static void GLAPIENTRY genQueries(GLsizei n, GLuint* names) {
    realGenQueries(n, names);
    note(GLNameKind::Query, n, names);
}
static GLuint GLAPIENTRY createProgram() {
    GLuint name = realCreateProgram();
    note(GLNameKind::Program, 1, &name);
    return name;
}
static GLuint GLAPIENTRY createShader(GLenum type) {
    GLuint name = realCreateShader(type);
    note(GLNameKind::Program, 1, &name);
    return name;
}

template <typename F>
static void wrap(F& glewPointer, F& real, F tracked) {
    if (glewPointer == tracked || !glewPointer) return;  // a second App in one process, or no function
    real = glewPointer;
    glewPointer = tracked;
}

void trackGLNames() {
    std::fill(std::begin(g_highest), std::end(g_highest), 0u);
    wrap(__glewGenBuffers, realGenBuffers, genBuffers);
    wrap(__glewGenVertexArrays, realGenVertexArrays, genVertexArrays);
    wrap(__glewGenFramebuffers, realGenFramebuffers, genFramebuffers);
    wrap(__glewGenRenderbuffers, realGenRenderbuffers, genRenderbuffers);
    wrap(__glewGenSamplers, realGenSamplers, genSamplers);
    wrap(__glewGenQueries, realGenQueries, genQueries);
    wrap(__glewCreateProgram, realCreateProgram, createProgram);
    wrap(__glewCreateShader, realCreateShader, createShader);
}

}  // namespace ogl

// glGenTextures is GL 1.1: GLEW does not load it, the program calls libGL's (or, under OSMesa,
// the preloaded libOSMesa's: context_osmesa.cpp) directly. This definition stands in front of
// it for the program's own calls and forwards to the next one in the search order, the one the
// call would have reached.
extern "C" void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
    using Real = void(GLAPIENTRY*)(GLsizei, GLuint*);
    static Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "glGenTextures"));
    real(n, textures);
    ogl::note(ogl::GLNameKind::Texture, n, textures);
}
