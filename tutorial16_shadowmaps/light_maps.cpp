#include "light_maps.hpp"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "common/controls.hpp"

MapsShape::MapsShape(const ogl::App& app) {
    simple = app.knob("variant") == "simple";
    shadows = app.knob("shadows") == "on";
    spot = app.knob("light") == "spot";
    point = !simple && app.knob("light") == "point";  // the simple variant keeps the box
    cascades = int(app.knobNumber("cascades"));
    // Fitted boxes for the directional light in the full variant; the spot light keeps its
    // frustum and the simple variant the text's box.
    fitted = !simple && !spot && !point && (app.knob("light-frustum") == "fit" || cascades > 1);
    lightCount = simple || spot || point ? 1 : int(app.knobNumber("lights"));
}

LightMaps::LightMaps(ogl::App& app, const Scene& room, const Light& light)
    : MapsShape(app), app(app), room(room), light(light), madeAt(app.frameIndex()) {
    for (int i = 0; i < lightCount; ++i) {
        glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f * float(i)), glm::vec3(0, 1, 0));
        lightDirs.push_back(glm::vec3(turn * glm::vec4(light.lightInvDir, 0.0f)));
    }
}

LightMaps::~LightMaps() {
    esm.destroy();
    box.destroy();
}

bool LightMaps::knobsChanged(const ogl::App& app) {
    return app.changed({"shadows", "shadow-size", "light-frustum", "cascades", "variant", "light", "lights"});
}

bool LightMaps::update() {
    if (fresh() && shadows) {
        size = int(app.knobNumber("shadow-size"));
        const std::string error = makeMaps(size);
        if (!error.empty()) {
            app.fail(error);
            return false;
        }
    }
    moving = app.knob("moving") == "on";
    if (moving && !box.made()) box.make();
    boxModelMatrix = MovingBox::modelMatrix(app.time());
    exponential = shadows && !simple && !point && app.knob("filter") == "esm";
    if (fresh() || app.changed("filter")) {  // the exponential maps, a layer per depth map
        esm.destroy();
        const std::string error = exponential ? esm.make(maps(), size) : "";
        if (!error.empty()) {
            app.fail(error);
            return false;
        }
    }
    follow();
    return true;
}

// The map holds the casters as the light sees them: besides the text's reasons (main's), it is
// drawn again when it is new, something moves, the scene changes, fitted boxes follow the camera
// (a fixed light box does not care where the camera is), the lamp moves or ESM's maps change.
bool LightMaps::stale(const glm::mat4& ViewMatrix, const glm::mat4& ProjectionMatrix) {
    const bool cameraMoved = ViewMatrix != lastView || ProjectionMatrix != lastProjection;
    lastView = ViewMatrix, lastProjection = ProjectionMatrix;
    return fresh() || moving || app.changed({"moving", "scene"}) || (fitted && cameraMoved) ||
           (point && app.changed("lamp-pos")) || (exponential && app.changed({"filter", "esm-exponent"}));
}

void LightMaps::drawCasters(GLuint depthProgramID, const DrawCasters& drawRoom) {
    beforeDrawing(lastView);
    GLint depthMatrixID = glGetUniformLocation(depthProgramID, "depthMVP");
    GLint depthModelID = glGetUniformLocation(depthProgramID, "depthM");  // the cube's only
    depthUniforms(depthProgramID);
    const glm::mat4 identity(1.0f);
    for (int i = 0; i < maps(); ++i) {
        bindTarget(i);
        glClear(GL_DEPTH_BUFFER_BIT);
        const glm::mat4 depthVP = viewProjection(i);
        glUniformMatrix4fv(depthModelID, 1, GL_FALSE, &identity[0][0]);
        drawRoom(depthVP);
        if (moving) {
            glm::mat4 boxDepthMVP = depthVP * boxModelMatrix;
            glUniformMatrix4fv(depthMatrixID, 1, GL_FALSE, &boxDepthMVP[0][0]);
            glUniformMatrix4fv(depthModelID, 1, GL_FALSE, &boxModelMatrix[0][0]);
            glBindBuffer(GL_ARRAY_BUFFER, box.vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glDrawArrays(GL_TRIANGLES, 0, MovingBox::vertexCount);
        }
    }
}

bool LightMaps::prefilter(GLuint quad_vertexbuffer, ogl::ShaderVariants& filterShaders) {
    if (!exponential) return true;
    auto pass = app.pass("esm_filter");
    const float exponent = float(app.knobNumber("esm-exponent"));
    bool filtered = true;
    for (int i = 0; i < esm.layers && filtered; ++i)
        filtered = esm.filter(filterShaders, quad_vertexbuffer, mapTexture(), layered(), i, exponent,
                              spot ? light.spotNear : 0.0f, spot ? light.spotFar : 0.0f);
    if (!filtered) app.fail("cannot build the shader program");
    return filtered;
}

void LightMaps::bind(GLuint programID, const glm::mat4& biasMatrix) {
    bindMaps(programID, biasMatrix);
    if (exponential) {
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D_ARRAY, esm.textures);
        glUniform1f(glGetUniformLocation(programID, "EsmExponent"), float(app.knobNumber("esm-exponent")));
        glUniform2f(glGetUniformLocation(programID, "LightNearFar"), light.spotNear, light.spotFar);
    }
}

void LightMaps::drawMovingCaster(GLuint programID, const glm::mat4& ViewProjection, const glm::mat4& depthBiasMVP) {
    if (!moving) return;
    // The same shader, with the box's model matrix in each matrix it takes.
    glm::mat4 boxMVP = ViewProjection * boxModelMatrix;
    glm::mat4 boxDepthBiasMVP = depthBiasMVP * boxModelMatrix;
    glUniformMatrix4fv(glGetUniformLocation(programID, "MVP"), 1, GL_FALSE, &boxMVP[0][0]);
    glUniformMatrix4fv(glGetUniformLocation(programID, "M"), 1, GL_FALSE, &boxModelMatrix[0][0]);
    glUniformMatrix4fv(glGetUniformLocation(programID, "DepthBiasMVP"), 1, GL_FALSE, &boxDepthBiasMVP[0][0]);
    GLuint boxBuffers[3] = {box.vertexbuffer, box.uvbuffer, box.normalbuffer};
    for (GLuint attribute = 0; attribute < 3; ++attribute) {
        glBindBuffer(GL_ARRAY_BUFFER, boxBuffers[attribute]);
        glVertexAttribPointer(attribute, attribute == 1 ? 2 : 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
    }
    glDrawArrays(GL_TRIANGLES, 0, MovingBox::vertexCount);
}

bool LightMaps::programChanged() const {
    return app.changed({"light-frustum", "cascades", "show-cascades", "show-visibility", "lamp-pos", "lights"});
}

void LightMaps::addDefines(ogl::Defines& defines) const {
    // POINT_LIGHT beside SPOT_LIGHT, where the shaders' messages have always listed it.
    auto spotLight = std::find_if(defines.begin(), defines.end(), [](auto& d) { return d.first == "SPOT_LIGHT"; });
    defines.insert(spotLight + 1, {"POINT_LIGHT", point});
    defines.push_back({"CASCADES", shadows && (fitted || lightCount > 1) ? (fitted ? cascades : 1) : 0});
    defines.push_back({"LIGHTS", lightCount});
    defines.push_back({"SHOW_CASCADES", app.knobOn("show-cascades") && fitted});
    defines.push_back({"SHOW_VISIBILITY", app.knobOn("show-visibility")});
}

void LightMaps::setUniforms(GLuint programID) const {
    const glm::vec3 towardLight = light.lightInvDir, position = light.lightPos;
    glUniform3f(glGetUniformLocation(programID, "LightInvDirection_worldspace"), towardLight.x, towardLight.y,
                towardLight.z);
    glUniform3f(glGetUniformLocation(programID, "LightPosition_worldspace"), position.x, position.y, position.z);
    glUniform3f(glGetUniformLocation(programID, "LightColor"), 1, 1, 1);
    glUniform1f(glGetUniformLocation(programID, "LightPower"), 1.0f);
    glUniform1i(glGetUniformLocation(programID, "esmMaps"), 2);
}

LightBox LightMaps::fixedBox(glm::vec3 towardLight) const {
    if (app.knob("scene") == "field") return boxAround(room.bounds, towardLight);
    LightBox b;  // depth range 30
    b.viewProjection = glm::ortho<float>(-10, 10, -10, 10, -10, 20) *
                       glm::lookAt(towardLight, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    return b;
}

float LightMaps::fitScene(glm::mat4& depthMVP) const {
    if (spot || point || app.knob("scene") != "field") return 1.0f;
    LightBox whole = fixedBox(light.lightInvDir);
    depthMVP = whole.viewProjection;
    return 30.0f / whole.depthRange;
}

std::unique_ptr<LightMaps> makeGoingFurtherMaps(ogl::App& app, const Scene& room, const Light& light) {
    const MapsShape shape(app);
    if (shape.point) return makePointLightMaps(app, room, light);
    // Fitted maps and several lights' maps are layers of one texture array.
    if (shape.fitted || shape.lightCount > 1) return makeLayeredMaps(app, room, light);
    return nullptr;
}

bool updateScene(ogl::App& app, Scene& room) {
    if (!app.changed("scene")) return true;
    const bool field = app.knob("scene") == "field";
    const char* path = field ? "shadow_field.obj" : "room_thickwalls.obj";
    if (!loadScene(path, room)) {
        app.fail(std::string("cannot load the scene ") + path);
        return false;
    }
    ogl::controls().farPlane = field ? 1000.0f : 100.0f;  // the field reaches 700 m
    return true;
}

std::vector<ogl::Knob> withGoingFurtherKnobs(std::vector<ogl::Knob> textKnobs) {
    // Each text knob's name, and the going further's knobs that follow it.
    const std::vector<std::pair<std::string, std::vector<ogl::Knob>>> goingFurther = {
        {"filter",
         {ogl::Knob::number("esm-exponent", 80, "--filter esm's c: larger is sharper and bleeds less light "
                                                "near contacts (at most 88: exp(88 d) must fit a float)",
                            5, 88)}},
        {"light", {ogl::Knob::vec3("lamp-pos", "0,0,-2", "where --light point's lamp is")}},
        {"shadow-update",
         {ogl::Knob::choice("moving", "off", "on: a box flies over the room and casts a shadow (the map is "
                                             "then drawn every frame)",
                            {"off", "on"}),
          ogl::Knob::choice("scene", "room",
                            "room: the lesson's; field: a ground 1 km wide with poles, boxes and towers "
                            "from 3 m to 450 m away (its fixed light box holds all of it)", {"room", "field"}),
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
                                             "full shadow (full variant; for tools/shadowtruth)")}},
    };
    std::vector<ogl::Knob> knobs;
    for (const ogl::Knob& knob : textKnobs) {
        knobs.push_back(knob);
        for (const auto& [after, added] : goingFurther)
            if (knob.name == after) knobs.insert(knobs.end(), added.begin(), added.end());
    }
    return knobs;
}
