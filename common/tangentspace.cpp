#include "tangentspace.hpp"

#include <cmath>

namespace {

using glm::dvec2;
using glm::dvec3;

template <typename T>
T at(const std::vector<T>& in, size_t i) {
    return i < in.size() ? in[i] : T(0);
}

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Unit `v` in `out`, or false when v is zero or not finite.
bool normalised(const dvec3& v, dvec3& out) {
    if (!finite(v)) return false;
    double len = glm::length(v);
    if (!(len > 0) || !std::isfinite(len)) return false;
    out = v / len;
    return true;
}

// One triangle's solution and face normal.
struct Triangle {
    bool solved = false;
    dvec3 tangent{0}, bitangent{0};
    bool hasFaceNormal = false;
    dvec3 faceNormal{0};
};

Triangle solveTriangle(const dvec3 v[3], const dvec2 uv[3]) {
    Triangle tri;
    dvec3 deltaPos1 = v[1] - v[0], deltaPos2 = v[2] - v[0];
    dvec2 deltaUV1 = uv[1] - uv[0], deltaUV2 = uv[2] - uv[0];
    tri.hasFaceNormal = normalised(glm::cross(deltaPos1, deltaPos2), tri.faceNormal);

    double det = deltaUV1.x * deltaUV2.y - deltaUV1.y * deltaUV2.x;
    // Relative to the UV edges' lengths: the sine of the angle between them. Equal or collinear
    // UVs give ~0, where the text's 1/det is inf and its T and B are inf or NaN.
    double scale = glm::length(deltaUV1) * glm::length(deltaUV2);
    if (!std::isfinite(det) || !(std::fabs(det) > 1e-6 * scale)) return tri;
    double r = 1.0 / det;
    dvec3 tangent = (deltaPos1 * deltaUV2.y - deltaPos2 * deltaUV1.y) * r;
    dvec3 bitangent = (deltaPos2 * deltaUV1.x - deltaPos1 * deltaUV2.x) * r;
    dvec3 unit;
    // A zero-area triangle solves to zero vectors: no direction to keep.
    if (!normalised(tangent, unit) || !normalised(bitangent, unit)) return tri;
    tri.solved = true;
    tri.tangent = tangent;
    tri.bitangent = bitangent;
    return tri;
}

glm::vec3 storableBitangent(const dvec3& b) {
    double len = glm::length(b);
    if (len < 1e-18 || len > 1e18) return glm::vec3(b / len);  // the shader's dot(b,b) must fit a float
    return glm::vec3(b);
}

}  // namespace

namespace ogl {

void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
    double sign = std::copysign(1.0, n.z);
    double a = -1.0 / (sign + n.z);
    double c = n.x * n.y * a;
    t = dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = dvec3(c, sign + n.y * n.y * a, -n.y);
}

}  // namespace ogl

void computeTangentBasis(std::vector<glm::vec3>& vertices, std::vector<glm::vec2>& uvs,
                         std::vector<glm::vec3>& normals, std::vector<glm::vec3>& tangents,
                         std::vector<glm::vec3>& bitangents) {
    const size_t count = vertices.size();
    tangents.assign(count, glm::vec3(0));
    bitangents.assign(count, glm::vec3(0));

    for (size_t first = 0; first < count; first += 3) {
        Triangle tri;
        if (first + 2 < count) {  // trailing corners that make no triangle solve as degenerate
            dvec3 v[3];
            dvec2 uv[3];
            for (size_t k = 0; k < 3; ++k) v[k] = dvec3(vertices[first + k]), uv[k] = dvec2(at(uvs, first + k));
            tri = solveTriangle(v, uv);
        }

        // "At the end of computeTangentBasis, for each vertex": orthogonalise and fix handedness.
        for (size_t i = first; i < first + 3 && i < count; ++i) {
            dvec3 n;
            bool hasNormal = normalised(dvec3(at(normals, i)), n);
            if (!hasNormal && tri.hasFaceNormal) n = tri.faceNormal, hasNormal = true;

            dvec3 t, b;
            if (!hasNormal) {
                if (tri.solved) {
                    normalised(tri.tangent, t);
                    b = tri.bitangent;
                } else {
                    t = dvec3(1, 0, 0), b = dvec3(0, 1, 0);
                }
            } else {
                // Gram-Schmidt: push t along -n by dot(n, t).
                dvec3 projected = tri.tangent - n * glm::dot(n, tri.tangent);
                bool usable = tri.solved && glm::length(projected) > 1e-6 * glm::length(tri.tangent) &&
                              normalised(projected, t);
                if (usable) {
                    b = tri.bitangent;
                } else {
                    dvec3 around;
                    ogl::orthonormalBasis(n, t, around);
                    b = tri.solved ? tri.bitangent : around;
                }
                // Handedness: T, B, N must be right-handed, cross(n, t) pointing along b.
                if (glm::dot(glm::cross(n, t), b) < 0.0) t = -t;
            }
            tangents[i] = glm::vec3(t);
            bitangents[i] = storableBitangent(b);
        }
    }
}
