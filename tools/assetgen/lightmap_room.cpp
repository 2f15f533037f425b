#include "lightmap_room.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace assetgen {

namespace {

// A flat rectangle: corners origin, origin+u, origin+u+v, origin+v, counter-clockwise seen from the
// side cross(u, v) points to.
struct Quad {
    glm::vec3 origin, u, v;
};

constexpr float kInnerX = 4.0f, kInnerZ = 6.0f, kThick = 0.25f, kFloorY = -1.5f, kHeight = 3.0f;

void addRoom(std::vector<Quad>& quads) {
    const float X = kInnerX, Z = kInnerZ, T = kThick, y0 = kFloorY, H = kHeight, y1 = y0 + H;
    const glm::vec3 up(0, H, 0);
    // Floor, then the four inner wall faces (facing into the room).
    quads.push_back({{-X, y0, Z}, {2 * X, 0, 0}, {0, 0, -2 * Z}});
    quads.push_back({{-X, y0, -Z}, {2 * X, 0, 0}, up});
    quads.push_back({{X, y0, Z}, {-2 * X, 0, 0}, up});
    quads.push_back({{-X, y0, Z}, {0, 0, -2 * Z}, up});
    quads.push_back({{X, y0, -Z}, {0, 0, 2 * Z}, up});
    // Outer faces: the north and south walls run the full outer width, so the corners close.
    quads.push_back({{X + T, y0, -Z - T}, {-2 * (X + T), 0, 0}, up});
    quads.push_back({{-X - T, y0, Z + T}, {2 * (X + T), 0, 0}, up});
    quads.push_back({{-X - T, y0, -Z - T}, {0, 0, 2 * (Z + T)}, up});
    quads.push_back({{X + T, y0, Z + T}, {0, 0, -2 * (Z + T)}, up});
    // Wall tops, split the same way.
    auto top = [&](float x0, float x1, float z0, float z1) {
        quads.push_back({{x0, y1, z1}, {x1 - x0, 0, 0}, {0, 0, z0 - z1}});
    };
    top(-X - T, X + T, -Z - T, -Z);
    top(-X - T, X + T, Z, Z + T);
    top(-X - T, -X, -Z, Z);
    top(X, X + T, -Z, Z);
}

// A box turned by `yawDegrees` about Y, without its bottom face (it stands on something).
void addBox(std::vector<Quad>& quads, glm::vec3 centre, glm::vec3 half, float yawDegrees) {
    const float a = yawDegrees * 3.14159265f / 180.0f;
    const glm::vec3 ex(std::cos(a), 0, -std::sin(a)), ey(0, 1, 0), ez(std::sin(a), 0, std::cos(a));
    // Per face: outward normal, its half extent, and V's axis; U = cross(V, n) makes cross(U, V) = n.
    struct Face {
        glm::vec3 n;
        float depth;
        glm::vec3 v;
        float vHalf;
        float uHalf;
    };
    const Face faces[5] = {{ex, half.x, ey, half.y, half.z},  {-ex, half.x, ey, half.y, half.z},
                           {ez, half.z, ey, half.y, half.x},  {-ez, half.z, ey, half.y, half.x},
                           {ey, half.y, -ez, half.z, half.x}};
    for (const Face& f : faces) {
        glm::vec3 u = glm::cross(f.v, f.n) * (2 * f.uHalf), v = f.v * (2 * f.vHalf);
        quads.push_back({centre + f.n * f.depth - 0.5f * u - 0.5f * v, u, v});
    }
}

struct Placement {
    int w = 0, h = 0;     // texels
    bool turned = false;  // the quad's u runs along the atlas' v
    int x = 0, y = 0;     // bottom-left texel
};

// Shelf packing, tallest first, at `density` texels per unit; false when the charts do not fit.
bool pack(const std::vector<Quad>& quads, float density, std::vector<Placement>& out) {
    const int R = kRoomAtlasSize, M = kRoomAtlasMargin;
    out.assign(quads.size(), Placement{});
    std::vector<size_t> order(quads.size());
    for (size_t i = 0; i < quads.size(); ++i) {
        Placement& p = out[i];
        int lu = std::max(1, int(std::ceil(glm::length(quads[i].u) * density - 1e-3f)));
        int lv = std::max(1, int(std::ceil(glm::length(quads[i].v) * density - 1e-3f)));
        p.turned = lv > lu;  // lying down packs shelves tighter
        p.w = p.turned ? lv : lu, p.h = p.turned ? lu : lv;
        order[i] = i;
    }
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return out[a].h != out[b].h ? out[a].h > out[b].h : out[a].w > out[b].w;
    });
    int x = M, y = M, shelf = 0;
    for (size_t i : order) {
        Placement& p = out[i];
        if (x + p.w + M > R) x = M, y += shelf + M, shelf = 0;
        if (p.w + 2 * M > R || y + p.h + M > R) return false;
        p.x = x, p.y = y;
        x += p.w + M, shelf = std::max(shelf, p.h);
    }
    return true;
}

}  // namespace

Mesh makeLightmapRoom() {
    std::vector<Quad> quads;
    addRoom(quads);
    addBox(quads, {-1.6f, 0.0f, -2.5f}, {0.3f, 1.5f, 0.3f}, 0);       // pillars, floor to wall top
    addBox(quads, {1.6f, 0.0f, -2.5f}, {0.3f, 1.5f, 0.3f}, 0);
    addBox(quads, {1.6f, -1.0f, 2.0f}, {0.5f, 0.5f, 0.5f}, 20);       // a crate
    addBox(quads, {1.55f, -0.3f, 2.0f}, {0.2f, 0.2f, 0.2f}, 55);      // a small one on top of it
    addBox(quads, {-2.3f, -0.9f, 0.8f}, {0.6f, 0.6f, 0.45f}, -15);    // a taller crate
    addBox(quads, {3.3f, -1.3f, -4.0f}, {0.5f, 0.2f, 1.2f}, 0);       // a bench by the east wall

    // The largest density that still fits (bisection: the fit is monotonic in the density).
    std::vector<Placement> placed;
    float lo = 1, hi = 256;
    for (int i = 0; i < 40; ++i) {
        float mid = 0.5f * (lo + hi);
        (pack(quads, mid, placed) ? lo : hi) = mid;
    }
    pack(quads, lo, placed);

    Mesh m;
    m.object = "LightmapRoom";
    m.smooth = false;
    const float R = float(kRoomAtlasSize);
    for (size_t i = 0; i < quads.size(); ++i) {
        const Quad& q = quads[i];
        const Placement& p = placed[i];
        const uint32_t base = uint32_t(m.positions.size()), n = uint32_t(m.normals.size());
        m.positions.push_back(q.origin);
        m.positions.push_back(q.origin + q.u);
        m.positions.push_back(q.origin + q.u + q.v);
        m.positions.push_back(q.origin + q.v);
        m.normals.push_back(glm::normalize(glm::cross(q.u, q.v)));
        // Quad coordinates (a along u, b along v) to texels; a turned chart is rotated, not mirrored.
        const float ab[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (const auto& c : ab) {
            float tx = p.turned ? float(p.x) + (1 - c[1]) * float(p.w) : float(p.x) + c[0] * float(p.w);
            float ty = p.turned ? float(p.y) + c[0] * float(p.h) : float(p.y) + c[1] * float(p.h);
            m.uvs.push_back({tx / R, ty / R});
        }
        m.triangles.push_back({Mesh::Corner{base, base, n}, {base + 1, base + 1, n}, {base + 2, base + 2, n}});
        m.triangles.push_back({Mesh::Corner{base, base, n}, {base + 2, base + 2, n}, {base + 3, base + 3, n}});
    }
    return m;
}

}  // namespace assetgen
