// Holstein.DDS: lesson 11's font atlas, in the layout of the text's CBFG texture.
#pragma once
#include "raster.hpp"

namespace assetgen {

// A `size` x `size` picture of 16 x 16 cells holding the bytes 0-255 as Latin-1: byte c in column
// c % 16 and row c / 16 counted from the TOP (the text's UVs use 1 - row/16). Glyphs are white
// with their coverage in alpha; everything else is transparent white, so filtering never darkens
// the edges. Control codes (0-31, 127-159) and code points the font lacks stay blank. Each glyph
// is stretched sideways to fill its cell (the text advances one cell a character) and kept inside
// it with a transparent border of at least one pixel, so neighbours never bleed into each other
// through filtering or the mip chain.
Canvas makeFontAtlas(const Font& font, int size);

}  // namespace assetgen
