#include "fontatlas.hpp"

#include <algorithm>
#include <string>

namespace assetgen {

Canvas makeFontAtlas(const Font& font, int size) {
    const int cell = size / 16;
    // Ascent plus descent take 7/8 of the cell: accented capitals and descenders stay inside.
    const float pixelHeight = float(cell) * 0.875f;
    float ascent = 0, descent = 0;
    font.verticalMetrics(pixelHeight, ascent, descent);
    const float baseline = (float(cell) - (ascent + descent)) * 0.5f + ascent;

    Canvas atlas(size, size, Color{255, 255, 255, 0});
    Canvas glyph(cell, cell);
    for (int code = 0; code < 256; ++code) {
        bool control = code < 32 || (code >= 127 && code < 160);
        if (control || !font.hasGlyph(code)) continue;  // Latin-1 bytes are Unicode's first 256 code points
        // White on opaque black: the red channel is then the coverage, clipped to the cell.
        glyph.fill(rgb(0, 0, 0));
        std::string text(1, char(code));
        float x = (float(cell) - font.textWidth(text, pixelHeight)) * 0.5f;
        font.draw(glyph, text, x, baseline, pixelHeight, rgb(255, 255, 255));
        int x0 = (code % 16) * cell, y0 = (code / 16) * cell;
        for (int y = 0; y < cell; ++y)
            for (int i = 0; i < cell; ++i) atlas.set(x0 + i, y0 + y, Color{255, 255, 255, glyph.get(i, y).r});
    }
    return atlas;
}

}  // namespace assetgen
