// Lesson 13's debug lines (--show): the text draws the normals, tangents and bitangents with
// glBegin(GL_LINES) in a compatibility profile; a core context has no immediate mode, so here
// the lines go into a VBO drawn by a tiny shader (LineDebug.*), both made on the first use.
#pragma once

#include <GL/glew.h>

#include <vector>

#include <glm/glm.hpp>

struct DebugLines {
    GLuint lineProgramID = 0, linebuffer = 0;
    GLuint LineMatrixID = 0, LineColorID = 0;
    std::vector<glm::vec3> lines;
    glm::vec3 lineColor{0, 0, 1};

    // One line from each vertex, 0.1 long along its (normalised) vector, in `color`.
    // False when the line shader does not build.
    bool set(const std::vector<glm::vec3>& vertices, const std::vector<glm::vec3>& along, glm::vec3 color);
    void draw(const glm::mat4& MVP) const;
    void destroy();
};
