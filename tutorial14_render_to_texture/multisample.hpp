// Lesson 14's going further, multisampling (--variant msaa): Suzanne goes into a multisampled
// framebuffer, which no shader can sample directly, and glBlitFramebuffer resolves it into the
// lesson's renderedTexture. The text suggests glTexImage2DMultisample and a resolving shader;
// renderbuffers and a blit do the same with less code.
#pragma once

#include <GL/glew.h>

#include <string>

struct MultisampledFramebuffer {
    GLuint msaaFramebuffer = 0, msaaRenderbuffers[2] = {0, 0};  // colour, depth

    // Makes it with `samples` samples at width x height; returns what is wrong, or "".
    std::string make(GLint samples, int width, int height);
    // Copies the resolved colour into `framebuffer` (the one renderedTexture is attached to).
    void resolveInto(GLuint framebuffer, int width, int height) const;
    void destroy();
};
