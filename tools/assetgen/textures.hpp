// Procedural pictures for the lessons' textures, drawn top row first (see raster.hpp).
#pragma once
#include "raster.hpp"

namespace assetgen {

// uvtemplate.*: an 8x8 labelled UV grid, 512x512. Columns A-H run left to right, rows 1-8 bottom to
// top, so cell A1 is the bottom-left, at UV (0,0). Each column has its own hue, rows get lighter
// upwards, cells alternate light and dark, and each carries its label and an up arrow.
Canvas makeUVTemplate(const Font& font);

// uvmap.DDS: the head's texture in suzanne.obj's spherical UVs: brown fur, a light face mask around
// the eyes and muzzle, eyes, brows, nostrils, a mouth and pink ears, with faint mottling and a faint
// 1/16 UV grid. `size` x `size` pixels.
Canvas makeUVMap(int size);

}  // namespace assetgen
