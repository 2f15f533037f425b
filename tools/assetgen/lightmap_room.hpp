// room.obj (lesson 15): an open-topped room with thick walls, two pillars and four boxes, whose one
// UV set is a lightmap atlas for tools/lightmapbaker.
#pragma once
#include "writers.hpp"

namespace assetgen {

// The atlas is laid out for a lightmap of this many texels a side: every chart is a whole number of
// texels, with at least kRoomAtlasMargin empty texels between charts and to the atlas border. Bakes at
// other sizes scale the margin with the size.
constexpr int kRoomAtlasSize = 512;
constexpr int kRoomAtlasMargin = 8;

// Floor y = -1.5, walls 3 high and 0.25 thick around x in [-4,4], z in [-6,6], so the lessons' default
// camera (0,0,5) stands inside the room, 1.5 above the floor, looking down its length (-Z).
// Each flat rectangle (floor, wall side, wall top, box face) is its own chart: a rectangle in [0,1]^2 of
// the same texel density for all (within rounding to whole texels), never mirrored, packed in shelves.
Mesh makeLightmapRoom();

}  // namespace assetgen
