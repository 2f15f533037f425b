// Tutorial 04: a coloured cube, 12 triangles with a colour per vertex, and the Z-buffer.
#include <GL/glew.h>

#include <cmath>
#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/framework/cube.hpp"
#include "common/shader.hpp"

// A float in [0, 1) from the generator, the same on every standard library.
static float random01(std::mt19937& rng) { return float(rng() >> 8) * (1.0f / 16777216.0f); }

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 04 - Colored Cube",
                 {ogl::Knob::choice("colors", "random", "vertex colours: random from --seed, or from the position",
                                    {"random", "position"}),
                  ogl::Knob::flag("animate-colors", "the exercise: new colours every frame (glBufferData each frame)"),
                  ogl::Knob::choice("depth-test", "on", "the Z-buffer (off shows the problem it solves)", {"on", "off"}),
                  ogl::Knob::choice("cull", "none", "face culling", {"none", "back"}),
                  ogl::Knob::flag("with-triangle", "the exercise: the cube and a triangle, two MVPs, one shader")});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);


    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("TransformVertexShader.vertexshader", "ColorFragmentShader.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");

    // The text's note: "if you don't see the problem, put the camera at (4,3,-3)".
    glm::mat4 View = glm::lookAt(glm::vec3(4, 3, -3), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    glm::mat4 Model = glm::mat4(1.0f);

    // Our vertices: 12 triangles, 12*3 vertices, in common/framework/cube.hpp (lessons 5 and 6 reuse
    // them). The text's array is cut short and partly wrong; that one is complete.
    using ogl::cube::g_vertex_buffer_data;

    // One colour for each vertex. The text lists 36 colours "generated randomly"; the
    // exercise asks for our own: random from --seed, or from the vertex position.
    static GLfloat g_color_buffer_data[12 * 3 * 3];
    GLfloat randomColors[12 * 3 * 3], phase[12 * 3 * 3];
    std::mt19937 rng(app.seed());
    for (int i = 0; i < 12 * 3 * 3; i++) {
        randomColors[i] = random01(rng);
        phase[i] = 6.2831853f * random01(rng);
    }

    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_vertex_buffer_data), g_vertex_buffer_data, GL_STATIC_DRAW);

    GLuint colorbuffer;  // filled in the loop: --colors can change while the lesson runs
    glGenBuffers(1, &colorbuffer);

    // The exercise's second object: lesson 3's triangle, beside the cube, in one red.
    static const GLfloat g_triangle_buffer_data[] = {-1.0f, -1.0f, 0.0f, 1.0f, -1.0f, 0.0f, 0.0f, 1.0f, 0.0f};
    static const GLfloat g_triangle_color_data[] = {1, 0, 0, 1, 0, 0, 1, 0, 0};
    glm::mat4 TriangleModel = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 3.0f));
    GLuint trianglebuffer, trianglecolorbuffer;
    glGenBuffers(1, &trianglebuffer);
    glBindBuffer(GL_ARRAY_BUFFER, trianglebuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_triangle_buffer_data), g_triangle_buffer_data, GL_STATIC_DRAW);
    glGenBuffers(1, &trianglecolorbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, trianglecolorbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_triangle_color_data), g_triangle_color_data, GL_STATIC_DRAW);

    // Draws `count` vertices from the two buffers with the given MVP.
    auto draw = [&](GLuint positions, GLuint colors, int count, const glm::mat4& mvp) {
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &mvp[0][0]);
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, positions);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, colors);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glDrawArrays(GL_TRIANGLES, 0, count);
        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
    };

    while (app.frame()) {
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        // Enable depth test: accept a fragment if it is closer to the camera than the former one.
        if (app.knob("depth-test") == "on") {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
        } else {
            glDisable(GL_DEPTH_TEST);
        }
        if (app.knob("cull") == "back") glEnable(GL_CULL_FACE);
        else glDisable(GL_CULL_FACE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        if (app.changed({"colors", "animate-colors"})) {  // the colours, from the position or random ones
            for (int i = 0; i < 12 * 3 * 3; i++)
                g_color_buffer_data[i] =
                    app.knob("colors") == "position" ? 0.5f + 0.5f * g_vertex_buffer_data[i] : randomColors[i];
            glBindBuffer(GL_ARRAY_BUFFER, colorbuffer);
            glBufferData(GL_ARRAY_BUFFER, sizeof(g_color_buffer_data), g_color_buffer_data, GL_STATIC_DRAW);
        }

        // The projection follows the framebuffer's aspect, each frame: a window may be resized.
        glm::mat4 Projection =
            glm::perspective(glm::radians(45.0f), float(app.width()) / float(app.height()), 0.1f, 100.0f);
        glm::mat4 MVP = Projection * View * Model;

        if (app.knobOn("animate-colors")) {  // new colours each frame, a smooth wave from each vertex's own phase
            GLfloat animated[12 * 3 * 3];
            for (int i = 0; i < 12 * 3 * 3; i++)
                animated[i] = 0.5f + 0.5f * std::sin(float(app.time()) * 2.0f + phase[i] + g_color_buffer_data[i]);
            glBindBuffer(GL_ARRAY_BUFFER, colorbuffer);  // bind the right buffer before glBufferData
            glBufferData(GL_ARRAY_BUFFER, sizeof(animated), animated, GL_STREAM_DRAW);
        }

        glUseProgram(programID);
        draw(vertexbuffer, colorbuffer, 12 * 3, MVP);  // 12*3 indices starting at 0 -> 12 triangles
        if (app.knobOn("with-triangle"))
            draw(trianglebuffer, trianglecolorbuffer, 3, Projection * View * TriangleModel);
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &colorbuffer);
    glDeleteBuffers(1, &trianglebuffer);
    glDeleteBuffers(1, &trianglecolorbuffer);
    glDeleteProgram(programID);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
