#include "point_light.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "common/framework/gldebug.hpp"
#include "light_maps.hpp"

std::string PointShadowMap::make(int faceSize) {
    destroy();
    size = faceSize;
    glGenTextures(1, &cube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    for (int i = 0; i < 6; ++i)
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), 0, GL_DEPTH_COMPONENT24, faceSize, faceSize, 0,
                     GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_CUBE_MAP_POSITIVE_X, cube, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return std::string("the cube map's framebuffer is incomplete: ") + ogl::glFramebufferStatusName(status);
    return "";
}

void PointShadowMap::destroy() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &cube);
    framebuffer = cube = 0;
    size = 0;
}

void PointShadowMap::bindFace(int i) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), cube, 0);
    glViewport(0, 0, size, size);
}

glm::mat4 PointShadowMap::faceViewProjection(glm::vec3 lamp, int i) {
    static const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    return glm::perspective(glm::radians(90.0f), 1.0f, kNear, kFar) *
           glm::lookAt(lamp, lamp + forward[i], up[i]);
}

namespace {

// --light point behind the lesson's seam: the cube's six faces are its six maps.
class PointLightMaps : public LightMaps {
public:
    using LightMaps::LightMaps;
    ~PointLightMaps() override { map.destroy(); }
    int maps() const override { return 6; }  // six faces, six passes
    ogl::Defines depthDefines() const override { return {{"DISTANCE", 1}}; }
    std::string lookup(const std::string& filter) const override { return filter == "esm" ? "pcf" : filter; }
    ogl::Defines quadDefines() const override { return {{"LAYERED", 2}}; }
    void setUniforms(GLuint programID) const override {
        LightMaps::setUniforms(programID);
        const glm::vec3 lamp = app.knobVec3("lamp-pos");
        glUniform3f(glGetUniformLocation(programID, "LightPosition_worldspace"), lamp.x, lamp.y, lamp.z);
        glUniform1i(glGetUniformLocation(programID, "shadowCube"), 1);
    }

protected:
    std::string makeMaps(int shadowSize) override {
        // Its cube map is read across its faces' seams (GL 3.2 core; no other texture of this
        // lesson is a cube map).
        glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        return map.make(shadowSize);
    }
    void bindTarget(int i) override { map.bindFace(i); }
    glm::mat4 viewProjection(int i) const override {
        return PointShadowMap::faceViewProjection(app.knobVec3("lamp-pos"), i);
    }
    void depthUniforms(GLuint depthProgramID) const override { lampUniforms(depthProgramID); }
    void bindMaps(GLuint programID, const glm::mat4& /*biasMatrix*/) override {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_CUBE_MAP, map.cube);
        glUniform1f(glGetUniformLocation(programID, "BiasScale"), 1.0f);
        lampUniforms(programID);
    }
    GLuint mapTexture() const override { return 0; }  // no ESM: --filter esm takes pcf

private:
    void lampUniforms(GLuint programID) const {
        const glm::vec3 lamp = app.knobVec3("lamp-pos");
        glUniform3f(glGetUniformLocation(programID, "LampPosition"), lamp.x, lamp.y, lamp.z);
        glUniform1f(glGetUniformLocation(programID, "LampFar"), PointShadowMap::kFar);
    }
    PointShadowMap map;
};

}  // namespace

std::unique_ptr<LightMaps> makePointLightMaps(ogl::App& app, const Scene& room, const Light& light) {
    return std::make_unique<PointLightMaps>(app, room, light);
}
