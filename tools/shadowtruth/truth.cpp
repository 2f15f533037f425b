#include "truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "common/controls.hpp"
#include "tools/lightmapbaker/bvh.hpp"

namespace shadowtruth {

namespace {

struct Sample {
    bool surface = false;  // a lit-facing surface point (else sky or turned away from the light)
    float depth = 0;       // along the camera ray
    glm::vec3 normal{0.0f}, point{0.0f};
    bool shadowed = false, penumbra = false;
};

// Any of 8 rays on the rim of a cone of half-angle `radians` around `axis` (as long as the way to
// the light: tMax 1 for a lamp at origin + axis, unbounded for a sun) disagrees with `centre`.
bool rimDisagrees(const lightmap::Bvh& bvh, glm::vec3 origin, glm::vec3 axis, float radians, bool centre,
                  float tMax) {
    const glm::vec3 w = glm::normalize(axis);
    glm::vec3 u = glm::normalize(glm::cross(w, std::abs(w.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    glm::vec3 v = glm::cross(w, u);
    for (int i = 0; i < 8; ++i) {
        float a = float(i) * 0.785398163f;
        lightmap::Ray r;
        r.origin = origin;
        r.direction = axis + std::tan(radians) * glm::length(axis) * (std::cos(a) * u + std::sin(a) * v);
        r.tMax = tMax;
        if (bvh.occluded(r) != centre) return true;
    }
    return false;
}

}  // namespace

bool cameraFor(const std::string& pose, int width, int height, float farPlane, glm::mat4& view,
               glm::mat4& projection) {
    ogl::Controls c;
    c.farPlane = farPlane;
    if (!c.setPose(pose)) return false;
    ogl::InputState in;
    in.width = width, in.height = height;
    c.update(in);
    view = c.viewMatrix(), projection = c.projectionMatrix();
    return true;
}

Result compare(const Setup& setup, const ogl::Image& visibility, ogl::Image* mask) {
    const int W = setup.width, H = setup.height;
    lightmap::Bvh bvh(setup.corners);
    const glm::vec3 L = glm::normalize(setup.lightInvDir);
    const glm::mat4 inverse = glm::inverse(setup.projection * setup.view);
    const float penumbra = glm::radians(setup.penumbraDegrees);
    std::vector<Sample> samples(size_t(W) * size_t(H));

    // Rows in parallel; each pixel's rays are its own, so the result does not depend on the split.
    auto trace = [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = 0; x < W; ++x) {
                // The pixel's centre; the picture's rows run top-down, GL's bottom-up.
                glm::vec2 ndc((float(x) + 0.5f) / float(W) * 2 - 1, 1 - (float(y) + 0.5f) / float(H) * 2);
                glm::vec4 a = inverse * glm::vec4(ndc, -1, 1), b = inverse * glm::vec4(ndc, 1, 1);
                lightmap::Ray ray;
                ray.origin = glm::vec3(a) / a.w;
                ray.direction = glm::vec3(b) / b.w - ray.origin;
                ray.tMax = 1.0f;  // up to the far plane
                lightmap::Hit hit;
                Sample& s = samples[size_t(y) * size_t(W) + size_t(x)];
                if (!bvh.closestHit(ray, hit)) continue;
                const glm::vec3* t = &setup.corners[size_t(hit.triangle) * 3];
                glm::vec3 n = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
                if (glm::dot(n, ray.direction) > 0) n = -n;  // the side the camera sees
                s.depth = hit.t * glm::length(ray.direction);
                s.normal = n;
                s.point = ray.origin + hit.t * ray.direction;
                // Towards the light: the sun's direction, or the way to the lamp (a segment, tMax 1).
                const glm::vec3 toLight = setup.pointLight ? setup.lightPos - s.point : L;
                const float lightT = setup.pointLight ? 1.0f : std::numeric_limits<float>::infinity();
                if (glm::dot(n, glm::normalize(toLight)) <= 0.05f) continue;  // turned away, or grazing
                s.surface = true;
                // Off the surface by a hair that grows with distance (float precision of the hit).
                glm::vec3 p = s.point + n * (1e-3f + 1e-5f * s.depth);
                lightmap::Ray shadow;
                shadow.origin = p, shadow.direction = toLight - (setup.pointLight ? p - s.point : glm::vec3(0.0f));
                shadow.tMax = lightT;
                s.shadowed = bvh.occluded(shadow);
                // The penumbra band: where a light of angular radius `penumbra` would be partly
                // hidden. A filtered shadow map is a soft shadow of about that kind; inside the
                // band it is neither right nor wrong against a hard truth, so it is not compared.
                if (penumbra > 0) s.penumbra = rimDisagrees(bvh, p, shadow.direction, penumbra, s.shadowed, lightT);
            }
    };
    const int threads = int(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(trace, H * i / threads, H * (i + 1) / threads);
    for (std::thread& t : pool) t.join();

    Result r;
    if (mask) *mask = ogl::Image{W, H, std::vector<uint8_t>(size_t(W) * size_t(H) * 3, 0)};
    const bool region = setup.regionLo.x <= setup.regionHi.x;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const Sample& s = samples[size_t(y) * size_t(W) + size_t(x)];
            if (!s.surface) continue;
            if (region && (s.point.x < setup.regionLo.x || s.point.x > setup.regionHi.x ||
                           s.point.z < setup.regionLo.y || s.point.z > setup.regionHi.y))
                continue;
            // A silhouette or a crease: a neighbour shows another surface (sky, another depth,
            // another face), and rasterisation may give this pixel to either.
            bool edge = false;
            for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
                const Sample& o = samples[size_t(ny) * size_t(W) + size_t(nx)];
                if (o.depth == 0 || std::abs(o.depth - s.depth) > 0.02f * s.depth ||
                    glm::dot(o.normal, s.normal) < 0.99f)
                    edge = true;
            }
            uint8_t* m = mask ? &mask->rgb[(size_t(y) * size_t(W) + size_t(x)) * 3] : nullptr;
            if (edge) {
                r.edges++;
                continue;
            }
            if (s.penumbra) {
                r.penumbra++;
                if (m) m[0] = m[1] = m[2] = 128;
                continue;
            }
            const bool rendered = visibility.at(x, y)[0] < 0.6 * 255;
            r.counted++;
            r.truthShadowed += s.shadowed;
            if (m) m[0] = m[1] = m[2] = s.shadowed ? 64 : 255;
            if (rendered != s.shadowed) {
                r.disagreeing++;
                if (m) m[0] = 255, m[1] = m[2] = 0;
            }
        }
    return r;
}

}  // namespace shadowtruth
