// The seam between lesson 16 and its going further. The text draws one depth map, from one
// light, of a room that stands still (ShadowMap, in tutorial16.cpp). The going further draws
// other maps in its place, one implementation each: a point light's cube map (point_light.cpp);
// several lights' maps and boxes fitted to the view, one or a cascade of them, as layers of one
// array (layered_maps.cpp). What they share is here (light_maps.cpp): ESM's filter (esm.cpp), the
// field 1 km wide that replaces the room, and a caster that moves (moving_box.cpp).
// main() names none of it; it calls a LightMaps at fixed places:
//   the knobs that pick or size the maps changed (knobsChanged): a new one, the going further's
//     (makeGoingFurtherMaps) or else the text's;
//   each frame, before the passes: update() (its maps when new, what its own knobs rebuild);
//     lightChanged() and fitScene() for the text's box;
//   the scene's program: programChanged(), addDefines(), setUniforms();
//   whether to draw the maps: stale(); the depth pass: depthDefines(), drawCasters(); after it:
//     prefilter(); the scene pass: bind(), drawMovingCaster(); the debug view:
//     quadDefines(), maps().
#pragma once
#include <GL/glew.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/framework/app.hpp"
#include "common/shader.hpp"
#include "esm.hpp"
#include "moving_box.hpp"
#include "scene.hpp"

// The text's light: towards the directional light, and the spot light's place and planes.
struct Light {
    glm::vec3 lightInvDir, lightPos;
    float spotNear, spotFar;
};

// main's depth pass: draws the room into the map bound now, seen through one box of light.
using DrawCasters = std::function<void(const glm::mat4& depthMVP)>;

// The knobs that shape the maps, read when the maps are picked; they stay so for the maps' life.
struct MapsShape {
    explicit MapsShape(const ogl::App& app);
    bool simple, shadows, spot, point;
    bool fitted;  // boxes fitted to the view: one, or a cascade of them
    int cascades, lightCount;
};

class LightMaps : protected MapsShape {
public:
    LightMaps(ogl::App& app, const Scene& room, const Light& light);
    virtual ~LightMaps();
    LightMaps(const LightMaps&) = delete;
    LightMaps& operator=(const LightMaps&) = delete;

    // Whether a knob that picks the maps or sizes them changed (the first frame too): then main
    // makes new ones.
    static bool knobsChanged(const ogl::App& app);
    // Each frame, before the passes: the maps when they are new (with --shadows on, --shadow-size
    // texels a side), then what its own knobs rebuild. false after app.fail.
    bool update();
    // Whether the maps no longer hold what the light sees, besides the text's reasons (main's):
    // call it every frame, with the camera (the boxes fitted to the view follow it).
    bool stale(const glm::mat4& ViewMatrix, const glm::mat4& ProjectionMatrix);
    // The depth pass, with depthProgramID in use: each map (face, layer) bound and cleared, the
    // casters drawn into it through its box.
    void drawCasters(GLuint depthProgramID, const DrawCasters& drawRoom);
    // After the depth pass: what a technique makes of the maps before they are read (ESM's blur,
    // in pass esm_filter), through the full-screen quad and ESMFilter's programs (main's, so that
    // they outlive the maps). false after app.fail.
    bool prefilter(GLuint quad_vertexbuffer, ogl::ShaderVariants& filterShaders);
    // The scene pass, with programID in use: the maps on unit 1 (and 2) and what reads them.
    void bind(GLuint programID, const glm::mat4& biasMatrix);
    // The moving caster, drawn by the scene's program as the room is (attributes 0-2 enabled).
    void drawMovingCaster(GLuint programID, const glm::mat4& ViewProjection, const glm::mat4& depthBiasMVP);

    // The scene's program: the knobs (besides the text's) that pick it changed; the defines its
    // maps and lights need; their uniforms once it is built.
    bool programChanged() const;
    void addDefines(ogl::Defines& defines) const;
    virtual void setUniforms(GLuint programID) const;
    // The depth pass's defines; the lookup the shader makes for --filter (point lights: no ESM).
    virtual ogl::Defines depthDefines() const { return {{"DISTANCE", 0}}; }
    virtual std::string lookup(const std::string& filter) const { return filter; }
    // How many maps it draws (faces, layers; the text's one), which the debug view shows side
    // by side, through the quad's program for these defines.
    virtual int maps() const { return 1; }
    virtual ogl::Defines quadDefines() const { return {{"LAYERED", 0}}; }

    // The text's box of light (main's depthMVP) must be made again: --light, or the scene changed.
    bool lightChanged() const { return app.changed({"light", "scene"}); }
    // On the field, the directional light's box grown to hold all of it: 30 m over its depth
    // range, the bias's scale (1 for the text's box, left as it is).
    float fitScene(glm::mat4& depthMVP) const;

protected:
    // What each implementation does, in the order the calls above use it: makes its maps ("" or
    // why not); follows its own knobs each frame; before the depth pass, fits its boxes to the
    // camera's view; with the depth program in use, sets what it needs; binds map i for drawing,
    // whose box of light is viewProjection(i); in the scene pass, binds its maps on unit 1.
    virtual std::string makeMaps(int shadowSize) = 0;
    virtual void follow() {}
    virtual void beforeDrawing(const glm::mat4& /*ViewMatrix*/) {}
    virtual void depthUniforms(GLuint /*depthProgramID*/) const {}
    virtual void bindTarget(int i) = 0;
    virtual glm::mat4 viewProjection(int i) const = 0;
    virtual void bindMaps(GLuint programID, const glm::mat4& biasMatrix) = 0;
    // The depth texture ESM filters: a 2D texture, or the layers of an array.
    virtual GLuint mapTexture() const = 0;
    virtual bool layered() const { return false; }

    // New this frame: made (or not, --shadows off) since the knobs that shape it changed.
    bool fresh() const { return app.frameIndex() == madeAt; }
    // Whether fixed boxes of light must be set again: new maps, or another scene.
    bool boxesChanged() const { return fresh() || app.changed("scene"); }
    // The text's box holding the room; on the field, a box grown to hold all of it.
    LightBox fixedBox(glm::vec3 towardLight) const;

    ogl::App& app;
    const Scene& room;
    const Light light;
    std::vector<glm::vec3> lightDirs;  // towards each light: the text's, then turned about y
    int size = 0;                      // texels a side, once made

private:
    int madeAt;
    bool moving = false, exponential = false;
    glm::mat4 boxModelMatrix{1.0f};
    glm::mat4 lastView{0.0f}, lastProjection{0.0f};  // the camera, as stale() last saw it
    MovingBox box;
    ExponentialShadowMap esm;
};

// The going further's maps when the knobs ask for them (--light point; --lights, --light-frustum
// fit or --cascades with the directional light, full variant); nullptr for the text's one map.
std::unique_ptr<LightMaps> makeGoingFurtherMaps(ogl::App& app, const Scene& room, const Light& light);
std::unique_ptr<LightMaps> makePointLightMaps(ogl::App& app, const Scene& room, const Light& light);
std::unique_ptr<LightMaps> makeLayeredMaps(ogl::App& app, const Scene& room, const Light& light);

// The scene: the text's room, or with --scene field the going further's field, loaded on the
// first frame and when --scene changes, with the camera's far plane to match. false after
// app.fail.
bool updateScene(ogl::App& app, Scene& room);

// The lesson's knobs with the going further's put in after the text's knobs they extend (--filter
// esm's exponent, --light point's lamp, the rest after --shadow-update), in --help's order.
std::vector<ogl::Knob> withGoingFurtherKnobs(std::vector<ogl::Knob> knobs);
