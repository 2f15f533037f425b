// Lightmap baking (lesson 15): rasterise every triangle into the lightmap by its UVs, light each covered
// texel's surface point (a sun and a spherical lamp with ray-traced soft shadows, plus sky light times
// ambient occlusion), dilate the charts into the empty texels around them, encode for display.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bvh.hpp"

namespace lightmap {

// Triangles as loadOBJ gives them: three corners each, with one UV set (the lightmap atlas).
struct Mesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    size_t triangleCount() const { return positions.size() / 3; }
};

// Reads an OBJ file through ogl::parseOBJ; false with a one-line error.
bool loadMesh(const std::string& path, Mesh& mesh, std::string& error);

// Fixed lights of the bake, in linear units where 1 is the irradiance that makes albedo show as itself.
struct Lights {
    glm::vec3 sunDirection{-0.5f, 1.0f, 0.45f};  // towards the sun (normalised when used)
    float sunRadius = 0.045f;                    // angular radius in radians: the penumbra's width
    glm::vec3 sunColor{1.15f, 1.07f, 0.95f};      // irradiance on a surface facing the sun
    glm::vec3 lampPosition{0.3f, 0.2f, 0.6f};
    float lampRadius = 0.35f;                    // a sphere: soft shadows
    glm::vec3 lampIntensity{1.8f, 0.95f, 0.35f};   // irradiance = intensity * cos / distance^2
    glm::vec3 skyColor{0.15f, 0.19f, 0.30f};     // irradiance from an unoccluded sky, times the AO
    float aoDistance = 3.0f;                     // occluders further than this do not count
    float albedo = 0.7f;
};

struct Settings {
    int size = 1024;      // texels a side
    int samples = 32;     // per texel: each sample is one AO ray, one sun ray and one lamp ray
    uint32_t seed = 1;
    int threads = 2;      // the result does not depend on it: every texel has its own random stream
    int dilation = 8;     // texels the charts grow into the empty space
    Lights lights;
};

// Where texel (x, y) lies on the mesh (y = 0 is the bottom row, v = 0). A texel is covered when its
// square overlaps a triangle's UV footprint (conservative, so chart borders have no holes); its point
// is the texel centre clamped onto the triangle that holds the centre, or else comes closest to it.
struct Coverage {
    int size = 0;
    std::vector<int32_t> triangle;  // per texel, -1 when no triangle covers it
    std::vector<glm::vec3> position, normal;
};
Coverage rasterize(const Mesh& mesh, int size);

// Monte Carlo estimates at one surface point, each from `samples` stratified samples.
// Fraction of the cosine-weighted hemisphere around n that is open for `distance`.
float ambientOcclusion(const Bvh& bvh, glm::vec3 p, glm::vec3 n, int samples, float distance, uint64_t seed);

// Linear outgoing radiance (albedo times irradiance); the samples are split into two independent halves,
// whose means give the noise estimate.
struct TexelEstimate {
    glm::vec3 radiance{0.0f};
    glm::vec3 halfA{0.0f}, halfB{0.0f};
    int countA = 0, countB = 0;
};
// The surface a texel stands for: its square in UV space, clamped onto the triangle that owns it. Sample
// points spread over it, so a shadow edge through a texel gives that texel a partial value.
struct TexelPatch {
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 point{0.0f};  // the surface point when `spread` is false
    bool spread = false;
    glm::vec2 centre{0.0f}, uv[3];  // texel units
    glm::vec3 corner[3];
    // The point at `offset` (in [-0.5, 0.5]^2 texels) from the centre.
    glm::vec3 at(glm::vec2 offset) const;
};
TexelPatch texelPatch(const Mesh& mesh, const Coverage& coverage, int x, int y);
TexelEstimate shadeTexel(const Bvh& bvh, const Lights& lights, const TexelPatch& patch, int samples, uint64_t seed);
// At one point (the tests' probe).
TexelEstimate shadeTexel(const Bvh& bvh, const Lights& lights, glm::vec3 p, glm::vec3 n, int samples, uint64_t seed);

// Display value in [0,1] of a linear radiance: exposure curve 1 - e^-x, then gamma 1/2.2 (the lesson
// writes the texture to the screen as it is).
float toDisplay(float linear);

struct Lightmap {
    int size = 0;
    std::vector<glm::vec3> radiance;  // linear, per texel, bottom row first; 0 where empty
    std::vector<uint8_t> filled;      // 1 covered, 2 filled by dilation, 0 empty
    size_t covered = 0;               // texels covered by the mesh
    // RMS over covered texels of the standard error of the texel's display value, in 1/255 units,
    // estimated from two independent half-sample bakes: SE = |A - B| * sqrt(nA * nB) / N.
    double noise = 0;
    double seconds = 0;               // the lighting, without rasterisation or dilation
};

// Bakes and dilates. progress(done, total) is called from the worker threads (rows finished).
Lightmap bake(const Mesh& mesh, const Settings& settings,
              const std::function<void(int done, int total)>& progress = nullptr);

// Grows the filled texels into empty ones, `passes` times: each pass gives every empty texel with a
// filled 8-neighbour the mean of those neighbours (from the previous pass). Filled texels never change;
// after k passes exactly the texels within Chebyshev distance k of a filled one are filled.
void dilate(std::vector<glm::vec3>& texels, std::vector<uint8_t>& filled, int width, int height, int passes);

// RGBA8, top row first (the order assetgen's Canvas and DDS writer use), black where empty.
std::vector<uint8_t> displayRGBA(const Lightmap& map);
// The DDS file: DXT1 with every mip level, through assetgen's writer.
std::vector<uint8_t> encodeLightmapDDS(const Lightmap& map, uint32_t* mipCount = nullptr);

}  // namespace lightmap
