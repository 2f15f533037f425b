// Headless EGL: a hardware device when one exists (EGL_EXT_device_enumeration), else Mesa's
// surfaceless platform. The context is made current without a surface; the App renders into
// its own framebuffer object.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>
#include <link.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "context_internal.hpp"

namespace ogl {
namespace {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string eglErrorName() {
    char buf[32];
    std::snprintf(buf, sizeof buf, "EGL error 0x%04x", unsigned(eglGetError()));
    return buf;
}

int pinDriver(struct dl_phdr_info* info, size_t, void*) {
    const char* name = info->dlpi_name;
    if (name && (std::strstr(name, "_dri.so") || std::strstr(name, "libgallium")))
        dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
    return 0;
}

struct EglContext : NativeContext {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    ~EglContext() override {
        if (display == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
        pinMesaDrivers();
        eglTerminate(display);
        eglReleaseThread();
    }
};

// Initialises `display` and creates a current 3.3 core context on it.
bool makeCurrentOn(EglContext& c, EGLDisplay display, std::string& error) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        error = "eglInitialize failed (" + eglErrorName() + ")";
        return false;
    }
    c.display = display;
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error = "this EGL display has no desktop OpenGL";
        return false;
    }
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) {
        // Surfaceless Mesa may offer configs without pbuffer support.
        const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        if (!eglChooseConfig(display, any, &config, 1, &count) || count < 1) {
            error = "no EGL config with desktop OpenGL";
            return false;
        }
    }
    // A debug context, so that KHR_debug reports every GL error (falls back without).
    for (int debug = 1; debug >= 0 && c.context == EGL_NO_CONTEXT; --debug) {
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                         EGL_CONTEXT_MINOR_VERSION, 3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         debug ? EGL_CONTEXT_OPENGL_DEBUG : EGL_NONE, EGL_TRUE,
                                         EGL_NONE};
        c.context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    }
    if (c.context == EGL_NO_CONTEXT) {
        error = "cannot create an OpenGL 3.3 core context (" + eglErrorName() + ")";
        return false;
    }
    if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
        const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        c.surface = eglCreatePbufferSurface(display, config, pbufferAttribs);
    }
    if (!eglMakeCurrent(display, c.surface, c.surface, c.context)) {
        error = "eglMakeCurrent failed (" + eglErrorName() + ")";
        return false;
    }
    return true;
}

}  // namespace

void pinMesaDrivers() { dl_iterate_phdr(pinDriver, nullptr); }

std::unique_ptr<NativeContext> makeEglContext(const ContextConfig& config, std::string& error) {
    // Mesa otherwise may pick a DRM driver; --software pins llvmpipe.
    if (config.software) {
        setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
        setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    }
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!clientExtensions || !getPlatformDisplay) {
        error = "EGL has no client extensions (eglGetPlatformDisplayEXT); install libegl-mesa0 or a GPU driver";
        return nullptr;
    }

    // 1. A hardware device: any device that is not Mesa's software one.
    std::string tried;
    if (!config.software && hasExtension(clientExtensions, "EGL_EXT_device_enumeration") &&
        hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        auto queryDeviceString =
            reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (queryDevices && queryDeviceString && queryDevices(16, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                const char* ext = queryDeviceString(devices[i], EGL_EXTENSIONS);
                if (hasExtension(ext, "EGL_MESA_device_software")) continue;
                auto c = std::make_unique<EglContext>();
                EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                std::string why;
                if (display != EGL_NO_DISPLAY && makeCurrentOn(*c, display, why)) {
                    const char* vendor = eglQueryString(display, EGL_VENDOR);
                    c->description = "egl device " + std::to_string(i) + " (" + (vendor ? vendor : "?") + ")";
                    return c;
                }
                tried += " device " + std::to_string(i) + ": " + (why.empty() ? "no display" : why) + ";";
            }
        }
    }
    if (config.gpu) {
        error = "--gpu: no hardware EGL device could be used;" + (tried.empty() ? std::string(" none found") : tried);
        return nullptr;
    }

    // 2. Mesa surfaceless (llvmpipe on a machine without a GPU).
    if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        error = "EGL offers neither a hardware device nor EGL_MESA_platform_surfaceless" + tried;
        return nullptr;
    }
    auto c = std::make_unique<EglContext>();
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY || !makeCurrentOn(*c, display, error)) {
        if (error.empty()) error = "no surfaceless EGL display";
        error = "Mesa surfaceless EGL: " + error;
        return nullptr;
    }
    c->description = "egl surfaceless (Mesa)";
    return c;
}

}  // namespace ogl
