#include "bricks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace assetgen {

namespace {

constexpr int kRowHeight = kBrickSize / kBrickRows, kBrickWidth = kBrickSize / kBricksPerRow;
constexpr float kBevel = 5.0f;         // texels over which a brick's edge rises from the mortar
constexpr float kCornerRadius = 3.0f;  // bricks are not sharp boxes
constexpr float kNormalStrength = 3.0f;  // height units per texel of slope; the bevels tilt ~40 degrees

int wrap(int i, int n) { return ((i % n) + n) % n; }

uint32_t mixBits(uint32_t a, uint32_t b, uint32_t c) {
    uint32_t h = a * 0x9e3779b1u ^ b * 0x85ebca77u ^ c * 0xc2b2ae3du ^ 0x27d4eb2fu;  // fixed seed
    h ^= h >> 16, h *= 0x7feb352du, h ^= h >> 15, h *= 0x846ca68bu, h ^= h >> 16;
    return h;
}
float random01(uint32_t a, uint32_t b, uint32_t c) { return float(mixBits(a, b, c) & 0xffffff) / float(0xffffff); }

// Smooth value noise on a lattice of `cell` texels that repeats every kBrickSize texels both ways.
float noise(float x, float y, int cell, uint32_t salt) {
    const int period = kBrickSize / cell;
    float gx = x / float(cell), gy = y / float(cell);
    float fx = std::floor(gx), fy = std::floor(gy);
    float tx = gx - fx, ty = gy - fy;
    tx = tx * tx * (3 - 2 * tx), ty = ty * ty * (3 - 2 * ty);
    auto at = [&](int i, int j) {
        return random01(uint32_t(wrap(int(fx) + i, period)), uint32_t(wrap(int(fy) + j, period)), salt);
    };
    float top = at(0, 0) + (at(1, 0) - at(0, 0)) * tx, bottom = at(0, 1) + (at(1, 1) - at(0, 1)) * tx;
    return top + (bottom - top) * ty;
}

float smoothstep(float e0, float e1, float x) {
    float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

// Where a point of the picture (texel units, y down, any value: it wraps) lies in the wall.
struct Spot {
    int row, column;   // the brick's cell, wrapped into the picture
    glm::vec2 local;   // from the brick's centre, in texels
    float inside;      // distance inside the brick's rounded outline; <= 0 in the mortar
};

Spot locate(float x, float y) {
    Spot s;
    float wy = y - float(kBrickSize) * std::floor(y / float(kBrickSize));
    s.row = std::min(int(wy / float(kRowHeight)), kBrickRows - 1);
    float offset = s.row % 2 ? 0.5f * float(kBrickWidth) : 0.0f;  // running bond
    float wx = x - offset;
    wx -= float(kBrickSize) * std::floor(wx / float(kBrickSize));
    s.column = std::min(int(wx / float(kBrickWidth)), kBricksPerRow - 1);
    s.local = glm::vec2(wx - (float(s.column) + 0.5f) * float(kBrickWidth), wy - (float(s.row) + 0.5f) * float(kRowHeight));
    // Rounded-box distance; half a joint of mortar on each side of the cell.
    glm::vec2 half(0.5f * float(kBrickWidth - kMortar), 0.5f * float(kRowHeight - kMortar));
    glm::vec2 q = glm::abs(s.local) - (half - kCornerRadius);
    float outside = glm::length(glm::max(q, glm::vec2(0))) + std::min(std::max(q.x, q.y), 0.0f) - kCornerRadius;
    s.inside = -outside;
    return s;
}

// A few shallow chips per brick: 0 where there is none, up to 1 at a chip's centre.
float chips(const Spot& s) {
    float deepest = 0;
    for (uint32_t k = 0; k < 3; ++k) {
        uint32_t id = uint32_t(s.row * kBricksPerRow + s.column);
        glm::vec2 c((random01(id, k, 11) - 0.5f) * float(kBrickWidth - 24),
                    (random01(id, k, 12) - 0.5f) * float(kRowHeight - 20));
        float radius = 2.0f + 3.5f * random01(id, k, 13);
        deepest = std::max(deepest, 1.0f - smoothstep(0.3f * radius, radius, glm::length(s.local - c)));
    }
    return deepest;
}

float heightAt(float x, float y) {
    Spot s = locate(x, y);
    if (s.inside <= 0) return 0;  // the mortar: low and flat
    float h = 0.82f * smoothstep(0, kBevel, s.inside);
    float grain = 0.6f * noise(x, y, 4, 1) + 0.4f * noise(x, y, 2, 2);  // rough fired clay
    h += 0.06f * (grain - 0.5f) * smoothstep(0, kBevel, s.inside);
    h -= 0.25f * chips(s);
    return std::clamp(h, 0.0f, 1.0f);
}

uint8_t toByte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }
Color toColor(glm::vec3 c) { return Color{toByte(c.r), toByte(c.g), toByte(c.b), 255}; }

// Diffuse and specular colour of one point, before antialiasing.
void surface(float x, float y, glm::vec3& diffuse, float& specular) {
    Spot s = locate(x, y);
    float speckle = noise(x, y, 2, 3), blotch = noise(x, y, 16, 4);
    if (s.inside <= 0) {
        diffuse = glm::vec3(0.70f, 0.68f, 0.64f) * (0.88f + 0.16f * speckle);
        specular = 0;  // the mortar is black in the specular map: no highlight
        return;
    }
    uint32_t id = uint32_t(s.row * kBricksPerRow + s.column);
    Color base = hsv(8.0f + 12.0f * random01(id, 0, 5), 0.55f + 0.2f * random01(id, 0, 6),
                     0.50f + 0.16f * random01(id, 0, 7));
    glm::vec3 brick(float(base.r) / 255.0f, float(base.g) / 255.0f, float(base.b) / 255.0f);
    float edge = smoothstep(0, kBevel, s.inside), chip = chips(s);
    brick *= (0.80f + 0.12f * speckle + 0.14f * blotch) * (0.78f + 0.22f * edge) * (1.0f - 0.35f * chip);
    diffuse = brick;
    specular = (0.42f + 0.22f * speckle) * (0.6f + 0.4f * edge) * (1.0f - 0.6f * chip);
}

BrickTextures build() {
    BrickTextures t;
    const int n = kBrickSize;
    t.diffuse = Canvas(n, n), t.normal = Canvas(n, n), t.specular = Canvas(n, n);
    std::vector<float> height(size_t(n) * size_t(n));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) height[size_t(y) * size_t(n) + size_t(x)] = brickHeight(x, y);
    auto h = [&](int x, int y) { return height[size_t(wrap(y, n)) * size_t(n) + size_t(wrap(x, n))]; };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            // Central differences, wrapping so the map tiles. Canvas y runs down while v runs up,
            // so dh/dv = -dh/dy; the normal of the surface z = h(u, v) is (-dh/du, -dh/dv, 1).
            float dhdx = 0.5f * (h(x + 1, y) - h(x - 1, y)), dhdy = 0.5f * (h(x, y + 1) - h(x, y - 1));
            glm::vec3 normal = glm::normalize(glm::vec3(-kNormalStrength * dhdx, kNormalStrength * dhdy, 1.0f));
            t.normal.set(x, y, toColor(normal * 0.5f + 0.5f));

            // Colours: 4x4 samples per texel, so the mortar's edges are smooth.
            glm::vec3 diffuse(0);
            float specular = 0;
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i) {
                    glm::vec3 d;
                    float s;
                    surface(float(x) + (float(i) + 0.5f) / 4, float(y) + (float(j) + 0.5f) / 4, d, s);
                    diffuse += d, specular += s;
                }
            t.diffuse.set(x, y, toColor(diffuse / 16.0f));
            t.specular.set(x, y, toColor(glm::vec3(specular / 16.0f)));
        }
    return t;
}

}  // namespace

float brickHeight(int x, int y) { return heightAt(float(x) + 0.5f, float(y) + 0.5f); }

const BrickTextures& brickTextures() {
    static const BrickTextures textures = build();
    return textures;
}

}  // namespace assetgen
