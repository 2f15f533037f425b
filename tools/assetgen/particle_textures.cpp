#include "particle_textures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "texture.hpp"
#include "writers.hpp"

namespace assetgen {

Canvas makeParticle(int size) {
    Canvas c(size, size, Color{255, 255, 255, 0});
    const float centre = 0.5f * float(size), radius = kParticleRadius * float(size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float dx = (float(x) + 0.5f - centre) / radius, dy = (float(y) + 0.5f - centre) / radius;
            float r2 = dx * dx + dy * dy;
            float a = r2 < 1.0f ? std::pow(1.0f - r2, 1.5f) : 0.0f;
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
    // The levels as GL gets them: particle.DDS's bytes (DXT5, its mip chain), decoded again.
    std::vector<uint8_t> file = encodeDDS(particle, DxtFormat::DXT5, nullptr, kParticleLevels);
    ogl::DdsImage dds;
    std::string error;
    if (!ogl::decodeDDS(file.data(), file.size(), dds, error)) return "# " + error + "\n";
    std::string text =
        "# lesson 18's tight particle (assetgen): for each mip level of particle.DDS, the octagon that holds\n"
        "# every texel with alpha of that level and the finer ones, grown by the half texel that bilinear\n"
        "# filtering reaches; u v of each corner, counter-clockwise. Coarser levels need the quad.\n";
    float reach = 0;  // the farthest, in UV units from the centre, over this level and the finer ones
    for (size_t level = 0; level < dds.levels.size(); ++level) {
        const ogl::DdsImage::Level& l = dds.levels[level];
        std::vector<uint8_t> rgba = l.bytes;
        if (dds.format != ogl::DdsImage::Format::RGBA8 &&
            !ogl::decompressDXT(dds.format, l.bytes.data(), l.bytes.size(), l.width, l.height, rgba))
            return "# cannot decompress level " + std::to_string(level) + "\n";
        const float w = float(l.width), h = float(l.height);
        for (int y = 0; y < l.height; ++y)
            for (int x = 0; x < l.width; ++x) {
                if (rgba[(size_t(y) * size_t(l.width) + size_t(x)) * 4 + 3] == 0) continue;
                // Bilinear filtering reads a texel up to half a texel beyond its square.
                for (float u : {(float(x) - 0.5f) / w, (float(x) + 1.5f) / w})
                    for (float v : {(float(y) - 0.5f) / h, (float(y) + 1.5f) / h})
                        reach = std::max(reach, std::hypot(u - 0.5f, v - 0.5f));
            }
        // The octagon whose sides are `reach` from the centre; its corners lie 22.5° off the axes,
        // at reach in x or y: inside the UV square while reach <= 0.5 (outside it UVs would wrap).
        if (reach > 0.5f) break;
        // (1e-4 more: a texel's corner can lie on a side, and the file rounds to 6 decimals.)
        const float r = (reach + 1e-4f) / std::cos(3.14159265f / 8.0f);
        text += "level " + std::to_string(level) + "\n";
        char line[64];
        for (int k = 0; k < 8; ++k) {
            float a = 3.14159265f / 8.0f + float(k) * 3.14159265f / 4.0f;
            std::snprintf(line, sizeof line, "%.6f %.6f\n", double(0.5f + r * std::cos(a)), double(0.5f + r * std::sin(a)));
            text += line;
        }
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
