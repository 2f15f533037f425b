// Tutorial 08: basic shading. Suzanne, textured and lit by one point light: ambient, diffuse
// and specular, falling off with the square of the distance.
#include <GL/glew.h>

#include <vector>

#include <glm/glm.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/controls.hpp"
#include "common/objloader.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 08 - Basic Shading",
                 {ogl::cameraKnob(), ogl::Knob::vec3("light-pos", "4,4,4", "light position in world space"),
                  ogl::Knob::number("light-power", 50, "light power (the text's \"60 W\")", 0, 10000),
                  ogl::Knob::vec3("light-color", "1,1,1", "light colour", 0, 1), ogl::textureFilterKnob()});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("StandardShading.vertexshader", "StandardShading.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");

    // Get a handle for our uniforms: M and V go to the shader exactly like MVP.
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");
    GLuint ViewMatrixID = glGetUniformLocation(programID, "V");
    GLuint ModelMatrixID = glGetUniformLocation(programID, "M");
    GLuint LightID = glGetUniformLocation(programID, "LightPosition_worldspace");
    GLuint LightColorID = glGetUniformLocation(programID, "LightColor");
    GLuint LightPowerID = glGetUniformLocation(programID, "LightPower");

    GLuint Texture = loadDDS("uvmap.DDS");
    if (!Texture) return app.fail("cannot load the texture");
    GLuint TextureID = glGetUniformLocation(programID, "myTextureSampler");

    std::vector<glm::vec3> vertices;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> normals;
    if (!loadOBJ("suzanne.obj", vertices, uvs, normals)) return app.fail("cannot load the model");

    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(glm::vec3), &vertices[0], GL_STATIC_DRAW);

    GLuint uvbuffer;
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, uvs.size() * sizeof(glm::vec2), &uvs[0], GL_STATIC_DRAW);

    GLuint normalbuffer;
    glGenBuffers(1, &normalbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
    glBufferData(GL_ARRAY_BUFFER, normals.size() * sizeof(glm::vec3), &normals[0], GL_STATIC_DRAW);

    while (app.frame()) {
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        glUseProgram(programID);

        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::mat4 ModelMatrix = glm::mat4(1.0);
        glm::mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;

        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
        glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &ModelMatrix[0][0]);
        glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
        // The light's knobs, read each frame: they may change while the lesson runs.
        glm::vec3 lightPos = app.knobVec3("light-pos");
        glm::vec3 lightColor = app.knobVec3("light-color");
        glUniform3f(LightID, lightPos.x, lightPos.y, lightPos.z);
        glUniform3f(LightColorID, lightColor.x, lightColor.y, lightColor.z);
        glUniform1f(LightPowerID, float(app.knobNumber("light-power")));

        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);

        // 1rst attribute buffer : vertices
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        // 2nd attribute buffer : UVs
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
        // 3rd attribute buffer : normals
        glEnableVertexAttribArray(2);
        glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
        glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);

        glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));

        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
        glDisableVertexAttribArray(2);
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteBuffers(1, &normalbuffer);
    glDeleteProgram(programID);
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
