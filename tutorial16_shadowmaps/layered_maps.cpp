// Going further behind the lesson's seam: several lights (--lights), a box fitted to the view
// (--light-frustum fit) and cascades (--cascades), each map a layer of one depth texture array
// (CascadedShadowMap, cascades.hpp). The text: "one shadow map per light, and a render each".
#include <glm/gtc/matrix_transform.hpp>

#include "common/controls.hpp"
#include "light_maps.hpp"

namespace {

class LayeredMaps : public LightMaps {
public:
    using LightMaps::LightMaps;
    ~LayeredMaps() override { array.destroy(); }
    int maps() const override { return array.layers(); }  // light 0's cascade 0 first
    ogl::Defines quadDefines() const override { return {{"LAYERED", 1}}; }
    void setUniforms(GLuint programID) const override {
        LightMaps::setUniforms(programID);
        glUniform1f(glGetUniformLocation(programID, "LightPower"), 1.0f / float(lightCount));  // upstream's: 1
        if (lightCount > 1) {
            const GLfloat colors[CascadedShadowMap::kMaxLights][3] = {
                {1.0f, 0.85f, 0.7f}, {0.7f, 0.85f, 1.0f}, {0.8f, 1.0f, 0.7f}, {1.0f, 0.7f, 0.9f}};
            glUniform3fv(glGetUniformLocation(programID, "LightInvDirections"), lightCount, &lightDirs[0][0]);
            glUniform3fv(glGetUniformLocation(programID, "LightColors"), lightCount, &colors[0][0]);
        }
        glUniform1i(glGetUniformLocation(programID, "shadowMaps"), 1);  // the cascades' array
    }

protected:
    std::string makeMaps(int shadowSize) override {
        return array.make(fitted ? cascades : 1, lightCount, shadowSize);
    }
    void follow() override {  // --lights without fitting: the text's fixed box each
        if (array.made() && !fitted && boxesChanged())
            for (int i = 0; i < lightCount; ++i) array.boxes[size_t(i)] = fixedBox(lightDirs[size_t(i)]);
    }
    // Each light's boxes, fitted to slices of the view.
    void beforeDrawing(const glm::mat4& ViewMatrix) override {
        const float aspect = float(app.width()) / float(app.height());
        if (fitted)
            array.fit(ViewMatrix, glm::radians(ogl::controls().fieldOfView()), aspect, ogl::controls().farPlane,
                      room.bounds, lightDirs);
    }
    void bindTarget(int i) override { array.bindLayer(i); }
    glm::mat4 viewProjection(int i) const override { return array.boxes[size_t(i)].viewProjection; }
    // Every layer's box, from world space, and where each cascade ends.
    void bindMaps(GLuint programID, const glm::mat4& biasMatrix) override {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D_ARRAY, array.depthTextures);
        if (!shadows) return;  // the shader reads no map
        constexpr int kMaxLayers = CascadedShadowMap::kMaxCascades * CascadedShadowMap::kMaxLights;
        glm::mat4 depthBiasVP[kMaxLayers];
        float cascadeFar[kMaxLayers], biasScales[kMaxLayers];
        for (int i = 0; i < array.layers(); ++i) {
            const LightBox& b = array.boxes[size_t(i)];
            depthBiasVP[i] = biasMatrix * b.viewProjection;
            cascadeFar[i] = b.splitFar, biasScales[i] = 30.0f / b.depthRange;
        }
        glUniformMatrix4fv(glGetUniformLocation(programID, "DepthBiasVP"), array.layers(), GL_FALSE,
                           &depthBiasVP[0][0][0]);
        glUniform1fv(glGetUniformLocation(programID, "CascadeFar"), array.count, cascadeFar);
        glUniform1fv(glGetUniformLocation(programID, "BiasScale"), array.layers(), biasScales);
    }
    GLuint mapTexture() const override { return array.depthTextures; }
    bool layered() const override { return true; }

private:
    CascadedShadowMap array;  // a layer per map
};

}  // namespace

std::unique_ptr<LightMaps> makeLayeredMaps(ogl::App& app, const Scene& room, const Light& light) {
    return std::make_unique<LayeredMaps>(app, room, light);
}
