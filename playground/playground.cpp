// Playground: the smallest lesson, for you to hack in.
// Start here: paste a lesson's set-up (buffers, LoadShaders) above the loop and its drawing
// inside it. Put shader files next to this file; the build copies them beside the program.
// Run it from build/playground, or from anywhere: it finds its files by itself.
#include <GL/glew.h>

#include <glm/glm.hpp>
using namespace glm;

#include "common/framework/app.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Playground");
    if (!app.ok()) return app.exitCode();

    // Dark blue background
    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    while (app.frame()) {
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        // Draw here.
    }

    glDeleteVertexArrays(1, &VertexArrayID);
    return app.exitCode();
}
