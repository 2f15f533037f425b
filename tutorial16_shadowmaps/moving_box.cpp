#include "moving_box.hpp"

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "common/framework/cube.hpp"

void MovingBox::make() {
    // The cube's corners are at ±1: halved, so that the model matrix only moves and turns it (the
    // shader's normals need a matrix without scaling).
    std::vector<glm::vec3> positions, normals;
    for (int v = 0; v < vertexCount; ++v) {
        const GLfloat* p = &ogl::cube::g_vertex_buffer_data[3 * v];
        positions.push_back(0.5f * glm::vec3(p[0], p[1], p[2]));
    }
    // Counter-clockwise from outside, so each triangle's normal is (b - a) x (c - a).
    for (int t = 0; t < vertexCount / 3; ++t) {
        const glm::vec3* tri = &positions[size_t(3 * t)];
        glm::vec3 n = glm::normalize(glm::cross(tri[1] - tri[0], tri[2] - tri[0]));
        normals.insert(normals.end(), {n, n, n});
    }
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(positions.size() * sizeof(glm::vec3)), positions.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(ogl::cube::g_uv_buffer_data), ogl::cube::g_uv_buffer_data, GL_STATIC_DRAW);
    glGenBuffers(1, &normalbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(normals.size() * sizeof(glm::vec3)), normals.data(), GL_STATIC_DRAW);
}

void MovingBox::destroy() {
    for (GLuint* buffer : {&vertexbuffer, &uvbuffer, &normalbuffer}) {
        glDeleteBuffers(1, buffer);
        *buffer = 0;
    }
}

glm::mat4 MovingBox::modelMatrix(double t) {
    // The room is 16 m square, its floor at y = -2, its walls 4 m high and its pillars 3.5 m: the
    // box circles 4 m from the centre, 5 m above the floor (over everything), once every 12.6 s,
    // and turns as it goes.
    const float angle = float(0.5 * t);
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(4.0f * std::cos(angle), 3.0f, 4.0f * std::sin(angle)));
    return glm::rotate(m, 2.0f * angle, glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f)));
}
