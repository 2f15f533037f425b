// Tutorial 16: shadow mapping. Each frame draws the room twice: from the light into a depth
// texture (pass "shadow"), then from the camera (pass "scene"), where every fragment compares
// its depth seen from the light with the depth the map holds there. --variant simple is the
// text's first try, acne and all; --variant full has the fixes the text goes on to make.
// Going further: the map is drawn only when what it holds changes (--shadow-update), and
// --moving on adds a caster that moves (moving_box.cpp), so that it changes every frame;
// --scene field is 1 km wide, too wide for one fixed box of light, and --light-frustum fit and
// --cascades fit boxes to what the camera sees (cascades.cpp); --filter esm filters the map
// before it is read (esm.cpp); --light point shadows in every direction (point_light.cpp).
#include <GL/glew.h>

#include <algorithm>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/controls.hpp"
#include "common/framework/gldebug.hpp"
#include "common/objloader.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"
#include "cascades.hpp"
#include "esm.hpp"
#include "moving_box.hpp"
#include "point_light.hpp"

static const std::vector<std::string> kFilters = {"hard", "pcf", "poisson4", "poisson16", "stratified", "esm"};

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

// The scene's model in the lesson's four buffers (the text's loading steps), and its bounds.
struct Scene {
    GLuint vertexbuffer = 0, uvbuffer = 0, normalbuffer = 0, elementbuffer = 0;
    GLsizei indexCount = 0;
    GLenum indexType = GL_UNSIGNED_INT;
    Bounds bounds;
};

static bool loadScene(const char* path, Scene& scene) {
    std::vector<glm::vec3> vertices, normals;
    std::vector<glm::vec2> uvs;
    if (!loadOBJ(path, vertices, uvs, normals)) return false;
    std::vector<unsigned int> indices;
    std::vector<glm::vec3> indexed_vertices, indexed_normals;
    std::vector<glm::vec2> indexed_uvs;
    indexVBO(vertices, uvs, normals, indices, indexed_vertices, indexed_uvs, indexed_normals);
    std::vector<uint8_t> indexBytes;
    scene.indexType = ogl::packIndices(indices, indexBytes);
    scene.indexCount = GLsizei(indices.size());
    scene.bounds = {indexed_vertices[0], indexed_vertices[0]};
    for (const glm::vec3& v : indexed_vertices)
        scene.bounds.lo = glm::min(scene.bounds.lo, v), scene.bounds.hi = glm::max(scene.bounds.hi, v);

    if (!scene.vertexbuffer) {
        glGenBuffers(1, &scene.vertexbuffer);
        glGenBuffers(1, &scene.uvbuffer);
        glGenBuffers(1, &scene.normalbuffer);
        glGenBuffers(1, &scene.elementbuffer);
    }
    glBindBuffer(GL_ARRAY_BUFFER, scene.vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_vertices.size() * sizeof(glm::vec3), &indexed_vertices[0], GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, scene.uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_uvs.size() * sizeof(glm::vec2), &indexed_uvs[0], GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, scene.normalbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_normals.size() * sizeof(glm::vec3), &indexed_normals[0], GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, scene.elementbuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), indexBytes.data(), GL_STATIC_DRAW);
    return true;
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
                                    "samples on a Poisson disk; stratified: 4 of the 16 picked per world position; "
                                    "esm: an exponential shadow map, prefiltered by a 5x5 blur (the point light "
                                    "takes pcf instead)",
                                    kFilters),
                  ogl::Knob::number("esm-exponent", 80, "--filter esm's c: larger is sharper and bleeds less light "
                                                        "near contacts (at most 88: exp(88 d) must fit a float)",
                                    5, 88),
                  ogl::Knob::choice("light", "directional",
                                    "directional (an orthographic box), spot (a 45 degree frustum from 5,20,20) or "
                                    "point (a lamp at --lamp-pos, a depth cube map of six faces; full variant)",
                                    {"directional", "spot", "point"}),
                  ogl::Knob::vec3("lamp-pos", "0,0,-2", "where --light point's lamp is"),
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
                  ogl::Knob::choice("scene", "room",
                                    "room: the lesson's; field: a ground 1 km wide with poles, boxes and towers "
                                    "from 3 m to 450 m away (its fixed light box holds all of it)",
                                    {"room", "field"}),
                  ogl::Knob::choice("light-frustum", "fixed",
                                    "fixed: one box of light that holds the whole scene, as the text; fit: a box "
                                    "fitted to what the camera sees, each frame (directional light, full variant)",
                                    {"fixed", "fit"}),
                  ogl::Knob::integer("cascades", 1, "2..4: that many fitted boxes, near ones small, far ones large "
                                                    "(directional light, full variant, whatever --light-frustum)",
                                     1, CascadedShadowMap::kMaxCascades),
                  ogl::Knob::integer("lights", 1, "that many directional lights, each with its own map(s): "
                                                  "(0.5,2,2) turned about y by 90 degrees for each next one, "
                                                  "warm, cool, green, pink, 1/N as bright each (full variant)",
                                     1, CascadedShadowMap::kMaxLights),
                  ogl::Knob::flag("show-cascades", "tint each cascade: red, green, blue, yellow (with fitted maps)"),
                  ogl::Knob::flag("show-visibility", "draw only the shadow test's visibility: white lit, 0.2 grey in "
                                                     "full shadow (full variant; for tools/shadowtruth)"),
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
    ogl::ShaderVariants quadShaders("Passthrough.vertexshader", "SimpleTexture.fragmentshader");
    ogl::ShaderVariants esmFilters("Passthrough.vertexshader", "ESMFilter.fragmentshader");
    ogl::ShaderVariants depthShaders("DepthRTT.vertexshader", "DepthRTT.fragmentshader");

    GLuint Texture = loadDDS("uvmap.DDS");
    if (!Texture) return app.fail("cannot load the texture");
    Scene room;  // loaded in the loop, for --scene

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
    const float spotNear = 2.0f, spotFar = 50.0f;  // the spot light's frustum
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

    // A point light's cube map is read across its faces' seams (GL 3.2 core; no other texture
    // of this lesson is a cube map).
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

    ShadowMap shadowMap;
    PointShadowMap pointMap;
    CascadedShadowMap cascadedMap;
    ExponentialShadowMap esm;
    MovingBox box;
    GLuint programID = 0, MatrixID = 0, ViewMatrixID = 0, ModelMatrixID = 0, DepthBiasID = 0;
    float biasScale = 1.0f;  // 30 m / the fixed box's depth range (the text's box: 1)
    glm::mat4 lastView(0.0f), lastProjection(0.0f);
    while (app.frame()) {
        const bool simple = app.knob("variant") == "simple";
        const bool shadows = app.knob("shadows") == "on";
        const bool spot = app.knob("light") == "spot";
        const bool point = !simple && app.knob("light") == "point";  // the simple variant keeps the box
        const glm::vec3 lamp = app.knobVec3("lamp-pos");
        const std::string filter = app.knob("filter");
        const int shadowSize = int(app.knobNumber("shadow-size"));
        const bool moving = app.knob("moving") == "on";
        const bool field = app.knob("scene") == "field";
        const int cascades = int(app.knobNumber("cascades"));
        // Fitted boxes (one, or a cascade of them) for the directional light in the full variant;
        // the spot light keeps its frustum and the simple variant the text's box.
        const bool fitted = !simple && !spot && !point && (app.knob("light-frustum") == "fit" || cascades > 1);
        const int lightCount = simple || spot || point ? 1 : int(app.knobNumber("lights"));
        // Fitted maps and several lights' maps are layers of one texture array.
        const bool layered = fitted || lightCount > 1;
        std::vector<glm::vec3> lightDirs;  // towards each light: the text's, then turned about y
        for (int i = 0; i < lightCount; ++i) {
            glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f * float(i)), glm::vec3(0, 1, 0));
            lightDirs.push_back(glm::vec3(turn * glm::vec4(lightInvDir, 0.0f)));
        }
        const bool exponential = shadows && !simple && !point && filter == "esm";
        const std::string lookup = point && filter == "esm" ? "pcf" : filter;
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;
        if (moving && !box.made()) box.make();
        glm::mat4 boxModelMatrix = MovingBox::modelMatrix(app.time());

        // What the knobs rebuild, when they change (the first frame too).
        if (app.changed("scene")) {
            const char* path = field ? "shadow_field.obj" : "room_thickwalls.obj";
            if (!loadScene(path, room)) {
                app.fail(std::string("cannot load the scene ") + path);
                break;
            }
            ogl::controls().farPlane = field ? 1000.0f : 100.0f;  // the field reaches 700 m
        }
        const bool newMap =
            app.changed({"shadows", "shadow-size", "light-frustum", "cascades", "variant", "light", "lights"});
        if (newMap) {
            deleteShadowMap(shadowMap);
            cascadedMap.destroy();
            pointMap.destroy();
            std::string error;
            if (shadows && point)
                error = pointMap.make(shadowSize);
            else if (shadows)
                error = layered ? cascadedMap.make(fitted ? cascades : 1, lightCount, shadowSize)
                                : makeShadowMap(shadowMap, shadowSize);
            if (!error.empty()) {
                app.fail(error);
                break;
            }
        }
        if (newMap || app.changed("filter")) {  // the exponential maps, a layer per depth map
            esm.destroy();
            std::string error = exponential ? esm.make(layered ? cascadedMap.layers() : 1, shadowSize) : "";
            if (!error.empty()) {
                app.fail(error);
                break;
            }
        }
        // The text's box, holding the room; on the field, one grown to hold all of it.
        auto fixedBox = [&](glm::vec3 towardLight) {
            if (field) return boxAround(room.bounds, towardLight);
            LightBox b;  // depth range 30
            b.viewProjection = glm::ortho<float>(-10, 10, -10, 10, -10, 20) *
                               glm::lookAt(towardLight, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
            return b;
        };
        if (cascadedMap.made() && !fitted && (newMap || app.changed("scene")))  // --lights: a fixed box each
            for (int i = 0; i < lightCount; ++i) cascadedMap.boxes[size_t(i)] = fixedBox(lightDirs[size_t(i)]);
        if (app.changed({"light", "scene"})) {  // GLM now takes radians where the text's took degrees
            glm::mat4 depthProjectionMatrix = glm::ortho<float>(-10, 10, -10, 10, -10, 20);
            glm::mat4 depthViewMatrix = glm::lookAt(lightInvDir, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
            if (spot) {
                depthProjectionMatrix = glm::perspective<float>(glm::radians(45.0f), 1.0f, spotNear, spotFar);
                depthViewMatrix = glm::lookAt(lightPos, lightPos - lightInvDir, glm::vec3(0, 1, 0));
            }
            glm::mat4 depthModelMatrix = glm::mat4(1.0);
            depthMVP = depthProjectionMatrix * depthViewMatrix * depthModelMatrix;
            biasScale = 1.0f;
            if (field && !spot && !point) {  // the text's box, grown to hold the whole field
                LightBox whole = fixedBox(lightInvDir);
                depthMVP = whole.viewProjection, biasScale = 30.0f / whole.depthRange;
            }
            depthBiasMVP = biasMatrix * depthMVP;
        }

        // The camera, before the depth pass: fitted boxes follow it.
        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        const bool cameraMoved = ViewMatrix != lastView || ProjectionMatrix != lastProjection;
        lastView = ViewMatrix, lastProjection = ProjectionMatrix;
        if (app.changed({"filter", "light"})) {
            GLint filtering = lookup == "hard" ? GL_NEAREST : GL_LINEAR;
            glSamplerParameteri(shadowSampler, GL_TEXTURE_MAG_FILTER, filtering);
            glSamplerParameteri(shadowSampler, GL_TEXTURE_MIN_FILTER, filtering);
        }
        if (app.changed({"variant", "shadows", "light", "filter", "bias", "early-bail", "light-frustum", "cascades",
                         "show-cascades", "show-visibility", "lamp-pos", "lights"})) {
            // The program for these settings (see ShadowMapping.fragmentshader), with its uniforms.
            const std::string bias = app.knob("bias");
            ogl::Defines defines = {{"SHADOWS", shadows}, {"SPOT_LIGHT", spot}};
            if (!simple) {
                defines.push_back({"POINT_LIGHT", point});
                const int filterIndex = int(std::find(kFilters.begin(), kFilters.end(), lookup) - kFilters.begin());
                defines.push_back({"FILTER", filterIndex});
                defines.push_back({"BIAS", bias == "slope" ? 2 : bias == "fixed" ? 1 : 0});
                defines.push_back({"EARLY_BAIL", app.knobOn("early-bail")});
                defines.push_back({"CASCADES", shadows && layered ? (fitted ? cascades : 1) : 0});
                defines.push_back({"LIGHTS", lightCount});
                defines.push_back({"SHOW_CASCADES", app.knobOn("show-cascades") && fitted});
                defines.push_back({"SHOW_VISIBILITY", app.knobOn("show-visibility")});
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
            glm::vec3 position = point ? lamp : lightPos;
            glUniform3f(glGetUniformLocation(programID, "LightPosition_worldspace"), position.x, position.y,
                        position.z);
            glUniform3f(glGetUniformLocation(programID, "LightColor"), 1, 1, 1);
            glUniform1f(glGetUniformLocation(programID, "LightPower"), 1.0f / float(lightCount));  // upstream's: 1
            if (lightCount > 1) {
                const GLfloat colors[CascadedShadowMap::kMaxLights][3] = {
                    {1.0f, 0.85f, 0.7f}, {0.7f, 0.85f, 1.0f}, {0.8f, 1.0f, 0.7f}, {1.0f, 0.7f, 0.9f}};
                glUniform3fv(glGetUniformLocation(programID, "LightInvDirections"), lightCount, &lightDirs[0][0]);
                glUniform3fv(glGetUniformLocation(programID, "LightColors"), lightCount, &colors[0][0]);
            }
            glUniform1i(glGetUniformLocation(programID, "myTextureSampler"), 0);
            glUniform1i(glGetUniformLocation(programID, "shadowMap"), 1);
            glUniform1i(glGetUniformLocation(programID, "shadowMaps"), 1);  // the cascades' array, there too
            glUniform1i(glGetUniformLocation(programID, "esmMaps"), 2);
            glUniform1i(glGetUniformLocation(programID, "shadowCube"), 1);
        }

        // The map holds the casters as the light sees them: the text draws it every frame, but the
        // room and the light stand still, so on-change draws it when the map is new, the light or
        // the faces it keeps (--variant, --cull) change, or something moves; else the last frame's
        // map is still right. (The camera does not matter to a fixed light box; fitted boxes
        // follow it.)
        const bool redrawMap = app.knob("shadow-update") == "every-frame" || moving || newMap ||
                               app.changed({"cull", "moving", "scene"}) || (fitted && cameraMoved) ||
                               (point && app.changed("lamp-pos")) ||
                               (exponential && app.changed({"filter", "esm-exponent"}));
        if (shadows && redrawMap) {
            auto pass = app.pass("shadow");
            // --cull front: only the faces turned away from the light go into the map, a thick
            // wall's depth from its lit side, so lit surfaces never compare with themselves.
            // (The simple variant culls back faces, as the text's first try.)
            glCullFace(simple || app.knob("cull") == "back" ? GL_BACK : GL_FRONT);
            GLuint depthProgramID = depthShaders.get({{"DISTANCE", point}});
            if (!depthProgramID) {
                app.fail("cannot build the shader program");
                break;
            }
            glUseProgram(depthProgramID);
            GLint depthMatrixID = glGetUniformLocation(depthProgramID, "depthMVP");
            GLint depthModelID = glGetUniformLocation(depthProgramID, "depthM");  // the cube's only
            glUniform3f(glGetUniformLocation(depthProgramID, "LampPosition"), lamp.x, lamp.y, lamp.z);
            glUniform1f(glGetUniformLocation(depthProgramID, "LampFar"), PointShadowMap::kFar);
            glEnableVertexAttribArray(0);
            // Everything that casts, seen through one box of light.
            auto drawCasters = [&](const glm::mat4& depthVP) {
                const glm::mat4 identity(1.0f);
                glUniformMatrix4fv(depthMatrixID, 1, GL_FALSE, &depthVP[0][0]);
                glUniformMatrix4fv(depthModelID, 1, GL_FALSE, &identity[0][0]);
                glBindBuffer(GL_ARRAY_BUFFER, room.vertexbuffer);
                glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
                glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, room.elementbuffer);
                glDrawElements(GL_TRIANGLES, room.indexCount, room.indexType, (void*)0);
                if (moving) {
                    glm::mat4 boxDepthMVP = depthVP * boxModelMatrix;
                    glUniformMatrix4fv(depthMatrixID, 1, GL_FALSE, &boxDepthMVP[0][0]);
                    glUniformMatrix4fv(depthModelID, 1, GL_FALSE, &boxModelMatrix[0][0]);
                    glBindBuffer(GL_ARRAY_BUFFER, box.vertexbuffer);
                    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
                    glDrawArrays(GL_TRIANGLES, 0, MovingBox::vertexCount);
                }
            };
            if (point) {  // six faces, six passes
                for (int i = 0; i < 6; ++i) {
                    pointMap.bindFace(i);
                    glClear(GL_DEPTH_BUFFER_BIT);
                    drawCasters(PointShadowMap::faceViewProjection(lamp, i));
                }
            } else if (layered) {  // each light's boxes (fitted to slices of the view), a layer each
                if (fitted)
                    cascadedMap.fit(ViewMatrix, glm::radians(ogl::controls().fieldOfView()),
                                    float(app.width()) / float(app.height()), ogl::controls().farPlane, room.bounds,
                                    lightDirs);
                for (int i = 0; i < cascadedMap.layers(); ++i) {
                    cascadedMap.bindLayer(i);
                    glClear(GL_DEPTH_BUFFER_BIT);
                    drawCasters(cascadedMap.boxes[size_t(i)].viewProjection);
                }
            } else {
                // Render to our framebuffer, all of the shadow map.
                glBindFramebuffer(GL_FRAMEBUFFER, shadowMap.FramebufferName);
                glViewport(0, 0, shadowSize, shadowSize);
                glClear(GL_DEPTH_BUFFER_BIT);
                drawCasters(depthMVP);
            }
            glDisableVertexAttribArray(0);
        }
        if (shadows && redrawMap && exponential) {
            auto pass = app.pass("esm_filter");
            const float exponent = float(app.knobNumber("esm-exponent"));
            GLuint depth = layered ? cascadedMap.depthTextures : shadowMap.depthTexture;
            bool filtered = true;
            for (int i = 0; i < esm.layers && filtered; ++i)
                filtered = esm.filter(esmFilters, quad_vertexbuffer, depth, layered, i, exponent,
                                      spot ? spotNear : 0.0f, spot ? spotFar : 0.0f);
            if (!filtered) {
                app.fail("cannot build the shader program");
                break;
            }
        }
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
            glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
            glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &ModelMatrix[0][0]);
            glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
            glUniformMatrix4fv(DepthBiasID, 1, GL_FALSE, &depthBiasMVP[0][0]);
            if (layered && shadows) {  // every layer's box, from world space, and where each cascade ends
                constexpr int kMaxLayers = CascadedShadowMap::kMaxCascades * CascadedShadowMap::kMaxLights;
                glm::mat4 depthBiasVP[kMaxLayers];
                float cascadeFar[kMaxLayers], biasScales[kMaxLayers];
                for (int i = 0; i < cascadedMap.layers(); ++i) {
                    const LightBox& b = cascadedMap.boxes[size_t(i)];
                    depthBiasVP[i] = biasMatrix * b.viewProjection;
                    cascadeFar[i] = b.splitFar, biasScales[i] = 30.0f / b.depthRange;
                }
                glUniformMatrix4fv(glGetUniformLocation(programID, "DepthBiasVP"), cascadedMap.layers(), GL_FALSE,
                                   &depthBiasVP[0][0][0]);
                glUniform1fv(glGetUniformLocation(programID, "CascadeFar"), cascadedMap.count, cascadeFar);
                glUniform1fv(glGetUniformLocation(programID, "BiasScale"), cascadedMap.layers(), biasScales);
            } else {
                glUniform1f(glGetUniformLocation(programID, "BiasScale"), point ? 1.0f : biasScale);
            }
            if (point) {
                glUniform3f(glGetUniformLocation(programID, "LampPosition"), lamp.x, lamp.y, lamp.z);
                glUniform1f(glGetUniformLocation(programID, "LampFar"), PointShadowMap::kFar);
            }

            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, Texture);
            glActiveTexture(GL_TEXTURE1);  // the shadow map, read through the sampler the shader expects
            if (point)
                glBindTexture(GL_TEXTURE_CUBE_MAP, pointMap.cube);
            else if (layered)
                glBindTexture(GL_TEXTURE_2D_ARRAY, cascadedMap.depthTextures);
            else
                glBindTexture(GL_TEXTURE_2D, shadowMap.depthTexture);
            glBindSampler(1, simple ? plainSampler : shadowSampler);
            if (exponential) {
                glActiveTexture(GL_TEXTURE2);
                glBindTexture(GL_TEXTURE_2D_ARRAY, esm.textures);
                glUniform1f(glGetUniformLocation(programID, "EsmExponent"), float(app.knobNumber("esm-exponent")));
                glUniform2f(glGetUniformLocation(programID, "LightNearFar"), spotNear, spotFar);
            }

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
            // sampler without compare mode; fitted maps side by side, cascade 0 first.
            GLuint quad_programID = quadShaders.get({{"LAYERED", point ? 2 : layered ? 1 : 0}});
            if (!quad_programID) {
                app.fail("cannot build the shader program");
                break;
            }
            glUseProgram(quad_programID);
            glUniform1i(glGetUniformLocation(quad_programID, "depthTexture"), 1);
            glDisable(GL_DEPTH_TEST);
            glBindSampler(1, plainSampler);
            glEnableVertexAttribArray(0);
            glBindBuffer(GL_ARRAY_BUFFER, quad_vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            const int maps = point ? 6 : layered ? cascadedMap.layers() : 1;
            const int side = std::min(std::min(app.width(), app.height()) * 2 / 5, app.width() / maps);
            for (int i = 0; i < maps; ++i) {
                glViewport(i * side, 0, side, side);
                glUniform1i(glGetUniformLocation(quad_programID, "layer"), i);
                glDrawArrays(GL_TRIANGLES, 0, 6);
            }
            glDisableVertexAttribArray(0);
            glEnable(GL_DEPTH_TEST);
        }
    }

    deleteShadowMap(shadowMap);
    cascadedMap.destroy();
    pointMap.destroy();
    esm.destroy();
    box.destroy();
    glDeleteSamplers(1, &shadowSampler);
    glDeleteSamplers(1, &plainSampler);
    glDeleteBuffers(1, &quad_vertexbuffer);
    glDeleteBuffers(1, &room.vertexbuffer);
    glDeleteBuffers(1, &room.uvbuffer);
    glDeleteBuffers(1, &room.normalbuffer);
    glDeleteBuffers(1, &room.elementbuffer);
    fullShaders.deleteAll();
    simpleShaders.deleteAll();
    quadShaders.deleteAll();
    esmFilters.deleteAll();
    depthShaders.deleteAll();
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
