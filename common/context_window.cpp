// The window backend: GLFW 3.3 with a forward-compatible 3.3 core context, as the text's
// lesson 1 opens with GLFW 2 (glfwOpenWindowHint → glfwWindowHint, glfwPollEvents added).
#include <GL/glew.h>
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>

#include "context_internal.hpp"

namespace ogl {
namespace {

void onGlfwError(int code, const char* description) {
    std::fprintf(stderr, "GLFW error 0x%x: %s\n", code, description);
}

class WindowContext : public Context {
public:
    GLFWwindow* window = nullptr;
    int samples_ = 0;
    bool keyWasDown[GLFW_KEY_LAST + 1] = {};

    ~WindowContext() override {
        if (window) glfwDestroyWindow(window);
        pinMesaDrivers();
        glfwTerminate();
    }
    unsigned int screenFramebuffer() const override { return 0; }
    int width() const override {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        return w;
    }
    int height() const override {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        return h;
    }
    bool headless() const override { return false; }
    void present() override {
        glfwSwapBuffers(window);
        glfwPollEvents();
    }
    bool closeRequested() override {
        return glfwGetKey(window, GLFW_KEY_ESCAPE) == GLFW_PRESS || glfwWindowShouldClose(window);
    }
    bool keyPressedOnce(int key) override {
        if (key < 0 || key > GLFW_KEY_LAST) return false;
        bool down = glfwGetKey(window, key) == GLFW_PRESS;
        bool pressed = down && !keyWasDown[key];
        keyWasDown[key] = down;
        return pressed;
    }
    bool readPixels(std::vector<uint8_t>& rgba) override {
        return readFramebufferTopDown(0, true, width(), height(), rgba);
    }
    void* nativeWindow() override { return window; }
    int samples() const override { return samples_; }
    std::string description() const override { return "window (GLFW " + std::string(glfwGetVersionString()) + ")"; }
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
    if (!loadGL(false, config.gpu, error)) return nullptr;
    GLint actual = 0;  // what the window really got, which may differ from the hint
    glGetIntegerv(GL_SAMPLES, &actual);
    c->samples_ = actual;
    return c;
}

}  // namespace ogl
