// Lesson 13's brick wall: one layout, three pictures (diffuse.DDS, normal.bmp, specular.DDS).
#pragma once
#include "raster.hpp"

namespace assetgen {

// The layout, in texels of a kBrickSize x kBrickSize picture that tiles in both directions:
// kBricksPerRow bricks per row, kBrickRows rows, every other row shifted by half a brick
// (running bond), mortar joints kMortar texels wide.
constexpr int kBrickSize = 512, kBricksPerRow = 4, kBrickRows = 8, kMortar = 8;

struct BrickTextures {
    Canvas diffuse;   // red-brown bricks, each its own shade, with speckles; light grey mortar
    // The normal map, derived from a height field (bricks raised with bevelled edges and a little
    // noise, mortar low and flat): rgb = n * 0.5 + 0.5 in tangent space, OpenGL convention:
    // +X along u (right in the picture), +Y along v (up in the picture), +Z out of the surface.
    // Mostly blue; the mortar is exactly (128,128,255).
    Canvas normal;
    Canvas specular;  // bricks shiny-ish grey, mortar black (no highlight), as the text says
};

// Computed once; the same bytes on every run.
const BrickTextures& brickTextures();

// The height field the normal map is derived from, in [0,1] (0 = mortar), at texel centre (x, y),
// y counted from the top row; wraps around both edges.
float brickHeight(int x, int y);

}  // namespace assetgen
