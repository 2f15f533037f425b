// Lesson 18's generated textures, decoded with common/texture's DDS reader: particle.DDS is a soft
// white disc with alpha falling to 0 at its rim, ExampleBillboard.DDS a health-bar frame.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/texture.hpp"

namespace {

namespace fs = std::filesystem;

// Generates `name` with tools/assetgen and decodes its top level, top row first (as stored).
struct Decoded {
    ogl::DdsImage dds;
    std::vector<uint8_t> rgba;
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(dds.width) + size_t(x)) * 4]; }
};

bool generateAndDecode(const std::string& name, Decoded& out, std::string& error) {
    fs::path dir = fs::temp_directory_path() / ("ogl_particle_assets_" + std::to_string(getpid()));
    std::string cmd = "'" + std::string(OGL_BUILD_DIR) + "/tools/assetgen' --out '" + dir.string() + "' " + name +
                      " >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return error = "assetgen failed: " + cmd, false;
    std::ifstream in(dir / name, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    fs::remove_all(dir);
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
    EXPECT_EQ(d.dds.levels.size(), 7u) << "a full mip chain";
    EXPECT_GE(d.at(31, 31)[3], 245);
    for (int corner : {0, 63}) {
        EXPECT_EQ(d.at(corner, corner)[3], 0);
        EXPECT_EQ(d.at(corner, 63 - corner)[3], 0);
    }
    EXPECT_EQ(d.at(0, 32)[3], 0) << "0 at the rim";
    // Halfway out, (1 - r²)² = 0.5625 (DXT5's alpha ramp is within about 1/14 of it).
    EXPECT_NEAR(d.at(48, 32)[3], 0.5625 * 255, 18);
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
