// Lesson 18's generated textures, decoded with common/texture's DDS reader: particle.DDS is a soft
// white disc with alpha falling to 0 at its rim (and particle.mesh its tight polygons),
// ExampleBillboard.DDS a health-bar frame.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tutorial18_particles/particles.hpp"
#include "common/texture.hpp"

namespace {

namespace fs = std::filesystem;

// Generates `name` with tools/assetgen and decodes its top level, top row first (as stored).
struct Decoded {
    ogl::DdsImage dds;
    std::vector<uint8_t> rgba;
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(dds.width) + size_t(x)) * 4]; }
};

// The bytes of `name` as tools/assetgen writes it.
bool generate(const std::string& name, std::vector<uint8_t>& bytes, std::string& error) {
    fs::path dir = fs::temp_directory_path() / ("ogl_particle_assets_" + std::to_string(getpid()));
    std::string cmd = "'" + std::string(OGL_BUILD_DIR) + "/tools/assetgen' --out '" + dir.string() + "' " + name +
                      " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return error = "assetgen failed: " + cmd, false;
    std::ifstream in(dir / name, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    fs::remove_all(dir);
    return true;
}

bool generateAndDecode(const std::string& name, Decoded& out, std::string& error) {
    std::vector<uint8_t> bytes;
    if (!generate(name, bytes, error)) return false;
    if (!ogl::decodeDDS(bytes.data(), bytes.size(), out.dds, error)) return false;
    const ogl::DdsImage::Level& top = out.dds.levels[0];
    // decodeDDS hands back GL row order (bottom first); decompressDXT keeps the blocks' order.
    if (!ogl::decompressDXT(out.dds.format, top.bytes.data(), top.bytes.size(), top.width, top.height, out.rgba))
        return error = "cannot decompress", false;
    return true;
}

}  // namespace

TEST(ParticleAssets, ParticleIsAWhiteDiscWhoseAlphaFallsSmoothlyToZeroAtTheRim) {
    Decoded d;
    std::string error;
    ASSERT_TRUE(generateAndDecode("particle.DDS", d, error)) << error;
    EXPECT_EQ(d.dds.format, ogl::DdsImage::Format::DXT5);
    ASSERT_EQ(d.dds.width, 64);
    ASSERT_EQ(d.dds.height, 64);
    EXPECT_EQ(d.dds.levels.size(), 3u) << "64x64 to 16x16: the tight particle's levels";
    EXPECT_GE(d.at(31, 31)[3], 245);
    for (int corner : {0, 63}) {
        EXPECT_EQ(d.at(corner, corner)[3], 0);
        EXPECT_EQ(d.at(corner, 63 - corner)[3], 0);
    }
    EXPECT_EQ(d.at(0, 32)[3], 0);
    EXPECT_EQ(d.at(32 + 23, 32)[3], 0) << "0 beyond the rim, 0.34 of the side from the centre";
    EXPECT_GT(d.at(32 + 20, 32)[3], 0) << "inside it";
    // About halfway out, (1 - r²)^1.5 (DXT5's alpha ramp is within about 1/14 of it).
    const double r = (42.5 - 32) / (0.34 * 64);
    EXPECT_NEAR(d.at(42, 32)[3], std::pow(1 - r * r, 1.5) * 255, 18);
    int previous = 256;
    for (int x = 32; x < 64; ++x) {  // outward along a radius: never more opaque
        int a = d.at(x, 32)[3];
        EXPECT_LE(a, previous + 4) << "x " << x;
        previous = std::min(previous, a);
        if (a > 0) {
            for (int c = 0; c < 3; ++c) EXPECT_EQ(d.at(x, 32)[c], 255) << "white, so the tint is the particle's colour";
        }
    }
}

// particle.mesh against particle.DDS as a renderer gets it, level by level: each polygon holds
// every texel with alpha (grown by the half texel bilinear filtering reaches) of its level and of
// the finer ones, which a trilinear read between them takes; and each is at most 70 % of the
// quad, the fragments it saves. A polygon made for a finer level does not hold a coarser one's.
TEST(ParticleAssets, TheTightMeshHoldsEveryTexelWithAlphaOfItsLevelAndTheFinerOnesInAtMost70PercentOfTheQuad) {
    std::vector<uint8_t> ddsBytes, meshBytes;
    std::string error;
    ASSERT_TRUE(generate("particle.DDS", ddsBytes, error)) << error;
    ASSERT_TRUE(generate("particle.mesh", meshBytes, error)) << error;
    ogl::DdsImage dds;
    ASSERT_TRUE(ogl::decodeDDS(ddsBytes.data(), ddsBytes.size(), dds, error)) << error;
    ogl::ParticleMesh mesh;
    ASSERT_TRUE(ogl::parseParticleMesh(std::string(meshBytes.begin(), meshBytes.end()), "particle.mesh", mesh, error))
        << error;
    ASSERT_EQ(mesh.levels.size(), dds.levels.size()) << "a polygon for every level stored";
    std::vector<std::vector<uint8_t>> texels;
    for (const ogl::DdsImage::Level& l : dds.levels) {
        texels.emplace_back();
        ASSERT_TRUE(ogl::decompressDXT(dds.format, l.bytes.data(), l.bytes.size(), l.width, l.height, texels.back()));
    }
    for (size_t polygon = 0; polygon < mesh.levels.size(); ++polygon) {
        const std::vector<glm::vec2>& p = mesh.levels[polygon];
        EXPECT_EQ(p.size(), 8u);
        double area = 0;
        for (size_t i = 0; i < p.size(); ++i) area += 0.5 * double(p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y);
        EXPECT_LE(area, 0.7) << "level " << polygon;
        for (size_t level = 0; level <= polygon; ++level) {
            const ogl::DdsImage::Level& l = dds.levels[level];
            EXPECT_TRUE(ogl::polygonCoversTexels(p, texels[level], l.width, l.height, error))
                << "level " << polygon << "'s polygon, level " << level << ": " << error;
        }
    }
    const ogl::DdsImage::Level& coarsest = dds.levels.back();
    EXPECT_FALSE(ogl::polygonCoversTexels(mesh.levels[0], texels.back(), coarsest.width, coarsest.height, error))
        << "the coarser level's alpha reaches beyond level 0's polygon";
}

TEST(ParticleAssets, BillboardIsADarkFrameAroundATranslucentInside) {
    Decoded d;
    std::string error;
    ASSERT_TRUE(generateAndDecode("ExampleBillboard.DDS", d, error)) << error;
    EXPECT_EQ(d.dds.format, ogl::DdsImage::Format::DXT5);
    ASSERT_EQ(d.dds.width, 256);
    ASSERT_EQ(d.dds.height, 32);
    EXPECT_EQ(d.dds.levels.size(), 9u) << "down to 1x1";
    for (int x : {0, 255})
        for (int y : {0, 31}) EXPECT_EQ(d.at(x, y)[3], 0) << "rounded corner " << x << "," << y;
    const uint8_t* frame = d.at(3, 16);
    EXPECT_EQ(frame[3], 255);
    EXPECT_LT(frame[0] + frame[1] + frame[2], 3 * 60) << "dark";
    // Where the shader draws the green bar (UV x 0.04..LifeLevel, y 0.3..0.7): translucent grey.
    for (int x : {20, 128, 240}) {
        const uint8_t* inside = d.at(x, 16);
        EXPECT_GT(inside[3], 90);
        EXPECT_LT(inside[3], 210);
        EXPECT_NEAR(inside[0], inside[2], 12) << "grey";
        EXPECT_GT(inside[0], 80);
    }
}

// particle_atlas.DDS (--animate on): 4x4 frames of 64x64, frame 0 at the picture's top left. Each
// frame's rim is transparent; from frame to frame the puff grows (alpha reaches farther out) and
// thins (its centre gets more transparent).
TEST(ParticleAssets, AtlasFramesAreAPuffThatSwellsAndFadesWithTransparentRims) {
    Decoded d;
    std::string error;
    ASSERT_TRUE(generateAndDecode("particle_atlas.DDS", d, error)) << error;
    EXPECT_EQ(d.dds.format, ogl::DdsImage::Format::DXT5);
    ASSERT_EQ(d.dds.width, 256);
    ASSERT_EQ(d.dds.height, 256);
    // decodeDDS gives rows bottom first: the picture's row y is row 255 - y here.
    auto alpha = [&](int frame, int x, int y) { return int(d.at((frame % 4) * 64 + x, 255 - ((frame / 4) * 64 + y))[3]); };
    int previousCentre = 256, previousReach = -1;
    for (int frame = 0; frame < 16; ++frame) {
        for (int i = 0; i < 64; ++i) {  // the cell's border: nothing bleeds into a neighbour
            EXPECT_EQ(alpha(frame, i, 0), 0);
            EXPECT_EQ(alpha(frame, i, 63), 0);
            EXPECT_EQ(alpha(frame, 0, i), 0);
            EXPECT_EQ(alpha(frame, 63, i), 0);
        }
        int centre = alpha(frame, 32, 32), reach = 0;
        for (int x = 32; x < 64; ++x)
            if (alpha(frame, x, 32) > 8) reach = x - 32;
        EXPECT_LT(centre, previousCentre + 4) << "frame " << frame << " thins";
        EXPECT_GE(reach, previousReach) << "frame " << frame << " grows";
        previousCentre = std::min(previousCentre, centre), previousReach = std::max(previousReach, reach);
    }
    EXPECT_GE(alpha(0, 32, 32), 245);
    EXPECT_NEAR(alpha(15, 32, 32), 0.3 * 255, 18);
    EXPECT_LT(alpha(0, 32 + 16, 32), 20) << "frame 0 is small";
    EXPECT_GT(alpha(15, 32 + 16, 32), 30) << "frame 15 fills the cell";
}
