// Reading a frame back as RGBA8, top row first: the screenshots of every backend.
#include <GL/glew.h>

#include <cstring>

#include "context_internal.hpp"

namespace ogl {

void Context::finish() { glFinish(); }

// Reads fbo's colour into rgba, top row first, restoring the state it touches.
bool readFramebufferTopDown(GLuint fbo, bool backBuffer, int w, int h, std::vector<uint8_t>& rgba) {
    GLint read = 0, alignment = 0, rowLength = 0, packBuffer = 0, readBuffer = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &rowLength);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &packBuffer);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glGetIntegerv(GL_READ_BUFFER, &readBuffer);
    glReadBuffer(backBuffer ? GL_BACK : GL_COLOR_ATTACHMENT0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    std::vector<uint8_t> bottomUp(size_t(w) * size_t(h) * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    glReadBuffer(GLenum(readBuffer));
    glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(packBuffer));
    glPixelStorei(GL_PACK_ROW_LENGTH, rowLength);
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    rgba.resize(bottomUp.size());
    size_t row = size_t(w) * 4;
    for (int y = 0; y < h; ++y)
        std::memcpy(&rgba[size_t(y) * row], &bottomUp[size_t(h - 1 - y) * row], row);
    return true;
}

}  // namespace ogl
