// The text's tangent basis for normal mapping (lesson 13).
#pragma once
#include <vector>

#include <glm/glm.hpp>

// Inputs are un-indexed triangle corners, as loadOBJ gives them: corners 3k, 3k+1, 3k+2 make
// triangle k. The outputs are cleared and get one tangent and one bitangent per corner
// (vertices.size() each). Missing uvs/normals (shorter vectors) read as zero, as in indexVBO.
// The inputs are not changed; they are non-const references only to keep the text's signature.
//
// Per triangle, the text's solution of deltaPos = deltaUV.x * T + deltaUV.y * B (in double, so
// large and tiny coordinates neither overflow nor lose the determinant). Then per corner, with
// n = normalize(normals[i]) (a non-unit normal is normalised first; the text assumes unit):
//   - Gram-Schmidt: t = normalize(t - n * dot(n, t)), so the tangent is unit and orthogonal to n;
//   - handedness (the text's rule): if dot(cross(n, t), b) < 0, t = -t.
//     (This makes T, B, N right-handed; on mirrored UVs the normal map's x then reads mirrored.
//     Engines store the sign as the tangent's w instead; the lesson keeps the text's rule.)
//   - the bitangent keeps the solved vector, not normalised (the text's area weighting).
//
// Degenerate input never gives inf or NaN. The rule:
//   - The solve fails when the UV determinant is below 1e-6 of |deltaUV1| |deltaUV2| (equal or
//     collinear UVs), when the result is zero or not finite (zero-area triangle, NaN input).
//   - The reference normal n is normalize(normals[i]); if that is zero or not finite, the
//     triangle's face normal (CCW); if that is zero too, there is none.
//   - With n and a failed solve, or a solved tangent within 1e-6 of parallel to n: t from the
//     orthonormal basis around n of Duff et al. 2017 ("Building an orthonormal basis,
//     revisited"), and b = cross(n, t) where the solve failed (else the solved b, which may then
//     flip t). For n = +Z that is t = +X, b = +Y.
//   - Without any n: t = normalize(solved t) and b = solved b when the solve worked, else
//     t = (1,0,0), b = (0,1,0).
//   - A bitangent whose length would fall outside [1e-18, 1e18] is stored unit length, so the
//     shader's dot(b, b) neither overflows nor underflows in float.
// So every tangent is finite and unit length, orthogonal to normalize(normals[i]) where that
// exists (to rounding, ~1e-7), and every bitangent is finite and non-zero.
//
// These bases are per corner, orthogonalised BEFORE indexing; indexVBO_TBN then sums the
// tangents and bitangents of the corners it merges. The sums are neither unit length nor exactly
// orthogonal to the normal, so the shader must normalise T, B and N (as the text's shader does).
void computeTangentBasis(std::vector<glm::vec3>& vertices, std::vector<glm::vec2>& uvs,
                         std::vector<glm::vec3>& normals, std::vector<glm::vec3>& tangents,
                         std::vector<glm::vec3>& bitangents);

namespace ogl {

// The orthonormal basis around unit `n` (Duff et al. 2017, the branch-free revision of
// Frisvad's): t, b unit, orthogonal to n and each other, cross(n, t) = b. Stable for every unit
// n, including n = -Z where Frisvad's original divides by zero.
void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b);

}  // namespace ogl
