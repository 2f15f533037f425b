#include "room_thickwalls.hpp"

#include <glm/geometric.hpp>

namespace assetgen {

namespace {

// Patches of uvmap.DDS (u0, v0, u1, v1): inside one cell of its 1/16 grid, away from the eyes,
// nostrils and mouth, so each reads as one surface.
constexpr float kCheek[4] = {0.5255f, 0.3918f, 0.5541f, 0.4300f};  // light skin
constexpr float kEar[4] = {0.7520f, 0.5050f, 0.7620f, 0.5450f};    // pink, inside the +X ear
constexpr float kFur[4] = {0.0100f, 0.5100f, 0.0550f, 0.5550f};    // the back of the head

}  // namespace

Mesh makeBoxesMesh(const RoomBox* boxes, size_t count, const char* object) {
    Mesh m;
    m.object = object;
    m.smooth = false;
    // Normals 0..5: +x, -x, +y, -y, +z, -z. UVs: 4 corners per patch, in RoomSurface's order.
    for (int k = 0; k < 3; ++k)
        for (float s : {1.0f, -1.0f}) {
            glm::vec3 n(0);
            n[k] = s;
            m.normals.push_back(n);
        }
    for (const float* patch : {kCheek, kEar, kFur})
        for (int c = 0; c < 4; ++c)  // (0,0), (1,0), (1,1), (0,1): the quad's order below
            m.uvs.push_back({patch[(c == 1 || c == 2) ? 2 : 0], patch[c >= 2 ? 3 : 1]});

    // Each face's texture axes: u across and v up on the walls' sides, u along x and v along z
    // on tops and bottoms.
    const int uAxis[3] = {2, 0, 0}, vAxis[3] = {1, 2, 1};
    for (size_t b = 0; b < count; ++b) {
        const RoomBox& box = boxes[b];
        const uint32_t base = uint32_t(m.positions.size());
        for (int c = 0; c < 8; ++c)  // corner c has max x if bit 0, max y if bit 1, max z if bit 2
            m.positions.push_back({(c & 1 ? box.max : box.min)[0], (c & 2 ? box.max : box.min)[1],
                                   (c & 4 ? box.max : box.min)[2]});
        const uint32_t uvBase = 4 * uint32_t(box.surface);
        for (int k = 0; k < 3; ++k)
            for (int side = 0; side < 2; ++side) {
                const int U = uAxis[k], V = vAxis[k];
                glm::vec3 eu(0), ev(0);
                eu[U] = 1, ev[V] = 1;
                // Run u the way that makes (u, v) right-handed about the outward normal: then the
                // quad (0,0) (1,0) (1,1) (0,1) is counter-clockwise from outside and unmirrored.
                const bool flipU = glm::dot(glm::cross(eu, ev), m.normals[size_t(2 * k + side)]) < 0;
                auto corner = [&](int c) {
                    int u = (c == 1 || c == 2) ? 1 : 0, v = c >= 2 ? 1 : 0;
                    int bits = (side == 0 ? 1 : 0) << k;
                    bits |= (flipU ? 1 - u : u) << U;
                    bits |= v << V;
                    return Mesh::Corner{base + uint32_t(bits), uvBase + uint32_t(c), uint32_t(2 * k + side)};
                };
                m.triangles.push_back({corner(0), corner(1), corner(2)});
                m.triangles.push_back({corner(0), corner(2), corner(3)});
            }
    }
    return m;
}

Mesh makeRoomThickwalls() { return makeBoxesMesh(kRoomBoxes.data(), kRoomBoxes.size(), "RoomThickwalls"); }

Mesh makeShadowField() { return makeBoxesMesh(kFieldBoxes.data(), kFieldBoxes.size(), "ShadowField"); }

}  // namespace assetgen
