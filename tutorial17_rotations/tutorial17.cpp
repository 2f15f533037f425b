// Tutorial 17: Rotations. Two Suzannes: #1 (left) is oriented by Euler angles and spins about
// Y; #2 (right) is oriented by a quaternion and, with --look-at on, turns toward #1 at a
// limited speed with LookAt and RotateTowards (common/quaternion_utils). The upstream demo's
// AntTweakBar panels are the knobs below.
#include <GL/glew.h>

#include <cstdio>

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#define GLM_ENABLE_EXPERIMENTAL  // eulerAngleYXZ lives in GLM's "experimental" gtx
#include <glm/gtx/euler_angles.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/objloader.hpp"
#include "common/quaternion_utils.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 17 - Rotations",
                 {ogl::Knob::vec3("euler", "0,0,0",
                                  "Suzanne #1's Euler angles x,y,z in degrees (eulerAngleYXZ: Z, then X, then Y)", -360, 360),
                  ogl::Knob::vec3("quat-euler", "0,0,0",
                                  "Suzanne #2's orientation from Euler degrees (quat(vec3): X, then Y, then Z)", -360, 360),
                  ogl::Knob::choice("look-at", "on", "Suzanne #2 turns toward #1 (the demo's \"Use LookAt\")", {"on", "off"}),
                  ogl::Knob::number("turn-speed", 1.0, "how fast #2 may turn, in radians per second", 0, 100),
                  ogl::Knob::number("spin", 3.14159265 / 2.0, "the yaw speed of #1, in radians per second", -100, 100),
                  ogl::textureFilterKnob()});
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

    std::vector<unsigned int> indices;
    std::vector<glm::vec3> indexed_vertices;
    std::vector<glm::vec2> indexed_uvs;
    std::vector<glm::vec3> indexed_normals;
    indexVBO(vertices, uvs, normals, indices, indexed_vertices, indexed_uvs, indexed_normals);
    std::vector<uint8_t> indexBytes;
    GLenum indexType = ogl::packIndices(indices, indexBytes);

    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_vertices.size() * sizeof(glm::vec3), &indexed_vertices[0], GL_STATIC_DRAW);

    GLuint uvbuffer;
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_uvs.size() * sizeof(glm::vec2), &indexed_uvs[0], GL_STATIC_DRAW);

    GLuint normalbuffer;
    glGenBuffers(1, &normalbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_normals.size() * sizeof(glm::vec3), &indexed_normals[0], GL_STATIC_DRAW);

    GLuint elementbuffer;
    glGenBuffers(1, &elementbuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), indexBytes.data(), GL_STATIC_DRAW);

    // Suzanne #1: a position and Euler angles (radians inside, degrees on the command line);
    // Suzanne #2: a position and a quaternion. Both orientations are set from their knobs on
    // the first frame and whenever the knobs change (the original demo's tweak bar: the overlay).
    vec3 gPosition1(-1.5f, 0.0f, 0.0f);
    vec3 gOrientation1(0.0f);
    vec3 gPosition2(1.5f, 0.0f, 0.0f);
    quat gOrientation2(1.0f, 0.0f, 0.0f, 0.0f);

    vec3 lightPos(4, 4, 4);

    // Both Suzannes share the mesh; only the model matrix differs.
    auto drawSuzanne = [&](const mat4& ModelMatrix, const mat4& ViewMatrix, const mat4& ProjectionMatrix) {
        mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
        glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &ModelMatrix[0][0]);
        glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), indexType, (void*)0);
    };

    while (app.frame()) {
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;
        if (app.changed("euler")) gOrientation1 = radians(app.knobVec3("euler"));
        // The text's quat(EulerAngles) takes radians, though its example passes 90 and 45 (lessons.md L17).
        if (app.changed("quat-euler")) gOrientation2 = quat(radians(app.knobVec3("quat-euler")));
        bool gLookAtOther = app.knobOn("look-at");
        float turnSpeed = float(app.knobNumber("turn-speed"));
        float spin = float(app.knobNumber("spin"));
        auto pass = app.pass("scene");  // timed with --stats and --benchmark
        float deltaTime = float(app.deltaTime());  // simulated headless, so runs repeat exactly

        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(programID);

        // A fixed camera; the aspect follows the framebuffer rather than the text's 4:3.
        mat4 ProjectionMatrix = perspective(radians(45.0f), float(app.width()) / float(app.height()), 0.1f, 100.0f);
        mat4 ViewMatrix = lookAt(vec3(0, 0, 7), vec3(0, 0, 0), vec3(0, 1, 0));
        glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
        glUniform3f(LightID, lightPos.x, lightPos.y, lightPos.z);
        glUniform3f(LightColorID, 1.0f, 1.0f, 1.0f);
        glUniform1f(LightPowerID, 50.0f);

        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);

        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(2);
        glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
        glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);

        {  // Euler angles: turning about Y is just adding to one angle.
            gOrientation1.y += spin * deltaTime;
            mat4 RotationMatrix = eulerAngleYXZ(gOrientation1.y, gOrientation1.x, gOrientation1.z);
            mat4 TranslationMatrix = translate(mat4(1.0f), gPosition1);
            mat4 ScalingMatrix = scale(mat4(1.0f), vec3(1.0f, 1.0f, 1.0f));
            mat4 ModelMatrix = TranslationMatrix * RotationMatrix * ScalingMatrix;
            drawSuzanne(ModelMatrix, ViewMatrix, ProjectionMatrix);
        }

        {  // Quaternion: face the other Suzanne, turning at most turnSpeed radians per second.
            if (gLookAtOther) {
                vec3 desiredDir = gPosition1 - gPosition2;  // a direction, not a target
                vec3 desiredUp = vec3(0.0f, 1.0f, 0.0f);
                quat targetOrientation = normalize(LookAt(desiredDir, desiredUp));
                gOrientation2 = RotateTowards(gOrientation2, targetOrientation, turnSpeed * deltaTime);
            }
            mat4 RotationMatrix = mat4_cast(gOrientation2);
            mat4 TranslationMatrix = translate(mat4(1.0f), gPosition2);
            mat4 ScalingMatrix = scale(mat4(1.0f), vec3(1.0f, 1.0f, 1.0f));
            mat4 ModelMatrix = TranslationMatrix * RotationMatrix * ScalingMatrix;
            drawSuzanne(ModelMatrix, ViewMatrix, ProjectionMatrix);
        }

        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
        glDisableVertexAttribArray(2);

        // The tweak bar's read-outs: #2's orientation shown as the quaternion it is.
        if (app.showsValues()) {
            char text[96];
            std::snprintf(text, sizeof text, "w %.3f  x %.3f  y %.3f  z %.3f", gOrientation2.w, gOrientation2.x,
                          gOrientation2.y, gOrientation2.z);
            app.showValue("#2 quaternion", text);
            vec3 d = degrees(gOrientation1);
            std::snprintf(text, sizeof text, "%.1f, %.1f, %.1f", d.x, d.y, d.z);
            app.showValue("#1 Euler angles now", text);
        }
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteBuffers(1, &normalbuffer);
    glDeleteBuffers(1, &elementbuffer);
    glDeleteProgram(programID);
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
