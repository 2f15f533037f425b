// The text's VBO indexer (lesson 9) and its tangent-space variant (lesson 13).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

// Equality rule of indexVBO and indexVBO_TBN: two corners are the same vertex when every
// component of position, uv and normal is equal as a value, where
// - -0.0 equals +0.0 (the original's bitwise map keeps them apart), and
// - every NaN equals every other NaN in the same component (all NaNs are canonicalised to one
//   quiet NaN before hashing), so NaN input merges with NaN input and cannot corrupt the map.
// No tolerance: the original's slow version merges within 0.01 per component, which is not
// transitive and cannot be hashed. Exact equality is what loadOBJ produces for a shared corner.
// A new vertex keeps the values of the first corner that made it.
// Linear time: one lookup per corner in an open-addressing table sized from the corner count.
// The in_uvs / in_normals (and tangents / bitangents) should be as long as in_vertices;
// missing entries read as zero. The out_ vectors are cleared first.

// 32-bit indices: the original's unsigned short wraps silently past 65,535 vertices.
void indexVBO(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
              const std::vector<glm::vec3>& in_normals, std::vector<unsigned int>& out_indices,
              std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
              std::vector<glm::vec3>& out_normals);

namespace ogl {
// How indexVBO_TBN accumulates the tangents and bitangents of the corners that merge.
enum class TBNAccumulate {
    Sum,         // "+=" as the text does: each corner weighs by its vector's length (|dP/du|)
    Normalized,  // the text's exercise: each normalised before adding, so every corner weighs the same
};
}  // namespace ogl

// Like indexVBO (merging on position, uv and normal only). The tangents and bitangents of the
// corners that merge are summed ("+=" as the text does) by default, not normalised: longer
// vectors (where the texture is stretched more) weigh more, and the shader normalises.
// A zero vector (a degenerate triangle's) adds nothing under Normalized either.
void indexVBO_TBN(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
                  const std::vector<glm::vec3>& in_normals, const std::vector<glm::vec3>& in_tangents,
                  const std::vector<glm::vec3>& in_bitangents, std::vector<unsigned int>& out_indices,
                  std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                  std::vector<glm::vec3>& out_normals, std::vector<glm::vec3>& out_tangents,
                  std::vector<glm::vec3>& out_bitangents,
                  ogl::TBNAccumulate accumulate = ogl::TBNAccumulate::Sum);

namespace ogl {

// The index type for glDrawElements: GL_UNSIGNED_SHORT (0x1403) when every index is below
// 65536 (the text's choice, half the memory), else GL_UNSIGNED_INT (0x1405). `bytes` gets the
// indices in that type, in native byte order, ready for glBufferData(GL_ELEMENT_ARRAY_BUFFER).
unsigned int packIndices(const std::vector<unsigned int>& indices, std::vector<uint8_t>& bytes);

// The original's algorithms, kept as baselines for the benchmark; not for the lessons.
namespace baseline {

// The original indexVBO: a std::map<PackedVertex, unsigned short> ordered by memcmp of the
// 32 bytes of position, uv and normal. Bitwise equality (-0.0 != +0.0; NaN only merges with
// the same bits), O(n log n), and 16-bit indices that wrap silently past 65,535 vertices.
void indexVBO_map(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
                  const std::vector<glm::vec3>& in_normals, std::vector<unsigned short>& out_indices,
                  std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                  std::vector<glm::vec3>& out_normals);

// The original indexVBO_TBN: for each corner a linear search of the vertices output so far
// for one whose 8 components are all within 0.01 (is_near); O(n^2), 16-bit indices that wrap.
void indexVBO_TBN_quadratic(const std::vector<glm::vec3>& in_vertices, const std::vector<glm::vec2>& in_uvs,
                            const std::vector<glm::vec3>& in_normals, const std::vector<glm::vec3>& in_tangents,
                            const std::vector<glm::vec3>& in_bitangents, std::vector<unsigned short>& out_indices,
                            std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
                            std::vector<glm::vec3>& out_normals, std::vector<glm::vec3>& out_tangents,
                            std::vector<glm::vec3>& out_bitangents);

}  // namespace baseline
}  // namespace ogl
