// Tutorial 06: keyboard and mouse. The textured cube seen through an FPS camera: the mouse
// looks around, the arrows (or WASD) move, the wheel zooms (common/controls).
#include <GL/glew.h>

#include <cmath>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/framework/cube.hpp"
#include "common/controls.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 06 - Keyboard and Mouse",
                 {ogl::cameraKnob(),
                  ogl::Knob::flag("orbit", "the exercise: orbit the cube instead of flying; Up/Down raise and lower "
                                           "the orbit, Left/Right slow it and speed it up, the wheel moves in and out"),
                  ogl::Knob::number("orbit-radius", 5, "the orbit's radius (the wheel: 0.5 a step)", 1, 50),
                  ogl::Knob::number("orbit-height", 2, "the orbit's height (Up/Down: 2 units/s)", -20, 20),
                  ogl::Knob::number("orbit-speed", 1, "the orbit's speed in radians/s (Left/Right: 0.5 rad/s per s)", -5, 5),
                  ogl::Knob::choice("cull", "back", "hidden-surface removal by face culling", {"back", "none"}),
                  ogl::textureFilterKnob()});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("TransformVertexShader.vertexshader", "TextureFragmentShader.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");

    GLuint Texture = loadDDS("uvtemplate.DDS");
    if (!Texture) return app.fail("cannot load the texture");
    GLuint TextureID = glGetUniformLocation(programID, "myTextureSampler");

    // The lesson-4 cube and two UV coordinates for each of its vertices (common/framework/cube.hpp: the
    // whole uvtemplate on every face, upright seen from outside, as assetgen's cube.obj).
    using ogl::cube::g_vertex_buffer_data;
    using ogl::cube::g_uv_buffer_data;

    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_vertex_buffer_data), g_vertex_buffer_data, GL_STATIC_DRAW);

    GLuint uvbuffer;
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_uv_buffer_data), g_uv_buffer_data, GL_STATIC_DRAW);

    // The orbit's angle is phase + speed * time, so that a new speed goes on from the angle reached.
    double orbitPhase = 0, orbitSpeed = 1;

    while (app.frame()) {
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        // Cull triangles which normal is not towards the camera
        if (app.knob("cull") == "back") glEnable(GL_CULL_FACE);
        else glDisable(GL_CULL_FACE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        glUseProgram(programID);

        glm::mat4 ProjectionMatrix, ViewMatrix;
        if (!app.knobOn("orbit")) {
            // Compute the MVP matrix from keyboard and mouse input
            computeMatricesFromInputs();
            ProjectionMatrix = getProjectionMatrix();
            ViewMatrix = getViewMatrix();
        } else {  // position = ObjectCenter + (radius*cos(time), height, radius*sin(time))
            // The exercise: the keys and the wheel drive the orbit's knobs (from the next frame on,
            // as the overlay's sliders do), not the FPS camera, which stays where it was.
            ogl::InputState in = ogl::readInputs();
            const double dt = app.deltaTime();
            auto nudge = [&app](const char* knob, double by, double lo, double hi) {
                if (by != 0) app.set(knob, std::to_string(glm::clamp(app.knobNumber(knob) + by, lo, hi)));
            };
            nudge("orbit-height", 2.0 * dt * (int(in.forward) - int(in.back)), -20, 20);
            nudge("orbit-speed", 0.5 * dt * (int(in.right) - int(in.left)), -5, 5);
            nudge("orbit-radius", -0.5 * in.scroll, 1, 50);
            const double speed = app.knobNumber("orbit-speed");
            orbitPhase += (orbitSpeed - speed) * app.time();
            orbitSpeed = speed;
            float t = float(orbitPhase + orbitSpeed * app.time());
            float radius = float(app.knobNumber("orbit-radius")), height = float(app.knobNumber("orbit-height"));
            glm::vec3 ObjectCenter(0, 0, 0);
            glm::vec3 position = ObjectCenter + glm::vec3(radius * std::cos(t), height, radius * std::sin(t));
            ViewMatrix = glm::lookAt(position, ObjectCenter, glm::vec3(0, 1, 0));
            // The wheel is the radius's here, so the field of view stays the text's 45 degrees.
            ProjectionMatrix = glm::perspective(glm::radians(45.0f), float(app.width()) / float(app.height()), 0.1f, 100.0f);
        }
        glm::mat4 ModelMatrix = glm::mat4(1.0);
        glm::mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);

        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);

        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);

        glDrawArrays(GL_TRIANGLES, 0, 12 * 3);

        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteProgram(programID);
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
