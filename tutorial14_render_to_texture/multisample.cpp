#include "multisample.hpp"

#include "common/framework/gldebug.hpp"

std::string MultisampledFramebuffer::make(GLint samples, int width, int height) {
    glGenFramebuffers(1, &msaaFramebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, msaaFramebuffer);
    glGenRenderbuffers(2, msaaRenderbuffers);
    glBindRenderbuffer(GL_RENDERBUFFER, msaaRenderbuffers[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGB8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaRenderbuffers[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, msaaRenderbuffers[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaaRenderbuffers[1]);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return std::string("the multisampled framebuffer is incomplete: ") + ogl::glFramebufferStatusName(status);
    return "";
}

void MultisampledFramebuffer::resolveInto(GLuint framebuffer, int width, int height) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFramebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void MultisampledFramebuffer::destroy() {
    glDeleteFramebuffers(1, &msaaFramebuffer);
    glDeleteRenderbuffers(2, msaaRenderbuffers);
    *this = MultisampledFramebuffer();
}
