// Going further: boxes of light fitted to what the camera sees (--light-frustum fit), and
// cascades of them (--cascades 2..4), which the text calls the best complexity/quality ratio.
// The text's box is fixed and holds the whole room; on a scene 1 km wide a fixed box holding it
// all has texels over a metre wide. A fitted box holds only the part of the view it shadows;
// cascades cut the view into slices by distance, near ones small and sharp, far ones large.
#pragma once
#include <GL/glew.h>

#include <string>
#include <vector>

#include <glm/glm.hpp>

// An axis-aligned box in world space: the scene's bounds.
struct Bounds {
    glm::vec3 lo{0.0f}, hi{0.0f};
};

// One box of light: an orthographic projection seen along -lightInvDir.
struct LightBox {
    glm::mat4 viewProjection{1.0f};  // world to the light's clip space
    float depthRange = 30.0f;        // metres between its near and far planes (the text's box: 30)
    float splitFar = 0.0f;           // a cascade shadows view depths up to here
};

// The box that holds all of `scene`: --light-frustum fixed on a scene other than the text's room.
LightBox boxAround(const Bounds& scene, glm::vec3 lightInvDir);

// The far ends of n slices of the view depths [near, far], by the practical split scheme: each
// split lambda of the way from the uniform split to the logarithmic one (which keeps a texel's
// size on screen the same in every slice, but gives the near slices too little depth).
std::vector<float> practicalSplits(int n, float near, float far, float lambda);

// The box fitted to the camera's view depths [sliceNear, sliceFar]: around the bounding sphere
// of that slice of its frustum, so that the box keeps its size when the camera turns; moved by
// whole texels of a map of mapSize only, so that shadows do not crawl when the camera moves; and
// in depth, everything of the scene between the slice and the light (casters outside the view).
LightBox fitLightBox(const glm::mat4& cameraView, float fovYRadians, float aspect, float sliceNear, float sliceFar,
                     const Bounds& scene, glm::vec3 lightInvDir, int mapSize);

// The text's automatic frustum for one box: around the light-space bounds of what may receive a
// shadow (the view's slice [sliceNear, sliceFar], within the scene's bounds), and in depth the
// casters between them and the light. Tighter than fitLightBox's sphere, but its size changes as
// the camera turns, so its texels do (no snapping can hold still a grid whose step changes).
LightBox fitTightLightBox(const glm::mat4& cameraView, float fovYRadians, float aspect, float sliceNear,
                          float sliceFar, const Bounds& scene, glm::vec3 lightInvDir);

// Up to 4 cascades for each of up to 4 lights (--lights), in the layers of one depth texture
// array (a sampler2DArrayShadow in the shader), drawn one layer at a time through one
// framebuffer: light i's cascade c is layer i * count + c.
struct CascadedShadowMap {
    static constexpr int kMaxCascades = 4, kMaxLights = 4;
    GLuint framebuffer = 0, depthTextures = 0;
    int count = 0, lights = 0, size = 0;  // cascades per light, lights
    std::vector<LightBox> boxes;          // a layer each

    std::string make(int cascades, int lightCount, int mapSize);  // "" or why it failed
    int layers() const { return count * lights; }
    void destroy();
    bool made() const { return framebuffer != 0; }
    // Points the framebuffer at cascade i's layer, with the viewport on all of it.
    void bindLayer(int i) const;
    // Fits every cascade of light i to the camera, seen along lightInvDirs[i]: splits of [0.1,
    // farthest scene point seen, at most zFar]. One map takes the text's tight box; cascades take
    // stable ones.
    void fit(const glm::mat4& cameraView, float fovYRadians, float aspect, float zFar, const Bounds& scene,
             const std::vector<glm::vec3>& lightInvDirs);
};
