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
// notes the names it returned. The glGen* functions share one signature.
using GenNames = void(GLAPIENTRY*)(GLsizei, GLuint*);
static GenNames realGen[int(GLNameKind::Count)];
static PFNGLCREATEPROGRAMPROC realCreateProgram;
static PFNGLCREATESHADERPROC realCreateShader;

template <GLNameKind kind>
static void GLAPIENTRY genNames(GLsizei n, GLuint* names) {
    realGen[int(kind)](n, names);
    note(kind, n, names);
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

template <typename F, typename G>
static void wrap(F& glewPointer, G& real, G tracked) {
    if (glewPointer == tracked || !glewPointer) return;  // a second App in one process, or no function
    real = glewPointer;
    glewPointer = tracked;
}

void trackGLNames() {
    std::fill(std::begin(g_highest), std::end(g_highest), 0u);
    wrap(__glewGenBuffers, realGen[int(GLNameKind::Buffer)], genNames<GLNameKind::Buffer>);
    wrap(__glewGenVertexArrays, realGen[int(GLNameKind::VertexArray)], genNames<GLNameKind::VertexArray>);
    wrap(__glewGenFramebuffers, realGen[int(GLNameKind::Framebuffer)], genNames<GLNameKind::Framebuffer>);
    wrap(__glewGenRenderbuffers, realGen[int(GLNameKind::Renderbuffer)], genNames<GLNameKind::Renderbuffer>);
    wrap(__glewGenSamplers, realGen[int(GLNameKind::Sampler)], genNames<GLNameKind::Sampler>);
    wrap(__glewGenQueries, realGen[int(GLNameKind::Query)], genNames<GLNameKind::Query>);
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
