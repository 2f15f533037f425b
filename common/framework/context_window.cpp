// The window backend: GLFW 3.3 with a forward-compatible 3.3 core context, as the text's
// lesson 1 opens with GLFW 2 (glfwOpenWindowHint → glfwWindowHint, glfwPollEvents added).
#include <GL/glew.h>
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <tuple>

#include "context_glfw.hpp"
#include "context_internal.hpp"
#include "mapwatch_x11.hpp"

namespace ogl {
namespace {

void onGlfwError(int code, const char* description) {
    std::fprintf(stderr, "GLFW error 0x%x: %s\n", code, description);
}

class WindowContext;
WindowContext* g_context = nullptr;  // GLFW's callbacks reach it here: one window a process

// The framebuffer's size and whether the window can be seen are kept from GLFW's callbacks
// (and the map watch), not asked each frame: under X11 each glfwGetFramebufferSize or
// glfwGetWindowAttrib is a round trip to the server, and five a frame made lesson 1's window
// frame 0.2 ms slower than the text's bare loop (issue 25).
class WindowContext : public GlfwContext {
public:
    ~WindowContext() override {
        g_context = nullptr;
        if (window) glfwDestroyWindow(window);
        pinMesaDrivers();
        glfwTerminate();
    }
    void listen() {
        g_context = this;
        std::tie(width_, height_) = framebufferSize();
        iconified_ = glfwGetWindowAttrib(window, GLFW_ICONIFIED);
        mapWatch_.start(window);
        glfwSetFramebufferSizeCallback(window, [](GLFWwindow*, int w, int h) {
            if (g_context) g_context->width_ = w, g_context->height_ = h;
        });
        glfwSetWindowIconifyCallback(window, [](GLFWwindow*, int iconified) {
            if (g_context) g_context->iconified_ = iconified == GLFW_TRUE;
        });
    }
    int width() const override { return width_; }
    int height() const override { return height_; }
    void present() override {
        glfwSwapBuffers(window);
        glfwPollEvents();
    }
    // An iconified X11 window keeps its size but is unmapped (ICCCM); Windows makes it 0x0.
    bool drawable() override { return width_ > 0 && height_ > 0 && !iconified_ && mapWatch_.mapped(); }
    void waitEvents(double seconds) override { glfwWaitEventsTimeout(seconds); }
    bool closeRequested() override {
        return glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS || glfwWindowShouldClose(window);
    }
    bool readPixels(std::vector<uint8_t>& rgba) override {
        int w = width(), h = height();
        if (samples_ == 0) return readFramebufferTopDown(0, true, w, h, rgba);
        // Mesa's glReadPixels of a multisampled window returns one sample per pixel, not their
        // average (measured on llvmpipe under Xvfb: hard edges). Resolve with a blit, as
        // headless does, so F12 saves what the window shows.
        GLint read = 0, draw = 0;
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
        GLuint fbo = 0, colour = 0;
        glGenRenderbuffers(1, &colour);
        glBindRenderbuffer(GL_RENDERBUFFER, colour);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        bool ok = readFramebufferTopDown(fbo, false, w, h, rgba);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &colour);
        return ok;
    }
    std::string description() const override { return "window (GLFW " + std::string(glfwGetVersionString()) + ")"; }

private:
    int width_ = 0, height_ = 0;
    bool iconified_ = false;
    MapWatch mapWatch_;
};

}  // namespace

std::unique_ptr<Context> createWindowContext(const ContextConfig& config, std::string& error) {
    if (config.software) setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
        error = "Failed to initialize GLFW (is there a display? try --backend egl)";
        return nullptr;
    }
    auto c = std::make_unique<WindowContext>();
    glfwWindowHint(GLFW_SAMPLES, config.samples);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    c->window = glfwCreateWindow(config.width, config.height, config.title.c_str(), nullptr, nullptr);
    if (!c->window) {
        error = "Failed to open GLFW window with an OpenGL 3.3 core context";
        return nullptr;
    }
    glfwMakeContextCurrent(c->window);
    glfwSwapInterval(config.vsync ? 1 : 0);
    c->samples_ = config.samples;
    // The text's glfwEnable(GLFW_STICKY_KEYS): a press between two polls is not lost.
    glfwSetInputMode(c->window, GLFW_STICKY_KEYS, GLFW_TRUE);
    c->listen();
    if (!loadGL(false, config.gpu, error)) return nullptr;
    GLint actual = 0;  // what the window really got, which may differ from the hint
    glGetIntegerv(GL_SAMPLES, &actual);
    c->samples_ = actual;
    return c;
}

}  // namespace ogl
