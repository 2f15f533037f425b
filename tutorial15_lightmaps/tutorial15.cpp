// Tutorial 15: lightmaps. The text is a video about baking a lightmap in Blender; the program draws the
// baked room: room.obj textured with lightmap.DDS and nothing else, since the lightmap is the shading
// (sun, lamp, soft shadows and ambient occlusion, baked by tools/lightmapbaker). The lesson-6 camera.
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
    ogl::App app(argc, argv, "Tutorial 15 - Lightmaps",
                 {ogl::cameraKnob(),
                  ogl::Knob::number("bias", -2.0, "LOD bias of the lightmap fetch (mip levels; + is coarser)", -4, 4),
                  ogl::textureFilterKnob()});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("TransformVertexShader.vertexshader", "TextureFragmentShaderLOD.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");
    GLuint LODBiasID = glGetUniformLocation(programID, "LODBias");

    // Every mip level of the lightmap comes from the file (DXT1, down to 1x1).
    GLuint Texture = loadDDS("lightmap.DDS");
    if (!Texture) return app.fail("cannot load the lightmap");
    GLuint TextureID = glGetUniformLocation(programID, "myTextureSampler");

    std::vector<glm::vec3> vertices;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> normals;  // unused: the lighting is in the lightmap
    if (!loadOBJ("room.obj", vertices, uvs, normals)) return app.fail("cannot load the model");

    GLuint vertexbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(glm::vec3), &vertices[0], GL_STATIC_DRAW);

    GLuint uvbuffer;
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, uvs.size() * sizeof(glm::vec2), &uvs[0], GL_STATIC_DRAW);

    // The text: "the screenshot above used a bias of +2, i.e. OpenGL goes two mip levels further
    // (so texels become 1/16 the size and the artefacts shrink)". It is the other way round: +2 samples
    // two levels COARSER (texels 16 times the area), which is why its screenshot bleeds the black
    // background into the charts; -2 (upstream's TextureFragmentShaderLOD) picks finer levels.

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
        glUniform1f(LODBiasID, float(app.knobNumber("bias")));

        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);

        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);

        glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));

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
