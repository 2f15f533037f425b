// Lesson 13's cylinder.obj and cylinder.mtl.
#pragma once
#include <string>

#include "writers.hpp"

namespace assetgen {

// Radius 1, from y = -1.5 to 1.5, kCylinderSegments around and kCylinderRings bands up the side
// (so the debug lines cover it), closed by two caps. Smooth outward normals on the side, flat
// ones on the caps; every triangle counter-clockwise seen from outside.
// Side UVs: u = kCylinderWrapU * angle / 2pi with the angle atan2(x, z) (u grows towards +X at
// the front, so the bricks read unmirrored from outside), v = kCylinderWrapV * (y + 1.5) / 3.
// Caps: planar at the side's texel scale, also unmirrored seen from outside. So cross(N, T)
// points along B everywhere: no corner needs the handedness flip.
constexpr int kCylinderSegments = 48, kCylinderRings = 8;
constexpr float kCylinderWrapU = 3, kCylinderWrapV = 2;
Mesh makeCylinder();
std::string cylinderMaterialFile();

}  // namespace assetgen
