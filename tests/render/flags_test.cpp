// Flags whose picture equals their base's by design (cases.txt's same-as-base lines), told apart
// another way: here, by giving the flag a file only it would load.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include <stb_image_write.h>

#include "common/framework/image.hpp"
#include "lesson_runner.hpp"

// --format tga must load uvtemplate.tga: with a plain red one in --assets, the cube is red; the
// BMP of the same run's folders is the usual picture.
TEST(FormatTga, LoadsTheTgaFile) {
    std::string dir = tempPath("red_tga");
    std::filesystem::create_directories(dir);
    std::vector<unsigned char> red(16 * 16 * 3);
    for (size_t i = 0; i < red.size(); i += 3) red[i] = 220, red[i + 1] = 30, red[i + 2] = 30;
    ASSERT_TRUE(stbi_write_tga((dir + "/uvtemplate.tga").c_str(), 16, 16, 3, red.data()));
    LessonRun tga = renderLesson("tutorial05_textured_cube", "egl", "--format tga --assets " + dir);
    LessonRun bmp = renderLesson("tutorial05_textured_cube", "egl", "--format bmp --assets " + dir);
    ASSERT_EQ(tga.exitCode, 0) << tga.output;
    ASSERT_EQ(bmp.exitCode, 0) << bmp.output;
    auto isRed = [](const uint8_t* p) { return p[0] > 200 && p[1] < 50 && p[2] < 50; };
    size_t redTga = 0, redBmp = 0;
    for (int y = 0; y < tga.image.height; ++y)
        for (int x = 0; x < tga.image.width; ++x) {
            redTga += isRed(tga.image.at(x, y));
            redBmp += isRed(bmp.image.at(x, y));
        }
    // The cube covers about a fifth of the picture at the default pose (measured 40,000 pixels).
    EXPECT_GT(redTga, 20000u) << "the cube is not the red TGA's colour";
    EXPECT_LT(redBmp, 2000u) << "--format bmp read the TGA";  // uvtemplate.bmp's own red: 418 pixels
    std::filesystem::remove_all(dir);
}
