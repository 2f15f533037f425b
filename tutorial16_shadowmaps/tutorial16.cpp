// Tutorial 16: shadow mapping. Each frame draws the room twice: from the light into a depth
// texture (pass "shadow"), then from the camera (pass "scene"), where every fragment compares
// its depth seen from the light with the depth the map holds there. --variant simple is the
// text's first try, acne and all; --variant full has the fixes the text goes on to make.
// The map is drawn only when what it holds changes (--shadow-update). The going further (a
// point light, several lights, fitted boxes and cascades, ESM, the field, a moving caster)
// takes the text's map's place behind one seam, LightMaps (light_maps.hpp).
#include <GL/glew.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/controls.hpp"
#include "common/framework/gldebug.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "light_maps.hpp"

static const std::vector<std::string> kFilters = {"hard", "pcf", "poisson4", "poisson16", "stratified", "esm"};

// The text's shadow map: a framebuffer with only a depth texture, of --shadow-size, drawn from
// the directional light's box (or the spot light's frustum, the text's going further).
class ShadowMap : public LightMaps {
public:
    ShadowMap(ogl::App& app, const Scene& room, const Light& light, const glm::mat4& depthMVP, const float& biasScale)
        : LightMaps(app, room, light), depthMVP(depthMVP), biasScale(biasScale) {}
    ~ShadowMap() override {
        glDeleteFramebuffers(1, &FramebufferName);
        glDeleteTextures(1, &depthTexture);
    }

protected:
    std::string makeMaps(int shadowSize) override {
        glGenFramebuffers(1, &FramebufferName);
        glBindFramebuffer(GL_FRAMEBUFFER, FramebufferName);
        // Depth texture. Slower than a depth buffer, but you can sample it later in your shader.
        // 16 bits are usually plenty. (The text's call lacks the data argument: none, the depth
        // pass fills it.)
        glGenTextures(1, &depthTexture);
        glBindTexture(GL_TEXTURE_2D, depthTexture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, shadowSize, shadowSize, 0, GL_DEPTH_COMPONENT,
                     GL_UNSIGNED_SHORT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glFramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, depthTexture, 0);
        glDrawBuffer(GL_NONE);  // No color buffer is drawn to.
        glReadBuffer(GL_NONE);  // nor read: GL 3.3 counts a read buffer without attachment as incomplete
        GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            return std::string("the shadow-map framebuffer is incomplete: ") + ogl::glFramebufferStatusName(status);
        return "";
    }
    void bindTarget(int) override {  // Render to our framebuffer, all of the shadow map.
        glBindFramebuffer(GL_FRAMEBUFFER, FramebufferName);
        glViewport(0, 0, size, size);
    }
    glm::mat4 viewProjection(int) const override { return depthMVP; }
    void bindMaps(GLuint programID, const glm::mat4&) override {
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, depthTexture);
        glUniform1f(glGetUniformLocation(programID, "BiasScale"), biasScale);
    }
    GLuint mapTexture() const override { return depthTexture; }

private:
    GLuint FramebufferName = 0, depthTexture = 0;
    const glm::mat4& depthMVP;  // main's
    const float& biasScale;     // 30 m / the box's depth range (the text's box: 1)
};

// The text's knobs; the going further's go in after those they extend (light_maps.cpp).
static std::vector<ogl::Knob> lessonKnobs() {
    return withGoingFurtherKnobs(
        {ogl::cameraKnob(),
         ogl::Knob::choice("variant", "full",
                           "full: the lesson's fixes; simple: the first try, acne and all (visibility 0.5, "
                           "no bias, no PCF, back faces culled: ignores --bias --cull --filter --early-bail)",
                           {"full", "simple"}),
         ogl::Knob::integer("shadow-size", 1024, "side of the square shadow map, in texels", 256, 4096),
         ogl::Knob::choice("bias", "slope", "none, fixed (0.005) or slope (0.005*tan(theta), at most 0.01)",
                           {"none", "fixed", "slope"}),
         ogl::Knob::choice("cull", "front",
                           "faces the depth pass culls: front (the text's fix: the map holds back faces) "
                           "or back (what upstream's code does, despite its comment)",
                           {"front", "back"}),
         ogl::Knob::choice("filter", "poisson4",
                           "hard: one comparison; pcf: 2x2 hardware PCF; poisson4/poisson16: that many PCF "
                           "samples on a Poisson disk; stratified: 4 of the 16 picked per world position; "
                           "esm: an exponential shadow map, prefiltered by a 5x5 blur (the point light "
                           "takes pcf instead)",
                           kFilters),
         ogl::Knob::choice("light", "directional",
                           "directional (an orthographic box), spot (a 45 degree frustum from 5,20,20) or "
                           "point (a lamp at --lamp-pos, a depth cube map of six faces; full variant)",
                           {"directional", "spot", "point"}),
         ogl::Knob::flag("early-bail", "poisson16 and stratified: 4 samples, and 16 only where those 4 "
                                       "disagree (a shadow edge); no effect on the other filters"),
         ogl::Knob::choice("shadows", "on", "off: no depth pass at all, everything lit", {"on", "off"}),
         ogl::Knob::flag("show-shadowmap", "draw the shadow map's depths in the bottom-left corner "
                                           "(with --shadows on)"),
         ogl::Knob::choice("shadow-update", "on-change",
                           "every-frame: the depth pass each frame, as the text; on-change: only when the "
                           "map would change (the light, the map, the casters): once for the static room",
                           {"every-frame", "on-change"}),
         ogl::textureFilterKnob()});
}

// Sampler objects say how the map is read, so one texture serves two readers. The text
// leaves out what sampler2DShadow needs: compare mode (the lookup compares the depth it is
// given with the texels' and returns the lit fraction), LEQUAL, and LINEAR filters for the
// hardware's 2x2 PCF (NEAREST for --filter hard: one texel, one comparison; set in the loop).
static void makeSamplers(GLuint& shadowSampler, GLuint& plainSampler) {
    glGenSamplers(1, &shadowSampler);
    glSamplerParameteri(shadowSampler, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(shadowSampler, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    // Compare mode off: the raw depths, for the simple variant's own comparison and the debug
    // view (upstream: "You have to disable GL_COMPARE_R_TO_TEXTURE above in order to see anything!").
    glGenSamplers(1, &plainSampler);
    glSamplerParameteri(plainSampler, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glSamplerParameteri(plainSampler, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    for (GLuint sampler : {shadowSampler, plainSampler}) {
        glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
}

static void filterShadowSampler(GLuint shadowSampler, const std::string& lookup) {
    GLint filtering = lookup == "hard" ? GL_NEAREST : GL_LINEAR;
    glSamplerParameteri(shadowSampler, GL_TEXTURE_MAG_FILTER, filtering);
    glSamplerParameteri(shadowSampler, GL_TEXTURE_MIN_FILTER, filtering);
}

// Compute the MVP matrix from the light's point of view: the directional light's box holds the
// whole room; the spot light's frustum is the text's "going further". GLM now takes radians where
// the text's took degrees.
static glm::mat4 lightMVP(const Light& light, bool spot) {
    glm::mat4 depthProjectionMatrix = glm::ortho<float>(-10, 10, -10, 10, -10, 20);
    glm::mat4 depthViewMatrix = glm::lookAt(light.lightInvDir, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    if (spot) {
        depthProjectionMatrix = glm::perspective<float>(glm::radians(45.0f), 1.0f, light.spotNear, light.spotFar);
        depthViewMatrix = glm::lookAt(light.lightPos, light.lightPos - light.lightInvDir, glm::vec3(0, 1, 0));
    }
    glm::mat4 depthModelMatrix = glm::mat4(1.0);
    return depthProjectionMatrix * depthViewMatrix * depthModelMatrix;
}

// The program of `shaders` for these defines; 0 after app.fail.
static GLuint program(ogl::App& app, ogl::ShaderVariants& shaders, const ogl::Defines& defines) {
    GLuint programID = shaders.get(defines);
    if (!programID) app.fail("cannot build the shader program");
    return programID;
}

// The scene's program for the knobs (see ShadowMapping.fragmentshader), its light's uniforms set.
// The text branches on nothing; our first version took these as uniforms, which made llvmpipe
// 3x slower.
static GLuint sceneProgram(ogl::App& app, const LightMaps& lightMaps, ogl::ShaderVariants& shaders,
                           const std::string& lookup) {
    const std::string bias = app.knob("bias");
    ogl::Defines defines = {{"SHADOWS", app.knob("shadows") == "on"}, {"SPOT_LIGHT", app.knob("light") == "spot"}};
    if (app.knob("variant") != "simple") {
        const int filterIndex = int(std::find(kFilters.begin(), kFilters.end(), lookup) - kFilters.begin());
        defines.push_back({"FILTER", filterIndex});
        defines.push_back({"BIAS", bias == "slope" ? 2 : bias == "fixed" ? 1 : 0});
        defines.push_back({"EARLY_BAIL", app.knobOn("early-bail")});
        lightMaps.addDefines(defines);
    }
    GLuint programID = program(app, shaders, defines);
    if (!programID) return 0;
    glUseProgram(programID);
    glUniform1i(glGetUniformLocation(programID, "myTextureSampler"), 0);
    lightMaps.setUniforms(programID);  // the light's: towards it, its place, colour and power
    return programID;
}

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 16 - Shadows", lessonKnobs());
    if (!app.ok()) return app.exitCode();
    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    // The shaders are compiled for the knobs that pick their code (a filter, a bias, the light's
    // kind): one program per setting, built when first asked for (see sceneProgram).
    ogl::ShaderVariants depthShaders("DepthRTT.vertexshader", "DepthRTT.fragmentshader");
    ogl::ShaderVariants fullShaders("ShadowMapping.vertexshader", "ShadowMapping.fragmentshader");
    ogl::ShaderVariants simpleShaders("ShadowMapping_SimpleVersion.vertexshader",
                                      "ShadowMapping_SimpleVersion.fragmentshader");
    ogl::ShaderVariants quadShaders("Passthrough.vertexshader", "SimpleTexture.fragmentshader");
    ogl::ShaderVariants filterShaders("Passthrough.vertexshader", "ESMFilter.fragmentshader");  // prefilter()
    GLuint Texture = loadDDS("uvmap.DDS");
    if (!Texture) return app.fail("cannot load the texture");
    Scene room;  // loaded in the loop, for --scene
    GLuint shadowSampler, plainSampler;  // how the map is read: compared (PCF), or its raw depths
    makeSamplers(shadowSampler, plainSampler);
    glm::vec3 lightInvDir = glm::vec3(0.5f, 2, 2);  // towards the light
    glm::vec3 lightPos(5, 20, 20);                   // the spot light's, and its frustum's planes
    const Light light = {lightInvDir, lightPos, 2.0f, 50.0f};
    // Clip space [-1,1] to texture space [0,1]: halve, then add 0.5. GLM's constructor takes
    // columns, so the last four numbers are the translation column (the text's "last row").
    glm::mat4 biasMatrix(0.5, 0.0, 0.0, 0.0,
                         0.0, 0.5, 0.0, 0.0,
                         0.0, 0.0, 0.5, 0.0,
                         0.5, 0.5, 0.5, 1.0);
    // The debug view's quad: 2 triangles covering clip space, drawn into a corner viewport.
    static const GLfloat g_quad_vertex_buffer_data[] = {
        -1.0f, -1.0f, 0.0f,  1.0f, -1.0f, 0.0f,  -1.0f, 1.0f, 0.0f,
        -1.0f,  1.0f, 0.0f,  1.0f, -1.0f, 0.0f,   1.0f, 1.0f, 0.0f,
    };
    GLuint quad_vertexbuffer;
    glGenBuffers(1, &quad_vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_quad_vertex_buffer_data), g_quad_vertex_buffer_data, GL_STATIC_DRAW);

    std::unique_ptr<LightMaps> lightMaps;  // the text's ShadowMap, or the going further's
    GLuint programID = 0, MatrixID = 0, ViewMatrixID = 0, ModelMatrixID = 0, DepthBiasID = 0, ShadowMapID = 0;
    glm::mat4 depthMVP(1.0f);
    float biasScale = 1.0f;  // 30 m / the box's depth range (the text's box: 1)
    while (app.frame()) {
        const bool simple = app.knob("variant") == "simple";
        const bool shadows = app.knob("shadows") == "on";
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;

        // What the knobs rebuild, when they change (the first frame too): the scene, the maps
        // (the going further's when the knobs ask for them, else the text's), what they follow.
        if (!updateScene(app, room)) break;
        if (LightMaps::knobsChanged(app)) {
            lightMaps.reset();
            lightMaps = makeGoingFurtherMaps(app, room, light);
            if (!lightMaps) lightMaps = std::make_unique<ShadowMap>(app, room, light, depthMVP, biasScale);
        }
        if (!lightMaps->update()) break;  // made when new, with --shadows on
        if (lightMaps->lightChanged()) {  // the light does not move: its matrices change only with --light
            depthMVP = lightMVP(light, app.knob("light") == "spot");
            biasScale = lightMaps->fitScene(depthMVP);  // grown to hold the going further's field
        }
        const std::string lookup = lightMaps->lookup(app.knob("filter"));

        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        if (app.changed({"filter", "light"})) filterShadowSampler(shadowSampler, lookup);
        if (app.changed({"variant", "shadows", "light", "filter", "bias", "early-bail"}) ||
            lightMaps->programChanged()) {
            programID = sceneProgram(app, *lightMaps, simple ? simpleShaders : fullShaders, lookup);
            if (!programID) break;
            MatrixID = glGetUniformLocation(programID, "MVP");
            ViewMatrixID = glGetUniformLocation(programID, "V");
            ModelMatrixID = glGetUniformLocation(programID, "M");
            DepthBiasID = glGetUniformLocation(programID, "DepthBiasMVP");
            ShadowMapID = glGetUniformLocation(programID, "shadowMap");
        }

        // The text draws the map each frame; on-change when the faces it keeps or the maps change.
        const bool redrawMap = lightMaps->stale(ViewMatrix, ProjectionMatrix) ||
                               app.knob("shadow-update") == "every-frame" || app.changed("cull");
        if (shadows && redrawMap) {
            auto pass = app.pass("shadow");
            // --cull front: only the faces turned away from the light go into the map, a thick
            // wall's depth from its lit side, so lit surfaces never compare with themselves.
            // (The simple variant culls back faces, as the text's first try.)
            glCullFace(simple || app.knob("cull") == "back" ? GL_BACK : GL_FRONT);
            GLuint depthProgramID = program(app, depthShaders, lightMaps->depthDefines());
            if (!depthProgramID) break;
            glUseProgram(depthProgramID);
            GLint depthMatrixID = glGetUniformLocation(depthProgramID, "depthMVP");
            glEnableVertexAttribArray(0);
            // Into each map (the text's one), everything that casts, through its box of light.
            lightMaps->drawCasters(depthProgramID, [&](const glm::mat4& boxMVP) {  // the text's: depthMVP
                glUniformMatrix4fv(depthMatrixID, 1, GL_FALSE, &boxMVP[0][0]);
                glBindBuffer(GL_ARRAY_BUFFER, room.vertexbuffer);
                glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, room.elementbuffer);
                glDrawElements(GL_TRIANGLES, room.indexCount, room.indexType, (void*)0);
            });
            glDisableVertexAttribArray(0);
        }
        if (shadows && redrawMap && !lightMaps->prefilter(quad_vertexbuffer, filterShaders)) break;
        {
            auto pass = app.pass("scene");
            // Render to the screen: where the text binds framebuffer 0, with its viewport back.
            glBindFramebuffer(GL_FRAMEBUFFER, app.screenFramebuffer());
            glViewport(0, 0, app.width(), app.height());
            glCullFace(GL_BACK);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glUseProgram(programID);
            glm::mat4 ModelMatrix = glm::mat4(1.0);
            glm::mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;
            glm::mat4 depthBiasMVP = biasMatrix * depthMVP;
            glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
            glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &ModelMatrix[0][0]);
            glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
            glUniformMatrix4fv(DepthBiasID, 1, GL_FALSE, &depthBiasMVP[0][0]);

            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, Texture);
            lightMaps->bind(programID, biasMatrix);  // the shadow map on unit 1 (the text's: ShadowMapID)
            glUniform1i(ShadowMapID, 1);
            glBindSampler(1, simple ? plainSampler : shadowSampler);  // read through the sampler it expects

            glEnableVertexAttribArray(0);
            glBindBuffer(GL_ARRAY_BUFFER, room.vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glEnableVertexAttribArray(1);
            glBindBuffer(GL_ARRAY_BUFFER, room.uvbuffer);
            glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glEnableVertexAttribArray(2);
            glBindBuffer(GL_ARRAY_BUFFER, room.normalbuffer);
            glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, room.elementbuffer);
            glDrawElements(GL_TRIANGLES, room.indexCount, room.indexType, (void*)0);
            lightMaps->drawMovingCaster(programID, ProjectionMatrix * ViewMatrix, depthBiasMVP);
            glDisableVertexAttribArray(0);
            glDisableVertexAttribArray(1);
            glDisableVertexAttribArray(2);
        }
        if (shadows && app.knobOn("show-shadowmap")) {
            auto pass = app.pass("debug");
            // The map in the bottom-left corner, over the scene (no depth test), through the
            // sampler without compare mode; several maps side by side, the first first.
            GLuint quad_programID = program(app, quadShaders, lightMaps->quadDefines());
            if (!quad_programID) break;
            glUseProgram(quad_programID);
            glUniform1i(glGetUniformLocation(quad_programID, "depthTexture"), 1);
            glDisable(GL_DEPTH_TEST);
            glBindSampler(1, plainSampler);
            glEnableVertexAttribArray(0);
            glBindBuffer(GL_ARRAY_BUFFER, quad_vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            const int side = std::min(std::min(app.width(), app.height()) * 2 / 5, app.width() / lightMaps->maps());
            for (int i = 0; i < lightMaps->maps(); ++i) {
                glViewport(i * side, 0, side, side);
                glUniform1i(glGetUniformLocation(quad_programID, "layer"), i);
                glDrawArrays(GL_TRIANGLES, 0, 6);
            }
            glDisableVertexAttribArray(0);
            glEnable(GL_DEPTH_TEST);
        }
    }

    lightMaps.reset();
    for (GLuint sampler : {shadowSampler, plainSampler}) glDeleteSamplers(1, &sampler);
    glDeleteBuffers(1, &quad_vertexbuffer);
    deleteScene(room);
    for (ogl::ShaderVariants* variants : {&depthShaders, &fullShaders, &simpleShaders, &quadShaders, &filterShaders})
        variants->deleteAll();
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);
    return app.exitCode();
}
