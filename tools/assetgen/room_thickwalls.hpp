// Lesson 16's room_thickwalls.obj: a floor slab, two walls, pillars and boxes, every part a
// closed box. Thick parts are the text's cure for Peter Panning, and they let the depth pass
// cull either side of a surface.
#pragma once
#include <array>
#include <cstddef>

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
// Any list of boxes, made the same way.
Mesh makeBoxesMesh(const RoomBox* boxes, size_t count, const char* object);

// Lesson 16's shadow_field.obj (--scene field, the going-further part): a ground 1 km across
// with poles, boxes and towers from 3 m to 450 m in front of the start pose (0,0,5), which looks
// toward -z. A box of light that holds all of it has texels over a metre wide: the blocky
// shadows the text warns about, which cascades cure. Same floor height as the room; the ground
// slab is 2 m thick, so that the map of its back faces stays clear of its top even with those
// big texels. Pole i is kFieldPole square and 4 m tall up to 20 m away, larger farther out
// (by distance / 20), so that the far ones cover a few pixels; a pole's shadow falls along
// -lightInvDir, toward -z, 1.03 times its height long.
inline constexpr float kFieldHalf = 500.0f;
inline constexpr float kFieldPole = 0.4f;
// The poles' distances from the start pose, nearest first; pole i stands at
// x = kFieldPoleX[i], z = 5 - kFieldPoleDistances[i].
inline constexpr std::array<float, 5> kFieldPoleDistances = {3.0f, 8.0f, 20.0f, 50.0f, 120.0f};
inline constexpr std::array<float, 5> kFieldPoleX = {1.5f, -2.0f, 4.0f, -8.0f, 15.0f};
constexpr float fieldPoleScale(int i) { return kFieldPoleDistances[size_t(i)] > 20.0f ? kFieldPoleDistances[size_t(i)] / 20.0f : 1.0f; }
constexpr RoomBox fieldPole(int i) {
    return {{kFieldPoleX[size_t(i)] - kFieldPole * fieldPoleScale(i) / 2, -2.0f,
             5.0f - kFieldPoleDistances[size_t(i)] - kFieldPole * fieldPoleScale(i) / 2},
            {kFieldPoleX[size_t(i)] + kFieldPole * fieldPoleScale(i) / 2, -2.0f + 4.0f * fieldPoleScale(i),
             5.0f - kFieldPoleDistances[size_t(i)] + kFieldPole * fieldPoleScale(i) / 2},
            RoomSurface::Furniture};
}
inline constexpr std::array<RoomBox, 11> kFieldBoxes = {{
    {{-kFieldHalf, -4.0f, -kFieldHalf}, {kFieldHalf, -2.0f, kFieldHalf}, RoomSurface::Floor},  // the ground
    fieldPole(0), fieldPole(1), fieldPole(2), fieldPole(3), fieldPole(4),
    {{-8.0f, -2.0f, -12.0f}, {-4.0f, 0.0f, -8.0f}, RoomSurface::Furniture},      // a box 15 m out
    {{8.0f, -2.0f, -57.0f}, {14.0f, 1.0f, -51.0f}, RoomSurface::Furniture},      // a box 55 m out
    {{-34.0f, -2.0f, -199.0f}, {-26.0f, 4.0f, -191.0f}, RoomSurface::Furniture},  // a box 195 m out
    {{56.0f, -2.0f, -249.0f}, {64.0f, 78.0f, -241.0f}, RoomSurface::Wall},        // a tower 80 m tall, 250 m out
    {{-96.0f, -2.0f, -451.0f}, {-84.0f, 158.0f, -439.0f}, RoomSurface::Wall},     // one 160 m tall, 450 m out
}};
Mesh makeShadowField();

}  // namespace assetgen
