// Shared between the context files; not for lessons.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "context.hpp"

namespace ogl {

// A current headless GL context (EGL or OSMesa) without a framebuffer of ours yet.
struct NativeContext {
    virtual ~NativeContext() = default;
    std::string description;
    bool osmesa = false;
};

std::unique_ptr<NativeContext> makeEglContext(const ContextConfig& config, std::string& error);
std::unique_ptr<NativeContext> makeOSMesaContext(const ContextConfig& config, std::string& error);
// Checks that glClear and friends reach OSMesa, not libGL (see context_osmesa.cpp).
bool osmesaOwnsCoreFunctions(std::string& error);

// Mesa unloads its driver at eglTerminate / XCloseDisplay, leaving allocations LeakSanitizer
// then pins on no module (so no suppression can name them). Keeping the driver loaded until
// exit costs nothing; call before tearing a context down.
void pinMesaDrivers();

std::unique_ptr<Context> createWindowContext(const ContextConfig& config, std::string& error);
std::unique_ptr<Context> createHeadlessContext(const ContextConfig& config, std::string& error);

// After a context is current: load GL through GLEW and check that it is 3.3 core.
bool loadGL(bool headless, bool gpuRequired, std::string& error);

// Reads the colour of `fbo` (its back buffer when backBuffer, for framebuffer 0) as RGBA8,
// top row first, leaving the pixel-store and binding state as it was.
bool readFramebufferTopDown(unsigned int fbo, bool backBuffer, int w, int h, std::vector<uint8_t>& rgba);

}  // namespace ogl
