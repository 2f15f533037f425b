// One small API over the three ways to get an OpenGL 3.3 core context (DESIGN §3):
// a GLFW window, headless EGL (a GPU device or Mesa surfaceless) and headless OSMesa.
// This header includes no GL header, so the OSMesa file can include <GL/osmesa.h> without GLEW.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "args.hpp"

namespace ogl {

struct ContextConfig {
    Backend backend = Backend::Egl;
    bool gpu = false, software = false, verbose = false;
    int width = 1024, height = 768;
    int samples = 0;
    bool vsync = true;  // window only; off for --benchmark
    std::string title;
};

class Context {
public:
    virtual ~Context() = default;
    // The framebuffer a lesson binds where the tutorial binds 0.
    virtual unsigned int screenFramebuffer() const = 0;
    virtual int width() const = 0;
    virtual int height() const = 0;
    virtual bool headless() const = 0;
    // Ends a frame: swap and poll events in a window, resolve the samples headless.
    virtual void present() = 0;
    // Waits until the GPU has done every command so far (the frame times of --benchmark).
    virtual void finish();
    // False while there is nothing to draw into: a minimised or unmapped window, or a 0x0
    // framebuffer. Always true headless.
    virtual bool drawable() { return true; }
    // Sleeps until an event arrives or `seconds` pass (a window waiting to be restored).
    virtual void waitEvents(double seconds) { (void)seconds; }
    // ESC pressed or the window closed. Never true headless.
    virtual bool closeRequested() = 0;
    // True once for each press of the key (GLFW key code). Never true headless.
    virtual bool keyPressedOnce(int key) = 0;
    // The frame as RGBA8, top row first. Call before present().
    virtual bool readPixels(std::vector<uint8_t>& rgba) = 0;
    // Where the GLFW window is, for common/controls; nullptr headless.
    virtual void* nativeWindow() { return nullptr; }
    virtual std::string description() const = 0;
    virtual int samples() const = 0;
    // GL objects the context itself owns (the headless framebuffers), not the lesson's.
    virtual void ownObjects(std::vector<unsigned int>& framebuffers, std::vector<unsigned int>& renderbuffers) const {
        framebuffers.clear();
        renderbuffers.clear();
    }
};

std::unique_ptr<Context> createContext(const ContextConfig& config, std::string& error);

// For --backend osmesa: gives libOSMesa precedence over libGL for this process by
// re-executing it once with LD_PRELOAD (see context_osmesa.cpp for why). Returns only when
// the process is ready (true) or the re-exec failed (false, with error).
bool prepareOSMesaProcess(char** argv, std::string& error);

}  // namespace ogl
