// The lightmap baker's ray caster: a bounding-volume hierarchy (binned SAH) over a triangle soup,
// Möller–Trumbore triangle tests, closest-hit and any-hit queries. Triangles are two-sided.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

namespace lightmap {

struct Ray {
    glm::vec3 origin{0.0f}, direction{0.0f, 0.0f, 1.0f};  // direction need not be unit length
    float tMin = 0.0f, tMax = std::numeric_limits<float>::infinity();
};

struct Hit {
    float t = 0;
    uint32_t triangle = 0;
};

// Möller–Trumbore: the ray parameter t of the hit with triangle (a, b, c), from either side, when
// tMin < t < tMax; false for a miss, a parallel ray or a degenerate triangle.
bool intersectTriangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, float& t);

class Bvh {
public:
    // corners: three per triangle; triangle i is corners[3i..3i+2].
    explicit Bvh(std::vector<glm::vec3> corners);

    // The nearest hit in (tMin, tMax); ties keep the lower triangle index, as a brute-force loop would.
    bool closestHit(const Ray& ray, Hit& hit) const;
    // Whether anything is hit in (tMin, tMax): the shadow and occlusion query.
    bool occluded(const Ray& ray) const;

    size_t triangleCount() const { return corners_.size() / 3; }
    size_t nodeCount() const { return nodes_.size(); }

private:
    struct Node {
        glm::vec3 lo, hi;
        uint32_t first = 0;  // leaf: first index into order_; inner: index of the left child (right = +1)
        uint32_t count = 0;  // leaf: number of triangles; 0 marks an inner node
    };
    void build(uint32_t index, uint32_t begin, uint32_t end, const std::vector<glm::vec3>& centroids, int depth);
    template <bool AnyHit>
    bool traverse(const Ray& ray, Hit* hit) const;

    std::vector<glm::vec3> corners_;
    std::vector<uint32_t> order_;  // triangle indices, leaf by leaf
    std::vector<Node> nodes_;
};

}  // namespace lightmap
