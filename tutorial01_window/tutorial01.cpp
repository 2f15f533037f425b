// Tutorial 01: opening a window.
#include <GL/glew.h>  // always before gl.h and glfw3.h

#include <glm/glm.hpp>
using namespace glm;

#include "common/framework/app.hpp"

int main(int argc, char** argv) {
    // glfwInit, the window hints (4x MSAA, OpenGL 3.3 core), opening the window and glewInit
    // of the text happen here, for a window or headless alike (common/framework/app.cpp).
    ogl::App app(argc, argv, "Tutorial 01");
    if (!app.ok()) return app.exitCode();

    // Dark blue background (the text sets none; every lesson of the series uses this one).
    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);

    // The text's do { ... glfwSwapBuffers(); } while (no ESC && window open): app.frame()
    // swaps, polls the keyboard and returns false on ESC or when the window closes.
    while (app.frame()) {
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        glClear(GL_COLOR_BUFFER_BIT);
        // Draw nothing, see you in tutorial 2 !
    }

    return app.exitCode();
}
