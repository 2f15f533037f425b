#include "cylinder.hpp"

#include <cmath>

namespace assetgen {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kHalfHeight = 1.5f;

}  // namespace

Mesh makeCylinder() {
    Mesh m;
    m.object = "Cylinder";
    m.mtllib = "cylinder.mtl";
    m.material = "Bricks";
    m.smooth = true;
    const uint32_t S = kCylinderSegments, R = kCylinderRings;

    // Side: (R+1) rings of S positions; S+1 UV columns, the last repeating the first at u = wrap
    // (the seam), and one normal per column of positions.
    for (uint32_t i = 0; i <= R; ++i) {
        float y = -kHalfHeight + 2 * kHalfHeight * float(i) / float(R);
        for (uint32_t j = 0; j < S; ++j) {
            float angle = 2 * kPi * float(j) / float(S);
            m.positions.push_back({std::sin(angle), y, std::cos(angle)});
        }
    }
    for (uint32_t j = 0; j < S; ++j) {
        float angle = 2 * kPi * float(j) / float(S);
        m.normals.push_back({std::sin(angle), 0, std::cos(angle)});
    }
    for (uint32_t i = 0; i <= R; ++i)
        for (uint32_t j = 0; j <= S; ++j)
            m.uvs.push_back({kCylinderWrapU * float(j) / float(S), kCylinderWrapV * float(i) / float(R)});
    auto side = [&](uint32_t j, uint32_t i) {
        return Mesh::Corner{i * S + j % S, i * (S + 1) + j, j % S};
    };
    for (uint32_t i = 0; i < R; ++i)
        for (uint32_t j = 0; j < S; ++j) {
            // Around then up is right-handed about the outward normal: CCW from outside.
            m.triangles.push_back({side(j, i), side(j + 1, i), side(j + 1, i + 1)});
            m.triangles.push_back({side(j, i), side(j + 1, i + 1), side(j, i + 1)});
        }

    // Caps: the rims reuse the side's end rings, each cap adds its centre, normal and UVs.
    // Planar UVs at the side's scale: u along +X, and v along -Z on top, +Z below, so that
    // T x B = N on both (unmirrored from outside).
    const float uPerUnit = kCylinderWrapU / (2 * kPi), vPerUnit = kCylinderWrapV / (2 * kHalfHeight);
    for (int top = 0; top < 2; ++top) {
        const float y = top ? kHalfHeight : -kHalfHeight, vSign = top ? -1.0f : 1.0f;
        const uint32_t ring = top ? R * S : 0;
        const uint32_t centre = uint32_t(m.positions.size()), normal = uint32_t(m.normals.size());
        const uint32_t uvBase = uint32_t(m.uvs.size());
        m.positions.push_back({0, y, 0});
        m.normals.push_back({0, top ? 1.0f : -1.0f, 0});
        m.uvs.push_back({0.5f, 0.5f});
        for (uint32_t j = 0; j < S; ++j) {
            glm::vec3 p = m.positions[ring + j];
            m.uvs.push_back({0.5f + uPerUnit * p.x, 0.5f + vSign * vPerUnit * p.z});
        }
        Mesh::Corner c{centre, uvBase, normal};
        for (uint32_t j = 0; j < S; ++j) {
            uint32_t k = (j + 1) % S;
            Mesh::Corner a{ring + j, uvBase + 1 + j, normal}, b{ring + k, uvBase + 1 + k, normal};
            if (top) m.triangles.push_back({c, a, b});  // seen from above (+Y), increasing angle is CCW
            else m.triangles.push_back({c, b, a});
        }
    }
    return m;
}

std::string cylinderMaterialFile() {
    return "# ogl-tutorials assetgen MTL File: 'cylinder.obj'\n"
           "# generated at build time by tools/assetgen; do not edit\n"
           "newmtl Bricks\n"
           "Ns 96.078431\n"
           "Ka 0.000000 0.000000 0.000000\n"
           "Kd 0.640000 0.640000 0.640000\n"
           "Ks 0.500000 0.500000 0.500000\n"
           "Ni 1.000000\n"
           "d 1.000000\n"
           "illum 2\n"
           "map_Kd diffuse.DDS\n"
           "map_Bump normal.bmp\n"
           "map_Ks specular.DDS\n";
}

}  // namespace assetgen
