#include "colored_mesh.hpp"

#include "common/shader.hpp"
#include "make_buffer.hpp"

bool ColoredMesh::make(const GLfloat* positions, const GLfloat* colors, GLsizei count) {
    programID = LoadShaders("TransformVertexShader.vertexshader", "ColorFragmentShader.fragmentshader");
    if (!programID) return false;
    MatrixID = glGetUniformLocation(programID, "MVP");
    vertexCount = count;
    vertexbuffer = makeBuffer(GLsizeiptr(count) * 3 * GLsizeiptr(sizeof(GLfloat)), positions, GL_STATIC_DRAW);
    colorbuffer = makeBuffer(GLsizeiptr(count) * 3 * GLsizeiptr(sizeof(GLfloat)), colors, GL_STATIC_DRAW);
    GLint lessonVertexArray = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &lessonVertexArray);
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);
    for (GLuint attribute : {0u, 1u}) {  // positions, colours
        glEnableVertexAttribArray(attribute);
        glBindBuffer(GL_ARRAY_BUFFER, attribute == 0 ? vertexbuffer : colorbuffer);
        glVertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
    }
    glBindVertexArray(GLuint(lessonVertexArray));
    return true;
}

void ColoredMesh::draw(const glm::mat4& MVP) const {
    GLint lessonVertexArray = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &lessonVertexArray);
    glBindVertexArray(VertexArrayID);
    glUseProgram(programID);
    glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
    glDrawArrays(GL_TRIANGLES, 0, vertexCount);
    glBindVertexArray(GLuint(lessonVertexArray));
}

void ColoredMesh::destroy() {
    glDeleteVertexArrays(1, &VertexArrayID);
    for (GLuint buffer : {vertexbuffer, colorbuffer}) glDeleteBuffers(1, &buffer);
    glDeleteProgram(programID);
    *this = ColoredMesh();
}
