// Lesson 18's two textures, drawn top row first (see raster.hpp).
#pragma once
#include "raster.hpp"

namespace assetgen {

// particle.DDS: a soft round particle, `size` x `size`. White everywhere (so the mip box filter never
// darkens the rim), alpha (1 - r²)^1.5 of the distance r from the centre in radii: 1 in the middle,
// falling smoothly to 0 at the edge circle, kParticleRadius of the side, and 0 outside it. The
// transparent margin is what the tight particle (--particle-mesh tight) leaves out. (Before it, a
// disc the quad's full width at (1 - r²)²: half alpha 0.27 of the side out, here 0.23.)
constexpr float kParticleRadius = 0.34f;
constexpr int kParticleSide = 64;
// Its mip levels, 64x64 to 16x16 only. The soft blob has nothing finer than a few texels to lose
// at 16x16, so GL minifies that level for smaller particles without aliasing, where coarser levels
// would blur its alpha out to the quad's corners and the tight particle could leave out nothing.
constexpr int kParticleLevels = 3;
Canvas makeParticle(int size);

// particle_atlas.DDS (lesson 18's --animate on): a puff's life in 4x4 frames of `cell` x `cell`,
// frame 0 top left, row by row to frame 15 bottom right: white, its alpha the particle's
// (1 - r²)² on a radius growing from 40 % to 100 % of the cell's half side, and fading as it grows
// (peak alpha from 1 down to 0.3), so that a particle swells and thins out as it ages. Every
// cell's rim is transparent: coarse mip levels blend neighbouring frames only where both are 0.
Canvas makeParticleAtlas(int cell);

// particle.mesh: the tight particle of lesson 18 (--particle-mesh tight). For each mip level of
// `particle` written as particle.DDS (DXT5) and decoded again, "level N" then 8 "u v" lines,
// counter-clockwise: the octagon about the centre that holds every texel with alpha > 0 of that
// level and of the finer ones, grown by the half texel that bilinear filtering reaches (a trilinear read
// of level N also reads N-1). Levels stop where the octagon would leave the UV square. An octagon,
// not the texels' convex hull: round particles are the rule, 8 corners stay within the 6-8 a fan
// can afford, and every level's polygon has its corners in the same quadrants (the shader needs it).
std::string makeParticleMesh(const Canvas& particle);

// ExampleBillboard.DDS: a 256x32 health-bar frame like upstream's: a dark rounded frame 5 px wide
// around a translucent grey inside, transparent outside the rounded corners. The shader paints the
// green bar over UV x in (0.04, LifeLevel), y in (0.3, 0.7), which lies inside the frame.
Canvas makeHealthBar();

}  // namespace assetgen
