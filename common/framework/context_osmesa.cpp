// Headless OSMesa, and what it takes to make GLEW and the GL 1.1 entry points work with it.
//
// Measured on Debian 12 (GLEW 2.2, Mesa 22.3): GLEW resolves every function through
// glXGetProcAddressARB of glvnd's libGL, which knows nothing of OSMesa, and the GL 1.0/1.1
// functions (glClear, glDrawArrays, glReadPixels, ...) are bound by the dynamic linker to
// whichever library comes first; with libGL first they silently do nothing under OSMesa.
// So, for the OSMesa backend only:
//   1. this file defines glXGetProcAddressARB, which answers from OSMesa while it is active
//      and forwards to the real one otherwise (the window and EGL backends);
//   2. the process re-executes itself once with libOSMesa in LD_PRELOAD, so that its gl*
//      symbols come before libGL's. osmesaOwnsCoreFunctions() proves it took effect.
#include <GL/osmesa.h>  // brings <GL/gl.h>; GLEW must stay out of this file (it undefines GLAPI)

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "context_internal.hpp"

namespace {
bool g_osmesaActive = false;
const char* const kPreloadedMark = "OGL_OSMESA_PRELOADED";
}  // namespace

using GLXextFuncPtr = void (*)();

extern "C" __attribute__((visibility("default"))) GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name) {
    if (g_osmesaActive) return reinterpret_cast<GLXextFuncPtr>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
    using Real = GLXextFuncPtr (*)(const GLubyte*);
    static Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
    return real ? real(name) : nullptr;
}

namespace ogl {

static std::string osmesaLibraryPath() {
    Dl_info info{};
    void* sym = dlsym(RTLD_DEFAULT, "OSMesaCreateContextAttribs");
    if (!sym || !dladdr(sym, &info) || !info.dli_fname) return "";
    return info.dli_fname;
}

bool prepareOSMesaProcess(char** argv, std::string& error) {
    if (std::getenv(kPreloadedMark)) return true;
    std::string lib = osmesaLibraryPath();
    char exe[4096];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
    if (lib.empty() || n <= 0) {
        error = "cannot locate libOSMesa or this executable to give OSMesa precedence";
        return false;
    }
    exe[n] = '\0';
    std::string preload = lib;
    if (const char* old = std::getenv("LD_PRELOAD"); old && *old) preload += std::string(" ") + old;
    setenv("LD_PRELOAD", preload.c_str(), 1);
    setenv(kPreloadedMark, "1", 1);
    execv(exe, argv);
    error = std::string("re-executing with libOSMesa preloaded failed: ") + std::strerror(errno);
    return false;
}

bool osmesaOwnsCoreFunctions(std::string& error) {
    void* handle = dlopen(osmesaLibraryPath().c_str(), RTLD_NOW | RTLD_NOLOAD);
    void* fromOSMesa = handle ? dlsym(handle, "glClear") : nullptr;
    void* bound = dlsym(RTLD_DEFAULT, "glClear");
    if (handle) dlclose(handle);
    if (!fromOSMesa || fromOSMesa != bound) {
        error = "glClear is not OSMesa's: run with LD_PRELOAD=" + osmesaLibraryPath() +
                " (the program normally does this itself)";
        return false;
    }
    return true;
}

namespace {
struct OSMesaNative : NativeContext {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;  // OSMesa's own framebuffer; lessons draw into the App's FBO
    ~OSMesaNative() override {
        if (context) OSMesaDestroyContext(context);
        g_osmesaActive = false;
    }
};
}  // namespace

std::unique_ptr<NativeContext> makeOSMesaContext(const ContextConfig& config, std::string& error) {
    if (!osmesaOwnsCoreFunctions(error)) return nullptr;
    auto c = std::make_unique<OSMesaNative>();
    c->osmesa = true;
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    c->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!c->context) {
        error = "OSMesaCreateContextAttribs could not create an OpenGL 3.3 core context";
        return nullptr;
    }
    c->buffer.assign(size_t(config.width) * size_t(config.height) * 4, 0);
    if (!OSMesaMakeCurrent(c->context, c->buffer.data(), GL_UNSIGNED_BYTE, config.width, config.height)) {
        error = "OSMesaMakeCurrent failed";
        return nullptr;
    }
    g_osmesaActive = true;
    c->description = "osmesa";
    return c;
}

}  // namespace ogl
