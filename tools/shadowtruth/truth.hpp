// The truth for lesson 16's shadows: for every pixel of a picture, whether the surface point it
// shows sees the directional light, ray-traced on the CPU through tools/lightmapbaker's BVH, and
// how often a rendered shadow test disagrees with it.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/framework/image.hpp"

namespace shadowtruth {

struct Setup {
    std::vector<glm::vec3> corners;                     // the scene, three corners per triangle
    glm::mat4 view{1.0f}, projection{1.0f};             // the camera the picture was taken with
    int width = 0, height = 0;
    glm::vec3 lightInvDir{0.5f, 2.0f, 2.0f};            // towards the light (lesson 16's)
    bool pointLight = false;                            // a lamp at lightPos instead (--light point)
    glm::vec3 lightPos{0.0f, 0.0f, -2.0f};
    // 0: compare hard shadows everywhere. Else leave out the penumbra band: the points that a
    // light of this angular radius, in degrees, would shadow only in part (see truth.cpp).
    float penumbraDegrees = 0.0f;
    // Count only points whose x, z lie in [lo, hi] (all of them when lo > hi).
    glm::vec2 regionLo{1.0f}, regionHi{-1.0f};
};

struct Result {
    size_t counted = 0;     // lit-facing pixels compared
    size_t disagreeing = 0;
    size_t truthShadowed = 0;  // of the counted, how many the truth shadows
    size_t edges = 0;       // left out: silhouettes and creases, where a pixel may show either side
    size_t penumbra = 0;    // left out: in the penumbra band
    double mismatch() const { return counted ? double(disagreeing) / double(counted) : 0.0; }
};

// What each pixel shows, by the truth: 255 lit, 64 shadowed, 0 sky, back-facing or left out.
// `visibility` is the lesson's --show-visibility picture (white lit, 0.2 grey in full shadow; a
// pixel darker than 0.6 counts as shadowed). mask, when given, gets the truth with the
// disagreeing pixels red.
Result compare(const Setup& setup, const ogl::Image& visibility, ogl::Image* mask = nullptr);

// The camera of `pose` (x,y,z,yaw,pitch, as --camera) on a width x height picture, with lesson
// 16's far plane for the scene (100 for the room, 1000 for the field).
bool cameraFor(const std::string& pose, int width, int height, float farPlane, glm::mat4& view,
               glm::mat4& projection);

}  // namespace shadowtruth
