// <GL/glew.h> of the web build: OpenGL ES 3.0 (WebGL 2) with the names the lessons use from
// desktop GL 3.3, so that the lesson sources do not fork (issue 24). Every line here is where
// WebGL 2 differs from the GL 3.3 core the text targets; each lesson page's "On the web"
// section says what its lesson sees of it. The web build puts this folder first on the include
// path; emscripten's own GL/glew.h (a GL 1.x/2.x emulation) is not used.
#pragma once
#include <GLES3/gl3.h>
#include <GLES2/gl2ext.h>

#include <cstdint>

// --- GLEW itself: nothing to load, every function is there once the context is current.
#define GLEW_OK 0
#define GLEW_ERROR_NO_GLX_DISPLAY 4
#define GLEW_ERROR_GLX_VERSION_11_ONLY 3
#define GLAPIENTRY
#define APIENTRY
inline GLboolean glewExperimental = GL_FALSE;
inline GLenum glewInit() { return GLEW_OK; }
inline const GLubyte* glewGetErrorString(GLenum) { return reinterpret_cast<const GLubyte*>("no error"); }
namespace ogl::web {
// Whether the WebGL context has the extension (WEBGL_compressed_texture_s3tc,
// EXT_texture_filter_anisotropic, EXT_disjoint_timer_query_webgl2, EXT_color_buffer_float):
// emscripten enables those it knows at context creation, and GL_EXTENSIONS lists what is on.
bool hasExtension(const char* name);
}  // namespace ogl::web
// WebGL has no debug output (KHR_debug, ARB_debug_output): errors come from glGetError after each
// frame (gldebug.cpp), and lesson 12 takes its fallback path. As GLEW leaves an extension's
// functions that the driver lacks, their pointers are null.
#define GLEW_KHR_debug false
#define GLEW_ARB_debug_output false
typedef void (*GLDEBUGPROC)(GLenum, GLenum, GLuint, GLenum, GLsizei, const GLchar*, const void*);
inline void (*glDebugMessageCallback)(GLDEBUGPROC, const void*) = nullptr;
inline void (*glDebugMessageCallbackARB)(GLDEBUGPROC, const void*) = nullptr;
inline void (*glDebugMessageControl)(GLenum, GLenum, GLenum, GLsizei, const GLuint*, GLboolean) = nullptr;
#define GLEW_EXT_texture_compression_s3tc ogl::web::hasExtension("WEBGL_compressed_texture_s3tc")
#define GLEW_EXT_texture_filter_anisotropic ogl::web::hasExtension("EXT_texture_filter_anisotropic")
#define GLEW_ARB_texture_filter_anisotropic false
#define GLEW_AMD_seamless_cubemap_per_texture false

// --- Enums of desktop GL that ES 3.0 lacks (their desktop values, so a switch over them compiles).
#define GL_CONTEXT_PROFILE_MASK 0x9126
#define GL_CONTEXT_CORE_PROFILE_BIT 0x00000001
#define GL_TEXTURE_CUBE_MAP_SEAMLESS 0x884F  // ES 3.0 samples cube maps seamlessly: enabling it is dropped
#define GL_SAMPLES_PASSED 0x8914             // the web has only GL_ANY_SAMPLES_PASSED: no fragment counts
#define GL_TIME_ELAPSED GL_TIME_ELAPSED_EXT
#define GL_TEXTURE_MAX_ANISOTROPY GL_TEXTURE_MAX_ANISOTROPY_EXT
#define GL_MAX_TEXTURE_MAX_ANISOTROPY GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT
#define GL_COMPRESSED_RGBA_S3TC_DXT1_EXT 0x83F1
#define GL_COMPRESSED_RGBA_S3TC_DXT3_EXT 0x83F2
#define GL_COMPRESSED_RGBA_S3TC_DXT5_EXT 0x83F3
#define GL_STACK_OVERFLOW 0x0503
#define GL_STACK_UNDERFLOW 0x0504
#define GL_TEXTURE_WIDTH 0x1000
#define GL_TEXTURE_HEIGHT 0x1001
#define GL_LEFT 0x0406  // lesson 12's deliberate mistake: invalid for glDepthFunc on the web too
#define GL_LINE 0x1B01
#define GL_FILL 0x1B02
#define GL_TEXTURE_2D_MULTISAMPLE 0x9100
#define GL_DEBUG_OUTPUT 0x92E0
#define GL_DEBUG_OUTPUT_SYNCHRONOUS 0x8242
#define GL_DEBUG_OUTPUT_SYNCHRONOUS_ARB 0x8242
#define GL_DEBUG_SOURCE_API 0x8246
#define GL_DEBUG_SOURCE_WINDOW_SYSTEM 0x8247
#define GL_DEBUG_SOURCE_SHADER_COMPILER 0x8248
#define GL_DEBUG_SOURCE_THIRD_PARTY 0x8249
#define GL_DEBUG_SOURCE_APPLICATION 0x824A
#define GL_DEBUG_TYPE_ERROR 0x824C
#define GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR 0x824D
#define GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR 0x824E
#define GL_DEBUG_TYPE_PORTABILITY 0x824F
#define GL_DEBUG_TYPE_PERFORMANCE 0x8250
#define GL_DEBUG_SEVERITY_HIGH 0x9146
#define GL_DEBUG_SEVERITY_MEDIUM 0x9147
#define GL_DEBUG_SEVERITY_LOW 0x9148
#define GL_DEBUG_SEVERITY_NOTIFICATION 0x826B
#define GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER 0x8CDB
#define GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER 0x8CDC
#define GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS 0x8DA8
typedef uint64_t GLuint64;
// GL_EXT_disjoint_timer_query_webgl2's results (emscripten names it with the EXT suffix).
extern "C" void glGetQueryObjectui64vEXT(GLuint id, GLenum pname, GLuint64* params);
inline void glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
    GLuint v = 0;
    glGetQueryObjectuiv(id, pname, &v);
    *params = GLint(v);
}
inline void glGetQueryObjectui64v(GLuint id, GLenum pname, GLuint64* params) { glGetQueryObjectui64vEXT(id, pname, params); }

// --- Calls of desktop GL, on what WebGL 2 has.
// Every texture a lesson attaches whole is a 2D one; WebGL 2 has no layered attachment.
inline void glFramebufferTexture(GLenum target, GLenum attachment, GLuint texture, GLint level) {
    glFramebufferTexture2D(target, attachment, GL_TEXTURE_2D, texture, level);
}
// ES 3.0's draw buffers name every attachment up to the one drawn to (GL_NONE for the others).
inline void glDrawBuffer(GLenum buffer) {
    if (buffer == GL_NONE || buffer == GL_BACK) {
        glDrawBuffers(1, &buffer);
        return;
    }
    GLenum buffers[16];
    GLsizei n = 0;
    for (GLenum b = GL_COLOR_ATTACHMENT0; b <= buffer && n < 16; ++b) buffers[n++] = b == buffer ? b : GL_NONE;
    glDrawBuffers(n, buffers);
}
inline void glClearDepth(double depth) { glClearDepthf(float(depth)); }
// Not on the web: glEnable/glIsEnabled of a desktop-only capability is dropped instead of raising
// GL_INVALID_ENUM (the one the lessons use is GL_TEXTURE_CUBE_MAP_SEAMLESS, always on in ES 3.0).
namespace ogl::web {
inline bool desktopOnlyCapability(GLenum cap) { return cap == GL_TEXTURE_CUBE_MAP_SEAMLESS; }
}  // namespace ogl::web
inline void oglWebEnable(GLenum cap) {
    if (!ogl::web::desktopOnlyCapability(cap)) glEnable(cap);
}
inline void oglWebDisable(GLenum cap) {
    if (!ogl::web::desktopOnlyCapability(cap)) glDisable(cap);
}
inline GLboolean oglWebIsEnabled(GLenum cap) {
    return ogl::web::desktopOnlyCapability(cap) ? GL_TRUE : glIsEnabled(cap);
}
#define glEnable oglWebEnable
#define glDisable oglWebDisable
#define glIsEnabled oglWebIsEnabled
// A texture's level size and pixels: WebGL 2 cannot ask a texture for them; the web build reads
// them through a framebuffer (context_web.cpp). Only GL_TEXTURE_2D, GL_RGBA / GL_UNSIGNED_BYTE.
void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params);
void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, void* pixels);
// So that glGetTexLevelParameteriv can answer, 2D uploads note each level's size.
void oglWebTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border,
                      GLenum format, GLenum type, const void* pixels);
void oglWebCompressedTexImage2D(GLenum target, GLint level, GLenum internalformat, GLsizei width, GLsizei height,
                                GLint border, GLsizei imageSize, const void* data);
#define glTexImage2D oglWebTexImage2D
#define glCompressedTexImage2D oglWebCompressedTexImage2D
// ES 3.0 has no glGetBufferSubData, WebGL 2 has (getBufferSubData), and emscripten exports it.
extern "C" void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);
