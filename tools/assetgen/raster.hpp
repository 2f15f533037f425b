// A tiny RGBA canvas for drawing textures in code: fills, rectangles, lines, polygons and text.
// Memory is top row first, like an image file viewed on screen; (0,0) is the top-left pixel.
// Writers turn it into each format's own row order (BMP bottom-up, DDS top-down).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace assetgen {

struct Color {
    uint8_t r = 0, g = 0, b = 0, a = 255;
};

Color rgb(int r, int g, int b);
// Hue in degrees, saturation and value in [0,1].
Color hsv(float hueDegrees, float saturation, float value);
Color mix(Color a, Color b, float t);

class Canvas {
public:
    Canvas() = default;
    Canvas(int width, int height, Color fill = Color{});

    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<uint8_t>& rgba() const { return pixels_; }
    Color get(int x, int y) const;
    void set(int x, int y, Color c);
    // Blends c over the pixel with coverage in [0,1] (times c.a); outside pixels are ignored.
    void blend(int x, int y, Color c, float coverage);

    void fill(Color c);
    void fillRect(int x0, int y0, int x1, int y1, Color c);  // [x0,x1) x [y0,y1)
    // A line of the given width, antialiased by 4x4 supersampling of its distance.
    void line(glm::vec2 a, glm::vec2 b, float width, Color c);
    // A filled convex or concave polygon (even-odd rule), 4x4 supersampled.
    void polygon(const std::vector<glm::vec2>& points, Color c);

private:
    int width_ = 0, height_ = 0;
    std::vector<uint8_t> pixels_;
};

// A TrueType font rasterised by stb_truetype.
class Font {
public:
    // Fails with a one-line error naming the path and the Debian package that has the default font.
    static std::unique_ptr<Font> load(const std::string& path, std::string& error);
    ~Font();

    // Width in pixels of `text` at `pixelHeight` (the font's ascent-to-descent height), with the
    // glyphs stretched `stretchX` times sideways.
    float textWidth(const std::string& text, float pixelHeight, float stretchX = 1.0f) const;
    // Draws `text` with its baseline's left end at (x, baseline).
    void draw(Canvas& canvas, const std::string& text, float x, float baseline, float pixelHeight,
              Color c, float stretchX = 1.0f) const;
    // Left and right ends of the glyph's ink from its origin, in pixels (both 0 without ink).
    void inkExtent(int codepoint, float pixelHeight, float& left, float& right) const;
    // Draws `text` centred on (cx, cy): horizontally on its advance, vertically on its cap height.
    void drawCentered(Canvas& canvas, const std::string& text, float cx, float cy, float pixelHeight,
                      Color c) const;
    // Whether the font has a glyph of its own for the Unicode code point (not the missing-glyph box).
    bool hasGlyph(int codepoint) const;
    // Distance from the baseline up to the font's ascent and down to its descent (both >= 0), in pixels.
    void verticalMetrics(float pixelHeight, float& ascent, float& descent) const;

private:
    Font() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
constexpr const char* kDefaultFontPackage = "fonts-dejavu-core";

}  // namespace assetgen
