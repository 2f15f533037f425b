#include "soft_particles.hpp"

#include "common/controls.hpp"
#include "common/framework/gldebug.hpp"
#include "yard.hpp"

std::vector<ogl::Knob> SceneDepth::knobs() {
    return {ogl::Knob::choice("soft", "off",
                              "particles in the yard: on fades each one out where it comes within "
                              "--soft-distance of the floor or a box behind it (no hard line where it cuts in)",
                              {"off", "on"}),
            ogl::Knob::number("soft-distance", 0.5, "particles: --soft's fade, in metres", 0.01, 10)};
}

std::string SceneDepth::ensure(int w, int h) {
    if (framebuffer && w == width && h == height) return "";
    destroy();
    width = w, height = h;
    glGenTextures(1, &depthTexture);
    glBindTexture(GL_TEXTURE_2D, depthTexture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, w, h, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, depthTexture, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return std::string("the soft particles' depth framebuffer is incomplete: ") +
               ogl::glFramebufferStatusName(status);
    return "";
}

const std::vector<float>& SceneDepth::read() {
    depths.resize(size_t(width) * size_t(height));
    GLint previous = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depths.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
    return depths;
}

bool SceneDepth::render(ogl::App& app, Yard& yard, const glm::mat4& ViewProjectionMatrix) {
    if (app.knob("soft") != "on" && app.knob("collide") != "depth") return true;
    auto pass = app.pass("particles.scene_depth");
    std::string error = ensure(app.width(), app.height());
    if (!error.empty()) {
        app.fail(error);
        return false;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, app.width(), app.height());
    glClear(GL_DEPTH_BUFFER_BIT);
    yard.drawBoxes(ViewProjectionMatrix);
    glBindFramebuffer(GL_FRAMEBUFFER, app.screenFramebuffer());
    return true;
}

void SceneDepth::setUniforms(ogl::App& app, GLuint programID) const {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, depthTexture);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(glGetUniformLocation(programID, "sceneDepth"), 1);
    glUniform2f(glGetUniformLocation(programID, "NearFar"), 0.1f, ogl::controls().farPlane);
    glUniform1f(glGetUniformLocation(programID, "SoftDistance"), float(app.knobNumber("soft-distance")));
}

void SceneDepth::destroy() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &depthTexture);
    *this = SceneDepth();
}
