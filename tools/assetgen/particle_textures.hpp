// Lesson 18's two textures, drawn top row first (see raster.hpp).
#pragma once
#include "raster.hpp"

namespace assetgen {

// particle.DDS: a soft round particle, `size` x `size`. White everywhere (so the mip box filter never
// darkens the rim), alpha (1 - r²)² of the distance r from the centre in radii: 1 in the middle,
// falling smoothly to 0 with zero slope at the edge circle, 0 in the corners.
Canvas makeParticle(int size);

// particle_atlas.DDS (lesson 18's --animate on): a puff's life in 4x4 frames of `cell` x `cell`,
// frame 0 top left, row by row to frame 15 bottom right: white, its alpha the particle's
// (1 - r²)² on a radius growing from 40 % to 100 % of the cell's half side, and fading as it grows
// (peak alpha from 1 down to 0.3), so that a particle swells and thins out as it ages. Every
// cell's rim is transparent: coarse mip levels blend neighbouring frames only where both are 0.
Canvas makeParticleAtlas(int cell);

// particle.mesh: the tight particle of lesson 18 (--particle-mesh tight), one "u v" line a corner,
// counter-clockwise: the octagon around the smallest circle (about the centre) that holds every
// texel of `particle` with alpha > 0, grown by half a texel for bilinear filtering, clipped to
// the UV square. An octagon, not the texels' convex hull: round particles are the rule, 8 corners
// stay within the 6-8 a fan can afford, and it covers any picture, round or not.
std::string makeParticleMesh(const Canvas& particle);

// ExampleBillboard.DDS: a 256x32 health-bar frame like upstream's: a dark rounded frame 5 px wide
// around a translucent grey inside, transparent outside the rounded corners. The shader paints the
// green bar over UV x in (0.04, LifeLevel), y in (0.3, 0.7), which lies inside the frame.
Canvas makeHealthBar();

}  // namespace assetgen
