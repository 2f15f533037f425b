// Lesson 4's coloured triangles, drawn by its shaders (TransformVertexShader, ColorFragmentShader:
// a position and a colour a vertex, one MVP) from a vertex array of their own, so that the
// lesson's attributes stay as they are: the billboards' cube and the yard's boxes.
#pragma once
#include <GL/glew.h>

#include <glm/glm.hpp>

struct ColoredMesh {
    GLuint VertexArrayID = 0, programID = 0, vertexbuffer = 0, colorbuffer = 0, MatrixID = 0;
    GLsizei vertexCount = 0;

    // `count` vertices: x y z in `positions`, r g b in `colors`. False: the program could not be built.
    bool make(const GLfloat* positions, const GLfloat* colors, GLsizei count);
    void draw(const glm::mat4& MVP) const;
    void destroy();
};
