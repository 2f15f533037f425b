// The web backend: the page's canvas through emscripten's GLFW, a WebGL 2 context (OpenGL ES
// 3.0). The lesson's `while (app.frame())` loop runs as written: present() hands the browser
// its turn (ASYNCIFY unwinds and rewinds the stack), so the canvas shows the frame and the
// page's controls and input run between two frames.
#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <emscripten.h>

#include <cstdio>

#include "context_glfw.hpp"
#include "context_internal.hpp"

namespace ogl {
namespace {

// vsync: the next animation frame, as a window waits for the display; else a zero-delay
// message (setTimeout(0) is clamped to 4 ms after a few nested calls), for --benchmark.
EM_ASYNC_JS(void, waitForBrowser, (int vsync), {
    await new Promise(resolve => {
        if (vsync) { requestAnimationFrame(() => resolve()); return; }
        const channel = new MessageChannel();
        channel.port1.onmessage = () => resolve();
        channel.port2.postMessage(0);
    });
});

class WebContext : public GlfwContext {
public:
    bool vsync = true;

    ~WebContext() override {
        if (window) glfwDestroyWindow(window);
        glfwTerminate();
    }
    void present() override {
        glfwSwapBuffers(window);
        waitForBrowser(vsync ? 1 : 0);
        glfwPollEvents();
    }
    // WebGL's glFinish returns at once (Chromium runs GL in another process); reading a pixel
    // back waits for every command before it, so the frame's time includes the GPU's work.
    void finish() override {
        GLint read = 0;
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);  // the canvas: RGBA8, whatever the lesson left bound
        uint8_t pixel[4];
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    }
    // A page has no ESC-to-quit: ESC gives the mouse back to the page (pointer lock).
    bool closeRequested() override { return false; }
    // WebGL resolves a multisampled canvas when it is read; call before present().
    bool readPixels(std::vector<uint8_t>& rgba) override {
        return readFramebufferTopDown(0, true, width(), height(), rgba);
    }
    std::string description() const override { return "web (WebGL 2 through emscripten's GLFW)"; }
};

}  // namespace

bool loadGL(bool, bool, std::string&) { return true; }  // WebGL's functions need no loading

std::unique_ptr<Context> createContext(const ContextConfig& config, std::string& error) {
    if (!glfwInit()) {
        error = "Failed to initialize GLFW";
        return nullptr;
    }
    auto c = std::make_unique<WebContext>();
    // WebGL offers antialiasing on or off, not a sample count: the browser picks it (4 here).
    glfwWindowHint(GLFW_SAMPLES, config.samples);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    glfwWindowHint(GLFW_ALPHA_BITS, 0);  // an opaque canvas: the lessons clear alpha to 0
    c->window = glfwCreateWindow(config.width, config.height, config.title.c_str(), nullptr, nullptr);
    if (!c->window) {
        error = "this browser gives no WebGL 2 context";
        return nullptr;
    }
    glfwMakeContextCurrent(c->window);
    c->vsync = config.vsync;
    // No GLFW_STICKY_KEYS (emscripten's GLFW lacks it): the browser queues key events between frames anyway.
    GLint actual = 0;
    glGetIntegerv(GL_SAMPLES, &actual);
    c->samples_ = actual;
    return c;
}

bool prepareOSMesaProcess(char**, std::string& error) {
    error = "--backend osmesa: not in the web build";
    return false;
}

}  // namespace ogl
