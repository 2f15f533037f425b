#include "vboindexer.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

namespace {

// in[i], or zero where `in` is shorter than the positions.
template <typename T>
T at(const std::vector<T>& in, size_t i) {
    return i < in.size() ? in[i] : T(0);
}

// The bits that the equality rule compares: -0 becomes +0, every NaN the one quiet NaN.
uint32_t canonicalBits(float f) {
    if (f == 0.0f) f = 0.0f;
    else if (std::isnan(f)) f = std::numeric_limits<float>::quiet_NaN();
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits;
}

struct Key {
    uint32_t w[8];  // position xyz, uv, normal xyz
    bool operator==(const Key& o) const { return std::memcmp(w, o.w, sizeof w) == 0; }
};

Key keyOf(const glm::vec3& p, const glm::vec2& uv, const glm::vec3& n) {
    return Key{{canonicalBits(p.x), canonicalBits(p.y), canonicalBits(p.z), canonicalBits(uv.x),
                canonicalBits(uv.y), canonicalBits(n.x), canonicalBits(n.y), canonicalBits(n.z)}};
}

// Multiply-xorshift over the 8 words: every bit of every word reaches the high and low bits,
// so meshes on a regular grid (few distinct low bits) still spread over the buckets.
struct KeyHash {
    size_t operator()(const Key& k) const {
        uint64_t h = 0x243F6A8885A308D3ull;
        for (uint32_t w : k.w) {
            h = (h ^ w) * 0x9E3779B97F4A7C15ull;
            h ^= h >> 29;
        }
        return size_t(h);
    }
};

// The shared loop: calls added(i) when corner i makes a new vertex, merged(i, index) otherwise.
template <typename Added, typename Merged>
void indexCorners(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
                  const std::vector<glm::vec3>& in_normals, std::vector<unsigned int>& out_indices,
                  std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                  std::vector<glm::vec3>& out_normals, Added added, Merged merged) {
    out_indices.clear();
    out_vertices.clear();
    out_uvs.clear();
    out_normals.clear();
    out_indices.reserve(in_vertices.size());
    std::unordered_map<Key, unsigned int, KeyHash> known;
    known.reserve(in_vertices.size());
    for (size_t i = 0; i < in_vertices.size(); ++i) {
        glm::vec3 p = in_vertices[i], n = at(in_normals, i);
        glm::vec2 uv = at(in_uvs, i);
        auto [it, isNew] = known.try_emplace(keyOf(p, uv, n), unsigned(out_vertices.size()));
        if (isNew) {
            out_vertices.push_back(p);
            out_uvs.push_back(uv);
            out_normals.push_back(n);
            added(i);
        } else {
            merged(i, it->second);
        }
        out_indices.push_back(it->second);
    }
}

}  // namespace

void indexVBO(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
              const std::vector<glm::vec3>& in_normals, std::vector<unsigned int>& out_indices,
              std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
              std::vector<glm::vec3>& out_normals) {
    indexCorners(in_vertices, in_uvs, in_normals, out_indices, out_vertices, out_uvs, out_normals,
                 [](size_t) {}, [](size_t, unsigned int) {});
}

void indexVBO_TBN(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
                  const std::vector<glm::vec3>& in_normals, const std::vector<glm::vec3>& in_tangents,
                  const std::vector<glm::vec3>& in_bitangents, std::vector<unsigned int>& out_indices,
                  std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                  std::vector<glm::vec3>& out_normals, std::vector<glm::vec3>& out_tangents,
                  std::vector<glm::vec3>& out_bitangents) {
    out_tangents.clear();
    out_bitangents.clear();
    indexCorners(
        in_vertices, in_uvs, in_normals, out_indices, out_vertices, out_uvs, out_normals,
        [&](size_t i) {
            out_tangents.push_back(at(in_tangents, i));
            out_bitangents.push_back(at(in_bitangents, i));
        },
        [&](size_t i, unsigned int index) {
            out_tangents[index] += at(in_tangents, i);  // summed, as the text does; the shader normalises
            out_bitangents[index] += at(in_bitangents, i);
        });
}

namespace ogl {

unsigned int packIndices(const std::vector<unsigned int>& indices, std::vector<uint8_t>& bytes) {
    const unsigned int kUnsignedShort = 0x1403;  // GL_UNSIGNED_SHORT
    const unsigned int kUnsignedInt = 0x1405;    // GL_UNSIGNED_INT
    unsigned int largest = 0;
    for (unsigned int i : indices) largest = i > largest ? i : largest;
    if (largest <= 0xFFFF) {
        bytes.resize(indices.size() * sizeof(uint16_t));
        for (size_t i = 0; i < indices.size(); ++i) {
            uint16_t index = uint16_t(indices[i]);
            std::memcpy(&bytes[i * sizeof index], &index, sizeof index);
        }
        return kUnsignedShort;
    }
    bytes.resize(indices.size() * sizeof(uint32_t));
    std::memcpy(bytes.data(), indices.data(), bytes.size());
    return kUnsignedInt;
}

namespace baseline {

namespace {

// The original's key: 32 bytes compared with memcmp, so equality is bitwise.
struct PackedVertex {
    glm::vec3 position;
    glm::vec2 uv;
    glm::vec3 normal;
    bool operator<(const PackedVertex& that) const {
        return std::memcmp(static_cast<const void*>(this), static_cast<const void*>(&that), sizeof(PackedVertex)) > 0;
    }
};
static_assert(sizeof(PackedVertex) == 8 * sizeof(float), "memcmp must not see padding");

// The original's tolerance: absolute, per component.
bool is_near(float v1, float v2) { return std::fabs(v1 - v2) < 0.01f; }

// The original's linear search over every vertex output so far; the index is truncated to
// 16 bits as the original's `unsigned short& result` is.
bool getSimilarVertexIndex(const glm::vec3& in_vertex, const glm::vec2& in_uv, const glm::vec3& in_normal,
                           const std::vector<glm::vec3>& out_vertices, const std::vector<glm::vec2>& out_uvs,
                           const std::vector<glm::vec3>& out_normals, unsigned short& result) {
    for (size_t i = 0; i < out_vertices.size(); ++i) {
        if (is_near(in_vertex.x, out_vertices[i].x) && is_near(in_vertex.y, out_vertices[i].y) &&
            is_near(in_vertex.z, out_vertices[i].z) && is_near(in_uv.x, out_uvs[i].x) &&
            is_near(in_uv.y, out_uvs[i].y) && is_near(in_normal.x, out_normals[i].x) &&
            is_near(in_normal.y, out_normals[i].y) && is_near(in_normal.z, out_normals[i].z)) {
            result = static_cast<unsigned short>(i);
            return true;
        }
    }
    return false;
}

}  // namespace

// Missing uvs/normals read as zero here too (the original reads past the end), and the out_
// vectors are cleared first (the original appends); otherwise step for step the original.
void indexVBO_map(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
                  const std::vector<glm::vec3>& in_normals, std::vector<unsigned short>& out_indices,
                  std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                  std::vector<glm::vec3>& out_normals) {
    out_indices.clear();
    out_vertices.clear();
    out_uvs.clear();
    out_normals.clear();
    std::map<PackedVertex, unsigned short> VertexToOutIndex;
    for (size_t i = 0; i < in_vertices.size(); ++i) {
        PackedVertex packed{in_vertices[i], at(in_uvs, i), at(in_normals, i)};
        auto found = VertexToOutIndex.find(packed);
        if (found != VertexToOutIndex.end()) {
            out_indices.push_back(found->second);
        } else {
            out_vertices.push_back(packed.position);
            out_uvs.push_back(packed.uv);
            out_normals.push_back(packed.normal);
            unsigned short newindex = static_cast<unsigned short>(out_vertices.size() - 1);  // wraps
            out_indices.push_back(newindex);
            VertexToOutIndex[packed] = newindex;
        }
    }
}

void indexVBO_TBN_quadratic(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
                            const std::vector<glm::vec3>& in_normals, const std::vector<glm::vec3>& in_tangents,
                            const std::vector<glm::vec3>& in_bitangents, std::vector<unsigned short>& out_indices,
                            std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                            std::vector<glm::vec3>& out_normals, std::vector<glm::vec3>& out_tangents,
                            std::vector<glm::vec3>& out_bitangents) {
    out_indices.clear();
    out_vertices.clear();
    out_uvs.clear();
    out_normals.clear();
    out_tangents.clear();
    out_bitangents.clear();
    for (size_t i = 0; i < in_vertices.size(); ++i) {
        glm::vec3 p = in_vertices[i], n = at(in_normals, i), t = at(in_tangents, i), b = at(in_bitangents, i);
        glm::vec2 uv = at(in_uvs, i);
        unsigned short index;
        if (getSimilarVertexIndex(p, uv, n, out_vertices, out_uvs, out_normals, index)) {
            out_indices.push_back(index);
            out_tangents[index] += t;  // past 65,535 vertices this can be the wrong vertex, as in the original
            out_bitangents[index] += b;
        } else {
            out_vertices.push_back(p);
            out_uvs.push_back(uv);
            out_normals.push_back(n);
            out_tangents.push_back(t);
            out_bitangents.push_back(b);
            out_indices.push_back(static_cast<unsigned short>(out_vertices.size() - 1));
        }
    }
}

}  // namespace baseline
}  // namespace ogl
