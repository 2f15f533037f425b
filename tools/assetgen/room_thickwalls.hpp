// Lesson 16's room_thickwalls.obj: a floor slab, two walls, pillars and boxes, every part a
// closed box. Thick parts are the text's cure for Peter Panning, and they let the depth pass
// cull either side of a surface.
#pragma once
#include <array>

#include "writers.hpp"

namespace assetgen {

// Which patch of uvmap.DDS a box's faces show.
enum class RoomSurface { Floor, Wall, Furniture };

// An axis-aligned box in world units (y up).
struct RoomBox {
    float min[3], max[3];
    RoomSurface surface;
};

// The floor's top is y = -2, so that the text's start pose (0,0,5) looks across the room from
// eye height 2 instead of along the floor. The whole room lies inside the text's light box,
// ortho(-10,10,-10,10,-10,20) seen from lightInvDir (0.5,2,2) (tests/unit checks it).
inline constexpr float kRoomFloorY = -2.0f;
inline constexpr std::array<RoomBox, 8> kRoomBoxes = {{
    {{-8.0f, -2.5f, -8.0f}, {8.0f, -2.0f, 8.0f}, RoomSurface::Floor},         // floor slab, 0.5 thick
    {{-8.0f, -2.0f, -8.0f}, {8.0f, 2.0f, -7.4f}, RoomSurface::Wall},          // back wall
    {{-8.0f, -2.0f, -7.4f}, {-7.4f, 2.0f, 4.0f}, RoomSurface::Wall},          // left wall
    {{-3.4f, -2.0f, -1.4f}, {-2.6f, 1.5f, -0.6f}, RoomSurface::Furniture},    // pillar
    {{2.6f, -2.0f, -4.4f}, {3.4f, 1.5f, -3.6f}, RoomSurface::Furniture},      // pillar
    {{-1.9f, -2.0f, -6.4f}, {-1.1f, 1.5f, -5.6f}, RoomSurface::Furniture},  // pillar: its shadow climbs the back wall
    {{1.7f, -2.0f, 1.2f}, {3.3f, -0.4f, 2.8f}, RoomSurface::Furniture},       // box
    {{-4.5f, -2.0f, 2.5f}, {-3.5f, -1.0f, 3.5f}, RoomSurface::Furniture},     // small box
}};

// The boxes above as one OBJ mesh: 8 corners and 12 triangles each, counter-clockwise seen from
// outside, flat per-face normals. Each face maps a whole small patch of uvmap.DDS (lesson 8's
// head texture), unmirrored seen from outside: light cheek for the floor, the pink inside of an
// ear for the walls (lit as brightly as the floor by this light), fur for pillars and boxes.
// Another texture (a plain one) maps the same way.
Mesh makeRoomThickwalls();

}  // namespace assetgen
