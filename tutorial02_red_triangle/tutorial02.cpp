// Tutorial 02: the first triangle.
#include <GL/glew.h>

#include <glm/glm.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/shader.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 02 - Red triangle");
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);

    // A core profile draws nothing without a bound vertex array object.
    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    // Create and compile our GLSL program from the shaders
    GLuint programID = LoadShaders("SimpleVertexShader.vertexshader", "SimpleFragmentShader.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");

    // An array of 3 vectors which represents 3 vertices: bottom left, bottom right, top centre.
    static const GLfloat g_vertex_buffer_data[] = {
        -1.0f, -1.0f, 0.0f,
         1.0f, -1.0f, 0.0f,
         0.0f,  1.0f, 0.0f,
    };

    // This will identify our vertex buffer
    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    // Give our vertices to OpenGL, once.
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_vertex_buffer_data), g_vertex_buffer_data, GL_STATIC_DRAW);

    while (app.frame()) {
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        glClear(GL_COLOR_BUFFER_BIT);

        // Use our shader
        glUseProgram(programID);

        // 1st attribute buffer : vertices
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(
            0,         // attribute 0. No particular reason for 0, but must match the layout in the shader.
            3,         // size
            GL_FLOAT,  // type
            GL_FALSE,  // normalized?
            0,         // stride
            (void*)0   // array buffer offset
        );

        // Draw the triangle !
        glDrawArrays(GL_TRIANGLES, 0, 3);  // Starting from vertex 0; 3 vertices total -> 1 triangle

        glDisableVertexAttribArray(0);
    }

    // Cleanup VBO, shader and VAO
    glDeleteBuffers(1, &vertexbuffer);
    glDeleteProgram(programID);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
