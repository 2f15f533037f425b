#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/framework/image.hpp"

namespace {
ogl::Image solid(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
    ogl::Image img;
    img.width = w;
    img.height = h;
    for (int i = 0; i < w * h; ++i) img.rgb.insert(img.rgb.end(), {r, g, b});
    return img;
}
}  // namespace

TEST(Image, PngRoundTripKeepsPixelsAndOrientation) {
    ogl::Image img = solid(5, 3, 10, 20, 30);
    img.rgb[0] = 255;  // top-left red channel
    auto path = (std::filesystem::temp_directory_path() / "ogl_image_roundtrip.png").string();
    std::string error;
    ASSERT_TRUE(ogl::writePNG(path, img, error)) << error;
    ogl::Image back;
    ASSERT_TRUE(ogl::readPNG(path, back, error)) << error;
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.rgb, img.rgb);
    std::filesystem::remove(path);
}

TEST(Image, ReadingAMissingFileFailsWithItsName) {
    ogl::Image img;
    std::string error;
    EXPECT_FALSE(ogl::readPNG("/nonexistent/x.png", img, error));
    EXPECT_NE(error.find("/nonexistent/x.png"), std::string::npos);
}

TEST(ImageDiff, CountsPixelsOverTheToleranceAndComputesPsnr) {
    ogl::Image a = solid(10, 10, 100, 100, 100), b = a;
    auto same = ogl::compareImages(a, b, 8);
    EXPECT_TRUE(same.sameSize);
    EXPECT_EQ(same.failing, 0u);
    EXPECT_TRUE(std::isinf(same.psnr));
    b.rgb[0] = 108;  // within tolerance 8
    b.rgb[4] = 109;  // pixel 1, green: over it
    ogl::Image diff;
    auto d = ogl::compareImages(a, b, 8, &diff);
    EXPECT_EQ(d.failing, 1u);
    EXPECT_EQ(d.maxChannelDiff, 9);
    EXPECT_DOUBLE_EQ(d.failFraction(), 0.01);
    double mse = (64.0 + 81.0) / 300.0;
    EXPECT_NEAR(d.psnr, 10 * std::log10(255.0 * 255.0 / mse), 1e-9);
    EXPECT_EQ(diff.rgb[3], 255);  // the failing pixel is red in the diff image
    EXPECT_EQ(diff.rgb[4], 0);
}

TEST(ImageDiff, DifferentSizesNeverMatch) {
    ogl::ImageDiff d = ogl::compareImages(solid(2, 2, 0, 0, 0), solid(2, 3, 0, 0, 0), 255);
    EXPECT_FALSE(d.sameSize);
    // Even a test that reads only the failing count, at the loosest tolerance, sees no match.
    EXPECT_EQ(d.failing, 6u);
    EXPECT_EQ(d.pixels, 6u);
    EXPECT_DOUBLE_EQ(d.failFraction(), 1.0);
    EXPECT_EQ(d.psnr, 0.0);
}

TEST(ImageDiff, AnEmptyPictureNeverMatches) {
    ogl::Image none;  // what an unreadable screenshot leaves
    ogl::ImageDiff d = ogl::compareImages(none, none, 255);
    EXPECT_FALSE(d.sameSize);
    EXPECT_GT(d.failing, 0u);
    EXPECT_DOUBLE_EQ(d.failFraction(), 1.0);
    EXPECT_GT(ogl::compareImages(none, solid(4, 4, 0, 0, 0), 255).failing, 0u);
}
