#include "debug_lines.hpp"

#include "common/shader.hpp"

bool DebugLines::set(const std::vector<glm::vec3>& vertices, const std::vector<glm::vec3>& along,
                     glm::vec3 color) {
    if (!lineProgramID) {
        lineProgramID = LoadShaders("LineDebug.vertexshader", "LineDebug.fragmentshader");
        if (!lineProgramID) return false;
        LineMatrixID = glGetUniformLocation(lineProgramID, "MVP");
        LineColorID = glGetUniformLocation(lineProgramID, "LineColor");
        glGenBuffers(1, &linebuffer);
    }
    lineColor = color;
    lines.clear();
    for (size_t i = 0; i < vertices.size(); ++i) {
        glm::vec3 p = vertices[i];
        lines.push_back(p);
        p += glm::normalize(along[i]) * 0.1f;  // summed vectors are not unit: normalise first
        lines.push_back(p);
    }
    glBindBuffer(GL_ARRAY_BUFFER, linebuffer);
    glBufferData(GL_ARRAY_BUFFER, lines.size() * sizeof(glm::vec3), &lines[0], GL_STATIC_DRAW);
    return true;
}

void DebugLines::draw(const glm::mat4& MVP) const {
    glUseProgram(lineProgramID);
    glUniformMatrix4fv(LineMatrixID, 1, GL_FALSE, &MVP[0][0]);
    glUniform3f(LineColorID, lineColor.x, lineColor.y, lineColor.z);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, linebuffer);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
    glDrawArrays(GL_LINES, 0, GLsizei(lines.size()));
    glDisableVertexAttribArray(0);
}

void DebugLines::destroy() {
    glDeleteBuffers(1, &linebuffer);
    glDeleteProgram(lineProgramID);
    *this = DebugLines();
}
