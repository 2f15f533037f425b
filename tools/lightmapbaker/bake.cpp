#include "bake.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include <glm/geometric.hpp>

#include "common/objloader.hpp"
#include "tools/assetgen/writers.hpp"

namespace lightmap {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kRayOffset = 1e-3f;  // along the normal, against self-intersection (scene units)

uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Uniform in [0, 1): the top 24 bits, so the float is exact and never rounds up to 1.
float uniform(uint64_t& state) { return float(splitmix64(state) >> 40) * (1.0f / 16777216.0f); }

float radicalInverse2(uint32_t i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x55555555u) << 1) | ((i & 0xAAAAAAAAu) >> 1);
    i = ((i & 0x33333333u) << 2) | ((i & 0xCCCCCCCCu) >> 2);
    i = ((i & 0x0F0F0F0Fu) << 4) | ((i & 0xF0F0F0F0u) >> 4);
    i = ((i & 0x00FF00FFu) << 8) | ((i & 0xFF00FF00u) >> 8);
    return float(i >> 8) * (1.0f / 16777216.0f);
}

// Point i of n of a Hammersley set shifted by `shift` (mod 1): stratified, and unbiased because the
// shift is uniform (Cranley–Patterson rotation).
glm::vec2 sample2D(uint32_t i, uint32_t n, glm::vec2 shift) {
    glm::vec2 p((float(i) + 0.5f) / float(n), radicalInverse2(i));
    p += shift;
    p -= glm::floor(p);
    return glm::min(p, glm::vec2(0.99999994f));
}

// An orthonormal basis around unit n (Duff et al. 2017, no branch on a threshold).
void basis(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z), c = n.x * n.y * a;
    t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
    b = {c, sign + n.y * n.y * a, -n.y};
}

glm::vec3 cosineDirection(glm::vec3 n, glm::vec2 u) {
    glm::vec3 t, b;
    basis(n, t, b);
    const float r = std::sqrt(u.x), phi = 2 * kPi * u.y;
    return glm::normalize(t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + n * std::sqrt(std::max(0.0f, 1 - u.x)));
}

// Uniform in the cone of half-angle `radius` around unit axis w.
glm::vec3 coneDirection(glm::vec3 w, float radius, glm::vec2 u) {
    glm::vec3 t, b;
    basis(w, t, b);
    const float cosTheta = 1 - u.x * (1 - std::cos(radius));
    const float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta)), phi = 2 * kPi * u.y;
    return glm::normalize(t * (sinTheta * std::cos(phi)) + b * (sinTheta * std::sin(phi)) + w * cosTheta);
}

glm::vec2 shift(uint64_t& state) { return {uniform(state), uniform(state)}; }

// Closest point of triangle (a, b, c) to p in 2D, as barycentric weights.
glm::vec3 closestBarycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
    auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
    const float area = cross(b - a, c - a);
    glm::vec3 w(cross(b - p, c - p) / area, cross(c - p, a - p) / area, 0.0f);
    w.z = 1 - w.x - w.y;
    if (w.x >= 0 && w.y >= 0 && w.z >= 0) return w;
    // Outside: the nearest point of the three edges.
    const glm::vec2 corners[3] = {a, b, c};
    float best = std::numeric_limits<float>::infinity();
    glm::vec3 out(1, 0, 0);
    for (int e = 0; e < 3; ++e) {
        glm::vec2 s = corners[e], d = corners[(e + 1) % 3] - s;
        float len2 = glm::dot(d, d);
        float t = len2 > 0 ? std::clamp(glm::dot(p - s, d) / len2, 0.0f, 1.0f) : 0.0f;
        glm::vec2 q = s + t * d;
        float dist = glm::dot(p - q, p - q);
        if (dist < best) {
            best = dist;
            out = glm::vec3(0);
            out[e] = 1 - t, out[(e + 1) % 3] = t;
        }
    }
    return out;
}

}  // namespace

bool loadMesh(const std::string& path, Mesh& mesh, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return error = "cannot read " + path + ": no such file or not readable", false;
    std::ostringstream text;
    text << in.rdbuf();
    Mesh m;
    if (!ogl::parseOBJ(text.str(), path, m.positions, m.uvs, m.normals, error)) return false;
    mesh = std::move(m);
    return true;
}

Coverage rasterize(const Mesh& mesh, int size) {
    Coverage cov;
    cov.size = size;
    const size_t texels = size_t(size) * size_t(size);
    cov.triangle.assign(texels, -1);
    cov.position.assign(texels, glm::vec3(0));
    cov.normal.assign(texels, glm::vec3(0));
    std::vector<float> score(texels, -std::numeric_limits<float>::infinity());
    const float S = float(size);
    for (size_t tri = 0; tri < mesh.triangleCount(); ++tri) {
        glm::vec2 uv[3];
        for (int k = 0; k < 3; ++k) uv[k] = mesh.uvs[3 * tri + k] * S;
        const float area = (uv[1].x - uv[0].x) * (uv[2].y - uv[0].y) - (uv[1].y - uv[0].y) * (uv[2].x - uv[0].x);
        if (!(std::fabs(area) > 1e-9f)) continue;  // no footprint (or NaN UVs)
        // Edge lines as unit normals pointing inside: inside(p) = dot(n, p) + d >= 0.
        glm::vec2 en[3];
        float ed[3];
        for (int e = 0; e < 3; ++e) {
            glm::vec2 d = uv[(e + 1) % 3] - uv[e];
            glm::vec2 n = glm::vec2(-d.y, d.x) * (area > 0 ? 1.0f : -1.0f);
            float len = glm::length(n);
            n = len > 0 ? n / len : glm::vec2(0);
            en[e] = n, ed[e] = -glm::dot(n, uv[e]);
        }
        glm::vec3 geo = glm::cross(mesh.positions[3 * tri + 1] - mesh.positions[3 * tri],
                                   mesh.positions[3 * tri + 2] - mesh.positions[3 * tri]);
        if (!(glm::length(geo) > 0)) continue;
        geo = glm::normalize(geo);
        // Face the way the file's normals do (an OBJ may wind either way).
        glm::vec3 fileNormal = mesh.normals[3 * tri] + mesh.normals[3 * tri + 1] + mesh.normals[3 * tri + 2];
        if (glm::dot(geo, fileNormal) < 0) geo = -geo;

        glm::vec2 lo = glm::min(uv[0], glm::min(uv[1], uv[2])), hi = glm::max(uv[0], glm::max(uv[1], uv[2]));
        int x0 = std::max(0, int(std::ceil(lo.x - 1))), x1 = std::min(size - 1, int(std::floor(hi.x)));
        int y0 = std::max(0, int(std::ceil(lo.y - 1))), y1 = std::min(size - 1, int(std::floor(hi.y)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
                float inside = std::numeric_limits<float>::infinity();
                bool overlaps = true;
                for (int e = 0; e < 3; ++e) {
                    float dist = glm::dot(en[e], c) + ed[e];
                    // The square reaches dist + (|nx| + |ny|) / 2 at its best corner; touching counts.
                    overlaps = overlaps && dist + 0.5f * (std::fabs(en[e].x) + std::fabs(en[e].y)) >= -1e-4f;
                    inside = std::min(inside, dist);
                }
                const size_t i = size_t(y) * size_t(size) + size_t(x);
                if (!overlaps || !(inside > score[i])) continue;
                score[i] = inside;
                cov.triangle[i] = int32_t(tri);
                glm::vec3 w = closestBarycentric(c, uv[0], uv[1], uv[2]);
                cov.position[i] = w.x * mesh.positions[3 * tri] + w.y * mesh.positions[3 * tri + 1] +
                                  w.z * mesh.positions[3 * tri + 2];
                cov.normal[i] = geo;
            }
    }
    return cov;
}

float ambientOcclusion(const Bvh& bvh, glm::vec3 p, glm::vec3 n, int samples, float distance, uint64_t seed) {
    uint64_t state = seed;
    const glm::vec2 s = shift(state);
    int open = 0;
    for (int i = 0; i < samples; ++i) {
        Ray ray{p + n * kRayOffset, cosineDirection(n, sample2D(uint32_t(i), uint32_t(samples), s)), 0.0f, distance};
        open += !bvh.occluded(ray);
    }
    return samples > 0 ? float(open) / float(samples) : 1.0f;
}

glm::vec3 TexelPatch::at(glm::vec2 offset) const {
    if (!spread) return point;
    glm::vec3 w = closestBarycentric(centre + offset, uv[0], uv[1], uv[2]);
    return w.x * corner[0] + w.y * corner[1] + w.z * corner[2];
}

TexelPatch texelPatch(const Mesh& mesh, const Coverage& coverage, int x, int y) {
    const size_t i = size_t(y) * size_t(coverage.size) + size_t(x);
    TexelPatch patch;
    patch.normal = coverage.normal[i], patch.point = coverage.position[i];
    const int32_t tri = coverage.triangle[i];
    if (tri < 0) return patch;
    patch.spread = true;
    patch.centre = glm::vec2(float(x) + 0.5f, float(y) + 0.5f);
    for (int k = 0; k < 3; ++k) {
        patch.uv[k] = mesh.uvs[3 * size_t(tri) + size_t(k)] * float(coverage.size);
        patch.corner[k] = mesh.positions[3 * size_t(tri) + size_t(k)];
    }
    return patch;
}

TexelEstimate shadeTexel(const Bvh& bvh, const Lights& L, const TexelPatch& patch, int samples, uint64_t seed) {
    TexelEstimate est;
    uint64_t state = seed;
    const glm::vec3 n = patch.normal;
    const glm::vec3 sunAxis = glm::normalize(L.sunDirection);

    est.countA = samples / 2, est.countB = samples - samples / 2;
    for (int half = 0; half < 2; ++half) {
        const int count = half == 0 ? est.countA : est.countB;
        // Each half and each integral gets its own random shift: the halves are independent estimates.
        const glm::vec2 spotShift = shift(state), aoShift = shift(state), sunShift = shift(state),
                        lampShift = shift(state);
        glm::vec3 sum(0.0f);
        for (int i = 0; i < count; ++i) {
            const uint32_t k = uint32_t(i), m = uint32_t(count);
            const glm::vec3 origin = patch.at(sample2D(k, m, spotShift) - 0.5f) + n * kRayOffset;
            glm::vec3 e(0.0f);
            Ray ao{origin, cosineDirection(n, sample2D(k, m, aoShift)), 0.0f, L.aoDistance};
            if (!bvh.occluded(ao)) e += L.skyColor;

            glm::vec3 sun = coneDirection(sunAxis, L.sunRadius, sample2D(k, m, sunShift));
            float cosSun = glm::dot(n, sun);
            if (cosSun > 0 && !bvh.occluded(Ray{origin, sun})) e += L.sunColor * cosSun;

            // A point on the lamp's disc facing the receiver: uniform in area, so the sphere's soft shadow.
            glm::vec3 toLamp = L.lampPosition - origin, lampT, lampB;
            basis(glm::length(toLamp) > 0 ? glm::normalize(toLamp) : n, lampT, lampB);
            glm::vec2 u = sample2D(k, m, lampShift);
            float r = L.lampRadius * std::sqrt(u.x), phi = 2 * kPi * u.y;
            glm::vec3 l = toLamp + lampT * (r * std::cos(phi)) + lampB * (r * std::sin(phi));
            float d2 = glm::dot(l, l);
            float cosLamp = d2 > 0 ? glm::dot(n, l) / std::sqrt(d2) : 0.0f;
            if (cosLamp > 0 && !bvh.occluded(Ray{origin, l, 0.0f, 0.999f}))
                e += L.lampIntensity * (cosLamp / std::max(d2, L.lampRadius * L.lampRadius));
            sum += e * L.albedo;
        }
        (half == 0 ? est.halfA : est.halfB) = count > 0 ? sum / float(count) : glm::vec3(0.0f);
    }
    est.radiance = samples > 0 ? (est.halfA * float(est.countA) + est.halfB * float(est.countB)) / float(samples)
                               : glm::vec3(0.0f);
    return est;
}

TexelEstimate shadeTexel(const Bvh& bvh, const Lights& lights, glm::vec3 p, glm::vec3 n, int samples, uint64_t seed) {
    TexelPatch patch;
    patch.point = p, patch.normal = n;
    return shadeTexel(bvh, lights, patch, samples, seed);
}

float toDisplay(float linear) {
    return std::pow(1.0f - std::exp(-std::max(0.0f, linear)), 1.0f / 2.2f);
}

Lightmap bake(const Mesh& mesh, const Settings& settings, const std::function<void(int, int)>& progress) {
    const int size = settings.size;
    const Coverage cov = rasterize(mesh, size);
    const Bvh bvh(mesh.positions);
    Lightmap map;
    map.size = size;
    const size_t texels = size_t(size) * size_t(size);
    map.radiance.assign(texels, glm::vec3(0));
    map.filled.assign(texels, 0);
    std::vector<double> error2(texels, 0.0);  // squared standard error of each texel's display value

    const auto start = std::chrono::steady_clock::now();
    std::atomic<int> nextRow{0}, rowsDone{0};
    auto work = [&]() {
        for (int y; (y = nextRow.fetch_add(1)) < size;) {
            for (int x = 0; x < size; ++x) {
                const size_t i = size_t(y) * size_t(size) + size_t(x);
                if (cov.triangle[i] < 0) continue;
                uint64_t stream = (uint64_t(settings.seed) << 32) ^ uint64_t(i);  // one stream per texel
                const uint64_t seed = splitmix64(stream);
                TexelEstimate est = shadeTexel(bvh, settings.lights, texelPatch(mesh, cov, x, y), settings.samples, seed);
                map.radiance[i] = est.radiance;
                map.filled[i] = 1;
                const glm::vec3 luma(0.2126f, 0.7152f, 0.0722f);
                double diff = double(toDisplay(glm::dot(est.halfA, luma))) - double(toDisplay(glm::dot(est.halfB, luma)));
                double scale = std::sqrt(double(est.countA) * double(est.countB)) / double(settings.samples);
                error2[i] = diff * diff * scale * scale;
            }
            int done = rowsDone.fetch_add(1) + 1;
            if (progress) progress(done, size);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, settings.threads); ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    map.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    double sum = 0;
    for (size_t i = 0; i < texels; ++i)
        if (map.filled[i]) ++map.covered, sum += error2[i];
    map.noise = map.covered ? 255.0 * std::sqrt(sum / double(map.covered)) : 0.0;
    dilate(map.radiance, map.filled, size, size, settings.dilation);
    return map;
}

void dilate(std::vector<glm::vec3>& texels, std::vector<uint8_t>& filled, int width, int height, int passes) {
    std::vector<uint8_t> before;
    for (int pass = 0; pass < passes; ++pass) {
        before = filled;
        bool grew = false;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const size_t i = size_t(y) * size_t(width) + size_t(x);
                if (before[i]) continue;
                glm::vec3 sum(0.0f);
                int n = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                        const size_t j = size_t(ny) * size_t(width) + size_t(nx);
                        if (before[j]) sum += texels[j], ++n;
                    }
                if (n) texels[i] = sum / float(n), filled[i] = 2, grew = true;
            }
        if (!grew) break;
    }
}

std::vector<uint8_t> displayRGBA(const Lightmap& map) {
    const int size = map.size;
    std::vector<uint8_t> rgba(size_t(size) * size_t(size) * 4, 0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size_t(size) + size_t(x);
            uint8_t* out = &rgba[(size_t(size - 1 - y) * size_t(size) + size_t(x)) * 4];  // v up -> rows down
            for (int c = 0; c < 3; ++c)
                out[c] = map.filled[i] ? uint8_t(std::lround(255.0f * toDisplay(map.radiance[i][c]))) : 0;
            out[3] = 255;
        }
    return rgba;
}

std::vector<uint8_t> encodeLightmapDDS(const Lightmap& map, uint32_t* mipCount) {
    const std::vector<uint8_t> rgba = displayRGBA(map);
    assetgen::Canvas canvas(map.size, map.size);
    for (int y = 0; y < map.size; ++y)
        for (int x = 0; x < map.size; ++x) {
            const uint8_t* p = &rgba[(size_t(y) * size_t(map.size) + size_t(x)) * 4];
            canvas.set(x, y, assetgen::Color{p[0], p[1], p[2], 255});
        }
    return assetgen::encodeDDS(canvas, assetgen::DxtFormat::DXT1, mipCount);
}

}  // namespace lightmap
