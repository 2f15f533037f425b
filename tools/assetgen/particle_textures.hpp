// Lesson 18's two textures, drawn top row first (see raster.hpp).
#pragma once
#include "raster.hpp"

namespace assetgen {

// particle.DDS: a soft round particle, `size` x `size`. White everywhere (so the mip box filter never
// darkens the rim), alpha (1 - r²)² of the distance r from the centre in radii: 1 in the middle,
// falling smoothly to 0 with zero slope at the edge circle, 0 in the corners.
Canvas makeParticle(int size);

// ExampleBillboard.DDS: a 256x32 health-bar frame like upstream's: a dark rounded frame 5 px wide
// around a translucent grey inside, transparent outside the rounded corners. The shader paints the
// green bar over UV x in (0.04, LifeLevel), y in (0.3, 0.7), which lies inside the frame.
Canvas makeHealthBar();

}  // namespace assetgen
