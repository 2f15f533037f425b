// Tutorial 10: transparency. Three see-through Suzannes (or the text's red and green squares)
// blended with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, and sorted far to near.
#include <GL/glew.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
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

// What --scene picks: the shader, the mesh (Suzanne indexed as in lesson 9, or one square of
// side 1.5) and the objects drawn with it. Made again when the knob changes.
struct Scene {
    bool squares = false;
    GLuint programID = 0, Texture = 0, vertexbuffer = 0, uvbuffer = 0, normalbuffer = 0;
    GLuint MatrixID, ViewMatrixID, ModelMatrixID, LightID, LightColorID, LightPowerID, TintID, AlphaID, TextureID;
    std::vector<unsigned int> indices;
    std::vector<glm::vec3> centres;  // each triangle's centre, for the sort
    std::vector<TransparentObject> objects;
};

static GLuint arrayBuffer(GLsizeiptr size, const void* data) {
    GLuint buffer;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, size, data, GL_STATIC_DRAW);
    return buffer;
}

// False after printing why (a shader, the texture or the model that does not load).
static bool makeScene(Scene& s, bool squares) {
    s.squares = squares;
    s.programID = squares ? LoadShaders("SimpleTransform.vertexshader", "SingleColorTransparent.fragmentshader")
                          : LoadShaders("StandardShading.vertexshader", "StandardTransparentShading.fragmentshader");
    if (!s.programID) return false;
    s.MatrixID = glGetUniformLocation(s.programID, "MVP");
    s.ViewMatrixID = glGetUniformLocation(s.programID, "V");
    s.ModelMatrixID = glGetUniformLocation(s.programID, "M");
    s.LightID = glGetUniformLocation(s.programID, "LightPosition_worldspace");
    s.LightColorID = glGetUniformLocation(s.programID, "LightColor");
    s.LightPowerID = glGetUniformLocation(s.programID, "LightPower");
    s.TintID = glGetUniformLocation(s.programID, "Tint");
    s.AlphaID = glGetUniformLocation(s.programID, "Alpha");
    s.TextureID = glGetUniformLocation(s.programID, "myTextureSampler");

    std::vector<glm::vec3> indexed_vertices, indexed_normals;
    std::vector<glm::vec2> indexed_uvs;
    if (squares) {
        indexed_vertices = {{-0.75f, -0.75f, 0}, {0.75f, -0.75f, 0}, {0.75f, 0.75f, 0}, {-0.75f, 0.75f, 0}};
        s.indices = {0, 1, 2, 0, 2, 3};
    } else {
        s.Texture = loadDDS("uvmap.DDS");
        std::vector<glm::vec3> vertices, normals;
        std::vector<glm::vec2> uvs;
        if (!s.Texture || !loadOBJ("suzanne.obj", vertices, uvs, normals)) return false;
        indexVBO(vertices, uvs, normals, s.indices, indexed_vertices, indexed_uvs, indexed_normals);
        s.uvbuffer = arrayBuffer(GLsizeiptr(indexed_uvs.size() * sizeof(glm::vec2)), indexed_uvs.data());
        s.normalbuffer = arrayBuffer(GLsizeiptr(indexed_normals.size() * sizeof(glm::vec3)), indexed_normals.data());
    }
    s.vertexbuffer = arrayBuffer(GLsizeiptr(indexed_vertices.size() * sizeof(glm::vec3)), indexed_vertices.data());
    for (size_t t = 0; t < s.indices.size() / 3; t++)
        s.centres.push_back((indexed_vertices[s.indices[3 * t]] + indexed_vertices[s.indices[3 * t + 1]] +
                             indexed_vertices[s.indices[3 * t + 2]]) / 3.0f);

    // The objects, in the fixed order of --sort none: nearest first, the worst case.
    if (squares) {  // red in front of green, overlapping in the middle
        s.objects.push_back({glm::translate(glm::mat4(1), glm::vec3(-0.4f, 0.2f, 0.5f)), glm::vec3(1, 0, 0), 0});
        s.objects.push_back({glm::translate(glm::mat4(1), glm::vec3(0.4f, -0.2f, -0.5f)), glm::vec3(0, 1, 0), 0});
    } else {
        s.objects.push_back({glm::translate(glm::mat4(1), glm::vec3(0.9f, -0.3f, 1.2f)), glm::vec3(1, 0.5f, 0.5f), 0});
        s.objects.push_back({glm::translate(glm::mat4(1), glm::vec3(0, 0, 0)), glm::vec3(0.5f, 1, 0.5f), 0});
        s.objects.push_back({glm::translate(glm::mat4(1), glm::vec3(-0.9f, 0.3f, -1.2f)), glm::vec3(0.5f, 0.5f, 1), 0});
    }
    for (TransparentObject& o : s.objects) glGenBuffers(1, &o.elementbuffer);
    return true;
}

static void deleteScene(Scene& s) {
    for (TransparentObject& o : s.objects) glDeleteBuffers(1, &o.elementbuffer);
    for (GLuint b : {s.vertexbuffer, s.uvbuffer, s.normalbuffer}) glDeleteBuffers(1, &b);
    glDeleteTextures(1, &s.Texture);
    glDeleteProgram(s.programID);
    s = Scene();
}

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 10 - Transparency",
                 {ogl::cameraKnob(),
                  ogl::Knob::choice("scene", "suzannes", "three tinted Suzannes, or the text's red and green squares",
                                    {"suzannes", "squares"}),
                  ogl::Knob::choice("sort", "back-to-front",
                                    "draw objects and their triangles far to near, or in a fixed order",
                                    {"back-to-front", "none"}),
                  ogl::Knob::number("alpha", 0.3, "opacity of every object (the text's color.a = 0.3)", 0, 1),
                  ogl::textureFilterKnob()});
    if (!app.ok()) return app.exitCode();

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

    Scene scene;  // made in the loop, when --scene changes (the first frame too)
    glm::vec3 lightPos = glm::vec3(4, 4, 4);
    std::vector<unsigned int> order, sortedIndices;
    std::vector<float> distance2;
    std::vector<uint8_t> indexBytes;
    GLenum indexType = GL_UNSIGNED_SHORT;

    while (app.frame()) {
        if (app.changed("scene")) {
            deleteScene(scene);
            if (!makeScene(scene, app.knob("scene") == "squares")) {
                app.fail("cannot make the scene");
                break;
            }
        }
        if (!scene.squares && app.changed({"scene", "texture-filter"}) && !ogl::setTextureFilter(app, scene.Texture))
            break;
        const bool squares = scene.squares, sorted = app.knob("sort") == "back-to-front";
        const size_t triangleCount = scene.centres.size();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::vec3 camera = ogl::controls().position;

        // Sort the transparent objects far to near (the text says near to far, which blends
        // wrongly), then, within each object, its triangles.
        std::vector<TransparentObject*> drawOrder;
        for (TransparentObject& o : scene.objects) drawOrder.push_back(&o);
        if (sorted) {
            auto pass = app.pass("sort");
            auto far = [&](const TransparentObject* o) { return glm::length(glm::vec3(o->ModelMatrix[3]) - camera); };
            std::stable_sort(drawOrder.begin(), drawOrder.end(),
                             [&](auto* a, auto* b) { return far(a) > far(b); });
        }

        auto pass = app.pass("scene");
        glUseProgram(scene.programID);
        glUniform1f(scene.AlphaID, float(app.knobNumber("alpha")));
        if (!squares) {
            glUniformMatrix4fv(scene.ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
            glUniform3f(scene.LightID, lightPos.x, lightPos.y, lightPos.z);
            glUniform3f(scene.LightColorID, 1, 1, 1);
            glUniform1f(scene.LightPowerID, 50.0f);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, scene.Texture);
            glUniform1i(scene.TextureID, 0);
        }

        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, scene.vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        if (!squares) {
            glEnableVertexAttribArray(1);
            glBindBuffer(GL_ARRAY_BUFFER, scene.uvbuffer);
            glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glEnableVertexAttribArray(2);
            glBindBuffer(GL_ARRAY_BUFFER, scene.normalbuffer);
            glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        }

        const std::vector<unsigned int>& indices = scene.indices;
        for (TransparentObject* o : drawOrder) {
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, o->elementbuffer);
            if (sorted || app.changed({"scene", "sort"})) {  // unsorted: the fixed order, uploaded once
                const std::vector<unsigned int>* upload = &indices;
                if (sorted) {  // this object's triangles, far to near from the camera
                    glm::vec3 eye = glm::vec3(glm::inverse(o->ModelMatrix) * glm::vec4(camera, 1));
                    distance2.resize(triangleCount);
                    for (size_t t = 0; t < triangleCount; t++) {
                        glm::vec3 d = scene.centres[t] - eye;
                        distance2[t] = glm::dot(d, d);
                    }
                    order.resize(triangleCount);
                    std::iota(order.begin(), order.end(), 0u);
                    std::sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return distance2[a] > distance2[b]; });
                    sortedIndices.resize(indices.size());
                    for (size_t t = 0; t < triangleCount; t++)
                        for (int k = 0; k < 3; k++) sortedIndices[3 * t + k] = indices[3 * order[t] + k];
                    upload = &sortedIndices;
                }
                indexType = ogl::packIndices(*upload, indexBytes);
                glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), nullptr, GL_STREAM_DRAW);  // orphan
                glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, indexBytes.size(), indexBytes.data());
            }
            glm::mat4 MVP = ProjectionMatrix * ViewMatrix * o->ModelMatrix;
            glUniformMatrix4fv(scene.MatrixID, 1, GL_FALSE, &MVP[0][0]);
            if (!squares) glUniformMatrix4fv(scene.ModelMatrixID, 1, GL_FALSE, &o->ModelMatrix[0][0]);
            glUniform3f(scene.TintID, o->Tint.x, o->Tint.y, o->Tint.z);
            glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), indexType, (void*)0);
        }

        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
        glDisableVertexAttribArray(2);
    }

    deleteScene(scene);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
