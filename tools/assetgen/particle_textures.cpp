#include "particle_textures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace assetgen {

Canvas makeParticle(int size) {
    Canvas c(size, size, Color{255, 255, 255, 0});
    const float radius = 0.5f * float(size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float dx = (float(x) + 0.5f - radius) / radius, dy = (float(y) + 0.5f - radius) / radius;
            float r2 = dx * dx + dy * dy;
            float a = r2 < 1.0f ? (1.0f - r2) * (1.0f - r2) : 0.0f;
            c.set(x, y, Color{255, 255, 255, uint8_t(std::lround(255.0f * a))});
        }
    return c;
}

Canvas makeParticleAtlas(int cell) {
    Canvas c(4 * cell, 4 * cell, Color{255, 255, 255, 0});
    const float half = 0.5f * float(cell);
    for (int frame = 0; frame < 16; ++frame) {
        const float age = float(frame) / 15.0f;
        const float radius = half * (0.4f + 0.6f * age) - 1.0f;  // a texel of rim kept clear
        const float peak = 1.0f - 0.7f * age;
        const int x0 = (frame % 4) * cell, y0 = (frame / 4) * cell;
        for (int y = 0; y < cell; ++y)
            for (int x = 0; x < cell; ++x) {
                float dx = (float(x) + 0.5f - half) / radius, dy = (float(y) + 0.5f - half) / radius;
                float r2 = dx * dx + dy * dy;
                float a = r2 < 1.0f ? peak * (1.0f - r2) * (1.0f - r2) : 0.0f;
                c.set(x0 + x, y0 + y, Color{255, 255, 255, uint8_t(std::lround(255.0f * a))});
            }
    }
    return c;
}

std::string makeParticleMesh(const Canvas& particle) {
    const int w = particle.width(), h = particle.height();
    const float cx = 0.5f * float(w), cy = 0.5f * float(h);
    // The farthest reach, in texels, of any texel with alpha: its square grown by half a texel.
    float reach = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (particle.get(x, y).a == 0) continue;
            for (float dx : {float(x) - 0.5f - cx, float(x) + 1.5f - cx})
                for (float dy : {float(y) - 0.5f - cy, float(y) + 1.5f - cy})
                    reach = std::max(reach, std::sqrt(dx * dx + dy * dy));
        }
    // In UV units about (0.5, 0.5): the octagon whose sides are `reach` from the centre.
    const float r = reach / float(std::min(w, h)) / std::cos(3.14159265f / 8.0f);
    std::vector<std::pair<float, float>> polygon;
    for (int k = 0; k < 8; ++k) {
        float a = 3.14159265f / 8.0f + float(k) * 3.14159265f / 4.0f;
        polygon.push_back({0.5f + r * std::cos(a), 0.5f + r * std::sin(a)});
    }
    // Clipped to the square, one side at a time (Sutherland-Hodgman): outside it UVs would wrap.
    for (int side = 0; side < 4; ++side) {
        auto inside = [&](std::pair<float, float> p) {
            float c = side < 2 ? p.first : p.second;
            return side % 2 == 0 ? c >= 0.0f : c <= 1.0f;
        };
        auto cut = [&](std::pair<float, float> a, std::pair<float, float> b) {
            float edge = side % 2 == 0 ? 0.0f : 1.0f;
            float ca = side < 2 ? a.first : a.second, cb = side < 2 ? b.first : b.second;
            float t = (edge - ca) / (cb - ca);
            return std::pair<float, float>{a.first + t * (b.first - a.first), a.second + t * (b.second - a.second)};
        };
        std::vector<std::pair<float, float>> out;
        for (size_t i = 0; i < polygon.size(); ++i) {
            auto a = polygon[i], b = polygon[(i + 1) % polygon.size()];
            if (inside(a)) out.push_back(a);
            if (inside(a) != inside(b)) out.push_back(cut(a, b));
        }
        polygon = out;
    }
    std::string text = "# lesson 18's tight particle: u v of each corner, counter-clockwise (assetgen)\n";
    char line[64];
    for (auto [u, v] : polygon) {
        std::snprintf(line, sizeof line, "%.6f %.6f\n", double(std::clamp(u, 0.0f, 1.0f)), double(std::clamp(v, 0.0f, 1.0f)));
        text += line;
    }
    return text;
}

namespace {

// Signed distance in pixels from (px, py) to a rectangle with rounded corners (negative inside).
float roundedRectDistance(float px, float py, float x0, float y0, float x1, float y1, float radius) {
    float cx = 0.5f * (x0 + x1), cy = 0.5f * (y0 + y1);
    float hx = 0.5f * (x1 - x0) - radius, hy = 0.5f * (y1 - y0) - radius;
    float qx = std::fabs(px - cx) - hx, qy = std::fabs(py - cy) - hy;
    float ox = std::max(qx, 0.0f), oy = std::max(qy, 0.0f);
    return std::sqrt(ox * ox + oy * oy) + std::min(std::max(qx, qy), 0.0f) - radius;
}

float coverage(float signedDistance) { return std::clamp(0.5f - signedDistance, 0.0f, 1.0f); }

}  // namespace

Canvas makeHealthBar() {
    constexpr int kWidth = 256, kHeight = 32;
    constexpr float kFrame = 5.0f;  // frame width in pixels
    const Color frame = rgb(28, 28, 34), bevel = rgb(96, 96, 104), inside{120, 120, 124, 150};
    Canvas c(kWidth, kHeight, Color{0, 0, 0, 0});
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            float px = float(x) + 0.5f, py = float(y) + 0.5f;
            float outer = roundedRectDistance(px, py, 1, 1, kWidth - 1, kHeight - 1, 10);
            float inner = roundedRectDistance(px, py, 1 + kFrame, 1 + kFrame, kWidth - 1 - kFrame,
                                              kHeight - 1 - kFrame, 10 - kFrame);
            // Inside colour, then the frame over it where outside the inner edge, then a 1 px bevel
            // just outside the inner edge; the outer edge sets the alpha.
            float inFrame = 1.0f - coverage(inner);
            Color color = mix(inside, Color{frame.r, frame.g, frame.b, 255}, inFrame);
            float onBevel = std::clamp(1.0f - std::fabs(inner - 0.75f), 0.0f, 1.0f);
            color = mix(color, Color{bevel.r, bevel.g, bevel.b, 255}, 0.7f * onBevel);
            color.a = uint8_t(std::lround(float(color.a) * coverage(outer)));
            c.set(x, y, color);
        }
    return c;
}

}  // namespace assetgen
