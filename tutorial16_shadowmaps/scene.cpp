#include "scene.hpp"

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/objloader.hpp"
#include "common/vboindexer.hpp"

bool loadScene(const char* path, Scene& scene) {
    std::vector<glm::vec3> vertices, normals;
    std::vector<glm::vec2> uvs;
    if (!loadOBJ(path, vertices, uvs, normals)) return false;
    std::vector<unsigned int> indices;
    std::vector<glm::vec3> indexed_vertices, indexed_normals;
    std::vector<glm::vec2> indexed_uvs;
    indexVBO(vertices, uvs, normals, indices, indexed_vertices, indexed_uvs, indexed_normals);
    std::vector<uint8_t> indexBytes;
    scene.indexType = ogl::packIndices(indices, indexBytes);
    scene.indexCount = GLsizei(indices.size());
    scene.bounds = {indexed_vertices[0], indexed_vertices[0]};
    for (const glm::vec3& v : indexed_vertices)
        scene.bounds.lo = glm::min(scene.bounds.lo, v), scene.bounds.hi = glm::max(scene.bounds.hi, v);

    if (!scene.vertexbuffer) {
        glGenBuffers(1, &scene.vertexbuffer);
        glGenBuffers(1, &scene.uvbuffer);
        glGenBuffers(1, &scene.normalbuffer);
        glGenBuffers(1, &scene.elementbuffer);
    }
    glBindBuffer(GL_ARRAY_BUFFER, scene.vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_vertices.size() * sizeof(glm::vec3), &indexed_vertices[0], GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, scene.uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_uvs.size() * sizeof(glm::vec2), &indexed_uvs[0], GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, scene.normalbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_normals.size() * sizeof(glm::vec3), &indexed_normals[0], GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, scene.elementbuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), indexBytes.data(), GL_STATIC_DRAW);
    return true;
}

void deleteScene(Scene& scene) {
    glDeleteBuffers(1, &scene.vertexbuffer);
    glDeleteBuffers(1, &scene.uvbuffer);
    glDeleteBuffers(1, &scene.normalbuffer);
    glDeleteBuffers(1, &scene.elementbuffer);
    scene = Scene();
}
