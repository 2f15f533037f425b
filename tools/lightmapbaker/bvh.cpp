#include "bvh.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace lightmap {

namespace {

constexpr int kBins = 16;
constexpr uint32_t kMaxLeaf = 4;
constexpr int kMaxSahDepth = 64;
constexpr int kStackSize = kMaxSahDepth + 40;  // > the deepest tree build() makes

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};
    void grow(const glm::vec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
    void grow(const Box& b) { lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi); }
    float area() const {
        glm::vec3 e = hi - lo;
        return e.x < 0 ? 0.0f : e.x * e.y + e.y * e.z + e.z * e.x;
    }
};

// Entry distance of the ray into [lo, hi], or infinity when it misses within [tMin, tMax].
// tFar is widened by a few ulps so rounding never loses a box that a triangle inside it is hit in.
float slab(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& origin, const glm::vec3& inv, float tMin,
           float tMax) {
    glm::vec3 t0 = (lo - origin) * inv, t1 = (hi - origin) * inv;
    glm::vec3 near = glm::min(t0, t1), far = glm::max(t0, t1);
    float tNear = std::max(std::max(near.x, near.y), std::max(near.z, tMin));
    float tFar = std::min(std::min(far.x, far.y), std::min(far.z, tMax)) * 1.0000008f;
    return tNear <= tFar ? tNear : std::numeric_limits<float>::infinity();
}

// 1/d with zero components made huge but finite, so (lo - o) * inv is never 0 * inf = NaN.
glm::vec3 inverse(const glm::vec3& d) {
    glm::vec3 inv;
    for (int i = 0; i < 3; ++i) inv[i] = 1.0f / (d[i] != 0.0f ? d[i] : 1e-30f);
    return inv;
}

}  // namespace

bool intersectTriangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float& t) {
    const glm::vec3 e1 = b - a, e2 = c - a;
    const glm::vec3 p = glm::cross(ray.direction, e2);
    const float det = glm::dot(e1, p);
    if (std::fabs(det) < 1e-12f) return false;
    const float invDet = 1.0f / det;
    const glm::vec3 s = ray.origin - a;
    const float u = glm::dot(s, p) * invDet;
    if (u < 0.0f || u > 1.0f) return false;
    const glm::vec3 q = glm::cross(s, e1);
    const float v = glm::dot(ray.direction, q) * invDet;
    if (v < 0.0f || u + v > 1.0f) return false;
    const float hitT = glm::dot(e2, q) * invDet;
    if (!(hitT > ray.tMin && hitT < ray.tMax)) return false;
    t = hitT;
    return true;
}

Bvh::Bvh(std::vector<glm::vec3> corners) : corners_(std::move(corners)) {
    corners_.resize(corners_.size() / 3 * 3);
    const uint32_t n = uint32_t(corners_.size() / 3);
    order_.resize(n);
    std::vector<glm::vec3> centroids(n);
    for (uint32_t i = 0; i < n; ++i) {
        order_[i] = i;
        centroids[i] = (corners_[3 * i] + corners_[3 * i + 1] + corners_[3 * i + 2]) / 3.0f;
    }
    nodes_.reserve(n ? 2 * n : 1);
    nodes_.push_back(Node{});
    if (n) build(0, 0, n, centroids, 0);
}

// Fills node `index` with order_[begin, end) and splits it. The recursion depth is bounded: a split
// that SAH cannot make, or one past kMaxSahDepth, halves the range instead (so depth < kMaxSahDepth + 32).
void Bvh::build(uint32_t index, uint32_t begin, uint32_t end, const std::vector<glm::vec3>& centroids, int depth) {
    Box bounds, cbounds;
    for (uint32_t i = begin; i < end; ++i) {
        uint32_t t = order_[i];
        for (int k = 0; k < 3; ++k) bounds.grow(corners_[3 * t + k]);
        cbounds.grow(centroids[t]);
    }
    nodes_[index].lo = bounds.lo, nodes_[index].hi = bounds.hi;
    nodes_[index].first = begin, nodes_[index].count = end - begin;
    const uint32_t count = end - begin;
    if (count <= 1) return;

    // Binned SAH: cost of a split = area(L) * |L| + area(R) * |R|, against area * count for a leaf.
    float bestCost = std::numeric_limits<float>::infinity();
    int bestAxis = -1, bestSplit = 0;
    const glm::vec3 extent = cbounds.hi - cbounds.lo;
    for (int axis = 0; axis < 3; ++axis) {
        if (!(extent[axis] > 0.0f)) continue;
        Box bins[kBins];
        uint32_t binCount[kBins] = {};
        const float scale = float(kBins) / extent[axis];
        for (uint32_t i = begin; i < end; ++i) {
            uint32_t t = order_[i];
            int b = std::min(kBins - 1, int((centroids[t][axis] - cbounds.lo[axis]) * scale));
            ++binCount[b];
            for (int k = 0; k < 3; ++k) bins[b].grow(corners_[3 * t + k]);
        }
        float rightArea[kBins];
        uint32_t rightCount[kBins];
        Box acc;
        uint32_t n = 0;
        for (int b = kBins - 1; b > 0; --b) {
            acc.grow(bins[b]), n += binCount[b];
            rightArea[b] = acc.area(), rightCount[b] = n;
        }
        acc = Box{}, n = 0;
        for (int split = 1; split < kBins; ++split) {  // left = bins [0, split)
            acc.grow(bins[split - 1]), n += binCount[split - 1];
            if (n == 0 || rightCount[split] == 0) continue;
            float cost = acc.area() * float(n) + rightArea[split] * float(rightCount[split]);
            if (cost < bestCost) bestCost = cost, bestAxis = axis, bestSplit = split;
        }
    }

    uint32_t mid = begin + count / 2;  // no SAH split (centroids in one point, or too deep): halve
    if (bestAxis >= 0 && depth < kMaxSahDepth) {
        if (count <= kMaxLeaf && bestCost >= bounds.area() * float(count)) return;
        const float scale = float(kBins) / extent[bestAxis];
        auto left = [&](uint32_t t) {
            return std::min(kBins - 1, int((centroids[t][bestAxis] - cbounds.lo[bestAxis]) * scale)) < bestSplit;
        };
        mid = uint32_t(std::partition(order_.begin() + begin, order_.begin() + end, left) - order_.begin());
    } else if (count <= kMaxLeaf) {
        return;  // nothing to gain
    }

    const uint32_t child = uint32_t(nodes_.size());
    nodes_[index].first = child, nodes_[index].count = 0;
    nodes_.emplace_back();
    nodes_.emplace_back();
    build(child, begin, mid, centroids, depth + 1);
    build(child + 1, mid, end, centroids, depth + 1);
}

template <bool AnyHit>
bool Bvh::traverse(const Ray& ray, Hit* hit) const {
    if (order_.empty()) return false;
    const glm::vec3 inv = inverse(ray.direction);
    float best = ray.tMax;
    bool found = false;
    uint32_t stack[kStackSize];
    int top = 0;
    if (slab(nodes_[0].lo, nodes_[0].hi, ray.origin, inv, ray.tMin, ray.tMax) == std::numeric_limits<float>::infinity())
        return false;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (node.count > 0) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                const uint32_t tri = order_[i];
                float t;
                if (!intersectTriangle(ray, corners_[3 * tri], corners_[3 * tri + 1], corners_[3 * tri + 2], t)) continue;
                if (AnyHit) return true;
                if (t < best || (t == best && found && tri < hit->triangle)) best = t, hit->t = t, hit->triangle = tri, found = true;
            }
            continue;
        }
        // Near child last on the stack, so it is visited first; a child entered beyond `best` is skipped.
        const uint32_t a = node.first, b = node.first + 1;
        float ta = slab(nodes_[a].lo, nodes_[a].hi, ray.origin, inv, ray.tMin, best);
        float tb = slab(nodes_[b].lo, nodes_[b].hi, ray.origin, inv, ray.tMin, best);
        if (ta > tb) {
            if (ta != std::numeric_limits<float>::infinity()) stack[top++] = a;
            stack[top++] = b;
        } else {
            if (tb != std::numeric_limits<float>::infinity()) stack[top++] = b;
            if (ta != std::numeric_limits<float>::infinity()) stack[top++] = a;
        }
    }
    return found;
}

bool Bvh::closestHit(const Ray& ray, Hit& hit) const { return traverse<false>(ray, &hit); }
bool Bvh::occluded(const Ray& ray) const { return traverse<true>(ray, nullptr); }

}  // namespace lightmap
