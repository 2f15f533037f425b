// Lesson 13's generated assets (tools/assetgen bricks.cpp, cylinder.cpp): the normal map against
// its layout and convention, the three pictures sharing one layout, and the cylinder's geometry,
// UVs and handedness. The pictures are read with common/texture's decoders (GL row order), the
// OBJ with tinyobjloader.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_obj_loader.h>

#include "common/objloader.hpp"
#include "common/tangentspace.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"

namespace {

namespace fs = std::filesystem;

// The layout of tools/assetgen/bricks.hpp: 512x512, 4 bricks a row, 8 rows of 64 texels, joints 8 wide.
constexpr int kSize = 512, kRow = 64, kBrick = 128;

class BrickAssets : public ::testing::Test {
public:
    // A picture as RGB rows, top row first (canvas order, as the generator draws it).
    struct Picture {
        int width = 0, height = 0;
        std::vector<uint8_t> rgb;
        const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
    };

protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("ogl_bricks_" + std::to_string(getpid()));
        std::string cmd = "'" + std::string(OGL_BUILD_DIR) + "/tools/assetgen' --out '" + dir_.string() +
                          "' cylinder.obj cylinder.mtl diffuse.DDS normal.bmp specular.DDS >/dev/null 2>&1";
        int status = std::system(cmd.c_str());
        ok_ = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    void SetUp() override { ASSERT_TRUE(ok_) << "assetgen failed (is it built?)"; }

    static std::vector<uint8_t> bytes(const char* name) {
        std::ifstream in(dir_ / name, std::ios::binary);
        return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    static Picture bmp(const char* name) {
        std::vector<uint8_t> b = bytes(name);
        ogl::Pixels p;
        std::string error;
        EXPECT_TRUE(ogl::decodeBMP(b.data(), b.size(), p, error)) << error;
        return topFirst(p.width, p.height, p.channels, p.data);
    }
    static Picture dds(const char* name) {
        std::vector<uint8_t> b = bytes(name);
        ogl::DdsImage image;
        std::string error;
        EXPECT_TRUE(ogl::decodeDDS(b.data(), b.size(), image, error)) << error;
        EXPECT_EQ(image.format, ogl::DdsImage::Format::DXT1);
        EXPECT_EQ(image.levels.size(), 10u) << "a full mip chain";
        const auto& level = image.levels.at(0);
        std::vector<uint8_t> rgba;
        EXPECT_TRUE(ogl::decompressDXT(image.format, level.bytes.data(), level.bytes.size(), level.width,
                                       level.height, rgba));
        return topFirst(level.width, level.height, 4, rgba);
    }
    static Picture topFirst(int w, int h, int channels, const std::vector<uint8_t>& glRows) {
        Picture p{w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 3)};
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c)
                    p.rgb[(size_t(y) * size_t(w) + size_t(x)) * 3 + size_t(c)] =
                        glRows[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * size_t(channels) + size_t(c)];
        return p;
    }

    static fs::path dir_;
    static bool ok_;
};
fs::path BrickAssets::dir_;
bool BrickAssets::ok_ = false;

glm::vec3 decode(const uint8_t* p) { return glm::vec3(p[0], p[1], p[2]) / 255.0f * 2.0f - 1.0f; }

// Texels in the middle of the mortar joints: the horizontal joints at y = 64k, the vertical ones
// at x = 128k (+64 in odd rows), along the middle of each row.
template <typename F>
void forJointCentres(F f) {
    for (int k = 0; k < kSize / kRow; ++k)
        for (int x = 0; x < kSize; ++x) f(x, k * kRow);
    for (int row = 0; row < kSize / kRow; ++row)
        for (int k = 0; k < kSize / kBrick; ++k)
            for (int y = row * kRow + 8; y < row * kRow + kRow - 8; ++y) f(k * kBrick + (row % 2 ? kBrick / 2 : 0), y);
}

// The mean of channel c over a rectangle [x0,x1) x [y0,y1) of every brick of row 0 and row 1.
double brickStripMean(const BrickAssets::Picture& p, int c, int x0, int x1, int y0, int y1) {
    double sum = 0;
    int n = 0;
    for (int row = 0; row < 2; ++row)
        for (int k = 0; k < kSize / kBrick; ++k)
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) {
                    int bx = (k * kBrick + (row % 2 ? kBrick / 2 : 0) + x) % kSize, by = row * kRow + y;
                    sum += p.at(bx, by)[c], ++n;
                }
    return sum / n;
}

}  // namespace

TEST_F(BrickAssets, NormalMapIsUnitNormalsFacingOut) {
    Picture n = bmp("normal.bmp");
    ASSERT_EQ(n.width, kSize);
    ASSERT_EQ(n.height, kSize);
    int blue = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::vec3 v = decode(n.at(x, y));
            ASSERT_NEAR(glm::length(v), 1.0f, 0.02f) << x << "," << y;
            ASSERT_GT(v.z, 0.5f) << "no texel tilts more than 60 degrees";
            blue += v.z > 0.9f;  // within 26 degrees of straight out
        }
    EXPECT_GT(blue, kSize * kSize * 8 / 10) << "mostly blue: flat brick faces and mortar";
}

TEST_F(BrickAssets, MortarIsFlatBlueInTheNormalMapAndBlackInTheSpecularMap) {
    Picture n = bmp("normal.bmp"), s = dds("specular.DDS"), d = dds("diffuse.DDS");
    int notFlat = 0, notBlack = 0, notGrey = 0, count = 0;
    forJointCentres([&](int x, int y) {
        const uint8_t* p = n.at(x, y);
        notFlat += !(p[0] == 128 && p[1] == 128 && p[2] == 255);
        notBlack += s.at(x, y)[0] > 8;
        const uint8_t* c = d.at(x, y);
        notGrey += !(c[0] > 130 && std::abs(c[0] - c[2]) < 30);  // light grey, not brick red
        ++count;
    });
    EXPECT_GT(count, 5000);
    EXPECT_EQ(notFlat, 0);
    EXPECT_EQ(notBlack, 0);
    EXPECT_EQ(notGrey, 0);
}

TEST_F(BrickAssets, BrickBevelsFollowTheOpenGlConvention) {
    // Within a brick of row 0 (x 4..124, y 4..60 seen from the top-left): its right edge slopes
    // down towards +u, so the normal leans +X (red up); its top edge (towards +v, up in the
    // picture) leans +Y (green up); left and bottom the other way. The face between is flat.
    Picture n = bmp("normal.bmp");
    EXPECT_GT(brickStripMean(n, 0, 119, 124, 16, 48), 160) << "right bevel: +X";
    EXPECT_LT(brickStripMean(n, 0, 4, 9, 16, 48), 96) << "left bevel: -X";
    EXPECT_GT(brickStripMean(n, 1, 24, 104, 4, 9), 160) << "top bevel: +Y (v grows up)";
    EXPECT_LT(brickStripMean(n, 1, 24, 104, 55, 60), 96) << "bottom bevel: -Y";
    EXPECT_NEAR(brickStripMean(n, 0, 24, 104, 16, 48), 128, 6) << "the face is flat";
    EXPECT_NEAR(brickStripMean(n, 1, 24, 104, 16, 48), 128, 6);
    // The other maps: bricks red-brown in the diffuse, shiny-ish grey in the specular.
    Picture d = dds("diffuse.DDS"), s = dds("specular.DDS");
    EXPECT_GT(brickStripMean(d, 0, 24, 104, 16, 48), brickStripMean(d, 2, 24, 104, 16, 48) + 50);
    double grey = brickStripMean(s, 0, 24, 104, 16, 48);
    EXPECT_GT(grey, 70);
    EXPECT_LT(grey, 200);
}

TEST_F(BrickAssets, CylinderIsClosedOutwardAndNeedsNoHandednessFlip) {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    ASSERT_TRUE(tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, (dir_ / "cylinder.obj").c_str(),
                                 dir_.c_str()))
        << err;
    EXPECT_TRUE(warn.empty()) << warn;
    ASSERT_EQ(materials.size(), 1u);
    EXPECT_EQ(materials[0].diffuse_texname, "diffuse.DDS");
    ASSERT_EQ(shapes.size(), 1u);
    const auto& idx = shapes[0].mesh.indices;
    auto v = [&](int i) { return glm::vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]); };
    auto n = [&](int i) { return glm::vec3(attrib.normals[3 * i], attrib.normals[3 * i + 1], attrib.normals[3 * i + 2]); };
    auto t = [&](int i) { return glm::vec2(attrib.texcoords[2 * i], attrib.texcoords[2 * i + 1]); };

    std::map<std::pair<int, int>, int> edges;
    size_t side = 0;
    for (size_t k = 0; k < idx.size(); k += 3) {
        glm::vec3 p[3];
        glm::vec2 uv[3];
        for (int c = 0; c < 3; ++c) {
            p[c] = v(idx[k + c].vertex_index), uv[c] = t(idx[k + c].texcoord_index);
            ++edges[{idx[k + c].vertex_index, idx[k + (c + 1) % 3].vertex_index}];
            EXPECT_LE(std::hypot(p[c].x, p[c].z), 1.0f + 1e-5f);
            EXPECT_LE(std::fabs(p[c].y), 1.5f + 1e-5f);
        }
        glm::vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
        ASSERT_GT(glm::length(face), 1e-6f);
        glm::vec3 smooth = n(idx[k].normal_index) + n(idx[k + 1].normal_index) + n(idx[k + 2].normal_index);
        EXPECT_GT(glm::dot(face, smooth), 0.0f) << "triangle " << k / 3 << ": CCW seen from outside";
        EXPECT_GT(glm::dot(face, p[0] + p[1] + p[2]), 0.0f) << "and facing away from the centre";
        // The text's per-triangle T and B: right-handed with the face normal, so the
        // handedness fix of computeTangentBasis never fires on this mesh.
        glm::vec3 dp1 = p[1] - p[0], dp2 = p[2] - p[0];
        glm::vec2 du1 = uv[1] - uv[0], du2 = uv[2] - uv[0];
        float r = 1.0f / (du1.x * du2.y - du1.y * du2.x);
        glm::vec3 T = (dp1 * du2.y - dp2 * du1.y) * r, B = (dp2 * du1.x - dp1 * du2.x) * r;
        EXPECT_GT(glm::dot(glm::cross(face, T), B), 0.0f) << "triangle " << k / 3;
        if (std::fabs(glm::normalize(face).y) < 0.5f) {
            ++side;
            // Side: u wraps 3 times around, v twice up; T points around (+X at the front), B up.
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(uv[c].x, 0.0f);
                EXPECT_LE(uv[c].x, 3.0f);
                EXPECT_NEAR(uv[c].y, (p[c].y + 1.5f) / 3.0f * 2.0f, 1e-5f);
            }
            EXPECT_GT(glm::normalize(B).y, 0.99f);
        }
    }
    size_t open = 0;
    for (const auto& e : edges) open += e.second != 1 || edges.count({e.first.second, e.first.first}) != 1;
    EXPECT_EQ(open, 0u) << "closed: every edge shared by two opposite triangles";
    EXPECT_EQ(side, 48u * 8u * 2u);
    EXPECT_EQ(idx.size() / 3, side + 2 * 48u);
}

TEST_F(BrickAssets, CylinderTangentsAreTheAnalyticOnesSummedOrNormalized) {
    // Lesson 13's exercise, "normalise the vectors before adding them and look at the result",
    // measured: the angle of each side vertex's accumulated tangent from the cylinder's analytic
    // one, dP/du = (cos a, 0, -sin a) at the angle a = atan2(x, z). Every side triangle of this
    // cylinder has the same |dP/du|, so summing and normalising first give the same directions:
    // the picture does not change (cases.txt marks --tbn-accumulate normalized same-as-base).
    std::vector<glm::vec3> vertices, normals, tangents, bitangents;
    std::vector<glm::vec2> uvs;
    ASSERT_TRUE(loadOBJ((dir_ / "cylinder.obj").c_str(), vertices, uvs, normals));
    computeTangentBasis(vertices, uvs, normals, tangents, bitangents);
    double worst[2] = {0, 0}, worstApart = 0;
    std::vector<glm::vec3> byWay[2];
    for (int way = 0; way < 2; ++way) {
        std::vector<unsigned int> indices;
        std::vector<glm::vec3> v, n, t, b;
        std::vector<glm::vec2> uv;
        indexVBO_TBN(vertices, uvs, normals, tangents, bitangents, indices, v, uv, n, t, b,
                     way ? ogl::TBNAccumulate::Normalized : ogl::TBNAccumulate::Sum);
        for (size_t i = 0; i < v.size(); ++i) {
            if (std::fabs(n[i].y) > 0.01f) continue;  // the caps
            float a = std::atan2(v[i].x, v[i].z);
            glm::vec3 analytic(std::cos(a), 0, -std::sin(a));
            glm::vec3 along = glm::normalize(t[i]);
            worst[way] = std::max(worst[way], double(std::acos(std::min(1.0f, glm::dot(along, analytic)))));
            byWay[way].push_back(along);
        }
    }
    ASSERT_EQ(byWay[0].size(), byWay[1].size());
    ASSERT_EQ(byWay[0].size(), 9u * 49u);  // 9 rings of 48 columns, and the seam's repeated column
    for (size_t i = 0; i < byWay[0].size(); ++i)
        worstApart = std::max(worstApart, double(glm::length(byWay[0][i] - byWay[1][i])));
    // Within 0.1 degrees (measured: 0.02), though a chord of the 48 segments is 3.75 degrees off:
    // computeTangentBasis makes each corner's tangent orthogonal to the smooth normal, and what
    // remains of a chord then is the analytic direction.
    const double tenthOfADegree = 0.1 * 3.14159265 / 180;
    EXPECT_LT(worst[0], tenthOfADegree) << "sum";
    EXPECT_LT(worst[1], tenthOfADegree) << "normalized";
    EXPECT_LT(worstApart, 1e-5) << "the two ways agree on this cylinder";
    std::printf("cylinder tangents from the analytic ones: sum %.3f, normalized %.3f degrees at most; apart %.2g\n",
                worst[0] * 180 / 3.14159265, worst[1] * 180 / 3.14159265, worstApart);
}
