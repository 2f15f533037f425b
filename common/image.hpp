// PNG files and the image comparison that the render tests and tools/imgdiff use.
#pragma once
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
