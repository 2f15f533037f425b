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

    // printText2D advances one cell per character, as with the text's Holstein font, whose glyphs
    // fill their cells. DejaVu Sans Mono's advance is about half a cell at this height, so drawn
    // as is the timer read "1 . 4 8   s e c". Each glyph is stretched sideways until the font's
    // one advance spans the cell but for a clear pixel each side; a glyph whose ink is wider than
    // that is stretched less, and centred on its ink instead, so that it still fits.
    const float room = float(cell - 2);
    const float advance = font.textWidth("0", pixelHeight);

    Canvas atlas(size, size, Color{255, 255, 255, 0});
    Canvas glyph(cell, cell);
    for (int code = 0; code < 256; ++code) {
        bool control = code < 32 || (code >= 127 && code < 160);
        if (control || !font.hasGlyph(code)) continue;  // Latin-1 bytes are Unicode's first 256 code points
        std::string text(1, char(code));
        float left = 0, right = 0;
        font.inkExtent(code, pixelHeight, left, right);
        float stretch = room / advance;
        float x = 1.0f;  // the advance, stretched to `room`, centred in the cell
        if (stretch * left < 0.0f || stretch * right > room) {
            stretch = std::min(stretch, (room - 1.0f) / (right - left));
            x = float(cell) * 0.5f - stretch * (left + right) * 0.5f;
        }
        // White on opaque black: the red channel is then the coverage, clipped to the cell.
        glyph.fill(rgb(0, 0, 0));
        font.draw(glyph, text, x, baseline, pixelHeight, rgb(255, 255, 255), stretch);
        int x0 = (code % 16) * cell, y0 = (code / 16) * cell;
        for (int y = 0; y < cell; ++y)
            for (int i = 0; i < cell; ++i) atlas.set(x0 + i, y0 + y, Color{255, 255, 255, glyph.get(i, y).r});
    }
    return atlas;
}

}  // namespace assetgen
