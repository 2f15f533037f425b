// cube.obj UV layout (fixed; tutorial05's array uses the same one). Every face maps the whole texture
// [0,1]^2, upright seen from outside: u = (dot(p,U)+1)/2, v = (dot(p,V)+1)/2 with
//
//   face   normal   U (u grows)   V (v grows)
//   +X     +X       -Z            +Y
//   -X     -X       +Z            +Y
//   +Z     +Z       +X            +Y
//   -Z     -Z       -X            +Y
//   +Y     +Y       +X            -Z
//   -Y     -Y       +X            +Z
//
// U x V = normal on every face, so the corners (0,0) (1,0) (1,1) (0,1) run counter-clockwise seen
// from outside. (u,v) = (0,0) is the bottom-left of the picture (OpenGL's convention).
#include "meshes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <glm/geometric.hpp>

namespace assetgen {

namespace {

constexpr float kPi = 3.14159265358979f;

// Cube corners in the order of Blender's default cube, as the tutorial's cube.obj lists them.
const glm::vec3 kCubeCorners[8] = {{1, -1, -1}, {1, -1, 1}, {-1, -1, 1}, {-1, -1, -1},
                                   {1, 1, -1},  {1, 1, 1},  {-1, 1, 1},  {-1, 1, -1}};

uint32_t cornerIndex(glm::vec3 p) {
    for (uint32_t i = 0; i < 8; ++i)
        if (kCubeCorners[i] == p) return i;
    return 0;
}

}  // namespace

Mesh makeCube() {
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                           {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                           {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
    Mesh m;
    m.object = "Cube";
    m.mtllib = "cube.mtl";
    m.material = "Material_ray.png";
    m.smooth = false;
    m.positions.assign(std::begin(kCubeCorners), std::end(kCubeCorners));
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const glm::vec2 st[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // matches m.uvs: uv = (st+1)/2
    for (uint32_t f = 0; f < 6; ++f) {
        m.normals.push_back(faces[f].n);
        Mesh::Corner c[4];
        for (uint32_t k = 0; k < 4; ++k)
            c[k] = {cornerIndex(faces[f].n + st[k].x * faces[f].u + st[k].y * faces[f].v), k, f};
        m.triangles.push_back({c[0], c[1], c[2]});
        m.triangles.push_back({c[0], c[2], c[3]});
    }
    return m;
}

std::string cubeMaterialFile() {
    return "# ogl-tutorials assetgen MTL File: 'cube.obj'\n"
           "# generated at build time by tools/assetgen; do not edit\n"
           "newmtl Material_ray.png\n"
           "Ns 96.078431\n"
           "Ka 0.000000 0.000000 0.000000\n"
           "Kd 0.640000 0.640000 0.640000\n"
           "Ks 0.500000 0.500000 0.500000\n"
           "Ni 1.000000\n"
           "d 1.000000\n"
           "illum 2\n"
           "map_Kd uvmap.DDS\n";
}

// ---- The head ------------------------------------------------------------------------------------

namespace {

// The skull is a sphere pushed in and out along its radius, then scaled per axis.
const glm::vec3 kHeadScale(0.80f, 0.88f, 0.76f);

glm::vec3 direction(float lon, float lat) {
    return {std::cos(lat) * std::sin(lon), std::sin(lat), std::cos(lat) * std::cos(lon)};
}

float wrapAngle(float a) {
    while (a > kPi) a -= 2 * kPi;
    while (a < -kPi) a += 2 * kPi;
    return a;
}

// A smooth bump in (longitude, latitude) around a centre, with separate widths.
float bump(float lon, float lat, float lon0, float lat0, float sLon, float sLat) {
    float dl = wrapAngle(lon - lon0) / sLon, dt = (lat - lat0) / sLat;
    return std::exp(-(dl * dl + dt * dt));
}

constexpr float kEyeLon = 0.38f, kEyeLat = 0.15f;

float headRadius(float lon, float lat) {
    float r = 1.0f;
    r += 0.34f * bump(lon, lat, 0.0f, -0.32f, 0.46f, 0.24f);  // muzzle
    r += 0.05f * bump(lon, lat, 0.0f, 0.10f, 0.12f, 0.20f);   // bridge between the eyes
    for (float side : {-1.0f, 1.0f}) {
        r -= 0.14f * bump(lon, lat, side * kEyeLon, kEyeLat, 0.20f, 0.17f);  // eye socket
        r += 0.09f * bump(lon, lat, side * kEyeLon, 0.42f, 0.30f, 0.10f);    // brow ridge
    }
    r += 0.06f * bump(lon, lat, kPi, 0.35f, 1.0f, 0.6f);  // rounder back of the skull
    return r;
}

glm::vec3 headPoint(float lon, float lat) { return kHeadScale * (headRadius(lon, lat) * direction(lon, lat)); }

// The head's UV projection, for any point (eyes and ears included).
glm::vec2 projectLonLat(glm::vec3 p) {
    glm::vec3 q = p / kHeadScale;
    return {std::atan2(q.x, q.z), std::atan2(q.y, std::sqrt(q.x * q.x + q.z * q.z))};
}

constexpr float kEyeRadius = 0.25f;
glm::vec3 eyeCentre(float side) {
    // Sunk a little into its socket along -Z, so it bulges forward.
    glm::vec3 s = headPoint(side * kEyeLon, kEyeLat);
    return s - glm::vec3(0, 0, 0.38f * kEyeRadius);
}

// The +X ear: a flattened, cupped ellipsoid in the frame (a outward, b up, c its face normal).
// Its sphere's poles sit on the thin axis, so the rim is the equator, as round as `segments` allows.
constexpr float kEarLon = 1.62f, kEarLat = 0.08f, kEarYaw = 0.35f;
const float kEarLength = 0.27f, kEarHeight = 0.26f, kEarThickness = 0.06f, kEarCup = 0.09f;
// (lon, lat) on the ear's sphere to its plane (x outward, y up, both in [-1,1]) and thin axis.
glm::vec3 earLocal(float lon, float lat) {
    glm::vec3 s = direction(lon, lat);
    return {s.x, -s.z, s.y};  // a quarter turn about x: orientation kept
}
glm::vec3 earPoint(float lon, float lat) {
    glm::vec3 e = earLocal(lon, lat);
    glm::vec3 a(std::cos(kEarYaw), 0, -std::sin(kEarYaw)), b(0, 1, 0), c = glm::cross(a, b);
    glm::vec3 root = headPoint(kEarLon, kEarLat);
    glm::vec3 centre = root + a * (0.55f * kEarLength);  // the inner part is buried in the skull
    float z = kEarThickness * e.z + kEarCup * (e.x * e.x + e.y * e.y);  // rim leans forward: a cupped face
    return centre + kEarLength * e.x * a + kEarHeight * e.y * b + z * c;
}

// Triangles with per-corner UVs over shared positions; normals come last, from the triangles.
struct Builder {
    std::vector<glm::vec3> positions;
    std::vector<std::array<uint32_t, 3>> tris;
    std::vector<std::array<glm::vec2, 3>> uvs;
};

// A latitude/longitude sphere (poles along its local Y, seam at longitude +-pi), wound CCW seen from
// outside for any orientation-preserving `place`; `mirrored` reverses the winding for a mirrored one.
// latitudeAt maps ring fraction [0,1] to latitude. UVs: the (lon,lat) grid itself when paramUV, else
// uv(lon, lat) when given, else the head projection of each corner's position.
struct Sphere {
    int segments = 16, rings = 8;
    std::function<float(float)> latitudeAt = [](float t) { return (t - 0.5f) * kPi; };
    std::function<glm::vec3(float, float)> place;
    std::function<glm::vec2(float, float)> uv;
    bool mirrored = false, paramUV = false;
};

void addSphere(Builder& b, const Sphere& s) {
    const uint32_t base = uint32_t(b.positions.size());
    // Position index of grid point (column j, ring i): ring 0 and ring `rings` are the poles.
    auto index = [&](int j, int i) -> uint32_t {
        if (i == 0) return base;
        if (i == s.rings) return base + 1 + uint32_t((s.rings - 1) * s.segments);
        return base + 1 + uint32_t((i - 1) * s.segments + j % s.segments);
    };
    auto lonAt = [&](int j) { return -kPi + 2 * kPi * float(j) / float(s.segments); };
    auto latAt = [&](int i) { return s.latitudeAt(float(i) / float(s.rings)); };
    b.positions.push_back(s.place(0, -kPi / 2));
    for (int i = 1; i < s.rings; ++i)
        for (int j = 0; j < s.segments; ++j) b.positions.push_back(s.place(lonAt(j), latAt(i)));
    b.positions.push_back(s.place(0, kPi / 2));

    auto uvAt = [&](int j, int i, int poleColumn) -> glm::vec2 {
        if (s.uv) return s.uv(i == 0 || i == s.rings ? 0.0f : lonAt(j), latAt(i));
        if (!s.paramUV) return headUV(projectLonLat(b.positions[index(j, i)]));
        if (i == 0 || i == s.rings)  // a pole: the middle of its triangle's column
            return {(float(poleColumn) + 0.5f) / float(s.segments), i == 0 ? 0.0f : 1.0f};
        return headUV({lonAt(j), latAt(i)});
    };
    auto add = [&](std::array<int, 2> p, std::array<int, 2> q, std::array<int, 2> r, int column) {
        std::array<uint32_t, 3> t = {index(p[0], p[1]), index(q[0], q[1]), index(r[0], r[1])};
        std::array<glm::vec2, 3> uv = {uvAt(p[0], p[1], column), uvAt(q[0], q[1], column), uvAt(r[0], r[1], column)};
        if (s.mirrored) std::swap(t[1], t[2]), std::swap(uv[1], uv[2]);
        b.tris.push_back(t);
        b.uvs.push_back(uv);
    };
    // Longitude then latitude is a right-handed pair around the outward normal: (j,i) (j+1,i) (j+1,i+1) is CCW.
    for (int i = 0; i < s.rings; ++i)
        for (int j = 0; j < s.segments; ++j) {
            // Next to a pole one of the two triangles would repeat the pole vertex: skip it.
            if (i != 0) add({j, i}, {j + 1, i}, {j + 1, i + 1}, j);
            if (i != s.rings - 1) add({j, i}, {j + 1, i + 1}, {j, i + 1}, j);
        }
}

// Shared UVs (deduplicated in first-use order), smooth area-weighted normals per position.
Mesh finish(const Builder& b, const std::string& name) {
    Mesh m;
    m.object = name;
    m.smooth = true;
    m.positions = b.positions;
    m.normals.assign(b.positions.size(), glm::vec3(0));
    for (const auto& t : b.tris) {
        // The cross product's length is twice the area: larger triangles weigh more.
        glm::vec3 n = glm::cross(b.positions[t[1]] - b.positions[t[0]], b.positions[t[2]] - b.positions[t[0]]);
        for (uint32_t v : t) m.normals[v] += n;
    }
    for (glm::vec3& n : m.normals) n = glm::normalize(n);
    std::map<std::pair<float, float>, uint32_t> uvIndex;
    for (size_t k = 0; k < b.tris.size(); ++k) {
        std::array<Mesh::Corner, 3> tri;
        for (int c = 0; c < 3; ++c) {
            glm::vec2 uv = glm::clamp(b.uvs[k][c], glm::vec2(0), glm::vec2(1));
            auto found = uvIndex.emplace(std::make_pair(uv.x, uv.y), uint32_t(m.uvs.size()));
            if (found.second) m.uvs.push_back(uv);
            tri[c] = {b.tris[k][c], found.first->second, b.tris[k][c]};
        }
        m.triangles.push_back(tri);
    }
    return m;
}

}  // namespace

glm::vec2 headUV(glm::vec2 lonLat) { return {0.5f + lonLat.x / (2 * kPi), 0.5f + lonLat.y / kPi}; }
glm::vec2 headLonLat(glm::vec2 uv) { return {(uv.x - 0.5f) * 2 * kPi, (uv.y - 0.5f) * kPi}; }

const HeadLayout& headLayout() {
    static const HeadLayout layout = [] {
        HeadLayout l;
        glm::vec3 e = eyeCentre(1);
        l.eye = projectLonLat(e);
        // The outline of the eyeball's visible part (outside the skull) as the projection sees it.
        l.eyeRadius = 0;
        for (int i = 0; i <= 32; ++i)
            for (int j = 0; j < 64; ++j) {
                glm::vec3 p = e + kEyeRadius * direction(2 * kPi * float(j) / 64, (float(i) / 32 - 0.5f) * kPi);
                glm::vec2 ll = projectLonLat(p);
                if (glm::length(p / kHeadScale) < headRadius(ll.x, ll.y)) continue;
                glm::vec2 d((ll.x - l.eye.x) * std::cos(l.eye.y), ll.y - l.eye.y);
                l.eyeRadius = std::max(l.eyeRadius, glm::length(d));
            }
        l.iris = projectLonLat(e + glm::vec3(0, 0, kEyeRadius));
        l.brow = {kEyeLon, 0.43f};
        l.muzzle = {0, -0.32f};
        // The ears' island: where the skull's projection lies under the ear anyway.
        l.ear = projectLonLat(earPoint(0, kPi / 2));
        l.earExtent = {0.20f, 0.22f};
        return l;
    }();
    return layout;
}

Mesh makeSuzanne() {
    Builder b;
    Sphere skull;
    skull.segments = 36, skull.rings = 26;
    // Rings closer together around the face's latitudes, where the features are.
    skull.latitudeAt = [](float t) {
        float s = 2 * t - 1;
        return s * (0.65f + 0.35f * s * s) * kPi / 2;
    };
    skull.place = headPoint;
    skull.paramUV = true;
    addSphere(b, skull);
    for (float side : {1.0f, -1.0f}) {
        Sphere eye;
        eye.segments = 12, eye.rings = 8;
        glm::vec3 c = eyeCentre(side);
        eye.place = [c](float lon, float lat) { return c + kEyeRadius * direction(lon, lat); };
        addSphere(b, eye);
    }
    for (float side : {1.0f, -1.0f}) {
        Sphere ear;
        ear.segments = 20, ear.rings = 6;
        ear.place = [side](float lon, float lat) {
            glm::vec3 p = earPoint(lon, lat);
            return glm::vec3(side * p.x, p.y, p.z);
        };
        // Front and back map the ear's plane onto its island in uvmap: the rim lands on the island's edge.
        ear.uv = [side](float lon, float lat) {
            glm::vec3 e = earLocal(lon, lat);
            const HeadLayout& l = headLayout();
            return headUV({side * (l.ear.x + e.x * l.earExtent.x), l.ear.y + e.y * l.earExtent.y});
        };
        ear.mirrored = side < 0;
        addSphere(b, ear);
    }
    // Centre the bounding box on the origin and make it 2.2 wide, ears included (UVs are already fixed).
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : b.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    glm::vec3 centre = (lo + hi) * 0.5f;
    centre.x = 0;  // symmetric already; keep the mirror plane exact
    const float scale = 2.2f / (hi.x - lo.x);
    for (glm::vec3& p : b.positions) p = (p - centre) * scale;
    return finish(b, "Suzanne");
}

}  // namespace assetgen
