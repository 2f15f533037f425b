// computeTangentBasis against hand-computed bases, on the degenerate input the text does not
// guard (DESIGN §8), and with indexVBO_TBN after it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "common/tangentspace.hpp"
#include "common/vboindexer.hpp"

namespace {

using glm::vec2;
using glm::vec3;

struct Corners {
    std::vector<vec3> v, n;
    std::vector<vec2> uv;
    void triangle(vec3 a, vec3 b, vec3 c, vec2 ua, vec2 ub, vec2 uc, vec3 normal) {
        v.insert(v.end(), {a, b, c});
        uv.insert(uv.end(), {ua, ub, uc});
        n.insert(n.end(), {normal, normal, normal});
    }
};

struct Basis {
    std::vector<vec3> t, b;
};

Basis basisOf(Corners& c) {
    Basis out;
    computeTangentBasis(c.v, c.uv, c.n, out.t, out.b);
    EXPECT_EQ(out.t.size(), c.v.size());
    EXPECT_EQ(out.b.size(), c.v.size());
    return out;
}

bool finite(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void expectNear(vec3 actual, vec3 expected, float tolerance = 1e-6f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// What every output must be: a finite unit tangent, orthogonal to the normal when the corner has
// one (`normal` zero: none to check), and a finite non-zero bitangent whose dot(b,b) fits a float.
void expectSane(vec3 t, vec3 b, vec3 normal) {
    ASSERT_TRUE(finite(t)) << t.x << " " << t.y << " " << t.z;
    ASSERT_TRUE(finite(b)) << b.x << " " << b.y << " " << b.z;
    EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
    float bb = glm::dot(b, b);
    EXPECT_TRUE(std::isfinite(bb) && bb > 0) << bb;
    if (finite(normal) && glm::length(normal) > 0) {
        EXPECT_LT(std::fabs(glm::dot(t, glm::normalize(normal))), 1e-5f);
    }
}

const vec3 kZ(0, 0, 1);

}  // namespace

TEST(TangentBasis, UnitRightTriangleWithUvsEqualToPositions) {
    Corners c;
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, kZ);
    Basis r = basisOf(c);
    for (int i = 0; i < 3; ++i) {
        expectNear(r.t[i], {1, 0, 0});
        expectNear(r.b[i], {0, 1, 0});
    }
}

TEST(TangentBasis, ShearedUvsSolveTheTextsEquations) {
    // By hand: deltaPos1 = (2,0,0), deltaPos2 = (0,1,0), deltaUV1 = (1,0), deltaUV2 = (0.5,1);
    // det 1, T = (2,0,0), B = deltaPos2 - 0.5 deltaPos1 = (-1,1,0). Check: 0.5 T + B = deltaPos2.
    Corners c;
    c.triangle({0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0.5f, 1}, kZ);
    Basis r = basisOf(c);
    for (int i = 0; i < 3; ++i) {
        expectNear(r.t[i], {1, 0, 0});   // unit after Gram-Schmidt
        expectNear(r.b[i], {-1, 1, 0});  // the solved bitangent, not normalised (the text's weighting)
    }
}

TEST(TangentBasis, ScaledAndRotatedTriangleGivesTheRotatedAxes) {
    // Positions = R * (2u, 3v, 0) + offset: T = R(2,0,0), B = R(0,3,0), N = R(0,0,1).
    glm::mat3 R(glm::rotate(glm::mat4(1), 0.7f, glm::normalize(vec3(1, 2, 3))));
    vec3 offset(5, -2, 1);
    vec2 uvs[3] = {{0.25f, 0.5f}, {0.75f, 0.5f}, {0.25f, 1.25f}};
    Corners c;
    auto place = [&](vec2 uv) { return R * vec3(2 * uv.x, 3 * uv.y, 0) + offset; };
    c.triangle(place(uvs[0]), place(uvs[1]), place(uvs[2]), uvs[0], uvs[1], uvs[2], R * kZ);
    Basis r = basisOf(c);
    for (int i = 0; i < 3; ++i) {
        expectNear(r.t[i], R * vec3(1, 0, 0), 1e-5f);
        expectNear(r.b[i], R * vec3(0, 3, 0), 1e-5f);
        expectSane(r.t[i], r.b[i], c.n[i]);
    }
}

TEST(TangentBasis, MirroredUFlipsTheTangentByTheTextsRule) {
    // u = 1 - x: the solve gives T = (-1,0,0), B = (0,1,0); cross(n, T) = -B, a left-handed
    // basis, so the text's rule turns T around: (1,0,0).
    Corners c;
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0}, {0, 0}, {1, 1}, kZ);
    Basis r = basisOf(c);
    for (int i = 0; i < 3; ++i) {
        expectNear(r.t[i], {1, 0, 0});
        expectNear(r.b[i], {0, 1, 0});
        EXPECT_GT(glm::dot(glm::cross(c.n[i], r.t[i]), r.b[i]), 0.0f) << "right-handed";
    }
}

TEST(TangentBasis, GramSchmidtMakesTheTangentOrthogonalToATiltedNormal) {
    // n = (1,0,1)/sqrt2: t = (1,0,0) - n (1/sqrt2) = (0.5,0,-0.5), normalised (1,0,-1)/sqrt2.
    // The normal need not be unit: (2,0,2) gives the same.
    for (vec3 normal : {glm::normalize(vec3(1, 0, 1)), vec3(2, 0, 2)}) {
        Corners c;
        c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, normal);
        Basis r = basisOf(c);
        for (int i = 0; i < 3; ++i) {
            expectNear(r.t[i], glm::normalize(vec3(1, 0, -1)));
            expectSane(r.t[i], r.b[i], normal);
        }
    }
}

TEST(TangentBasis, EqualUvsFallBackToTheBasisAroundTheNormal) {
    Corners c;
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}, kZ);
    vec3 tilted = glm::normalize(vec3(0.2f, -0.5f, 1));
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {0, 0}, {0, 0}, tilted);
    Basis r = basisOf(c);
    for (int i = 0; i < 3; ++i) {
        expectNear(r.t[i], {1, 0, 0});  // Duff et al. around +Z: +X, +Y
        expectNear(r.b[i], {0, 1, 0});
    }
    for (int i = 3; i < 6; ++i) {
        expectSane(r.t[i], r.b[i], tilted);
        expectNear(glm::cross(tilted, r.t[i]), r.b[i], 1e-5f);  // right-handed and orthonormal
    }
}

TEST(TangentBasis, CollinearUvsStayFinite) {
    Corners c;
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 1}, {2, 2}, kZ);             // exactly collinear
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {0.1f, 0.2f}, {0.3f, 0.6f}, kZ);  // up to rounding
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 1}, {5, 2}, {5, 7}, kZ);             // only v varies
    Basis r = basisOf(c);
    for (size_t i = 0; i < c.v.size(); ++i) {
        SCOPED_TRACE(i);
        expectSane(r.t[i], r.b[i], c.n[i]);
    }
}

TEST(TangentBasis, ZeroAreaTrianglesStayFinite) {
    Corners c;
    vec3 p(1, 2, 3), tilted = glm::normalize(vec3(1, 1, 1));
    c.triangle(p, p, p, {0, 0}, {1, 0}, {0, 1}, tilted);                            // a point
    c.triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0}, {1, 0}, {0, 1}, kZ);       // a segment
    c.triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0}, {1, 0}, {0, 1}, vec3(1, 0, 0));  // along the normal
    Basis r = basisOf(c);
    for (size_t i = 0; i < c.v.size(); ++i) {
        SCOPED_TRACE(i);
        expectSane(r.t[i], r.b[i], c.n[i]);
    }
}

TEST(TangentBasis, ZeroNormalUsesTheFaceNormalThenTheIdentity) {
    Corners c;
    // Zero normals on a triangle with area: the face normal (CCW, +Z here) stands in.
    c.triangle({0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, 0}, {0, 0}, {0, 0}, vec3(0));
    // Zero normals, zero area, equal UVs: nothing defines a basis, so the identity.
    c.triangle({1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {0, 0}, {0, 0}, {0, 0}, vec3(0));
    // NaN normals count as none; NaN positions give no face normal either.
    float nan = std::numeric_limits<float>::quiet_NaN();
    c.triangle({nan, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, vec3(nan, 0, 1));
    Basis r = basisOf(c);
    for (int i = 0; i < 3; ++i) {
        expectSane(r.t[i], r.b[i], kZ);
        expectNear(r.t[i], {1, 0, 0});
    }
    for (int i = 3; i < 9; ++i) {
        expectSane(r.t[i], r.b[i], vec3(0));
        expectNear(r.t[i], {1, 0, 0});
        expectNear(r.b[i], {0, 1, 0});
    }
}

TEST(TangentBasis, HugeAndTinyCoordinatesStayFinite) {
    for (float scale : {1e-30f, 1e-20f, 1e20f, 1e30f, 3e38f}) {
        for (float uvScale : {1e-30f, 1e-6f, 1.0f, 1e6f}) {
            SCOPED_TRACE(std::to_string(scale) + " " + std::to_string(uvScale));
            Corners c;
            vec3 n = glm::normalize(vec3(0.3f, 0.1f, 1));
            c.triangle(vec3(0), vec3(scale, 0, 0), vec3(0, scale, 0), vec2(0), vec2(uvScale, 0), vec2(0, uvScale), n);
            c.triangle(vec3(-scale), vec3(scale, -scale, 0), vec3(0, scale, scale), vec2(uvScale), vec2(0, uvScale),
                       vec2(uvScale, 0), n);
            Basis r = basisOf(c);
            for (size_t i = 0; i < c.v.size(); ++i) expectSane(r.t[i], r.b[i], n);
            // The first triangle is the unit one scaled: its tangent is still +X projected.
            vec3 expected = glm::normalize(vec3(1, 0, 0) - n * glm::dot(n, vec3(1, 0, 0)));
            expectNear(r.t[0], expected, 1e-5f);
        }
    }
}

TEST(TangentBasis, RandomDegenerateMixIsAlwaysSane) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> value(-2, 2);
    std::uniform_int_distribution<int> kind(0, 5);
    Corners c;
    for (int k = 0; k < 3000; ++k) {
        vec3 p[3];
        vec2 uv[3];
        for (int j = 0; j < 3; ++j) p[j] = {value(rng), value(rng), value(rng)}, uv[j] = {value(rng), value(rng)};
        switch (kind(rng)) {
            case 0: uv[1] = uv[2] = uv[0]; break;                         // equal UVs
            case 1: uv[2] = uv[0] + 3.0f * (uv[1] - uv[0]); break;        // collinear UVs
            case 2: p[1] = p[2] = p[0]; break;                            // a point
            case 3: p[2] = p[0] + 0.5f * (p[1] - p[0]); break;            // a segment
            default: break;
        }
        vec3 n = kind(rng) == 0 ? vec3(0) : vec3(value(rng), value(rng), value(rng));
        c.triangle(p[0], p[1], p[2], uv[0], uv[1], uv[2], n);
    }
    Basis r = basisOf(c);
    for (size_t i = 0; i < c.v.size(); ++i) {
        SCOPED_TRACE(i);
        expectSane(r.t[i], r.b[i], c.n[i]);
        if (HasFatalFailure() || HasFailure()) break;
    }
}

TEST(TangentBasis, OutputsAreOnePerCornerAndInputsUnchanged) {
    Corners c;
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, kZ);
    c.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0}, {1, 0}, {0, 1}, kZ);
    c.v.push_back({3, 3, 3});  // 7 corners: the last makes no triangle
    c.uv.resize(4);            // shorter uvs and normals read as zero
    c.n.resize(5);
    Corners before = c;
    std::vector<vec3> t(50, vec3(9)), b(2, vec3(9));  // old contents are replaced, not appended to
    computeTangentBasis(c.v, c.uv, c.n, t, b);
    ASSERT_EQ(t.size(), 7u);
    ASSERT_EQ(b.size(), 7u);
    EXPECT_EQ(c.v, before.v);
    EXPECT_EQ(c.uv, before.uv);
    EXPECT_EQ(c.n, before.n);
    for (size_t i = 0; i < 7; ++i) expectSane(t[i], b[i], i < c.n.size() ? c.n[i] : vec3(0));
    std::vector<vec3> none, noT, noB;
    std::vector<vec2> noUV;
    computeTangentBasis(none, noUV, none, noT, noB);
    EXPECT_TRUE(noT.empty() && noB.empty());
}

TEST(TangentBasis, OrthonormalBasisIsRightHandedEverywhere) {
    std::vector<glm::dvec3> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0},
                                       glm::normalize(glm::dvec3(1e-9, 1e-9, -1)), glm::normalize(glm::dvec3(1, 1, 1))};
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    for (int i = 0; i < 1000; ++i) normals.push_back(glm::normalize(glm::dvec3(g(rng), g(rng), g(rng))));
    for (const glm::dvec3& n : normals) {
        glm::dvec3 t, b;
        ogl::orthonormalBasis(n, t, b);
        EXPECT_NEAR(glm::length(t), 1.0, 1e-12);
        EXPECT_NEAR(glm::length(b), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(t, n), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(b, n), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(t, b), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(glm::cross(n, t) - b), 0.0, 1e-12);
    }
}

TEST(TangentBasis, IndexVboTbnSumsTheCornersItMerges) {
    // A unit quad as two triangles sharing corners 0 and 2, then a second quad folded up along
    // x = 1 with its own normal (so its corners on the fold do not merge with the first quad's).
    Corners c;
    c.triangle({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0}, {1, 0}, {1, 1}, kZ);
    c.triangle({0, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0}, {1, 1}, {0, 1}, kZ);
    vec3 up(-1, 0, 0);
    c.triangle({1, 0, 0}, {1, 0, 2}, {1, 1, 2}, {1, 0}, {2, 0}, {2, 1}, up);
    Basis r = basisOf(c);
    std::vector<unsigned int> indices;
    std::vector<vec3> v, n, t, b;
    std::vector<vec2> uv;
    indexVBO_TBN(c.v, c.uv, c.n, r.t, r.b, indices, v, uv, n, t, b);
    ASSERT_EQ(v.size(), 7u);
    ASSERT_EQ(indices.size(), 9u);
    // Shared corners: the sum of two unit tangents (length 2), not their average or normalised.
    expectNear(t[indices[0]], {2, 0, 0});
    expectNear(b[indices[0]], {0, 2, 0});
    expectNear(t[indices[2]], {2, 0, 0});
    expectNear(t[indices[1]], {1, 0, 0});
    // In general: every output vertex holds the sum of its corners' vectors.
    std::vector<vec3> sumT(v.size(), vec3(0)), sumB(v.size(), vec3(0));
    for (size_t i = 0; i < indices.size(); ++i) sumT[indices[i]] += r.t[i], sumB[indices[i]] += r.b[i];
    for (size_t k = 0; k < v.size(); ++k) {
        expectNear(t[k], sumT[k]);
        expectNear(b[k], sumB[k]);
        // The sums stay orthogonal to the vertex normal here (all corners share it), but are not unit.
        EXPECT_LT(std::fabs(glm::dot(t[k], glm::normalize(n[k]))), 1e-5f);
    }
    // The folded quad (u along +Z there): its own tangent, orthogonal to its normal.
    expectNear(glm::normalize(t[indices[6]]), glm::normalize(vec3(0, 0, 1) - up * glm::dot(up, vec3(0, 0, 1))));
}
