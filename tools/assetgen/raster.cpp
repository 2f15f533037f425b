#include "raster.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include <glm/geometric.hpp>

// The one place stb_truetype is compiled (ogl_common compiles the other stb libraries).
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

namespace assetgen {

namespace {
uint8_t toByte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

// Sub-sample offsets for 4x4 supersampling, centred in the pixel.
constexpr int kSub = 4;
float subOffset(int i) { return (float(i) + 0.5f) / float(kSub); }
}  // namespace

Color rgb(int r, int g, int b) { return Color{uint8_t(r), uint8_t(g), uint8_t(b), 255}; }

Color hsv(float hueDegrees, float s, float v) {
    float h = std::fmod(hueDegrees, 360.0f);
    if (h < 0) h += 360.0f;
    float c = v * s, x = c * (1.0f - std::fabs(std::fmod(h / 60.0f, 2.0f) - 1.0f)), m = v - c;
    float r = 0, g = 0, b = 0;
    switch (int(h / 60.0f)) {
        case 0: r = c, g = x; break;
        case 1: r = x, g = c; break;
        case 2: g = c, b = x; break;
        case 3: g = x, b = c; break;
        case 4: r = x, b = c; break;
        default: r = c, b = x; break;
    }
    return Color{toByte(r + m), toByte(g + m), toByte(b + m), 255};
}

Color mix(Color a, Color b, float t) {
    auto lerp = [t](uint8_t p, uint8_t q) { return uint8_t(std::lround(float(p) + (float(q) - float(p)) * t)); };
    return Color{lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b), lerp(a.a, b.a)};
}

Canvas::Canvas(int width, int height, Color fill)
    : width_(width), height_(height), pixels_(size_t(width) * size_t(height) * 4) {
    this->fill(fill);
}

Color Canvas::get(int x, int y) const {
    const uint8_t* p = &pixels_[(size_t(y) * size_t(width_) + size_t(x)) * 4];
    return Color{p[0], p[1], p[2], p[3]};
}

void Canvas::set(int x, int y, Color c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    uint8_t* p = &pixels_[(size_t(y) * size_t(width_) + size_t(x)) * 4];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
}

void Canvas::blend(int x, int y, Color c, float coverage) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || coverage <= 0) return;
    float t = std::min(coverage, 1.0f) * float(c.a) / 255.0f;
    Color under = get(x, y);
    Color over = mix(under, Color{c.r, c.g, c.b, 255}, t);
    over.a = under.a;
    set(x, y, over);
}

void Canvas::fill(Color c) { fillRect(0, 0, width_, height_, c); }

void Canvas::fillRect(int x0, int y0, int x1, int y1, Color c) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, width_), y1 = std::min(y1, height_);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) set(x, y, c);
}

void Canvas::line(glm::vec2 a, glm::vec2 b, float width, Color c) {
    float r = width * 0.5f;
    int x0 = int(std::floor(std::min(a.x, b.x) - r)), x1 = int(std::ceil(std::max(a.x, b.x) + r));
    int y0 = int(std::floor(std::min(a.y, b.y) - r)), y1 = int(std::ceil(std::max(a.y, b.y) + r));
    glm::vec2 ab = b - a;
    float len2 = std::max(glm::dot(ab, ab), 1e-12f);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            int inside = 0;
            for (int sy = 0; sy < kSub; ++sy)
                for (int sx = 0; sx < kSub; ++sx) {
                    glm::vec2 p(float(x) + subOffset(sx), float(y) + subOffset(sy));
                    float t = std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f);
                    glm::vec2 d = p - (a + t * ab);
                    inside += glm::dot(d, d) <= r * r;
                }
            blend(x, y, c, float(inside) / float(kSub * kSub));
        }
}

void Canvas::polygon(const std::vector<glm::vec2>& pts, Color c) {
    if (pts.size() < 3) return;
    float minX = pts[0].x, maxX = pts[0].x, minY = pts[0].y, maxY = pts[0].y;
    for (glm::vec2 p : pts) {
        minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    }
    auto insideAt = [&pts](glm::vec2 p) {
        bool in = false;
        for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
            glm::vec2 a = pts[i], b = pts[j];
            if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
        }
        return in;
    };
    for (int y = int(std::floor(minY)); y <= int(std::ceil(maxY)); ++y)
        for (int x = int(std::floor(minX)); x <= int(std::ceil(maxX)); ++x) {
            int inside = 0;
            for (int sy = 0; sy < kSub; ++sy)
                for (int sx = 0; sx < kSub; ++sx)
                    inside += insideAt(glm::vec2(float(x) + subOffset(sx), float(y) + subOffset(sy)));
            blend(x, y, c, float(inside) / float(kSub * kSub));
        }
}

struct Font::Impl {
    std::vector<unsigned char> data;
    stbtt_fontinfo info{};
};

std::unique_ptr<Font> Font::load(const std::string& path, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot open font " + path + ": " + std::strerror(errno) + " (install the Debian package " +
                kDefaultFontPackage + ", or pass --font FILE.ttf)";
        return nullptr;
    }
    std::unique_ptr<Font> font(new Font());
    font->impl_ = std::make_unique<Impl>();
    font->impl_->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const unsigned char* bytes = font->impl_->data.data();
    int offset = font->impl_->data.size() >= 12 ? stbtt_GetFontOffsetForIndex(bytes, 0) : -1;
    if (offset < 0 || !stbtt_InitFont(&font->impl_->info, bytes, offset)) {
        error = "not a TrueType font: " + path;
        return nullptr;
    }
    return font;
}

Font::~Font() = default;

float Font::textWidth(const std::string& text, float pixelHeight, float stretchX) const {
    float scale = stbtt_ScaleForPixelHeight(&impl_->info, pixelHeight) * stretchX;
    float w = 0;
    int prev = 0;
    for (unsigned char ch : text) {
        int glyph = stbtt_FindGlyphIndex(&impl_->info, ch);
        int advance = 0, bearing = 0;
        stbtt_GetGlyphHMetrics(&impl_->info, glyph, &advance, &bearing);
        if (prev) w += scale * float(stbtt_GetGlyphKernAdvance(&impl_->info, prev, glyph));
        w += scale * float(advance);
        prev = glyph;
    }
    return w;
}

void Font::draw(Canvas& canvas, const std::string& text, float x, float baseline, float pixelHeight,
                Color c, float stretchX) const {
    const stbtt_fontinfo* info = &impl_->info;
    float scaleY = stbtt_ScaleForPixelHeight(info, pixelHeight), scale = scaleY * stretchX;
    int y = int(std::floor(baseline));
    float shiftY = baseline - float(y);
    int prev = 0;
    std::vector<unsigned char> bitmap;
    for (unsigned char ch : text) {
        int glyph = stbtt_FindGlyphIndex(info, ch);
        if (prev) x += scale * float(stbtt_GetGlyphKernAdvance(info, prev, glyph));
        int ix = int(std::floor(x));
        float shiftX = x - float(ix);
        int x0, y0, x1, y1;
        stbtt_GetGlyphBitmapBoxSubpixel(info, glyph, scale, scaleY, shiftX, shiftY, &x0, &y0, &x1, &y1);
        int w = x1 - x0, h = y1 - y0;
        if (w > 0 && h > 0) {
            bitmap.assign(size_t(w) * size_t(h), 0);
            stbtt_MakeGlyphBitmapSubpixel(info, bitmap.data(), w, h, w, scale, scaleY, shiftX, shiftY, glyph);
            for (int j = 0; j < h; ++j)
                for (int i = 0; i < w; ++i)
                    canvas.blend(ix + x0 + i, y + y0 + j, c, float(bitmap[size_t(j) * size_t(w) + size_t(i)]) / 255.0f);
        }
        int advance = 0, bearing = 0;
        stbtt_GetGlyphHMetrics(info, glyph, &advance, &bearing);
        x += scale * float(advance);
        prev = glyph;
    }
}

void Font::drawCentered(Canvas& canvas, const std::string& text, float cx, float cy, float pixelHeight,
                        Color c) const {
    float scale = stbtt_ScaleForPixelHeight(&impl_->info, pixelHeight);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBox(&impl_->info, 'H', &x0, &y0, &x1, &y1);
    float capHeight = scale * float(y1);
    draw(canvas, text, cx - textWidth(text, pixelHeight) * 0.5f, cy + capHeight * 0.5f, pixelHeight, c);
}

void Font::inkExtent(int codepoint, float pixelHeight, float& left, float& right) const {
    float scale = stbtt_ScaleForPixelHeight(&impl_->info, pixelHeight);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!stbtt_GetCodepointBox(&impl_->info, codepoint, &x0, &y0, &x1, &y1)) x0 = x1 = 0;
    left = scale * float(x0);
    right = scale * float(x1);
}

bool Font::hasGlyph(int codepoint) const { return stbtt_FindGlyphIndex(&impl_->info, codepoint) != 0; }

void Font::verticalMetrics(float pixelHeight, float& ascent, float& descent) const {
    float scale = stbtt_ScaleForPixelHeight(&impl_->info, pixelHeight);
    int a = 0, d = 0, gap = 0;
    stbtt_GetFontVMetrics(&impl_->info, &a, &d, &gap);
    ascent = scale * float(a), descent = -scale * float(d);
}

}  // namespace assetgen
