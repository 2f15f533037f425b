// Tutorial 06: keyboard and mouse. The textured cube seen through an FPS camera: the mouse
// looks around, the arrows (or WASD) move, the wheel zooms (common/controls).
#include <GL/glew.h>

#include <cmath>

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
                  ogl::Knob::flag("orbit", "the exercise: orbit the cube (radius 5, height 2) instead of flying"),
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

    while (app.frame()) {
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        // Cull triangles which normal is not towards the camera
        if (app.knob("cull") == "back") glEnable(GL_CULL_FACE);
        else glDisable(GL_CULL_FACE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        glUseProgram(programID);

        // Compute the MVP matrix from keyboard and mouse input
        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        if (app.knobOn("orbit")) {  // position = ObjectCenter + (radius*cos(time), height, radius*sin(time))
            float t = float(app.time());
            glm::vec3 ObjectCenter(0, 0, 0);
            glm::vec3 position = ObjectCenter + glm::vec3(5.0f * std::cos(t), 2.0f, 5.0f * std::sin(t));
            ViewMatrix = glm::lookAt(position, ObjectCenter, glm::vec3(0, 1, 0));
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
