// The one GL helper lesson 18's files share: the text's glGenBuffers, glBindBuffer, glBufferData.
#pragma once
#include <GL/glew.h>

// A new GL_ARRAY_BUFFER with `size` bytes of `data` (NULL: allocated, not filled).
inline GLuint makeBuffer(GLsizeiptr size, const void* data, GLenum usage) {
    GLuint buffer;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, size, data, usage);
    return buffer;
}
