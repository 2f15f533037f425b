// What the two GLFW contexts share, the window's (context_window.cpp) and the page's
// (context_web.cpp): the framebuffer's size, key presses, the window for common/controls.
// Include it after <GL/glew.h> and <GLFW/glfw3.h>.
#pragma once
#include <utility>

#include "context.hpp"

namespace ogl {

class GlfwContext : public Context {
public:
    GLFWwindow* window = nullptr;
    int samples_ = 0;

    unsigned int screenFramebuffer() const override { return 0; }
    int width() const override { return framebufferSize().first; }
    int height() const override { return framebufferSize().second; }
    bool headless() const override { return false; }
    bool keyPressedOnce(int key) override {
        if (key < 0 || key > GLFW_KEY_LAST) return false;
        bool down = glfwGetKey(window, key) == GLFW_PRESS;
        bool pressed = down && !keyWasDown_[key];
        keyWasDown_[key] = down;
        return pressed;
    }
    void* nativeWindow() override { return window; }
    int samples() const override { return samples_; }

protected:
    std::pair<int, int> framebufferSize() const {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        return {w, h};
    }

private:
    bool keyWasDown_[GLFW_KEY_LAST + 1] = {};
};

}  // namespace ogl
