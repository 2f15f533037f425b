#include "particle_textures.hpp"

#include <algorithm>
#include <cmath>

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
