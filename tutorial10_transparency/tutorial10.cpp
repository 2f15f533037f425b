// Tutorial 10: transparency. Three see-through Suzannes (or the text's red and green squares)
// blended with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, and sorted far to near.
#include <GL/glew.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/app.hpp"
#include "common/controls.hpp"
#include "common/objloader.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"

// One transparent object: where it is, its tint, and its index buffer (re-sorted each frame).
struct TransparentObject {
    glm::mat4 ModelMatrix;
    glm::vec3 Tint;
    GLuint elementbuffer;
};

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 10 - Transparency",
                 {ogl::cameraKnob(),
                  ogl::Knob::choice("scene", "suzannes", "three tinted Suzannes, or the text's red and green squares",
                                    {"suzannes", "squares"}),
                  ogl::Knob::choice("sort", "back-to-front",
                                    "draw objects and their triangles far to near, or in a fixed order",
                                    {"back-to-front", "none"}),
                  ogl::Knob::number("alpha", 0.3, "opacity of every object (the text's color.a = 0.3)", 0, 1)});
    if (!app.ok()) return app.exitCode();
    bool squares = app.knob("scene") == "squares";
    bool sorted = app.knob("sort") == "back-to-front";

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    // We can see through the surface, so its back faces must be drawn too.
    glDisable(GL_CULL_FACE);
    // Enable blending: new = src.a * src.rgb + (1 - src.a) * dst.rgb, where src is the
    // shader's output. (The text's explanation swaps the roles and its example adds up wrong.)
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = squares ? LoadShaders("SimpleTransform.vertexshader", "SingleColorTransparent.fragmentshader")
                               : LoadShaders("StandardShading.vertexshader", "StandardTransparentShading.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");
    GLuint ViewMatrixID = glGetUniformLocation(programID, "V");
    GLuint ModelMatrixID = glGetUniformLocation(programID, "M");
    GLuint LightID = glGetUniformLocation(programID, "LightPosition_worldspace");
    GLuint LightColorID = glGetUniformLocation(programID, "LightColor");
    GLuint LightPowerID = glGetUniformLocation(programID, "LightPower");
    GLuint TintID = glGetUniformLocation(programID, "Tint");
    GLuint AlphaID = glGetUniformLocation(programID, "Alpha");
    GLuint TextureID = glGetUniformLocation(programID, "myTextureSampler");

    // The mesh: Suzanne indexed as in lesson 9, or one square of side 1.5.
    std::vector<unsigned int> indices;
    std::vector<glm::vec3> indexed_vertices, indexed_normals;
    std::vector<glm::vec2> indexed_uvs;
    GLuint Texture = 0;
    if (squares) {
        indexed_vertices = {{-0.75f, -0.75f, 0}, {0.75f, -0.75f, 0}, {0.75f, 0.75f, 0}, {-0.75f, 0.75f, 0}};
        indices = {0, 1, 2, 0, 2, 3};
    } else {
        Texture = loadDDS("uvmap.DDS");
        if (!Texture) return app.fail("cannot load the texture");
        std::vector<glm::vec3> vertices, normals;
        std::vector<glm::vec2> uvs;
        if (!loadOBJ("suzanne.obj", vertices, uvs, normals)) return app.fail("cannot load the model");
        indexVBO(vertices, uvs, normals, indices, indexed_vertices, indexed_uvs, indexed_normals);
    }

    // Each triangle's centre, for the sort.
    size_t triangleCount = indices.size() / 3;
    std::vector<glm::vec3> centres(triangleCount);
    for (size_t t = 0; t < triangleCount; t++)
        centres[t] = (indexed_vertices[indices[3 * t]] + indexed_vertices[indices[3 * t + 1]] +
                      indexed_vertices[indices[3 * t + 2]]) / 3.0f;

    GLuint vertexbuffer, uvbuffer = 0, normalbuffer = 0;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_vertices.size() * sizeof(glm::vec3), &indexed_vertices[0], GL_STATIC_DRAW);
    if (!squares) {
        glGenBuffers(1, &uvbuffer);
        glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
        glBufferData(GL_ARRAY_BUFFER, indexed_uvs.size() * sizeof(glm::vec2), &indexed_uvs[0], GL_STATIC_DRAW);
        glGenBuffers(1, &normalbuffer);
        glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
        glBufferData(GL_ARRAY_BUFFER, indexed_normals.size() * sizeof(glm::vec3), &indexed_normals[0],
                     GL_STATIC_DRAW);
    }

    // The objects, in the fixed order of --sort none: nearest first, the worst case.
    std::vector<TransparentObject> objects;
    if (squares) {  // red in front of green, overlapping in the middle
        objects.push_back({glm::translate(glm::mat4(1), glm::vec3(-0.4f, 0.2f, 0.5f)), glm::vec3(1, 0, 0), 0});
        objects.push_back({glm::translate(glm::mat4(1), glm::vec3(0.4f, -0.2f, -0.5f)), glm::vec3(0, 1, 0), 0});
    } else {
        objects.push_back({glm::translate(glm::mat4(1), glm::vec3(0.9f, -0.3f, 1.2f)), glm::vec3(1, 0.5f, 0.5f), 0});
        objects.push_back({glm::translate(glm::mat4(1), glm::vec3(0, 0, 0)), glm::vec3(0.5f, 1, 0.5f), 0});
        objects.push_back({glm::translate(glm::mat4(1), glm::vec3(-0.9f, 0.3f, -1.2f)), glm::vec3(0.5f, 0.5f, 1), 0});
    }
    for (TransparentObject& o : objects) glGenBuffers(1, &o.elementbuffer);

    glm::vec3 lightPos = glm::vec3(4, 4, 4);
    float alpha = float(app.knobNumber("alpha"));
    std::vector<unsigned int> order(triangleCount), sortedIndices(indices.size());
    std::vector<float> distance2(triangleCount);
    std::vector<uint8_t> indexBytes;
    GLenum indexType = ogl::packIndices(indices, indexBytes);

    while (app.frame()) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::vec3 camera = ogl::controls().position;

        // Sort the transparent objects far to near (the text says near to far, which blends
        // wrongly), then, within each object, its triangles.
        std::vector<TransparentObject*> drawOrder;
        for (TransparentObject& o : objects) drawOrder.push_back(&o);
        if (sorted) {
            auto pass = app.pass("sort");
            auto far = [&](const TransparentObject* o) { return glm::length(glm::vec3(o->ModelMatrix[3]) - camera); };
            std::stable_sort(drawOrder.begin(), drawOrder.end(),
                             [&](auto* a, auto* b) { return far(a) > far(b); });
        }

        auto pass = app.pass("scene");
        glUseProgram(programID);
        glUniform1f(AlphaID, alpha);
        if (!squares) {
            glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
            glUniform3f(LightID, lightPos.x, lightPos.y, lightPos.z);
            glUniform3f(LightColorID, 1, 1, 1);
            glUniform1f(LightPowerID, 50.0f);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, Texture);
            glUniform1i(TextureID, 0);
        }

        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        if (!squares) {
            glEnableVertexAttribArray(1);
            glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
            glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glEnableVertexAttribArray(2);
            glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
            glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        }

        for (TransparentObject* o : drawOrder) {
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, o->elementbuffer);
            if (sorted || app.frameIndex() == 0) {
                std::vector<unsigned int>* upload = &indices;
                if (sorted) {  // this object's triangles, far to near from the camera
                    glm::vec3 eye = glm::vec3(glm::inverse(o->ModelMatrix) * glm::vec4(camera, 1));
                    for (size_t t = 0; t < triangleCount; t++) {
                        glm::vec3 d = centres[t] - eye;
                        distance2[t] = glm::dot(d, d);
                    }
                    std::iota(order.begin(), order.end(), 0u);
                    std::sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return distance2[a] > distance2[b]; });
                    for (size_t t = 0; t < triangleCount; t++)
                        for (int k = 0; k < 3; k++) sortedIndices[3 * t + k] = indices[3 * order[t] + k];
                    upload = &sortedIndices;
                }
                indexType = ogl::packIndices(*upload, indexBytes);
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), nullptr, GL_STREAM_DRAW);  // orphan
                glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, indexBytes.size(), indexBytes.data());
            }
            glm::mat4 MVP = ProjectionMatrix * ViewMatrix * o->ModelMatrix;
            glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
            if (!squares) glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &o->ModelMatrix[0][0]);
            glUniform3f(TintID, o->Tint.x, o->Tint.y, o->Tint.z);
            glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), indexType, (void*)0);
        }

        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
        glDisableVertexAttribArray(2);
    }

    for (TransparentObject& o : objects) glDeleteBuffers(1, &o.elementbuffer);
    glDeleteBuffers(1, &vertexbuffer);
    if (!squares) {
        glDeleteBuffers(1, &uvbuffer);
        glDeleteBuffers(1, &normalbuffer);
        glDeleteTextures(1, &Texture);
    }
    glDeleteProgram(programID);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
