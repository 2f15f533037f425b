// tools/lightmapbaker (lesson 15): the BVH against brute force, the lighting estimates from first
// principles, dilation, determinism and the noise estimate; and assetgen's room.obj atlas it bakes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "common/objloader.hpp"
#include "tools/lightmapbaker/bake.hpp"
#include "tools/lightmapbaker/bvh.hpp"

namespace {

namespace fs = std::filesystem;
using lightmap::Bvh;
using lightmap::Ray;

// Two triangles spanning the rectangle origin + [0,1]u + [0,1]v, facing cross(u, v); UVs map it onto
// uvLo..uvHi.
void addQuad(lightmap::Mesh& m, glm::vec3 o, glm::vec3 u, glm::vec3 v, glm::vec2 uvLo = glm::vec2(0),
             glm::vec2 uvHi = glm::vec2(0)) {
    const glm::vec3 p[4] = {o, o + u, o + u + v, o + v};
    const glm::vec2 t[4] = {uvLo, {uvHi.x, uvLo.y}, uvHi, {uvLo.x, uvHi.y}};
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    for (int k : {0, 1, 2, 0, 2, 3}) m.positions.push_back(p[k]), m.uvs.push_back(t[k]), m.normals.push_back(n);
}

// A closed box (for occluders), UVs unused.
void addBox(lightmap::Mesh& m, glm::vec3 lo, glm::vec3 hi) {
    const glm::vec3 d = hi - lo;
    const glm::vec3 x(d.x, 0, 0), y(0, d.y, 0), z(0, 0, d.z);
    addQuad(m, lo, y, x), addQuad(m, lo + z, x, y);      // -z, +z
    addQuad(m, lo, z, y), addQuad(m, lo + x, y, z);      // -x, +x
    addQuad(m, lo, x, z), addQuad(m, lo + y, z, x);      // -y, +y
}

// A lit test scene: a floor chart filling most of the atlas, with a floating box over part of it.
lightmap::Mesh floorWithBox() {
    lightmap::Mesh m;
    addQuad(m, {-4, 0, 4}, {8, 0, 0}, {0, 0, -8}, {0.1f, 0.1f}, {0.9f, 0.9f});
    addBox(m, {-1, 1, -1}, {1, 1.5f, 1});
    return m;
}

lightmap::Lights sunOnly() {
    lightmap::Lights l;
    l.sunDirection = {0, 1, 0};
    l.lampIntensity = glm::vec3(0);
    return l;
}

float luma(glm::vec3 c) { return glm::dot(c, glm::vec3(0.2126f, 0.7152f, 0.0722f)); }

bool bruteForce(const std::vector<glm::vec3>& corners, const Ray& ray, float& t, uint32_t& tri) {
    bool found = false;
    for (uint32_t i = 0; i * 3 < corners.size(); ++i) {
        float ti;
        if (lightmap::intersectTriangle(ray, corners[3 * i], corners[3 * i + 1], corners[3 * i + 2], ti) &&
            (!found || ti < t))
            t = ti, tri = i, found = true;
    }
    return found;
}

}  // namespace

TEST(Bvh, ClosestAndAnyHitMatchBruteForceOnRandomTriangles) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> pos(-5, 5), unit(-1, 1), size(0.05f, 2.0f);
    std::vector<glm::vec3> corners;
    for (int i = 0; i < 600; ++i) {
        glm::vec3 c(pos(rng), pos(rng), pos(rng));
        float s = size(rng);
        for (int k = 0; k < 3; ++k) corners.push_back(c + s * glm::vec3(unit(rng), unit(rng), unit(rng)));
    }
    Bvh bvh(corners);
    ASSERT_EQ(bvh.triangleCount(), 600u);
    EXPECT_GT(bvh.nodeCount(), 100u);  // it did split

    int hits = 0;
    for (int i = 0; i < 5000; ++i) {
        Ray ray;
        ray.origin = glm::vec3(pos(rng), pos(rng), pos(rng)) * 1.3f;
        ray.direction = glm::vec3(unit(rng), unit(rng), unit(rng)) * (0.5f + size(rng));
        if (i % 10 == 0) ray.direction = glm::vec3(0), ray.direction[i / 10 % 3] = i % 20 ? 1.0f : -1.0f;  // axis rays
        if (!(glm::length(ray.direction) > 0)) continue;
        if (i % 3 == 0) ray.tMax = size(rng) * 3;
        float t = 0;
        uint32_t tri = 0;
        const bool expected = bruteForce(corners, ray, t, tri);
        lightmap::Hit hit;
        ASSERT_EQ(bvh.closestHit(ray, hit), expected) << "ray " << i;
        ASSERT_EQ(bvh.occluded(ray), expected) << "ray " << i;
        if (!expected) continue;
        ++hits;
        EXPECT_NEAR(hit.t, t, 1e-5f) << "ray " << i;
        EXPECT_EQ(hit.triangle, tri) << "ray " << i;
    }
    EXPECT_GT(hits, 1000);  // the comparison covered plenty of hits, not only misses
}

TEST(Bvh, EmptyMeshAndParallelRaysMiss) {
    Bvh empty({});
    lightmap::Hit hit;
    EXPECT_FALSE(empty.closestHit(Ray{}, hit));
    EXPECT_FALSE(empty.occluded(Ray{}));
    Bvh one({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    EXPECT_TRUE(one.closestHit(Ray{{0.2f, 0.2f, 1}, {0, 0, -1}}, hit));
    EXPECT_FLOAT_EQ(hit.t, 1.0f);
    EXPECT_TRUE(one.occluded(Ray{{0.2f, 0.2f, -1}, {0, 0, 1}}));  // two-sided
    EXPECT_FALSE(one.occluded(Ray{{0.2f, 0.2f, 0}, {1, 0, 0}}));   // in the plane
    EXPECT_FALSE(one.occluded(Ray{{0.2f, 0.2f, 1}, {0, 0, -1}, 0.0f, 0.5f}));  // beyond tMax
}

TEST(Lightmap, AmbientOcclusionIsOneOnAnOpenPlaneAndLowerInACorner) {
    lightmap::Mesh plane;
    addQuad(plane, {-50, 0, 50}, {100, 0, 0}, {0, 0, -100});
    Bvh open(plane.positions);
    EXPECT_EQ(lightmap::ambientOcclusion(open, {0, 0, 0}, {0, 1, 0}, 256, 100, 1), 1.0f);

    // A wall at x = 0 facing +x meets the floor: a 90° corner. At the corner line the wall blocks
    // the half x < 0 of the cosine-weighted hemisphere: AO = 0.5. One unit away, with occluders
    // counted up to 2 units, it blocks the directions with x <= -0.5: cosine-weighted directions are
    // uniform on the unit disc below them, and that segment is 19.6 % of it, so AO = 0.804.
    lightmap::Mesh corner = plane;
    addQuad(corner, {0, 0, 50}, {0, 0, -100}, {0, 50, 0});
    Bvh bvh(corner.positions);
    EXPECT_NEAR(lightmap::ambientOcclusion(bvh, {0.01f, 0, 0}, {0, 1, 0}, 256, 2, 1), 0.5f, 0.03f);
    EXPECT_NEAR(lightmap::ambientOcclusion(bvh, {1.0f, 0, 0}, {0, 1, 0}, 256, 2, 1), 0.804f, 0.03f);
    // Limited to a distance shorter than the wall is away, nothing occludes.
    EXPECT_EQ(lightmap::ambientOcclusion(bvh, {1.0f, 0, 0}, {0, 1, 0}, 256, 0.9f, 1), 1.0f);
}

TEST(Lightmap, TexelBehindAnOccluderIsDarkerThanOneInTheOpen) {
    const lightmap::Mesh m = floorWithBox();
    Bvh bvh(m.positions);
    const lightmap::Lights lights = sunOnly();
    glm::vec3 under = lightmap::shadeTexel(bvh, lights, {0, 0, 0}, {0, 1, 0}, 64, 3).radiance;
    glm::vec3 open = lightmap::shadeTexel(bvh, lights, {3, 0, 3}, {0, 1, 0}, 64, 3).radiance;
    // In the open: albedo * (sun * cos ~1 + sky * AO ~1); under the box: the sky past its sides only.
    EXPECT_NEAR(luma(open), lights.albedo * (luma(lights.sunColor) * std::cos(lights.sunRadius) + luma(lights.skyColor)),
                0.05f);
    EXPECT_LT(luma(under), 0.35f * luma(open));
    EXPECT_GT(luma(under), 0.0f);  // the sky still reaches in from the sides
}

TEST(Lightmap, DilationFillsExactlyTheEmptyTexelsNearChartsAndKeepsCoveredOnes) {
    const int W = 40, H = 30, passes = 3;
    std::vector<glm::vec3> texels(W * H, glm::vec3(0));
    std::vector<uint8_t> filled(W * H, 0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> value(0.2f, 0.8f);
    auto chart = [&](int x0, int y0, int x1, int y1) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) texels[y * W + x] = glm::vec3(value(rng)), filled[y * W + x] = 1;
    };
    chart(2, 2, 10, 8), chart(20, 5, 23, 25), chart(30, 20, 39, 29), chart(12, 14, 13, 15);
    const std::vector<glm::vec3> before = texels;
    const std::vector<uint8_t> covered = filled;
    lightmap::dilate(texels, filled, W, H, passes);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int i = y * W + x;
            if (covered[i]) {
                EXPECT_EQ(filled[i], 1);
                EXPECT_EQ(texels[i], before[i]) << x << "," << y;
                continue;
            }
            int distance = 1 << 20;  // Chebyshev distance to the nearest covered texel
            for (int v = 0; v < H; ++v)
                for (int u = 0; u < W; ++u)
                    if (covered[v * W + u]) distance = std::min(distance, std::max(std::abs(u - x), std::abs(v - y)));
            EXPECT_EQ(filled[i] != 0, distance <= passes) << x << "," << y << " at distance " << distance;
            if (filled[i]) {
                EXPECT_EQ(filled[i], 2);
                EXPECT_GE(texels[i].x, 0.2f - 1e-6f);  // a mean of chart values, nothing made up
                EXPECT_LE(texels[i].x, 0.8f + 1e-6f);
            } else {
                EXPECT_EQ(texels[i], glm::vec3(0));
            }
        }
}

TEST(Lightmap, RasterizationCoversEveryTexelTheChartTouches) {
    lightmap::Mesh m;
    // A chart on texels [10,20) x [5,12) of a 32x32 map, edges on texel boundaries.
    addQuad(m, {0, 0, 0}, {10, 0, 0}, {0, 7, 0}, glm::vec2(10, 5) / 32.0f, glm::vec2(20, 12) / 32.0f);
    const lightmap::Coverage cov = lightmap::rasterize(m, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const size_t i = size_t(y) * 32 + size_t(x);
            const bool touches = x >= 9 && x <= 20 && y >= 4 && y <= 12;  // inside, or sharing an edge or corner
            ASSERT_EQ(cov.triangle[i] >= 0, touches) << x << "," << y;
            if (!touches) continue;
            // One world unit per texel here: the centre, clamped onto the chart.
            glm::vec3 expect(std::clamp(float(x) + 0.5f, 10.0f, 20.0f) - 10, std::clamp(float(y) + 0.5f, 5.0f, 12.0f) - 5, 0);
            EXPECT_NEAR(glm::length(cov.position[i] - expect), 0.0f, 1e-4f) << x << "," << y;
            EXPECT_EQ(cov.normal[i], glm::vec3(0, 0, 1));
        }
}

TEST(Lightmap, BakesWithTheSameSeedAreByteIdenticalWhateverTheThreads) {
    const lightmap::Mesh m = floorWithBox();
    lightmap::Settings s;
    s.size = 64, s.samples = 8, s.seed = 11;
    const std::vector<uint8_t> a = lightmap::encodeLightmapDDS(lightmap::bake(m, s));
    const std::vector<uint8_t> b = lightmap::encodeLightmapDDS(lightmap::bake(m, s));
    s.threads = 1;
    const std::vector<uint8_t> c = lightmap::encodeLightmapDDS(lightmap::bake(m, s));
    s.seed = 12;
    const std::vector<uint8_t> d = lightmap::encodeLightmapDDS(lightmap::bake(m, s));
    EXPECT_EQ(a, b);
    EXPECT_EQ(a, c);
    EXPECT_NE(a, d);  // and the seed matters
    // 64x64 DXT1: 128-byte header and 7 levels of 8-byte blocks.
    EXPECT_EQ(a.size(), 128u + 8u * (256 + 64 + 16 + 4 + 1 + 1 + 1));
}

TEST(Lightmap, MoreSamplesGiveALowerNoiseEstimate) {
    const lightmap::Mesh m = floorWithBox();
    lightmap::Settings s;
    s.size = 64;
    std::vector<double> noise;
    for (int samples : {4, 16, 64}) {
        s.samples = samples;
        lightmap::Lightmap map = lightmap::bake(m, s);
        EXPECT_GT(map.covered, 2000u);
        noise.push_back(map.noise);
    }
    EXPECT_GT(noise[0], 0.0);
    EXPECT_LT(noise[1], 0.75 * noise[0]);  // 1/sqrt(N) would be 0.5
    EXPECT_LT(noise[2], 0.75 * noise[1]);
    EXPECT_GT(noise[2], 0.0);
}

// Running the programs: assetgen's room.obj and the baker's command line.
namespace {

int run(const std::string& command, std::string& output) {
    output.clear();
    std::FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return -1;
    char buf[512];
    while (size_t n = std::fread(buf, 1, sizeof buf, p)) output.append(buf, n);
    int status = pclose(p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kTools = std::string(OGL_BUILD_DIR) + "/tools/";

class LightmapRoom : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("ogl_lightmap_" + std::to_string(getpid()));
        fs::create_directories(dir_);
        std::string output;
        ASSERT_EQ(run("'" + kTools + "assetgen' --out '" + dir_.string() + "' room.obj", output), 0) << output;
        std::ifstream in(dir_ / "room.obj");
        std::stringstream text;
        text << in.rdbuf();
        std::string error;
        ASSERT_TRUE(ogl::parseOBJ(text.str(), "room.obj", positions_, uvs_, normals_, error)) << error;
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<glm::vec2> uvs_;
};

}  // namespace

TEST_F(LightmapRoom, AtlasChartsAreDisjointTexelRectanglesWithAMarginAndOneDensity) {
    const float R = 512, M = 8;  // tools/assetgen/lightmap_room.hpp
    struct Chart {
        glm::vec2 lo, hi;  // texels
        float density;     // texels per world unit
    };
    std::vector<Chart> charts;
    ASSERT_EQ(uvs_.size() % 6, 0u);
    for (size_t q = 0; q < uvs_.size(); q += 6) {  // each flat rectangle is two triangles in a row
        Chart c{glm::vec2(1e9f), glm::vec2(-1e9f), 0};
        float uvArea = 0, worldArea = 0;
        for (size_t t = q; t < q + 6; t += 3) {
            glm::vec2 a = uvs_[t] * R, b = uvs_[t + 1] * R, d = uvs_[t + 2] * R;
            uvArea += 0.5f * ((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x));
            worldArea += 0.5f * glm::length(glm::cross(positions_[t + 1] - positions_[t], positions_[t + 2] - positions_[t]));
            for (glm::vec2 p : {a, b, d}) {
                c.lo = glm::min(c.lo, p), c.hi = glm::max(c.hi, p);
                EXPECT_NEAR(p.x, std::round(p.x), 1e-3f);  // corners on texel boundaries
                EXPECT_NEAR(p.y, std::round(p.y), 1e-3f);
            }
        }
        // A rectangle, counter-clockwise (not mirrored), covering its own bounding box.
        EXPECT_GT(uvArea, 0.0f);
        EXPECT_NEAR(uvArea, (c.hi.x - c.lo.x) * (c.hi.y - c.lo.y), 1e-2f);
        EXPECT_GE(std::min(c.lo.x, c.lo.y), M - 1e-2f);  // the atlas border is a margin too
        EXPECT_LE(std::max(c.hi.x, c.hi.y), R - M + 1e-2f);
        c.density = std::sqrt(uvArea / worldArea);
        charts.push_back(c);
    }
    EXPECT_EQ(charts.size(), 43u);  // 13 room rectangles and 6 boxes of 5 faces
    for (size_t i = 0; i < charts.size(); ++i)
        for (size_t j = i + 1; j < charts.size(); ++j) {
            float gap = std::max(std::max(charts[j].lo.x - charts[i].hi.x, charts[i].lo.x - charts[j].hi.x),
                                 std::max(charts[j].lo.y - charts[i].hi.y, charts[i].lo.y - charts[j].hi.y));
            EXPECT_GE(gap, M - 1e-2f) << "charts " << i << " and " << j;  // the OBJ has 6 decimals
        }
    std::vector<float> d;
    for (const Chart& c : charts) d.push_back(c.density);
    std::sort(d.begin(), d.end());
    EXPECT_GT(d.front(), 0.85f * d[d.size() / 2]);  // rounding to whole texels shows most on thin strips
    EXPECT_LT(d.back(), 1.25f * d[d.size() / 2]);
    EXPECT_GT(d[d.size() / 2], 10.0f);  // texels per unit at 512
}

TEST_F(LightmapRoom, BakerWritesAFullDxt1MipChainAndReportsNoise) {
    std::string output;
    const std::string out = (dir_ / "lightmap.DDS").string();
    ASSERT_EQ(run("'" + kTools + "lightmapbaker' --obj '" + (dir_ / "room.obj").string() + "' --out '" + out +
                      "' --size 128 --samples 4 --png '" + (dir_ / "preview.png").string() + "'",
                  output),
              0)
        << output;
    EXPECT_NE(output.find("lightmapbaker: 50%"), std::string::npos) << output;
    EXPECT_NE(output.find("texels lit in"), std::string::npos) << output;
    EXPECT_NE(output.find("noise "), std::string::npos) << output;
    EXPECT_NE(output.find("(DXT1, 128x128, 8 mips)"), std::string::npos) << output;
    std::ifstream in(out, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t blocks = 0;
    for (int s = 128; s >= 1; s /= 2) blocks += size_t((s + 3) / 4) * size_t((s + 3) / 4);
    EXPECT_EQ(bytes.size(), 128 + 8 * blocks);
    EXPECT_TRUE(fs::exists(dir_ / "preview.png"));
}

TEST_F(LightmapRoom, BakerRejectsBadInputWithOneLine) {
    const std::string baker = "'" + kTools + "lightmapbaker' ";
    const std::string obj = " --obj '" + (dir_ / "room.obj").string() + "' --out '" + (dir_ / "x.DDS").string() + "'";
    for (const std::string& args :
         {std::string(" --obj '") + (dir_ / "missing.obj").string() + "' --out x.DDS", obj + " --samples abc",
          obj + " --samples 1", obj + " --size 100", obj + " --size 0x40", obj + " --seed -1", obj + " --threads",
          obj + " --bogus 1", std::string(" --out x.DDS")}) {
        std::string output;
        EXPECT_EQ(run(baker + args, output), 1) << args << "\n" << output;
        EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << args << "\n" << output;
        EXPECT_EQ(output.rfind("lightmapbaker: ", 0), 0u) << output;
    }
    EXPECT_FALSE(fs::exists(dir_ / "x.DDS"));
}
