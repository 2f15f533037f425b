// PNG files and the image comparison that the render tests and tools/imgdiff use.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ogl {

// 8-bit RGB, top row first.
struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
};

Image imageFromRGBA(int width, int height, const std::vector<uint8_t>& rgba);
bool writePNG(const std::string& path, const Image& image, std::string& error);
bool readPNG(const std::string& path, Image& image, std::string& error);

// The golden comparison of the render tests (tests/render/render_test.sh, imgdiff --golden):
// a pixel fails when a channel is off by more than kGoldenTolerance, a picture when more than
// kGoldenMaxFailing pixels fail. Measured on 2026-12-21 (Mesa 22.3.6 llvmpipe, every case of
// cases.txt at 512x384 against its golden): egl and osmesa each differ by at most 2/255, in at
// most 38 pixels by 2 (tutorial11_2d_text-side) and 10391 by 1 (tutorial15_lightmaps-bias2, the
// lightmap baked again), and no pixel by more; egl and osmesa agree within 2/255 everywhere.
constexpr int kGoldenTolerance = 3;
constexpr size_t kGoldenMaxFailing = 0;
// In a window (GLX, tests/window/window_case.sh) a few isolated pixels differ by more, where a
// sample lands on the other side of an edge or a depth test flips (shadow acne, stratified
// noise): without MSAA, at most 66 pixels over 3/255 and 45 over 8/255 (the worst case,
// tutorial16_shadowmaps-stratified; 41 and 0 for the next worst, lesson 13's side views), max 94.
constexpr int kGoldenWindowTolerance = 8;
constexpr size_t kGoldenWindowMaxFailing = 96;

struct ImageDiff {
    bool sameSize = false;
    size_t pixels = 0;
    size_t failing = 0;       // pixels with a channel off by more than the tolerance
    int maxChannelDiff = 0;
    double psnr = 0;          // dB over RGB; infinity when identical
    double failFraction() const { return pixels ? double(failing) / double(pixels) : 1.0; }
};

// A pixel fails when any channel differs by more than `tolerance`. `diff`, when given,
// shows failing pixels red over a dimmed copy of `a`. Images of different sizes, or empty ones,
// are not the same size and fail in every pixel (psnr 0).
ImageDiff compareImages(const Image& a, const Image& b, int tolerance, Image* diff = nullptr);

}  // namespace ogl
