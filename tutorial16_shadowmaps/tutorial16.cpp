// Tutorial 16: shadow mapping. Each frame draws the room twice: from the light into a depth
// texture (pass "shadow"), then from the camera (pass "scene"), where every fragment compares
// its depth seen from the light with the depth the map holds there. --variant simple is the
// text's first try, acne and all; --variant full has the fixes the text goes on to make.
// Going further: the map is drawn only when what it holds changes (--shadow-update), and
// --moving on adds a caster that moves (moving_box.cpp), so that it changes every frame.
#include <GL/glew.h>

#include <algorithm>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/app.hpp"
#include "common/controls.hpp"
#include "common/gldebug.hpp"
#include "common/objloader.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"
#include "moving_box.hpp"

static const std::vector<std::string> kFilters = {"hard", "pcf", "poisson4", "poisson16", "stratified"};

// The shadow map: a framebuffer with only a depth texture, of --shadow-size. Made when the
// scene needs shadows, made again when the size changes; none of it with --shadows off.
struct ShadowMap {
    GLuint FramebufferName = 0, depthTexture = 0;
};

static std::string makeShadowMap(ShadowMap& m, int shadowSize) {
    glGenFramebuffers(1, &m.FramebufferName);
    glBindFramebuffer(GL_FRAMEBUFFER, m.FramebufferName);
    // Depth texture. Slower than a depth buffer, but you can sample it later in your shader.
    // 16 bits are usually plenty. (The text's call lacks the data argument: none, the depth
    // pass fills it.)
    glGenTextures(1, &m.depthTexture);
    glBindTexture(GL_TEXTURE_2D, m.depthTexture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, shadowSize, shadowSize, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_SHORT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glFramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, m.depthTexture, 0);
    glDrawBuffer(GL_NONE);  // No color buffer is drawn to.
    glReadBuffer(GL_NONE);  // nor read: GL 3.3 counts a read buffer without attachment as incomplete
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return std::string("the shadow-map framebuffer is incomplete: ") + ogl::glFramebufferStatusName(status);
    return "";
}

static void deleteShadowMap(ShadowMap& m) {
    glDeleteFramebuffers(1, &m.FramebufferName);
    glDeleteTextures(1, &m.depthTexture);
    m = ShadowMap();
}

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 16 - Shadows",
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
                                    "samples on a Poisson disk; stratified: 4 of the 16 picked per world position",
                                    kFilters),
                  ogl::Knob::choice("light", "directional",
                                    "directional (an orthographic box) or spot (a 45 degree frustum from 5,20,20)",
                                    {"directional", "spot"}),
                  ogl::Knob::flag("early-bail", "poisson16 and stratified: 4 samples, and 16 only where those 4 "
                                                "disagree (a shadow edge); no effect on the other filters"),
                  ogl::Knob::choice("shadows", "on", "off: no depth pass at all, everything lit", {"on", "off"}),
                  ogl::Knob::flag("show-shadowmap", "draw the shadow map's depths in the bottom-left corner "
                                                    "(with --shadows on)"),
                  ogl::Knob::choice("shadow-update", "on-change",
                                    "every-frame: the depth pass each frame, as the text; on-change: only when the "
                                    "map would change (the light, the map, the casters): once for the static room",
                                    {"every-frame", "on-change"}),
                  ogl::Knob::choice("moving", "off", "on: a box flies over the room and casts a shadow (the map is "
                                                     "then drawn every frame)",
                                    {"off", "on"}),
                  ogl::textureFilterKnob()});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    // The scene's shaders are compiled for the knobs that pick their code (a filter, a bias, the
    // light's kind): one program per setting, built when first asked for, picked again when the
    // knobs change. The text branches on nothing; our first version took these as uniforms,
    // which made llvmpipe 3x slower.
    ogl::ShaderVariants fullShaders("ShadowMapping.vertexshader", "ShadowMapping.fragmentshader");
    ogl::ShaderVariants simpleShaders("ShadowMapping_SimpleVersion.vertexshader",
                                      "ShadowMapping_SimpleVersion.fragmentshader");
    GLuint depthProgramID = LoadShaders("DepthRTT.vertexshader", "DepthRTT.fragmentshader");
    GLuint quad_programID = LoadShaders("Passthrough.vertexshader", "SimpleTexture.fragmentshader");
    if (!depthProgramID || !quad_programID) return app.fail("cannot build the shader programs");
    GLuint depthMatrixID = glGetUniformLocation(depthProgramID, "depthMVP");

    GLuint Texture = loadDDS("uvmap.DDS");
    if (!Texture) return app.fail("cannot load the texture");
    std::vector<glm::vec3> vertices, normals;
    std::vector<glm::vec2> uvs;
    if (!loadOBJ("room_thickwalls.obj", vertices, uvs, normals)) return app.fail("cannot load the room");
    std::vector<unsigned int> indices;
    std::vector<glm::vec3> indexed_vertices, indexed_normals;
    std::vector<glm::vec2> indexed_uvs;
    indexVBO(vertices, uvs, normals, indices, indexed_vertices, indexed_uvs, indexed_normals);
    std::vector<uint8_t> indexBytes;
    GLenum indexType = ogl::packIndices(indices, indexBytes);

    GLuint vertexbuffer, uvbuffer, normalbuffer, elementbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_vertices.size() * sizeof(glm::vec3), &indexed_vertices[0], GL_STATIC_DRAW);
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_uvs.size() * sizeof(glm::vec2), &indexed_uvs[0], GL_STATIC_DRAW);
    glGenBuffers(1, &normalbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_normals.size() * sizeof(glm::vec3), &indexed_normals[0], GL_STATIC_DRAW);
    glGenBuffers(1, &elementbuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), indexBytes.data(), GL_STATIC_DRAW);

    // Sampler objects say how the map is read, so one texture serves two readers. The text
    // leaves out what sampler2DShadow needs: compare mode (the lookup compares the depth it is
    // given with the texels' and returns the lit fraction), LEQUAL, and LINEAR filters for the
    // hardware's 2x2 PCF (NEAREST for --filter hard: one texel, one comparison; set in the loop).
    GLuint shadowSampler, plainSampler;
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

    // The light does not move: its matrices change only with --light. The directional light's
    // box holds the whole room; the spot light's frustum is the text's "going further".
    glm::vec3 lightInvDir = glm::vec3(0.5f, 2, 2);  // towards the light
    glm::vec3 lightPos(5, 20, 20);
    // Clip space [-1,1] to texture space [0,1]: halve, then add 0.5. GLM's constructor takes
    // columns, so the last four numbers are the translation column (the text's "last row").
    glm::mat4 biasMatrix(0.5, 0.0, 0.0, 0.0,
                         0.0, 0.5, 0.0, 0.0,
                         0.0, 0.0, 0.5, 0.0,
                         0.5, 0.5, 0.5, 1.0);
    glm::mat4 depthMVP(1.0f), depthBiasMVP(1.0f);

    // The debug view's quad: 2 triangles covering clip space, drawn into a corner viewport.
    static const GLfloat g_quad_vertex_buffer_data[] = {
        -1.0f, -1.0f, 0.0f,  1.0f, -1.0f, 0.0f,  -1.0f, 1.0f, 0.0f,
        -1.0f,  1.0f, 0.0f,  1.0f, -1.0f, 0.0f,   1.0f, 1.0f, 0.0f,
    };
    GLuint quad_vertexbuffer;
    glGenBuffers(1, &quad_vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_quad_vertex_buffer_data), g_quad_vertex_buffer_data, GL_STATIC_DRAW);
    glUseProgram(quad_programID);
    glUniform1i(glGetUniformLocation(quad_programID, "depthTexture"), 1);

    ShadowMap shadowMap;
    MovingBox box;
    GLuint programID = 0, MatrixID = 0, ViewMatrixID = 0, ModelMatrixID = 0, DepthBiasID = 0;
    while (app.frame()) {
        const bool simple = app.knob("variant") == "simple";
        const bool shadows = app.knob("shadows") == "on";
        const bool spot = app.knob("light") == "spot";
        const std::string filter = app.knob("filter");
        const int shadowSize = int(app.knobNumber("shadow-size"));
        const bool moving = app.knob("moving") == "on";
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;
        if (moving && !box.made()) box.make();
        glm::mat4 boxModelMatrix = MovingBox::modelMatrix(app.time());

        // What the knobs rebuild, when they change (the first frame too).
        if (app.changed({"shadows", "shadow-size"})) {
            deleteShadowMap(shadowMap);
            std::string error = shadows ? makeShadowMap(shadowMap, shadowSize) : "";
            if (!error.empty()) {
                app.fail(error);
                break;
            }
        }
        if (app.changed("light")) {  // GLM now takes radians where the text's took degrees
            glm::mat4 depthProjectionMatrix = glm::ortho<float>(-10, 10, -10, 10, -10, 20);
            glm::mat4 depthViewMatrix = glm::lookAt(lightInvDir, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
            if (spot) {
                depthProjectionMatrix = glm::perspective<float>(glm::radians(45.0f), 1.0f, 2.0f, 50.0f);
                depthViewMatrix = glm::lookAt(lightPos, lightPos - lightInvDir, glm::vec3(0, 1, 0));
            }
            glm::mat4 depthModelMatrix = glm::mat4(1.0);
            depthMVP = depthProjectionMatrix * depthViewMatrix * depthModelMatrix;
            depthBiasMVP = biasMatrix * depthMVP;
        }
        if (app.changed("filter")) {
            GLint filtering = filter == "hard" ? GL_NEAREST : GL_LINEAR;
            glSamplerParameteri(shadowSampler, GL_TEXTURE_MAG_FILTER, filtering);
            glSamplerParameteri(shadowSampler, GL_TEXTURE_MIN_FILTER, filtering);
        }
        if (app.changed({"variant", "shadows", "light", "filter", "bias", "early-bail"})) {
            // The program for these settings (see ShadowMapping.fragmentshader), with its uniforms.
            const std::string bias = app.knob("bias");
            ogl::Defines defines = {{"SHADOWS", shadows}, {"SPOT_LIGHT", spot}};
            if (!simple) {
                defines.push_back({"FILTER", int(std::find(kFilters.begin(), kFilters.end(), filter) - kFilters.begin())});
                defines.push_back({"BIAS", bias == "slope" ? 2 : bias == "fixed" ? 1 : 0});
                defines.push_back({"EARLY_BAIL", app.knobOn("early-bail")});
            }
            programID = (simple ? simpleShaders : fullShaders).get(defines);
            if (!programID) {
                app.fail("cannot build the shader program");
                break;
            }
            MatrixID = glGetUniformLocation(programID, "MVP");
            ViewMatrixID = glGetUniformLocation(programID, "V");
            ModelMatrixID = glGetUniformLocation(programID, "M");
            DepthBiasID = glGetUniformLocation(programID, "DepthBiasMVP");
            glUseProgram(programID);
            glUniform3f(glGetUniformLocation(programID, "LightInvDirection_worldspace"), lightInvDir.x, lightInvDir.y,
                        lightInvDir.z);
            glUniform3f(glGetUniformLocation(programID, "LightPosition_worldspace"), lightPos.x, lightPos.y, lightPos.z);
            glUniform3f(glGetUniformLocation(programID, "LightColor"), 1, 1, 1);
            glUniform1f(glGetUniformLocation(programID, "LightPower"), 1.0f);  // upstream's, for a directional light
            glUniform1i(glGetUniformLocation(programID, "myTextureSampler"), 0);
            glUniform1i(glGetUniformLocation(programID, "shadowMap"), 1);
        }

        // The map holds the casters as the light sees them: the text draws it every frame, but the
        // room and the light stand still, so on-change draws it when the map is new, the light or
        // the faces it keeps (--variant, --cull) change, or something moves; else the last frame's
        // map is still right. (The camera does not matter to a fixed light box.)
        const bool redrawMap = app.knob("shadow-update") == "every-frame" || moving ||
                               app.changed({"shadows", "shadow-size", "light", "variant", "cull", "moving"});
        if (shadows && redrawMap) {
            auto pass = app.pass("shadow");
            // Render to our framebuffer, all of the shadow map.
            glBindFramebuffer(GL_FRAMEBUFFER, shadowMap.FramebufferName);
            glViewport(0, 0, shadowSize, shadowSize);
            glClear(GL_DEPTH_BUFFER_BIT);
            // --cull front: only the faces turned away from the light go into the map, a thick
            // wall's depth from its lit side, so lit surfaces never compare with themselves.
            // (The simple variant culls back faces, as the text's first try.)
            glCullFace(simple || app.knob("cull") == "back" ? GL_BACK : GL_FRONT);
            glUseProgram(depthProgramID);
            glUniformMatrix4fv(depthMatrixID, 1, GL_FALSE, &depthMVP[0][0]);
            glEnableVertexAttribArray(0);
            glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);
            glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), indexType, (void*)0);
            if (moving) {
                glm::mat4 boxDepthMVP = depthMVP * boxModelMatrix;
                glUniformMatrix4fv(depthMatrixID, 1, GL_FALSE, &boxDepthMVP[0][0]);
                glBindBuffer(GL_ARRAY_BUFFER, box.vertexbuffer);
                glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
                glDrawArrays(GL_TRIANGLES, 0, MovingBox::vertexCount);
            }
            glDisableVertexAttribArray(0);
        }
        {
            auto pass = app.pass("scene");
            // Render to the screen: where the text binds framebuffer 0, with its viewport back.
            glBindFramebuffer(GL_FRAMEBUFFER, app.screenFramebuffer());
            glViewport(0, 0, app.width(), app.height());
            glCullFace(GL_BACK);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glUseProgram(programID);

            computeMatricesFromInputs();
            glm::mat4 ProjectionMatrix = getProjectionMatrix();
            glm::mat4 ViewMatrix = getViewMatrix();
            glm::mat4 ModelMatrix = glm::mat4(1.0);
            glm::mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;
            glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
            glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &ModelMatrix[0][0]);
            glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
            glUniformMatrix4fv(DepthBiasID, 1, GL_FALSE, &depthBiasMVP[0][0]);

            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, Texture);
            glActiveTexture(GL_TEXTURE1);  // the shadow map, read through the sampler the shader expects
            glBindTexture(GL_TEXTURE_2D, shadowMap.depthTexture);
            glBindSampler(1, simple ? plainSampler : shadowSampler);

            glEnableVertexAttribArray(0);
            glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glEnableVertexAttribArray(1);
            glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
            glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glEnableVertexAttribArray(2);
            glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
            glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);
            glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), indexType, (void*)0);
            if (moving) {  // the same shader, with the box's model matrix in each matrix it takes
                glm::mat4 boxMVP = ProjectionMatrix * ViewMatrix * boxModelMatrix;
                glm::mat4 boxDepthBiasMVP = depthBiasMVP * boxModelMatrix;
                glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &boxMVP[0][0]);
                glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &boxModelMatrix[0][0]);
                glUniformMatrix4fv(DepthBiasID, 1, GL_FALSE, &boxDepthBiasMVP[0][0]);
                GLuint boxBuffers[3] = {box.vertexbuffer, box.uvbuffer, box.normalbuffer};
                for (GLuint attribute = 0; attribute < 3; ++attribute) {
                    glBindBuffer(GL_ARRAY_BUFFER, boxBuffers[attribute]);
                    glVertexAttribPointer(attribute, attribute == 1 ? 2 : 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
                }
                glDrawArrays(GL_TRIANGLES, 0, MovingBox::vertexCount);
            }
            glDisableVertexAttribArray(0);
            glDisableVertexAttribArray(1);
            glDisableVertexAttribArray(2);
        }
        if (shadows && app.knobOn("show-shadowmap")) {
            auto pass = app.pass("debug");
            // The map in the bottom-left corner, over the scene (no depth test), through the
            // sampler without compare mode.
            int side = std::min(app.width(), app.height()) * 2 / 5;
            glViewport(0, 0, side, side);
            glDisable(GL_DEPTH_TEST);
            glUseProgram(quad_programID);
            glBindSampler(1, plainSampler);
            glEnableVertexAttribArray(0);
            glBindBuffer(GL_ARRAY_BUFFER, quad_vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glDrawArrays(GL_TRIANGLES, 0, 6);
            glDisableVertexAttribArray(0);
            glEnable(GL_DEPTH_TEST);
        }
    }

    deleteShadowMap(shadowMap);
    box.destroy();
    glDeleteSamplers(1, &shadowSampler);
    glDeleteSamplers(1, &plainSampler);
    glDeleteBuffers(1, &quad_vertexbuffer);
    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteBuffers(1, &normalbuffer);
    glDeleteBuffers(1, &elementbuffer);
    fullShaders.deleteAll();
    simpleShaders.deleteAll();
    glDeleteProgram(depthProgramID);
    glDeleteProgram(quad_programID);
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
