#include <gtest/gtest.h>

#include <GL/glew.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "common/vboindexer.hpp"

namespace {

struct Corners {
    std::vector<glm::vec3> v, n, t, b;
    std::vector<glm::vec2> uv;
    void add(glm::vec3 p, glm::vec2 u, glm::vec3 nn, glm::vec3 tt = glm::vec3(0), glm::vec3 bb = glm::vec3(0)) {
        v.push_back(p);
        uv.push_back(u);
        n.push_back(nn);
        t.push_back(tt);
        b.push_back(bb);
    }
};

struct Indexed {
    std::vector<unsigned int> indices;
    std::vector<glm::vec3> v, n, t, b;
    std::vector<glm::vec2> uv;
};

Indexed indexed(const Corners& c) {
    Indexed out;
    indexVBO(c.v, c.uv, c.n, out.indices, out.v, out.uv, out.n);
    EXPECT_EQ(out.indices.size(), c.v.size());
    EXPECT_EQ(out.uv.size(), out.v.size());
    EXPECT_EQ(out.n.size(), out.v.size());
    return out;
}

Indexed indexedTBN(const Corners& c, ogl::TBNAccumulate accumulate = ogl::TBNAccumulate::Sum) {
    Indexed out;
    indexVBO_TBN(c.v, c.uv, c.n, c.t, c.b, out.indices, out.v, out.uv, out.n, out.t, out.b, accumulate);
    EXPECT_EQ(out.indices.size(), c.v.size());
    EXPECT_EQ(out.t.size(), out.v.size());
    EXPECT_EQ(out.b.size(), out.v.size());
    return out;
}

// A cube of 12 triangles: each face's two triangles as 6 corners, with the face's normal and
// per-corner uvs (0,0) (1,0) (1,1) (0,1).
Corners cube(bool faceAttributes) {
    Corners c;
    const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec2 uvs[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec3& n : normals) {
        glm::vec3 u = n.z != 0 ? glm::vec3(1, 0, 0) : n.y != 0 ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
        glm::vec3 w = glm::cross(n, u);
        glm::vec3 quad[4] = {n - u - w, n + u - w, n + u + w, n - u + w};
        for (int k : {0, 1, 2, 0, 2, 3})
            c.add(quad[k], faceAttributes ? uvs[k] : glm::vec2(0), faceAttributes ? n : glm::vec3(0));
    }
    return c;
}

// `count` corners drawn from `pool` distinct vertices whose components lie on a 0.25 grid away
// from zero, so that equal values are bit-identical and different ones differ by at least 0.25.
Corners randomMesh(std::mt19937& rng, size_t pool, size_t count) {
    std::uniform_int_distribution<int> grid(1, 12), pick(0, int(pool) - 1);
    auto value = [&] { return 0.25f * float(grid(rng)); };
    Corners distinct;
    for (size_t i = 0; i < pool; ++i)
        distinct.add({value(), value(), value()}, {value(), value()}, {value(), value(), value()});
    Corners c;
    for (size_t i = 0; i < count; ++i) {
        size_t k = size_t(pick(rng));
        c.add(distinct.v[k], distinct.uv[k], distinct.n[k], {value(), value(), value()}, {value(), value(), value()});
    }
    return c;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(VboIndexer, ExpandingTheIndicesGivesBackTheInput) {
    std::mt19937 rng(7);
    Corners c = randomMesh(rng, 50, 600);
    Indexed out = indexed(c);
    EXPECT_EQ(out.v.size(), [&] {  // the number of distinct corners
        std::vector<size_t> firsts;
        for (size_t i = 0; i < c.v.size(); ++i) {
            bool seen = false;
            for (size_t f : firsts) seen = seen || (c.v[f] == c.v[i] && c.uv[f] == c.uv[i] && c.n[f] == c.n[i]);
            if (!seen) firsts.push_back(i);
        }
        return firsts.size();
    }());
    for (size_t i = 0; i < c.v.size(); ++i) {
        ASSERT_LT(out.indices[i], out.v.size());
        EXPECT_EQ(out.v[out.indices[i]], c.v[i]);
        EXPECT_EQ(out.uv[out.indices[i]], c.uv[i]);
        EXPECT_EQ(out.n[out.indices[i]], c.n[i]);
    }
}

TEST(VboIndexer, NewVerticesAreNumberedInOrderOfFirstUse) {
    Corners c;
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1});
    c.add({2, 0, 0}, {0, 0}, {0, 0, 1});
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1});
    c.add({3, 0, 0}, {0, 0}, {0, 0, 1});
    c.add({2, 0, 0}, {0, 0}, {0, 0, 1});
    Indexed out = indexed(c);
    EXPECT_EQ(out.indices, (std::vector<unsigned int>{0, 1, 0, 2, 1}));
    EXPECT_EQ(out.v, (std::vector<glm::vec3>{{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}));
}

TEST(VboIndexer, CubeWithFaceNormalsHas24VerticesAndWithPositionsOnly8) {
    Corners hard = cube(true);
    ASSERT_EQ(hard.v.size(), 36u);
    EXPECT_EQ(indexed(hard).v.size(), 24u);
    Indexed shared = indexed(cube(false));
    EXPECT_EQ(shared.v.size(), 8u);
    for (const glm::vec3& p : shared.v) EXPECT_EQ(std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z), 3.0f);
}

TEST(VboIndexer, DifferentUvOrNormalKeepsVerticesApart) {
    Corners c;
    c.add({1, 2, 3}, {0, 0}, {0, 0, 1});
    c.add({1, 2, 3}, {0, 0.5f}, {0, 0, 1});
    c.add({1, 2, 3}, {0, 0}, {0, 1, 0});
    c.add({1, 2, 3.0000005f}, {0, 0}, {0, 0, 1});  // no tolerance: one ulp apart is different
    EXPECT_EQ(indexed(c).v.size(), 4u);
}

TEST(VboIndexer, MoreThan65535VerticesNeedUnsignedInt) {
    Corners c;
    for (int i = 0; i < 70000; ++i) c.add({float(i), 0, 0}, {0, 0}, {0, 0, 1});
    c.add({69999.0f, 0, 0}, {0, 0}, {0, 0, 1});
    Indexed out = indexed(c);
    ASSERT_EQ(out.v.size(), 70000u);
    EXPECT_EQ(out.indices[65536], 65536u);
    EXPECT_EQ(out.indices.back(), 69999u);
    std::vector<uint8_t> bytes;
    EXPECT_EQ(ogl::packIndices(out.indices, bytes), unsigned(GL_UNSIGNED_INT));
    ASSERT_EQ(bytes.size(), out.indices.size() * 4);
    std::vector<unsigned int> back(out.indices.size());
    std::memcpy(back.data(), bytes.data(), bytes.size());
    EXPECT_EQ(back, out.indices);
}

TEST(VboIndexer, SmallMeshesPackToUnsignedShort) {
    Indexed out = indexed(cube(true));
    std::vector<uint8_t> bytes;
    EXPECT_EQ(ogl::packIndices(out.indices, bytes), unsigned(GL_UNSIGNED_SHORT));
    ASSERT_EQ(bytes.size(), out.indices.size() * 2);
    for (size_t i = 0; i < out.indices.size(); ++i) {
        uint16_t index;
        std::memcpy(&index, &bytes[2 * i], 2);
        EXPECT_EQ(index, out.indices[i]);
    }
}

TEST(VboIndexer, PackIndicesSwitchesTypeExactlyAt65536) {
    std::vector<uint8_t> bytes;
    EXPECT_EQ(ogl::packIndices({0, 65535, 7}, bytes), unsigned(GL_UNSIGNED_SHORT));
    EXPECT_EQ(bytes.size(), 6u);
    uint16_t largest;
    std::memcpy(&largest, &bytes[2], 2);
    EXPECT_EQ(largest, 65535);
    EXPECT_EQ(ogl::packIndices({0, 65536, 7}, bytes), unsigned(GL_UNSIGNED_INT));
    EXPECT_EQ(bytes.size(), 12u);
    EXPECT_EQ(ogl::packIndices({}, bytes), unsigned(GL_UNSIGNED_SHORT));
    EXPECT_TRUE(bytes.empty());
}

TEST(VboIndexer, NegativeZeroMergesWithPositiveZero) {
    Corners c;
    c.add({0.0f, 1, 0}, {0.0f, 0.5f}, {0, 0.0f, 1});
    c.add({-0.0f, 1, 0}, {-0.0f, 0.5f}, {0, -0.0f, 1});
    Indexed out = indexed(c);
    EXPECT_EQ(out.v.size(), 1u);
    EXPECT_EQ(out.indices, (std::vector<unsigned int>{0, 0}));
    EXPECT_FALSE(std::signbit(out.v[0].x));  // the first corner's values are kept
}

TEST(VboIndexer, NanInputTerminatesAndMergesNanWithNan) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    float otherNan;
    uint32_t bits = 0xFFC01234u;  // negative, another payload
    std::memcpy(&otherNan, &bits, sizeof bits);
    ASSERT_TRUE(std::isnan(otherNan));
    Corners c;
    c.add({nan, 0, 0}, {0, 0}, {0, 0, 1});
    c.add({otherNan, 0, 0}, {0, 0}, {0, 0, 1});
    c.add({0, nan, 0}, {0, 0}, {0, 0, 1});  // NaN in another component: a different vertex
    c.add({0, 0, 0}, {0, 0}, {0, 0, 1});
    c.add({0, 0, 0}, {nan, nan}, {nan, nan, nan});
    c.add({0, 0, 0}, {nan, nan}, {nan, nan, nan});
    Indexed out = indexed(c);
    EXPECT_EQ(out.indices, (std::vector<unsigned int>{0, 0, 1, 2, 3, 3}));
    EXPECT_TRUE(sameBits(out.v[0].x, nan));

    Corners many;  // a map keyed on NaN with operator< would break; ours must stay linear and sane
    for (int i = 0; i < 10000; ++i) many.add({nan, float(i % 100), nan}, {nan, 0}, {0, 0, nan});
    EXPECT_EQ(indexed(many).v.size(), 100u);
}

// The table starts sized from the corner count and grows when many corners are new vertices;
// -0 and other NaN payloads of early vertices must still find them after it has grown.
TEST(VboIndexer, SignedZerosAndNanPayloadsStillMergeAfterTheTableGrows) {
    float otherNan;
    uint32_t bits = 0xFF812345u;
    std::memcpy(&otherNan, &bits, sizeof bits);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    Corners c;
    c.add({0.0f, 1, 2}, {nan, 0}, {0, 0, 1});
    for (int i = 0; i < 5000; ++i) c.add({float(i + 1), 0, 0}, {0, float(i)}, {0, 1, 0});  // all new: grows
    c.add({-0.0f, 1, 2}, {otherNan, -0.0f}, {-0.0f, 0, 1});
    c.add({2500.0f, 0, 0}, {0, 2499.0f}, {-0.0f, 1, -0.0f});
    Indexed out = indexed(c);
    ASSERT_EQ(out.v.size(), 5001u);
    EXPECT_EQ(out.indices[5001], 0u);
    EXPECT_EQ(out.indices[5002], 2500u);
}

TEST(VboIndexer, ShorterAttributeVectorsReadAsZero) {
    Corners c = cube(false);
    std::vector<glm::vec2> noUvs;
    std::vector<glm::vec3> noNormals;
    Indexed out;
    indexVBO(c.v, noUvs, noNormals, out.indices, out.v, out.uv, out.n);
    EXPECT_EQ(out.v.size(), 8u);
    EXPECT_EQ(out.uv, std::vector<glm::vec2>(8, glm::vec2(0)));
    EXPECT_EQ(out.n, std::vector<glm::vec3>(8, glm::vec3(0)));
}

TEST(VboIndexer, OutputsAreClearedFirst) {
    Corners c = cube(true);
    Indexed out = indexed(c);
    indexVBO(c.v, c.uv, c.n, out.indices, out.v, out.uv, out.n);
    EXPECT_EQ(out.v.size(), 24u);
    EXPECT_EQ(out.indices.size(), 36u);
}

TEST(VboIndexer, TbnSumsTheTangentsOfMergedVertices) {
    Corners c;
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});
    c.add({2, 0, 0}, {0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1}, {0.5f, 0.5f, 0}, {0, 2, 0});  // merges with the first: tangents differ
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1}, {0, 0, 0.25f}, {-1, 0, 0});
    Indexed out = indexedTBN(c);
    EXPECT_EQ(out.indices, (std::vector<unsigned int>{0, 1, 0, 0}));
    ASSERT_EQ(out.v.size(), 2u);
    EXPECT_EQ(out.t[0], glm::vec3(1.5f, 0.5f, 0.25f));  // summed, not normalised
    EXPECT_EQ(out.b[0], glm::vec3(-1, 3, 0));
    EXPECT_EQ(out.t[1], glm::vec3(1, 0, 0));
    Indexed plain = indexed(c);
    EXPECT_EQ(plain.indices, out.indices);
    EXPECT_EQ(plain.v, out.v);
}

TEST(VboIndexer, TbnNormalizedAddsEachCornersUnitVector) {
    // Lesson 13's exercise: the same corners as above, each vector normalised before it is added.
    Corners c;
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});
    c.add({2, 0, 0}, {0, 0}, {0, 0, 1}, {3, 0, 0}, {0, 0, 0});  // alone: normalised; a zero stays zero
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1}, {0.5f, 0.5f, 0}, {0, 2, 0});
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1}, {0, 0, 0.25f}, {-1, 0, 0});
    Indexed out = indexedTBN(c, ogl::TBNAccumulate::Normalized);
    EXPECT_EQ(out.indices, (std::vector<unsigned int>{0, 1, 0, 0}));
    const float h = std::sqrt(0.5f);
    EXPECT_NEAR(glm::length(out.t[0] - glm::vec3(1 + h, h, 1)), 0.0f, 1e-6f);
    EXPECT_EQ(out.b[0], glm::vec3(-1, 2, 0));
    EXPECT_EQ(out.t[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(out.b[1], glm::vec3(0, 0, 0));
    // Where the merged vectors differ in length, the two ways point differently: the sum leans
    // towards the longer one (the more stretched texture), the normalised sum bisects them.
    Corners skew;
    skew.add({0, 0, 0}, {0, 0}, {0, 0, 1}, {1, 0, 0});
    skew.add({0, 0, 0}, {0, 0}, {0, 0, 1}, {0, 4, 0});
    glm::vec3 summed = indexedTBN(skew).t[0], normalised = indexedTBN(skew, ogl::TBNAccumulate::Normalized).t[0];
    EXPECT_NEAR(std::atan2(summed.y, summed.x), std::atan2(4.0f, 1.0f), 1e-6f);
    EXPECT_NEAR(std::atan2(normalised.y, normalised.x), std::atan2(1.0f, 1.0f), 1e-6f);
}

TEST(VboIndexer, TbnMissingTangentsReadAsZero) {
    Corners c = cube(true);
    std::vector<glm::vec3> none;
    Indexed out;
    indexVBO_TBN(c.v, c.uv, c.n, none, none, out.indices, out.v, out.uv, out.n, out.t, out.b);
    EXPECT_EQ(out.t, std::vector<glm::vec3>(24, glm::vec3(0)));
    EXPECT_EQ(out.b.size(), 24u);
}

// ---------------------------------------------------------------------------------------------
// The original's algorithms (baselines for the benchmark)

TEST(VboIndexerBaseline, MapVersionAgreesWithTheFastOneOnBitExactData) {
    std::mt19937 rng(11);
    for (int round = 0; round < 20; ++round) {
        Corners c = randomMesh(rng, 1 + size_t(round) * 13, 300);
        Indexed fast = indexed(c);
        std::vector<unsigned short> indices;
        std::vector<glm::vec3> v, n;
        std::vector<glm::vec2> uv;
        ogl::baseline::indexVBO_map(c.v, c.uv, c.n, indices, v, uv, n);
        EXPECT_EQ(std::vector<unsigned int>(indices.begin(), indices.end()), fast.indices);
        EXPECT_EQ(v, fast.v);
        EXPECT_EQ(uv, fast.uv);
        EXPECT_EQ(n, fast.n);
    }
}

TEST(VboIndexerBaseline, MapVersionKeepsSignedZerosApartAsTheOriginalDid) {
    Corners c;
    c.add({0.0f, 1, 0}, {0, 0}, {0, 0, 1});
    c.add({-0.0f, 1, 0}, {0, 0}, {0, 0, 1});
    std::vector<unsigned short> indices;
    std::vector<glm::vec3> v, n;
    std::vector<glm::vec2> uv;
    ogl::baseline::indexVBO_map(c.v, c.uv, c.n, indices, v, uv, n);
    EXPECT_EQ(v.size(), 2u);  // bitwise: the caveat of the original's fast version
    EXPECT_EQ(indexed(c).v.size(), 1u);
}

TEST(VboIndexerBaseline, MapVersionWrapsPast65535AsTheOriginalDid) {
    Corners c;
    for (int i = 0; i < 70000; ++i) c.add({float(i), 0, 0}, {0, 0}, {0, 0, 1});
    std::vector<unsigned short> indices;
    std::vector<glm::vec3> v, n;
    std::vector<glm::vec2> uv;
    ogl::baseline::indexVBO_map(c.v, c.uv, c.n, indices, v, uv, n);
    EXPECT_EQ(v.size(), 70000u);
    EXPECT_EQ(indices[65536], 0u);  // the silent wrap that our 32-bit indices avoid
    EXPECT_EQ(indexed(c).indices[65536], 65536u);
}

TEST(VboIndexerBaseline, QuadraticTbnAgreesWithTheFastOneWhenValuesAreFarApartOrEqual) {
    std::mt19937 rng(5);
    for (int round = 0; round < 20; ++round) {
        Corners c = randomMesh(rng, 1 + size_t(round) * 7, 200);
        Indexed fast = indexedTBN(c);
        std::vector<unsigned short> indices;
        std::vector<glm::vec3> v, n, t, b;
        std::vector<glm::vec2> uv;
        ogl::baseline::indexVBO_TBN_quadratic(c.v, c.uv, c.n, c.t, c.b, indices, v, uv, n, t, b);
        EXPECT_EQ(std::vector<unsigned int>(indices.begin(), indices.end()), fast.indices);
        EXPECT_EQ(v, fast.v);
        EXPECT_EQ(uv, fast.uv);
        EXPECT_EQ(n, fast.n);
        EXPECT_EQ(t, fast.t);  // the same sums in the same order: bit-identical
        EXPECT_EQ(b, fast.b);
    }
}

TEST(VboIndexerBaseline, QuadraticTbnMergesWithinTheOriginalsTolerance) {
    Corners c;
    c.add({1, 0, 0}, {0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});
    c.add({1.005f, 0, 0}, {0.009f, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});  // within 0.01
    c.add({1.02f, 0, 0}, {0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0});        // not
    std::vector<unsigned short> indices;
    std::vector<glm::vec3> v, n, t, b;
    std::vector<glm::vec2> uv;
    ogl::baseline::indexVBO_TBN_quadratic(c.v, c.uv, c.n, c.t, c.b, indices, v, uv, n, t, b);
    EXPECT_EQ(indices, (std::vector<unsigned short>{0, 0, 1}));
    EXPECT_EQ(t[0], glm::vec3(2, 0, 0));
    EXPECT_EQ(indexedTBN(c).v.size(), 3u);  // ours: exact
}
