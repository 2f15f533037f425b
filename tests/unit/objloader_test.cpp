#include <gtest/gtest.h>

#include <tiny_obj_loader.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

#include "common/objloader.hpp"
#include "common/framework/resources.hpp"

namespace {

struct Mesh {
    std::vector<glm::vec3> v;
    std::vector<glm::vec2> uv;
    std::vector<glm::vec3> n;
};

Mesh parseOk(const std::string& text) {
    Mesh m;
    std::string error;
    EXPECT_TRUE(ogl::parseOBJ(text, "test.obj", m.v, m.uv, m.n, error)) << error;
    EXPECT_EQ(m.v.size(), m.uv.size());
    EXPECT_EQ(m.v.size(), m.n.size());
    EXPECT_EQ(m.v.size() % 3, 0u);
    return m;
}

// The error for `text`, which must be rejected; it must start with `test.obj:<line>: `.
std::string parseError(const std::string& text, size_t line) {
    Mesh m;
    std::string error;
    EXPECT_FALSE(ogl::parseOBJ(text, "test.obj", m.v, m.uv, m.n, error)) << "accepted: " << text.substr(0, 80);
    std::string prefix = "test.obj:" + std::to_string(line) + ": ";
    EXPECT_EQ(error.compare(0, prefix.size(), prefix), 0) << error;
    EXPECT_LT(error.size(), 200u) << "the message should be one short line";
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    return error;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string str(const glm::vec3& v) {
    char b[96];
    std::snprintf(b, sizeof b, "(%.9g, %.9g, %.9g)", double(v.x), double(v.y), double(v.z));
    return b;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance, const std::string& what = "") {
    EXPECT_LE(glm::length(a - b), tolerance) << what << ": " << str(a) << " vs " << str(b);
}

const char* kTriangle =
    "v 0 0 0\n"
    "v 1 0 0\n"
    "v 0 1 0\n"
    "vt 0.25 0.5\n"
    "vt 0.75 0.5\n"
    "vt 0.25 1\n"
    "vn 0 0 1\n"
    "vn 0 0.6 0.8\n";

}  // namespace

// ---------------------------------------------------------------------------------------------
// What it reads

TEST(ObjLoader, ReadsTheTextsVtVnFormIndexedPerCorner) {
    Mesh m = parseOk(std::string(kTriangle) + "f 1/1/1 2/2/2 3/3/2\n");
    ASSERT_EQ(m.v.size(), 3u);
    EXPECT_EQ(m.v[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.v[2], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.uv[0], glm::vec2(0.25f, 0.5f));
    EXPECT_EQ(m.uv[2], glm::vec2(0.25f, 1.0f));  // not flipped: our loadDDS flips rows instead
    EXPECT_EQ(m.n[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(m.n[2], glm::vec3(0, 0.6f, 0.8f));  // given normals are used as they are
}

TEST(ObjLoader, ReadsEveryFaceForm) {
    Mesh m = parseOk(std::string(kTriangle) +
                     "f 1 2 3\n"
                     "f 1/2 2/3 3/1\n"
                     "f 1//2 2//2 3//2\n"
                     "f 3/1/2 2/2/1 1/3/2\n");
    ASSERT_EQ(m.v.size(), 12u);
    // v: no uv, computed normal (the triangle faces +Z)
    EXPECT_EQ(m.uv[0], glm::vec2(0));
    EXPECT_EQ(m.n[0], glm::vec3(0, 0, 1));
    // v/vt
    EXPECT_EQ(m.uv[3], glm::vec2(0.75f, 0.5f));
    EXPECT_EQ(m.uv[5], glm::vec2(0.25f, 0.5f));
    EXPECT_EQ(m.n[4], glm::vec3(0, 0, 1));
    // v//vn
    EXPECT_EQ(m.uv[6], glm::vec2(0));
    EXPECT_EQ(m.n[7], glm::vec3(0, 0.6f, 0.8f));
    // v/vt/vn
    EXPECT_EQ(m.v[9], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.uv[10], glm::vec2(0.75f, 0.5f));
    EXPECT_EQ(m.n[10], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, MixesFormsInOneFaceAndAcrossFaces) {
    Mesh m = parseOk(std::string(kTriangle) +
                     "f 1/1/2 2 3//2\n"
                     "f 1 2/2 3\n");
    ASSERT_EQ(m.v.size(), 6u);
    EXPECT_EQ(m.uv[0], glm::vec2(0.25f, 0.5f));
    EXPECT_EQ(m.n[0], glm::vec3(0, 0.6f, 0.8f));
    EXPECT_EQ(m.uv[1], glm::vec2(0));
    EXPECT_EQ(m.n[1], glm::vec3(0, 0, 1));  // computed
    EXPECT_EQ(m.n[2], glm::vec3(0, 0.6f, 0.8f));
    EXPECT_EQ(m.uv[4], glm::vec2(0.75f, 0.5f));
    EXPECT_EQ(m.n[5], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, FansQuadsAndPentagonsFromTheFirstCorner) {
    std::string text;
    for (int i = 0; i < 5; ++i) text += "v " + std::to_string(i) + " 0 0\n";
    text += "f 1 2 3 4\nf 1 2 3 4 5\n";
    Mesh m = parseOk(text);
    const int expected[] = {0, 1, 2, 0, 2, 3,  // quad
                            0, 1, 2, 0, 2, 3, 0, 3, 4};
    ASSERT_EQ(m.v.size(), std::size(expected));
    for (size_t i = 0; i < m.v.size(); ++i) EXPECT_EQ(m.v[i].x, float(expected[i])) << "corner " << i;
}

TEST(ObjLoader, NegativeIndicesCountBackFromTheLastDefined) {
    Mesh m = parseOk(
        "v 1 0 0\nv 2 0 0\nv 3 0 0\n"
        "vt 0.5 0.5\nvn 0 0 1\n"
        "f -3/-1/-1 -2/-1/-1 -1/-1/-1\n"
        "v 4 0 0\n"
        "vt 0.25 0.75\n"
        "f -1/-1 -2/-2 -4/-1\n");
    ASSERT_EQ(m.v.size(), 6u);
    EXPECT_EQ(m.v[0].x, 1);
    EXPECT_EQ(m.v[2].x, 3);
    EXPECT_EQ(m.uv[0], glm::vec2(0.5f));
    EXPECT_EQ(m.v[3].x, 4);
    EXPECT_EQ(m.v[4].x, 3);
    EXPECT_EQ(m.v[5].x, 1);
    EXPECT_EQ(m.uv[3], glm::vec2(0.25f, 0.75f));
    EXPECT_EQ(m.uv[4], glm::vec2(0.5f));
}

TEST(ObjLoader, PositiveIndicesMayReferToLaterVertices) {
    Mesh m = parseOk("f 1 2 3\nv 1 0 0\nv 0 1 0\nv 0 0 1\n");
    ASSERT_EQ(m.v.size(), 3u);
    EXPECT_EQ(m.v[2], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, CommentsBlankLinesCrlfTabsAndRepeatedSpacesChangeNothing) {
    std::string clean = std::string(kTriangle) + "f 1/1/1 2/2/2 3/3/2\nf 3 2 1\n";
    std::string messy =
        "# a comment\r\n"
        "\r\n"
        "   \t  \n"
        "v 0 0 0 # at the end of a line\r\n"
        "v\t1   0\t\t0\r\n"
        "  v 0 1 0\r\n"
        "#v 9 9 9\n"
        "vt 0.25 0.5\r\n"
        "vt   0.75 0.5   \n"
        "vt 0.25 1#no space before it\n"
        "vn 0 0 1\n"
        "vn 0 0.6 0.8\n"
        "\n"
        "f 1/1/1\t2/2/2   3/3/2 # a face\r\n"
        "\tf 3 2 1\r\n"
        "# the last line has no newline";
    Mesh a = parseOk(clean), b = parseOk(messy);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.uv, b.uv);
    EXPECT_EQ(a.n, b.n);
    EXPECT_EQ(b.v.size(), 6u);
}

TEST(ObjLoader, IgnoresStatementsThatMakeNoTriangles) {
    Mesh m = parseOk(
        "mtllib cube.mtl\n"
        "o Cube\n"
        "g group1 group2\n"
        "s off\n"
        "s 1\n"
        "usemtl Material_ray.png\n"
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "vp 0.5 0.5\n"
        "l 1 2 3\n"
        "p 1\n"
        "cstype bezier\n"
        "some_unknown_keyword 1 2 3 / //\n"
        "f 1 2 3\n");
    EXPECT_EQ(m.v.size(), 3u);
}

TEST(ObjLoader, IgnoresTheWOfVtAndV) {
    Mesh m = parseOk("v 0 0 0 1\nv 1 0 0 0.5\nv 0 1 0 2\nvt 0.5 0.25 0.75\nvt 0.5\nf 1/1 2/2 3/1\n");
    ASSERT_EQ(m.v.size(), 3u);
    EXPECT_EQ(m.v[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.uv[0], glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(m.uv[1], glm::vec2(0.5f, 0.0f));  // v defaults to 0
}

TEST(ObjLoader, ReadsVertexColoursAsExtraIgnoredNumbers) {
    Mesh m = parseOk("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
    EXPECT_EQ(m.v[1], glm::vec3(1, 0, 0));
}

TEST(ObjLoader, ReadsEveryNumberNotation) {
    Mesh m = parseOk("v +1.5 -2.25e1 .5\nv 3. 1E+2 -0\nv 1e-50 -1e-50 0.000000000000000000000000000000000000000001\nf 1 2 3\n");
    EXPECT_EQ(m.v[0], glm::vec3(1.5f, -22.5f, 0.5f));
    EXPECT_EQ(m.v[1], glm::vec3(3.0f, 100.0f, 0.0f));
    EXPECT_TRUE(std::signbit(m.v[1].z));
    EXPECT_EQ(m.v[2].x, 0.0f);  // too small for a float: zero, not an error
    EXPECT_TRUE(std::signbit(m.v[2].y));
    EXPECT_GT(m.v[2].z, 0.0f);  // a denormal
}

// parseOBJ reads short decimals ("-0.123456", up to 9 digits) without from_chars; the floats
// must be the ones from_chars gives, bit for bit, including at the edges of that shortcut
// (2^24 as digits, 9 and 10 digits, a point at either end, signed zeros).
TEST(ObjLoader, ShortDecimalsReadExactlyAsFromChars) {
    std::vector<std::string> words = {"16777216", "16777217", "1677721.6", "1677721.7", "0.16777217", "999999999",
                                      "9999999999", "99999.9999", "0.000000001", "0.0000000001", "-0.000000",
                                      "+0.5", "-.5", "5.", "-5.", "000000007", "0000000007", "1.000000001"};
    std::mt19937 rng(11);
    for (int i = 0; i < 20000; ++i) {
        std::string w = rng() % 2 ? "-" : "";
        const int digits = 1 + int(rng() % 10), point = int(rng() % unsigned(digits + 1));
        for (int d = 0; d < digits; ++d) {
            if (d == point) w += '.';
            w += char('0' + rng() % 10);
        }
        words.push_back(w);
    }
    for (const std::string& w : words) {
        const char* b = w.data() + (w[0] == '+');
        float expected = 0;
        ASSERT_EQ(std::from_chars(b, w.data() + w.size(), expected).ec, std::errc()) << w;
        Mesh one = parseOk("v " + w + " 0 0\nf 1 1 1\n");
        uint32_t got, want;
        std::memcpy(&got, &one.v[0].x, 4);
        std::memcpy(&want, &expected, 4);
        EXPECT_EQ(got, want) << w;
    }
}

// The arrays are reserved from a count of the lines that start with "v ", "vt", "vn" and "f ";
// lines that start with spaces and polygons are not counted, and must still all be read.
TEST(ObjLoader, LinesTheReservationDoesNotCountAreStillRead) {
    std::string text;
    for (int i = 0; i < 200; ++i) text += "  v " + std::to_string(i) + " 0 0\n\tvt 0.5 0.5\n";
    for (int i = 0; i + 3 < 200; i += 4)
        text += " f " + std::to_string(i + 1) + "/1 " + std::to_string(i + 2) + "/2 " + std::to_string(i + 3) + "/3 " +
                std::to_string(i + 4) + "/4\nf " + std::to_string(i + 1) + " " + std::to_string(i + 2) + " " +
                std::to_string(i + 3) + " " + std::to_string(i + 4) + " " + std::to_string(i + 1) + "\n";
    Mesh m = parseOk(text);
    ASSERT_EQ(m.v.size(), 50u * (6 + 9));
    EXPECT_EQ(m.v[6 + 9 + 1].x, 5.0f);  // second quad's second corner: vertex 6
    EXPECT_EQ(m.v.back().x, 196.0f);    // the last pentagon's last triangle ends at its first corner
}

// Indices are read inline when they are up to 9 digits; longer ones, leading zeros and '+'
// go through from_chars and must read the same.
TEST(ObjLoader, IndicesOfEveryLengthAndSignReadAlike) {
    Mesh m = parseOk(std::string(kTriangle) + "f +1/+1/+1 0000000002/00000000002/2 -1/-1/-1\n");
    ASSERT_EQ(m.v.size(), 3u);
    EXPECT_EQ(m.v[0], glm::vec3(0, 0, 0));
    EXPECT_EQ(m.v[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.v[2], glm::vec3(0, 1, 0));
    EXPECT_EQ(m.uv[1], glm::vec2(0.75f, 0.5f));
    EXPECT_TRUE(contains(parseError(std::string(kTriangle) + "f 1 2 2147483648\n", 9), "out of range"));
    EXPECT_TRUE(contains(parseError(std::string(kTriangle) + "f 1 2 1234567890\n", 9), "past the end"));
}

TEST(ObjLoader, MissingUvsAreZero) {
    Mesh m = parseOk("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1 2 3\n");
    for (const glm::vec2& uv : m.uv) EXPECT_EQ(uv, glm::vec2(0));
}

// ---------------------------------------------------------------------------------------------
// Computed normals

TEST(ObjLoader, FlatTriangleGetsItsFaceNormalByWinding) {
    Mesh m = parseOk("v 0 0 0\nv 0 2 0\nv 0 0 3\nf 1 2 3\nf 1 3 2\nv 5 5 5\nv 6 5 5\nv 5 5 6\nf 4 5 6\n");
    ASSERT_EQ(m.n.size(), 9u);
    // 1 2 3 winds counter-clockwise seen from +X, but 1 3 2 cancels it: the two-sided triangle
    // has no direction, so its corners fall back to +Z instead of NaN.
    for (int i = 0; i < 6; ++i) EXPECT_EQ(m.n[size_t(i)], glm::vec3(0, 0, 1)) << i;
    for (int i = 6; i < 9; ++i) expectNear(m.n[size_t(i)], glm::vec3(0, -1, 0), 1e-6f);
    Mesh one = parseOk("v 0 0 0\nv 0 2 0\nv 0 0 3\nf 1 2 3\n");
    for (const glm::vec3& n : one.n) expectNear(n, glm::vec3(1, 0, 0), 1e-6f);
}

TEST(ObjLoader, CubeCornerGetsTheDiagonalNormal) {
    // A cube of shared corners where each face is 4 triangles around its centre, so every
    // corner sees the same area from each of its 3 faces.
    std::string text;
    for (int i = 0; i < 8; ++i)
        text += "v " + std::to_string(i & 1 ? 1 : -1) + " " + std::to_string(i & 2 ? 1 : -1) + " " +
                std::to_string(i & 4 ? 1 : -1) + "\n";
    // Faces as 4 corners counter-clockwise seen from outside (1-based), and their centres.
    const int faces[6][4] = {{2, 4, 8, 6}, {1, 5, 7, 3}, {3, 7, 8, 4}, {1, 2, 6, 5}, {5, 6, 8, 7}, {1, 3, 4, 2}};
    const char* centres[6] = {"1 0 0", "-1 0 0", "0 1 0", "0 -1 0", "0 0 1", "0 0 -1"};
    for (int f = 0; f < 6; ++f) {
        text += std::string("v ") + centres[f] + "\n";
        for (int k = 0; k < 4; ++k)
            text += "f " + std::to_string(faces[f][k]) + " " + std::to_string(faces[f][(k + 1) % 4]) + " " +
                    std::to_string(9 + f) + "\n";
    }
    Mesh m = parseOk(text);
    ASSERT_EQ(m.v.size(), 72u);
    for (size_t i = 0; i < m.v.size(); ++i) {
        const glm::vec3& p = m.v[i];
        if (std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z) == 3.0f)  // a corner
            expectNear(m.n[i], glm::normalize(p), 1e-6f, "corner " + str(p));
        else  // a face centre: the face's normal
            expectNear(m.n[i], p, 1e-6f, "centre " + str(p));
    }
}

TEST(ObjLoader, SmoothNormalsAreAreaWeighted) {
    // Position 1 is shared by a triangle in the XY plane (area 2) and one in the XZ plane (area 0.5).
    Mesh m = parseOk("v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 1\nv 1 0 0\nf 1 2 3\nf 1 4 5\n");
    glm::vec3 expected = glm::normalize(2.0f * glm::vec3(0, 0, 1) + 0.5f * glm::vec3(0, 1, 0));
    expectNear(m.n[0], expected, 1e-6f);
    expectNear(m.n[3], expected, 1e-6f);
    expectNear(m.n[1], glm::vec3(0, 0, 1), 1e-6f);  // only in the first triangle
    expectNear(m.n[4], glm::vec3(0, 1, 0), 1e-6f);
}

TEST(ObjLoader, DegenerateTrianglesAddNothingAndLoneOnesGetPlusZ) {
    Mesh m = parseOk(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 5 5 5\n"
        "f 1 2 3\n"     // +Z
        "f 1 2 4\n"     // collinear, shares positions 1 and 2
        "f 5 5 5\n");   // a point
    expectNear(m.n[3], glm::vec3(0, 0, 1), 1e-6f);
    expectNear(m.n[4], glm::vec3(0, 0, 1), 1e-6f);
    EXPECT_EQ(m.n[5], glm::vec3(0, 0, 1));  // position 4: no usable triangle
    for (int i = 6; i < 9; ++i) EXPECT_EQ(m.n[size_t(i)], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, HugeAndTinyCoordinatesGiveFiniteUnitNormals) {
    Mesh m = parseOk(
        "v -3e38 -3e38 0\nv 3e38 -3e38 0\nv 0 3e38 0\nf 1 2 3\n"
        "v 0 0 0\nv 1e-38 0 0\nv 0 0 1e-38\nf 4 5 6\n");
    expectNear(m.n[0], glm::vec3(0, 0, 1), 1e-6f);
    expectNear(m.n[3], glm::vec3(0, -1, 0), 1e-6f);
    for (const glm::vec3& n : m.n) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
}

TEST(ObjLoader, SphereWithoutNormalsGetsRadialNormals) {
    // A UV sphere whose positions are shared across the seam and at the poles.
    const int stacks = 24, slices = 32;
    std::string text = "v 0 1 0\n";
    for (int s = 1; s < stacks; ++s)
        for (int l = 0; l < slices; ++l) {
            double t = M_PI * s / stacks, p = 2 * M_PI * l / slices;
            char b[128];
            std::snprintf(b, sizeof b, "v %.9g %.9g %.9g\n", std::sin(t) * std::cos(p), std::cos(t), -std::sin(t) * std::sin(p));
            text += b;
        }
    text += "v 0 -1 0\n";
    auto ring = [&](int s, int l) { return 2 + (s - 1) * slices + (l % slices); };
    const int south = 2 + (stacks - 1) * slices;
    for (int l = 0; l < slices; ++l) {
        text += "f 1 " + std::to_string(ring(1, l)) + " " + std::to_string(ring(1, l + 1)) + "\n";
        for (int s = 1; s + 1 < stacks; ++s)
            text += "f " + std::to_string(ring(s, l)) + " " + std::to_string(ring(s + 1, l)) + " " +
                    std::to_string(ring(s + 1, l + 1)) + " " + std::to_string(ring(s, l + 1)) + "\n";
        text += "f " + std::to_string(ring(stacks - 1, l)) + " " + std::to_string(south) + " " +
                std::to_string(ring(stacks - 1, l + 1)) + "\n";
    }
    Mesh m = parseOk(text);
    ASSERT_EQ(m.v.size(), size_t(3 * 2 * slices * (stacks - 1)));
    for (size_t i = 0; i < m.v.size(); ++i) {
        ASSERT_TRUE(std::isfinite(m.n[i].x) && std::isfinite(m.n[i].y) && std::isfinite(m.n[i].z));
        EXPECT_GT(glm::dot(m.n[i], glm::normalize(m.v[i])), std::cos(glm::radians(2.0f))) << str(m.v[i]);
    }
}

// ---------------------------------------------------------------------------------------------
// Hostile input: false with `name:line: reason`, never a crash.

TEST(ObjLoader, RejectsIndexZero) {
    std::string base = kTriangle;
    EXPECT_TRUE(contains(parseError(base + "f 0 1 2\n", 9), "'v' index 0"));
    EXPECT_TRUE(contains(parseError(base + "f 1/0 2/1 3/1\n", 9), "'vt' index 0"));
    EXPECT_TRUE(contains(parseError(base + "\nf 1//1 2//0 3//1\n", 10), "'vn' index 0"));
}

TEST(ObjLoader, RejectsNegativeIndexBeforeTheStart) {
    std::string base = kTriangle;
    EXPECT_TRUE(contains(parseError(base + "f -1 -2 -4\n", 9), "'v' index -4 is before the first"));
    EXPECT_TRUE(contains(parseError(base + "f 1/-4 2/1 3/1\n", 9), "'vt' index -4"));
    EXPECT_TRUE(contains(parseError(base + "f 1/1/-3 2/1/-1 3/1/1\n", 9), "'vn' index -3"));
    // Counted from what is defined so far, not from the end of the file.
    EXPECT_TRUE(contains(parseError("v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n", 3), "2 defined so far"));
    parseError(base + "f 1 2 -9223372036854775808\n", 9);
}

TEST(ObjLoader, RejectsIndexPastTheEnd) {
    std::string base = kTriangle;
    EXPECT_TRUE(contains(parseError(base + "f 1 2 4\n", 9), "'v' index 4 is past the end (the file has 3)"));
    EXPECT_TRUE(contains(parseError(base + "f 1/1 2/4 3/1\n", 9), "'vt' index 4 is past the end"));
    EXPECT_TRUE(contains(parseError(base + "f 1//1 2//1 3//1\nf 1//3 2//1 3//1\n", 10), "'vn' index 3"));
    EXPECT_TRUE(contains(parseError(base + "f 1 2 99999999999\n", 9), "out of range"));
    EXPECT_TRUE(contains(parseError(base + "f 1 2 99999999999999999999999\n", 9), "out of range"));
}

TEST(ObjLoader, RejectsMalformedNumbers) {
    for (const char* bad : {"1.2.3", "1e", "abc", "1,5", "--1", "+-1", "0x10", "1.0f", "-", "+", "."}) {
        std::string text = std::string("v 0 0 0\nv 1 ") + bad + " 0\n";
        EXPECT_TRUE(contains(parseError(text, 2), "malformed number '" + std::string(bad) + "'")) << bad;
    }
    EXPECT_TRUE(contains(parseError("vt 0.5 x\n", 1), "'vt': malformed"));
    EXPECT_TRUE(contains(parseError("vn 0 0 1\nvn 0 0 1 z\n", 2), "'vn': malformed"));
}

TEST(ObjLoader, RejectsNonFiniteNumbers) {
    // NaN and infinity would reach the GPU and the normal computation; a float that overflows
    // is an error too, rather than infinity.
    for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e39", "1e999", "-3.5e38"}) {
        std::string text = std::string("v 0 0 ") + bad + "\n";
        EXPECT_TRUE(contains(parseError(text, 1), "is not a finite float")) << bad;
    }
    std::string thousandDigits = "v 0 0 1" + std::string(1000, '0') + "\n";
    EXPECT_TRUE(contains(parseError(thousandDigits, 1), "is not a finite float"));
}

TEST(ObjLoader, RejectsTooFewNumbers) {
    EXPECT_TRUE(contains(parseError("v 1 2\n", 1), "'v' needs 3 numbers, found 2"));
    EXPECT_TRUE(contains(parseError("v 0 0 0\nvt\n", 2), "'vt' needs 1 number, found 0"));
    EXPECT_TRUE(contains(parseError("vn 0 1 # 0\n", 1), "'vn' needs 3 numbers, found 2"));
}

TEST(ObjLoader, RejectsMalformedCorners) {
    std::string base = kTriangle;
    for (const char* bad : {"1/", "1//", "/1", "1/1/1/1", "a", "1-2", "1/2/x", "1///1", "1/1/", "//1", "1.5"}) {
        std::string text = base + "f 1 2 " + bad + "\n";
        EXPECT_TRUE(contains(parseError(text, 9), "malformed corner '" + std::string(bad) + "'")) << bad;
    }
}

TEST(ObjLoader, RejectsFacesWithFewerThanThreeCorners) {
    std::string base = kTriangle;
    EXPECT_TRUE(contains(parseError(base + "f 1 2 3\nf 1 2\n", 10), "'f' needs at least 3 corners, found 2"));
    EXPECT_TRUE(contains(parseError(base + "f\n", 9), "found 0"));
    EXPECT_TRUE(contains(parseError(base + "f # 1 2 3\n", 9), "found 0"));
}

TEST(ObjLoader, RejectsFilesWithoutFaces) {
    // The lessons draw at least one triangle, so a file without faces is an error at its last line.
    EXPECT_TRUE(contains(parseError("# only\n# comments\n", 2), "no faces"));
    EXPECT_TRUE(contains(parseError("", 1), "no faces"));
    EXPECT_TRUE(contains(parseError("\n\n\n", 3), "no faces"));
    EXPECT_TRUE(contains(parseError(kTriangle, 8), "no faces"));
    EXPECT_TRUE(contains(parseError("v 0 0 0\nl 1 1\np 1", 3), "no faces"));
}

TEST(ObjLoader, RejectsNulBytes) {
    std::string inNumber = std::string(kTriangle) + "f 1 2 3\nv 1 " + std::string(1, '\0') + "2 3\n";
    EXPECT_TRUE(contains(parseError(inNumber, 10), "NUL byte"));
    std::string inComment = std::string("v 0 0 0\n# x") + std::string(1, '\0') + "\n";
    EXPECT_TRUE(contains(parseError(inComment, 2), "NUL byte"));
    parseError(std::string(100, '\0'), 1);
}

TEST(ObjLoader, RejectsATenMegabyteLineOfGarbageQuickly) {
    const size_t tenMB = 10u << 20;
    auto start = std::chrono::steady_clock::now();
    std::string word = "v 1 2 3 " + std::string(tenMB, 'x') + "\n";
    EXPECT_TRUE(contains(parseError(word, 1), "malformed number 'xxxx"));
    std::string digits = "v 1 2 " + std::string(tenMB, '7') + "\n";
    EXPECT_TRUE(contains(parseError(digits, 1), "is not a finite float"));
    std::string corner = "v 0 0 0\nf 1 1 " + std::string(tenMB, '1') + "\n";
    EXPECT_TRUE(contains(parseError(corner, 2), "out of range"));
    std::string manyNumbers = "v";
    while (manyNumbers.size() < tenMB) manyNumbers += " 1.25";
    EXPECT_TRUE(contains(parseError(manyNumbers, 1), "no faces"));  // extra numbers are ignored
    std::string badPolygon = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    while (badPolygon.size() < tenMB) badPolygon += " 00000001 00000002 00000003";
    EXPECT_TRUE(contains(parseError(badPolygon + " 4\n", 4), "'v' index 4 is past the end"));
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 20.0) << "linear work on 50 MB should take well under a second";
}

TEST(ObjLoader, FansATenMegabytePolygon) {
    std::string text = "v 0 0 0\nvt 0 0\nvn 0 0 1\nv 1 0 0\nvt 1 0\nv 0 1 0\nvt 0 1\nf";
    size_t corners = 0;
    const char* cycle[3] = {" -3/-3/1", " -2/-2/-1", " -1/-1/1"};
    while (text.size() < (10u << 20)) text += cycle[corners++ % 3];
    Mesh m = parseOk(text + "\n");
    ASSERT_EQ(m.v.size(), 3 * (corners - 2));
    EXPECT_EQ(m.v[0], glm::vec3(0, 0, 0));
    const glm::vec3 positions[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    EXPECT_EQ(m.v.back(), positions[(corners - 1) % 3]);  // the last triangle is (0, N-2, N-1)
    EXPECT_EQ(m.v[m.v.size() - 2], positions[(corners - 2) % 3]);
    EXPECT_EQ(m.v[m.v.size() - 3], positions[0]);
    EXPECT_EQ(m.uv[4], glm::vec2(0, 1));
    EXPECT_EQ(m.n[5], glm::vec3(0, 0, 1));
}

TEST(ObjLoader, FailureLeavesTheOutputsAsTheyWere) {
    Mesh m;
    m.v.assign(2, glm::vec3(7));
    std::string error;
    EXPECT_FALSE(ogl::parseOBJ(std::string(kTriangle) + "f 1 2 3\nf 1 2 5\n", "x", m.v, m.uv, m.n, error));
    EXPECT_EQ(m.v.size(), 2u);
    EXPECT_TRUE(m.uv.empty());
}

TEST(ObjLoader, LoadObjReadsAFileThroughTheResourceFolders) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("ogl_objloader_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "tri.obj") << kTriangle << "f 1/1/1 2/2/2 3/3/2\n";
    std::ofstream(dir / "bad.obj") << kTriangle << "f 1/1/1 2/2/2 3/3/9\n";
    ogl::setResourceDirs({dir.string()});
    Mesh m;
    EXPECT_TRUE(loadOBJ("tri.obj", m.v, m.uv, m.n));
    EXPECT_EQ(m.v, parseOk(std::string(kTriangle) + "f 1/1/1 2/2/2 3/3/2\n").v);

    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(loadOBJ("bad.obj", m.v, m.uv, m.n));
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(err, (dir / "bad.obj").string() + ":9: 'f': 'vn' index 9 is past the end (the file has 2)\n");

    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(loadOBJ("missing.obj", m.v, m.uv, m.n));
    err = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(contains(err, "missing.obj: not found (tried " + (dir / "missing.obj").string() + ")")) << err;

    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(loadOBJ("/nonexistent/dir/cube.obj", m.v, m.uv, m.n));
    err = ::testing::internal::GetCapturedStderr();
    EXPECT_TRUE(contains(err, "/nonexistent/dir/cube.obj: not found")) << err;

    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(loadOBJ(nullptr, m.v, m.uv, m.n));
    EXPECT_FALSE(::testing::internal::GetCapturedStderr().empty());
    ogl::setResourceDirs({});
    fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// tinyobjloader as an oracle. It splits a quad along its shorter diagonal ((0,1,2),(0,2,3) when
// 0-2 is shorter, else (0,1,3),(1,2,3)) and ear-clips larger polygons, where we fan like the
// text. So: triangle meshes and quads whose 0-2 diagonal is the shorter one are compared with
// tinyobjloader's own triangulation, corner by corner in order; every other polygon is compared
// with tinyobjloader's untriangulated polygons fanned here. Normals are compared where the file
// gives them (tinyobjloader computes none); uvs that the file does not give must be zero.

namespace {

Mesh tinyobjCorners(const std::string& text, bool triangulate, std::vector<bool>& hasNormal) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = triangulate;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    EXPECT_TRUE(reader.ParseFromString(text, "", config)) << reader.Error();
    const tinyobj::attrib_t& a = reader.GetAttrib();
    Mesh m;
    hasNormal.clear();
    auto corner = [&](const tinyobj::index_t& i) {
        m.v.emplace_back(a.vertices[3 * size_t(i.vertex_index)], a.vertices[3 * size_t(i.vertex_index) + 1],
                         a.vertices[3 * size_t(i.vertex_index) + 2]);
        m.uv.push_back(i.texcoord_index < 0 ? glm::vec2(0)
                                            : glm::vec2(a.texcoords[2 * size_t(i.texcoord_index)],
                                                        a.texcoords[2 * size_t(i.texcoord_index) + 1]));
        hasNormal.push_back(i.normal_index >= 0);
        m.n.push_back(i.normal_index < 0 ? glm::vec3(0)
                                         : glm::vec3(a.normals[3 * size_t(i.normal_index)],
                                                     a.normals[3 * size_t(i.normal_index) + 1],
                                                     a.normals[3 * size_t(i.normal_index) + 2]));
    };
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        size_t offset = 0;
        for (unsigned int count : shape.mesh.num_face_vertices) {
            for (size_t i = 1; i + 1 < count; ++i) {  // the identity on triangles
                corner(shape.mesh.indices[offset]);
                corner(shape.mesh.indices[offset + i]);
                corner(shape.mesh.indices[offset + i + 1]);
            }
            offset += count;
        }
    }
    return m;
}

// Compares our corners with tinyobjloader's (triangulated by it, or fanned here), in order.
void expectSameAsTinyobj(const std::string& text, bool tinyobjTriangulates) {
    SCOPED_TRACE(tinyobjTriangulates ? "tinyobjloader's triangulation" : "tinyobjloader's polygons, fanned");
    std::vector<bool> hasNormal;
    Mesh theirs = tinyobjCorners(text, tinyobjTriangulates, hasNormal);
    Mesh ours = parseOk(text);
    ASSERT_EQ(ours.v.size(), theirs.v.size());
    ASSERT_GT(ours.v.size(), 0u);
    size_t mismatches = 0;
    for (size_t i = 0; i < ours.v.size() && mismatches < 5; ++i) {
        bool same = ours.v[i] == theirs.v[i] && ours.uv[i] == theirs.uv[i] && (!hasNormal[i] || ours.n[i] == theirs.n[i]);
        if (!same) {
            ++mismatches;
            ADD_FAILURE() << "corner " << i << " (triangle " << i / 3 << "): ours " << str(ours.v[i]) << " uv "
                          << ours.uv[i].x << "," << ours.uv[i].y << " n " << str(ours.n[i]) << "; tinyobj "
                          << str(theirs.v[i]) << " uv " << theirs.uv[i].x << "," << theirs.uv[i].y << " n "
                          << str(theirs.n[i]);
        }
    }
}

std::string fmt(const char* format, double a, double b, double c = 0) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, format, a, b, c);
    return buffer;
}

// Appends " " and the number: floats in their shortest round-trip form, ints in decimal.
void append(std::string& text, float value) {
    char b[32];
    text += ' ';
    text.append(b, std::to_chars(b, b + sizeof b, value).ptr);
}
void append(std::string& text, int value) {
    char b[16];
    text += ' ';
    text.append(b, std::to_chars(b, b + sizeof b, value).ptr);
}

// A UV sphere of triangles with v/vt/vn, the seam and the poles duplicated as exporters do.
std::string sphereObj(int stacks, int slices) {
    std::string text = "# sphere\no Sphere\n";
    for (int s = 0; s <= stacks; ++s)
        for (int l = 0; l <= slices; ++l) {
            double t = M_PI * s / stacks, p = 2 * M_PI * l / slices;
            double x = std::sin(t) * std::cos(p), y = std::cos(t), z = -std::sin(t) * std::sin(p);
            text += 'v';
            for (double c : {x, y, z}) append(text, float(c));
            text += "\nvt";
            append(text, float(l) / float(slices));
            append(text, 1.0f - float(s) / float(stacks));
            text += "\nvn";
            for (double c : {x, y, z}) append(text, std::round(float(c) * 1e4f) / 1e4f);
            text += '\n';
        }
    auto corner = [&](int s, int l) {
        int id = 1 + s * (slices + 1) + l;
        append(text, id);
        text += '/';
        text += std::to_string(id);
        text += '/';
        text += std::to_string(id);
    };
    for (int s = 0; s < stacks; ++s)
        for (int l = 0; l < slices; ++l) {
            text += 'f';
            corner(s, l), corner(s + 1, l), corner(s + 1, l + 1);
            text += "\nf";
            corner(s, l), corner(s + 1, l + 1), corner(s, l + 1);
            text += '\n';
        }
    return text;
}

// A grid of quads, sheared so that each quad's 0-2 diagonal is the shorter one, with negative
// indices and v/vt faces (no normals).
std::string shearedGridObj(int n) {
    std::string text = "g grid\n";
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            text += fmt("v %.6g %.6g %.6g\n", i * 0.1 + j * 0.05, j * 0.1, 0.01 * std::sin(i * 0.7 + j));
            text += fmt("vt %.6g %.6g\n", double(i) / n, double(j) / n);
        }
    const int total = (n + 1) * (n + 1);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            int a = j * (n + 1) + i;  // 0-based corners: (i+1,j), (i+1,j+1), (i,j+1), (i,j)
            int corners[4] = {a + 1, a + n + 2, a + n + 1, a};
            text += "f";
            for (int k : corners) text += " " + std::to_string(k - total) + "/" + std::to_string(k - total);
            text += "\n";
        }
    return text;
}

}  // namespace

TEST(ObjLoaderOracle, BlenderStyleCubeMatchesTinyobj) {
    // Laid out like the text's cube.obj: 8 v, 14 vt, 8 vn, 12 triangles (our own numbers).
    std::string text =
        "# Blender-style export\nmtllib cube.mtl\no Cube\n"
        "v 1.000000 -1.000000 -1.000000\nv 1.000000 -1.000000 1.000000\nv -1.000000 -1.000000 1.000000\n"
        "v -1.000000 -1.000000 -1.000000\nv 1.000000 1.000000 -0.999999\nv 0.999999 1.000000 1.000001\n"
        "v -1.000000 1.000000 1.000000\nv -1.000000 1.000000 -1.000000\n";
    for (int i = 0; i < 14; ++i) text += fmt("vt %.6f %.6f\n", 0.0714 * i, 1.0 - 0.0666 * i);
    text += "vn 0 -1 0\nvn 0 1 0\nvn 1 0 0\nvn -0 -0 1\nvn -1 -0 -0\nvn 0 0 -1\nvn 0.577350 0.577350 0.577350\nvn 1 -0 0\n";
    text += "usemtl Material_ray.png\ns off\n";
    const char* faces[12] = {"5/1/1 1/2/1 4/3/1", "5/1/1 4/3/1 8/4/1", "3/5/2 7/6/2 8/7/2", "3/5/2 8/7/2 4/8/2",
                             "2/9/3 6/10/3 3/11/3", "6/10/4 7/6/4 3/11/4", "1/2/5 5/1/5 2/9/5", "5/1/6 6/10/6 2/9/6",
                             "5/1/7 8/12/7 6/10/7", "8/12/7 7/13/7 6/10/7", "1/2/8 2/9/8 3/14/8", "1/2/8 3/14/8 4/3/8"};
    for (const char* f : faces) text += std::string("f ") + f + "\n";
    expectSameAsTinyobj(text, true);
}

TEST(ObjLoaderOracle, SphereOfThousandsOfTrianglesMatchesTinyobj) {
    expectSameAsTinyobj(sphereObj(48, 64), true);  // 6,144 triangles
}

TEST(ObjLoaderOracle, ShearedQuadGridWithNegativeIndicesMatchesTinyobjsSplit) {
    std::string text = shearedGridObj(60);  // 3,600 quads
    expectSameAsTinyobj(text, true);
    expectSameAsTinyobj(text, false);
}

TEST(ObjLoaderOracle, PolygonsAndMixedFormsMatchTinyobjsPolygonsFanned) {
    std::string text = "o Discs\n";
    for (int d = 0; d < 50; ++d) {  // convex n-gons, 3 to 12 corners, v//vn and v with negative indices
        int n = 3 + d % 10;
        for (int k = 0; k < n; ++k)
            text += fmt("v %.7g %.7g %.7g\n", d + std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n), d * 0.5);
        text += fmt("vn %.3f %.3f %.3f\n", 0, 0, 1);
        text += "f";
        for (int k = 0; k < n; ++k) text += " " + std::to_string(k - n) + (d % 2 ? "//-1" : "");
        text += "\n";
    }
    text += "vt 0.5 0.5\nvt 0.125 0.875 0\n";
    text += "f 1/1/1 2/2/1 3/1/1 4/2/1\n";  // quads whose diagonals decide tinyobj's split
    text += "f 4/-1 5/-2 6/-1 7/-2 8/-1\n";
    expectSameAsTinyobj(text, false);
}

TEST(ObjLoaderOracle, NumberNotationsMatchTinyobj) {
    std::string text;
    const char* numbers[] = {"0.1", "-0.5", "3.", ".25", "1E+2", "1e-3", "-7.000001", "0.123456789012345678",
                             "123456.789", "1e-30", "-2.5e+10", "0.30000001192092896", "16777217", "1.17549435e-38",
                             "-0", "00012.5000", "9.999999e-1", "3.4e38"};
    const size_t count = std::size(numbers);
    for (size_t i = 0; i < 3 * count; ++i)
        text += std::string("v ") + numbers[i % count] + " " + numbers[(i + 1) % count] + " " +
                numbers[(i + 5) % count] + "\nvt " + numbers[(i + 2) % count] + " " + numbers[(i + 7) % count] +
                "\nvn " + numbers[(i + 3) % count] + " " + numbers[(i + 4) % count] + " " +
                numbers[(i + 9) % count] + "\n";
    for (size_t i = 0; i + 2 < 3 * count; ++i)
        text += "f " + std::to_string(i + 1) + "/" + std::to_string(i + 2) + "/" + std::to_string(i + 3) + " " +
                std::to_string(i + 2) + "/" + std::to_string(i + 3) + "/" + std::to_string(i + 1) + " " +
                std::to_string(i + 3) + "/" + std::to_string(i + 1) + "/" + std::to_string(i + 2) + "\n";
    expectSameAsTinyobj(text, true);
}

// Not a timed assertion: it makes sure a million triangles parse, and prints how long it took.
TEST(ObjLoader, ParsesAMillionTriangleMesh) {
    std::string text = sphereObj(500, 1000);  // 1,000,000 triangles
    auto start = std::chrono::steady_clock::now();
    Mesh m = parseOk(text);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(m.v.size(), 3000000u);
    std::printf("parseOBJ: %.1f MB, 1M triangles in %.3f s\n", text.size() / 1e6, seconds);
}
