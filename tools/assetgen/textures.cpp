#include "textures.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "meshes.hpp"

namespace assetgen {

// ---- uvtemplate ----------------------------------------------------------------------------------

namespace {

Color cellColor(int column, int row) {
    // Hue tells the column, lightness the row (1 darkest), saturation alternates like a checkerboard.
    float value = 0.58f + 0.05f * float(row);
    float saturation = (column + row) % 2 == 0 ? 0.80f : 0.38f;
    return hsv(45.0f * float(column), saturation, value);
}

Color inkFor(Color background) {
    float luma = 0.299f * float(background.r) + 0.587f * float(background.g) + 0.114f * float(background.b);
    return luma > 120 ? rgb(10, 10, 10) : rgb(250, 250, 250);
}

void upArrow(Canvas& c, float cx, float top, float bottom, Color ink) {
    c.polygon({{cx, top}, {cx + 6, top + 7}, {cx - 6, top + 7}}, ink);
    c.line({cx, top + 5}, {cx, bottom}, 2.5f, ink);
}

}  // namespace

Canvas makeUVTemplate(const Font& font) {
    constexpr int kSize = 512, kCells = 8, kCell = kSize / kCells;
    Canvas c(kSize, kSize);
    for (int row = 0; row < kCells; ++row)
        for (int col = 0; col < kCells; ++col) {
            // Row 1 is the bottom one: canvas y grows downwards.
            int y0 = (kCells - 1 - row) * kCell, x0 = col * kCell;
            Color bg = cellColor(col, row), ink = inkFor(bg);
            c.fillRect(x0, y0, x0 + kCell, y0 + kCell, bg);
            std::string label = std::string(1, char('A' + col)) + std::to_string(row + 1);
            float cx = float(x0) + kCell * 0.5f, cy = float(y0) + kCell * 0.5f;
            font.drawCentered(c, label, cx, cy - 5, 24, ink);
            upArrow(c, cx, cy + 7, cy + 18, ink);
        }
    const Color line = rgb(30, 30, 30);
    for (int k = 0; k <= kCells; ++k) {
        c.fillRect(k * kCell - 1, 0, k * kCell + 1, kSize, line);
        c.fillRect(0, k * kCell - 1, kSize, k * kCell + 1, line);
    }
    // The UV of each corner, in its corner.
    const float h = 11, margin = 4;  // in bands above and below the label and arrow
    auto corner = [&](const std::string& text, bool right, bool top) {
        float w = font.textWidth(text, h);
        float x = right ? kSize - margin - w : margin;
        float baseline = top ? margin + 8 : kSize - margin;
        int col = right ? kCells - 1 : 0, row = top ? kCells - 1 : 0;
        font.draw(c, text, x, baseline, h, inkFor(cellColor(col, row)));
    };
    corner("(0,0)", false, false);
    corner("(1,0)", true, false);
    corner("(0,1)", false, true);
    corner("(1,1)", true, true);
    return c;
}

// ---- uvmap ---------------------------------------------------------------------------------------

namespace {

using glm::vec3;

uint32_t hash(uint32_t x, uint32_t y) {
    uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ 0x9e3779b9u;  // fixed seed
    h ^= h >> 15, h *= 0x2c1b3c6du, h ^= h >> 12, h *= 0x297a2d39u, h ^= h >> 15;
    return h;
}

// Smooth value noise in [0,1], periodic in x with `period` cells so the u seam has no edge.
float valueNoise(float x, float y, int period) {
    float fx = std::floor(x), fy = std::floor(y);
    float tx = x - fx, ty = y - fy;
    tx = tx * tx * (3 - 2 * tx), ty = ty * ty * (3 - 2 * ty);
    auto at = [&](int i, int j) {
        uint32_t xi = uint32_t(((int(fx) + i) % period + period) % period);
        return float(hash(xi, uint32_t(int(fy) + j + 4096)) & 0xffff) / 65535.0f;
    };
    float top = at(0, 0) + (at(1, 0) - at(0, 0)) * tx, bottom = at(0, 1) + (at(1, 1) - at(0, 1)) * tx;
    return top + (bottom - top) * ty;
}

float smoothstep(float e0, float e1, float x) {
    float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

// 1 inside the ellipse of half extents r around c (in lon/lat), fading to 0 over its outer 15%.
float ellipse(glm::vec2 p, glm::vec2 c, glm::vec2 r) {
    glm::vec2 d = (p - c) / r;
    return 1.0f - smoothstep(0.85f, 1.0f, std::sqrt(glm::dot(d, d)));
}

// Angular distance on the sphere, good enough near a feature.
float angleTo(glm::vec2 p, glm::vec2 c) {
    glm::vec2 d((p.x - c.x) * std::cos(c.y), p.y - c.y);
    return std::sqrt(glm::dot(d, d));
}

vec3 over(vec3 under, vec3 colour, float alpha) { return under + (colour - under) * std::clamp(alpha, 0.0f, 1.0f); }

vec3 toVec(Color c) { return vec3(c.r, c.g, c.b) / 255.0f; }

vec3 headColour(glm::vec2 uv, float texel) {
    const HeadLayout& L = headLayout();
    glm::vec2 ll = headLonLat(uv);
    glm::vec2 p(std::fabs(ll.x), ll.y);  // the face is symmetric: work on the +X half
    float mottling = 0.6f * valueNoise(uv.x * 24, uv.y * 12, 24) + 0.4f * valueNoise(uv.x * 96, uv.y * 48, 96);

    vec3 fur = toVec(hsv(24, 0.62f, 0.40f)) * (0.80f + 0.35f * mottling);
    vec3 skin = toVec(hsv(26, 0.36f, 0.93f)) * (0.94f + 0.10f * mottling);
    vec3 colour = fur;

    // Light face mask: around both eyes and over the muzzle, like a monkey's.
    float mask = std::max(ellipse(p, L.eye, glm::vec2(L.eyeRadius / std::cos(L.eye.y), L.eyeRadius) + 0.08f),
                          ellipse(p, glm::vec2(0, L.muzzle.y + 0.02f), glm::vec2(0.60f, 0.44f)));
    colour = over(colour, skin, mask);
    // Ears: pink inside a rim of skin.
    colour = over(colour, skin, ellipse(p, L.ear, L.earExtent * 1.02f));
    colour = over(colour, toVec(hsv(6, 0.38f, 0.88f)), ellipse(p, L.ear, L.earExtent * 0.72f));

    // Brows: a dark arc above each eye.
    glm::vec2 browCentre(L.eye.x, L.eye.y + 1.25f * L.eyeRadius);
    float brow = ellipse(p, browCentre, glm::vec2(0.26f, 0.055f)) *
                 (1.0f - ellipse(p, browCentre - glm::vec2(0, 0.05f), glm::vec2(0.22f, 0.05f)));
    colour = over(colour, toVec(hsv(20, 0.65f, 0.22f)), brow);

    // Eyes: white with a dark rim, a hazel iris with streaks, a pupil and a highlight.
    float e = angleTo(p, L.eye) / L.eyeRadius;
    float aa = texel * 1.5f / L.eyeRadius;  // edge softness of about a texel
    colour = over(colour, vec3(0.12f, 0.07f, 0.05f), 1.0f - smoothstep(0.98f - aa, 0.98f + aa, e));
    colour = over(colour, vec3(0.96f, 0.95f, 0.90f), 1.0f - smoothstep(0.90f - aa, 0.90f + aa, e));
    float i = angleTo(p, L.iris) / L.eyeRadius;
    float streak = 0.85f + 0.15f * std::sin(24.0f * std::atan2(p.y - L.iris.y, p.x - L.iris.x));
    colour = over(colour, toVec(hsv(32, 0.75f, 0.55f)) * streak, 1.0f - smoothstep(0.42f - aa, 0.42f + aa, i));
    colour = over(colour, vec3(0.02f), 1.0f - smoothstep(0.19f - aa, 0.19f + aa, i));
    float hl = angleTo(p, L.iris + glm::vec2(-0.12f, 0.12f) * L.eyeRadius) / L.eyeRadius;
    colour = over(colour, vec3(1.0f), 0.9f * (1.0f - smoothstep(0.07f - aa, 0.07f + aa, hl)));

    // Nostrils and a smiling mouth on the muzzle.
    float nostril = ellipse(p, glm::vec2(0.085f, L.muzzle.y + 0.17f), glm::vec2(0.035f, 0.022f));
    colour = over(colour, toVec(hsv(10, 0.55f, 0.30f)), nostril);
    float mouthLat = L.muzzle.y - 0.14f + 0.55f * ll.x * ll.x;
    float mouth = (1.0f - smoothstep(0.012f, 0.012f + 2 * texel, std::fabs(ll.y - mouthLat))) *
                  (1.0f - smoothstep(0.36f, 0.42f, p.x));
    colour = over(colour, toVec(hsv(355, 0.65f, 0.45f)), mouth);

    // A faint 1/16 UV grid: shows how the projection stretches, without hiding the face.
    float gu = std::fabs(uv.x * 16 - std::round(uv.x * 16)), gv = std::fabs(uv.y * 16 - std::round(uv.y * 16));
    float grid = 1.0f - smoothstep(0.0f, 16 * texel, std::min(gu, gv));
    return colour * (1.0f - 0.10f * grid);
}

}  // namespace

Canvas makeUVMap(int size) {
    Canvas c(size, size);
    const float texel = 1.0f / float(size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // 2x2 samples per texel; v = 0 is the bottom row (canvas row size-1).
            vec3 sum(0);
            for (int sy = 0; sy < 2; ++sy)
                for (int sx = 0; sx < 2; ++sx) {
                    glm::vec2 uv((float(x) + 0.25f + 0.5f * float(sx)) * texel,
                                 1.0f - (float(y) + 0.25f + 0.5f * float(sy)) * texel);
                    sum += headColour(uv, texel);
                }
            vec3 col = glm::clamp(sum * 0.25f, vec3(0), vec3(1));
            c.set(x, y, Color{uint8_t(std::lround(col.r * 255)), uint8_t(std::lround(col.g * 255)),
                              uint8_t(std::lround(col.b * 255)), 255});
        }
    return c;
}

}  // namespace assetgen
