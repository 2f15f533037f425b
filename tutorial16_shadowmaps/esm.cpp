#include "esm.hpp"

#include "common/framework/gldebug.hpp"

namespace {

GLuint floatTexture(GLenum target, int size, int layers) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(target, t);
    if (target == GL_TEXTURE_2D_ARRAY)
        glTexImage3D(target, 0, GL_R32F, size, size, layers, 0, GL_RED, GL_FLOAT, nullptr);
    else
        glTexImage2D(target, 0, GL_R32F, size, size, 0, GL_RED, GL_FLOAT, nullptr);
    // Linear: the lookup is filtered too (the blur made it smooth, bilinear keeps it so).
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

}  // namespace

std::string ExponentialShadowMap::make(int layerCount, int mapSize) {
    destroy();
    size = mapSize, layers = layerCount;
    // 32-bit floats: exp(c*d) reaches e^80 (5.5e34) at the far end of the map; half floats
    // stop at 65504, e^11.
    textures = floatTexture(GL_TEXTURE_2D_ARRAY, mapSize, layerCount);
    across = floatTexture(GL_TEXTURE_2D, mapSize, 1);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, across, 0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return std::string("the exponential shadow map's framebuffer is incomplete: ") +
               ogl::glFramebufferStatusName(status);
    return "";
}

void ExponentialShadowMap::destroy() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &textures);
    glDeleteTextures(1, &across);
    framebuffer = textures = across = 0;
    size = layers = 0;
}

bool ExponentialShadowMap::filter(ogl::ShaderVariants& filters, GLuint quad, GLuint depthTexture, bool layered,
                                  int layer, float exponent, float lightNear, float lightFar) {
    const bool perspective = lightFar > 0;
    GLuint first = filters.get({{"DEPTH", layered ? 1 : 2}, {"PERSPECTIVE", perspective}});
    GLuint second = filters.get({{"DEPTH", 0}, {"PERSPECTIVE", 0}});
    if (!first || !second) return false;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, size, size);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnableVertexAttribArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, quad);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
    // Across: the depths, exp'd, into `across`.
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, across, 0);
    glUseProgram(first);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(layered ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D, depthTexture);
    glUniform1i(glGetUniformLocation(first, "depthTexture"), 3);
    glUniform1i(glGetUniformLocation(first, "layer"), layer);
    glUniform1f(glGetUniformLocation(first, "Exponent"), exponent);
    glUniform2i(glGetUniformLocation(first, "Step"), 1, 0);
    glUniform2f(glGetUniformLocation(first, "LightNearFar"), lightNear, lightFar);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    // Down: `across` into the layer.
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, textures, 0, layer);
    glUseProgram(second);
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_2D, across);
    glUniform1i(glGetUniformLocation(second, "depthTexture"), 4);
    glUniform2i(glGetUniformLocation(second, "Step"), 0, 1);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glDisableVertexAttribArray(0);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    return true;
}
