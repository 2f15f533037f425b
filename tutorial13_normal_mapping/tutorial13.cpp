// Tutorial 13: Normal mapping. A brick cylinder lit per fragment with a normal from the normal
// map, in tangent space; diffuse, normal and specular textures. --show draws the text's debug
// lines (normals, tangents or bitangents) over it.
#include <GL/glew.h>

#include <cstdio>
#include <string>
#include <vector>

#include <glm/glm.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/controls.hpp"
#include "common/objloader.hpp"
#include "common/shader.hpp"
#include "common/tangentspace.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"
#include "debug_lines.hpp"

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 13 - Normal Mapping",
                 {ogl::cameraKnob(), ogl::Knob::vec3("light-pos", "0,0,4", "light position in world space"),
                  ogl::Knob::number("light-power", 40, "light power", 0, 10000),
                  ogl::Knob::choice("show", "lighting",
                                    "debug lines: normals (blue), tangents (red), bitangents (green); debug colours: "
                                    "the light's or the eye's direction in tangent space as (v+1)/2",
                                    {"lighting", "normal", "tangent", "bitangent", "light-direction", "eye-direction"}),
                  ogl::Knob::choice("tbn-accumulate", "sum",
                                    "the exercise: indexVBO_TBN sums the merged corners' tangents as the text does, "
                                    "or normalises each first",
                                    {"sum", "normalized"}),
                  ogl::textureFilterKnob()});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("NormalMapping.vertexshader", "NormalMapping.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");
    GLuint ViewMatrixID = glGetUniformLocation(programID, "V");
    GLuint ModelMatrixID = glGetUniformLocation(programID, "M");
    GLuint ModelView3x3MatrixID = glGetUniformLocation(programID, "MV3x3");
    GLuint LightID = glGetUniformLocation(programID, "LightPosition_worldspace");
    GLuint LightPowerID = glGetUniformLocation(programID, "LightPower");
    GLuint ColorDebugID = glGetUniformLocation(programID, "ColorDebug");

    // The text loads normal.tga with loadTGA_glfw; upstream later switched to normal.bmp.
    GLuint DiffuseTexture = loadDDS("diffuse.DDS");
    GLuint NormalTexture = loadBMP_custom("normal.bmp");
    GLuint SpecularTexture = loadDDS("specular.DDS");
    if (!DiffuseTexture || !NormalTexture || !SpecularTexture) return app.fail("cannot load the textures");
    GLuint DiffuseTextureID = glGetUniformLocation(programID, "DiffuseTextureSampler");
    GLuint NormalTextureID = glGetUniformLocation(programID, "NormalTextureSampler");
    GLuint SpecularTextureID = glGetUniformLocation(programID, "SpecularTextureSampler");

    std::vector<glm::vec3> vertices;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> normals;
    if (!loadOBJ("cylinder.obj", vertices, uvs, normals)) return app.fail("cannot load the model");

    std::vector<glm::vec3> tangents;
    std::vector<glm::vec3> bitangents;
    computeTangentBasis(vertices, uvs, normals,  // input
                        tangents, bitangents);   // output

    std::vector<unsigned int> indices;
    std::vector<glm::vec3> indexed_vertices;
    std::vector<glm::vec2> indexed_uvs;
    std::vector<glm::vec3> indexed_normals;
    std::vector<glm::vec3> indexed_tangents;
    std::vector<glm::vec3> indexed_bitangents;
    auto tbnAccumulate = [&app] {
        return app.knob("tbn-accumulate") == "normalized" ? ogl::TBNAccumulate::Normalized : ogl::TBNAccumulate::Sum;
    };
    indexVBO_TBN(vertices, uvs, normals, tangents, bitangents, indices, indexed_vertices, indexed_uvs,
                 indexed_normals, indexed_tangents, indexed_bitangents, tbnAccumulate());
    std::vector<uint8_t> indexBytes;
    GLenum indexType = ogl::packIndices(indices, indexBytes);
    std::printf("%zu corners indexed into %zu vertices\n", vertices.size(), indexed_vertices.size());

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

    GLuint tangentbuffer;
    glGenBuffers(1, &tangentbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, tangentbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_tangents.size() * sizeof(glm::vec3), &indexed_tangents[0], GL_STATIC_DRAW);

    GLuint bitangentbuffer;
    glGenBuffers(1, &bitangentbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, bitangentbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_bitangents.size() * sizeof(glm::vec3), &indexed_bitangents[0],
                 GL_STATIC_DRAW);

    // Generate a buffer for the indices as well
    GLuint elementbuffer;
    glGenBuffers(1, &elementbuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), indexBytes.data(), GL_STATIC_DRAW);

    // Debugging with lines (--show): the text's glBegin(GL_LINES) needs a compatibility profile,
    // so the lines go into a VBO instead (debug_lines.cpp), made when --show first asks for them.
    DebugLines debugLines;

    while (app.frame()) {
        if (app.changed("texture-filter") &&
            !(ogl::setTextureFilter(app, DiffuseTexture) && ogl::setTextureFilter(app, NormalTexture) &&
              ogl::setTextureFilter(app, SpecularTexture)))
            break;
        if (app.changed("tbn-accumulate") && app.frameIndex() > 0) {  // the exercise, changed live
            indexVBO_TBN(vertices, uvs, normals, tangents, bitangents, indices, indexed_vertices, indexed_uvs,
                         indexed_normals, indexed_tangents, indexed_bitangents, tbnAccumulate());
            glBindBuffer(GL_ARRAY_BUFFER, tangentbuffer);
            glBufferData(GL_ARRAY_BUFFER, indexed_tangents.size() * sizeof(glm::vec3), &indexed_tangents[0],
                         GL_STATIC_DRAW);
            glBindBuffer(GL_ARRAY_BUFFER, bitangentbuffer);
            glBufferData(GL_ARRAY_BUFFER, indexed_bitangents.size() * sizeof(glm::vec3), &indexed_bitangents[0],
                         GL_STATIC_DRAW);
        }
        const std::string show = app.knob("show");
        const bool showLines = show == "normal" || show == "tangent" || show == "bitangent";
        if (app.changed({"show", "tbn-accumulate"}) && showLines) {
            // One line per indexed vertex (the text draws one per index, repeating shared vertices).
            const std::vector<glm::vec3>& along = show == "tangent"     ? indexed_tangents
                                                  : show == "bitangent" ? indexed_bitangents
                                                                        : indexed_normals;
            // normals in blue, as the text's glColor3f(0,0,1); tangents red, bitangents green
            glm::vec3 lineColor = show == "tangent"     ? glm::vec3(1, 0, 0)
                                  : show == "bitangent" ? glm::vec3(0, 1, 0)
                                                        : glm::vec3(0, 0, 1);
            if (!debugLines.set(indexed_vertices, along, lineColor)) {
                app.fail("cannot build the line shader program");
                break;
            }
        }
        glm::vec3 lightPos = app.knobVec3("light-pos");
        float lightPower = float(app.knobNumber("light-power"));
        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::mat4 ModelMatrix = glm::mat4(1.0);
        glm::mat4 ModelViewMatrix = ViewMatrix * ModelMatrix;
        glm::mat3 ModelView3x3Matrix = glm::mat3(ModelViewMatrix);  // Take the upper-left part of ModelViewMatrix
        glm::mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;
        {
            auto pass = app.pass("scene");  // timed with --stats and --benchmark
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

            glUseProgram(programID);

            // The text uploads V twice; once is enough.
            glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
            glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &ModelMatrix[0][0]);
            glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
            glUniformMatrix3fv(ModelView3x3MatrixID, 1, GL_FALSE, &ModelView3x3Matrix[0][0]);
            glUniform3f(LightID, lightPos.x, lightPos.y, lightPos.z);
            glUniform1f(LightPowerID, lightPower);
            glUniform1i(ColorDebugID, show == "light-direction" ? 1 : show == "eye-direction" ? 2 : 0);

            // Bind our diffuse texture in Texture Unit 0
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, DiffuseTexture);
            glUniform1i(DiffuseTextureID, 0);
            // Bind our normal texture in Texture Unit 1 (the text's comment says unit 0)
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, NormalTexture);
            glUniform1i(NormalTextureID, 1);
            // Bind our specular texture in Texture Unit 2
            glActiveTexture(GL_TEXTURE2);
            glBindTexture(GL_TEXTURE_2D, SpecularTexture);
            glUniform1i(SpecularTextureID, 2);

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
            // 4th attribute buffer : tangents
            glEnableVertexAttribArray(3);
            glBindBuffer(GL_ARRAY_BUFFER, tangentbuffer);
            glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            // 5th attribute buffer : bitangents
            glEnableVertexAttribArray(4);
            glBindBuffer(GL_ARRAY_BUFFER, bitangentbuffer);
            glVertexAttribPointer(4, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);

            // Index buffer
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);

            // Draw the triangles !
            glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), indexType, (void*)0);

            glDisableVertexAttribArray(0);
            glDisableVertexAttribArray(1);
            glDisableVertexAttribArray(2);
            glDisableVertexAttribArray(3);
            glDisableVertexAttribArray(4);
        }
        if (showLines) {
            auto pass = app.pass("debug");
            debugLines.draw(MVP);
        }
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteBuffers(1, &normalbuffer);
    glDeleteBuffers(1, &tangentbuffer);
    glDeleteBuffers(1, &bitangentbuffer);
    glDeleteBuffers(1, &elementbuffer);
    glDeleteProgram(programID);
    debugLines.destroy();
    glDeleteTextures(1, &DiffuseTexture);
    glDeleteTextures(1, &NormalTexture);
    glDeleteTextures(1, &SpecularTexture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
