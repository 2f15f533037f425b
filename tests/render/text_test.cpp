// Lesson 11's overlay from first principles: the text lands in the rectangle that the virtual
// 800x600 screen gives it, at any framebuffer size, and changes nothing else of lesson 9's scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "lesson_runner.hpp"

namespace {

// A rectangle on the virtual screen: x to the right, y up, both in [0,800] x [0,600].
struct Rect {
    float x0, y0, x1, y1;
};

// How the differences between two same-sized images sit relative to `r` (mapped to pixels,
// rows top first): outside it by more than 1.5 px, inside it, and their bounding box in virtual units.
struct Diff {
    int outside = 0, inside = 0;
    float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
};

Diff diffAround(const ogl::Image& a, const ogl::Image& b, Rect r) {
    Diff d;
    const float sx = float(a.width) / 800.0f, sy = float(a.height) / 600.0f;
    // The rectangle in pixels (y down), with a margin for the edge pixels filtering touches.
    const float px0 = r.x0 * sx - 1.5f, px1 = r.x1 * sx + 1.5f;
    const float py0 = (600.0f - r.y1) * sy - 1.5f, py1 = (600.0f - r.y0) * sy + 1.5f;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            if (p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) continue;
            float cx = x + 0.5f, cy = y + 0.5f;
            bool in = cx > px0 && cx < px1 && cy > py0 && cy < py1;
            if (!in) {
                ++d.outside;
                continue;
            }
            ++d.inside;
            float vx = cx / sx, vy = 600.0f - cy / sy;
            d.minX = std::min(d.minX, vx), d.maxX = std::max(d.maxX, vx);
            d.minY = std::min(d.minY, vy), d.maxY = std::max(d.maxY, vy);
        }
    return d;
}

class TextOverlay : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(TextOverlay, TimerChangesOnlyItsRectangleOfLessonNinesScene) {
    // Same model, texture, light and camera as lesson 9: only the timer differs.
    LessonRun scene = renderLesson("tutorial09_vbo_indexing", GetParam(), "--frames 90");
    LessonRun timed = renderLesson("tutorial11_2d_text", GetParam(), "--frames 90");
    ASSERT_EQ(scene.exitCode, 0) << scene.output;
    ASSERT_EQ(timed.exitCode, 0) << timed.output;
    // "1.48 sec" at (10, 500), size 60: eight cells of 60.
    Diff d = diffAround(scene.image, timed.image, {10, 500, 10 + 8 * 60, 560});
    EXPECT_EQ(d.outside, 0);
    EXPECT_GT(d.inside, 800);
    // The ink reaches into the first cell and the last, and the cells' vertical middle.
    EXPECT_LT(d.minX, 10 + 60);
    EXPECT_GT(d.maxX, 10 + 7 * 60);
    EXPECT_LT(d.minY, 530);
    EXPECT_GT(d.maxY, 530);
}

TEST_P(TextOverlay, ExtraLineKeepsItsVirtualPlaceAtEveryFramebufferSize) {
    for (const char* size : {"512x384", "640x640", "300x500"}) {
        SCOPED_TRACE(size);
        std::string flags = std::string("--frames 90 --size ") + size;
        LessonRun plain = renderLesson("tutorial11_2d_text", GetParam(), flags);
        LessonRun extra = renderLesson("tutorial11_2d_text", GetParam(), flags + " --text \"MMMM\"");
        ASSERT_EQ(plain.exitCode, 0) << plain.output;
        ASSERT_EQ(extra.exitCode, 0) << extra.output;
        ASSERT_EQ(plain.image.width, extra.image.width);
        // The extra line: (10, 400), size 30, four cells.
        Diff d = diffAround(plain.image, extra.image, {10, 400, 10 + 4 * 30, 430});
        EXPECT_EQ(d.outside, 0);
        EXPECT_GT(d.inside, 40);
        // Four M's fill most of the four cells' width and the middle of their height.
        EXPECT_LT(d.minX, 10 + 10);
        EXPECT_GT(d.maxX, 130 - 10);
        EXPECT_LT(d.minY, 410);
        EXPECT_GT(d.maxY, 420);
    }
}

TEST_P(TextOverlay, Utf8OnTheCommandLineDrawsTheLatin1Glyphs) {
    // é given as UTF-8 (two bytes) draws one glyph, the same as the atlas's é cell; as raw
    // bytes it would draw two cells (Ã and ©).
    LessonRun plain = renderLesson("tutorial11_2d_text", GetParam(), "");
    LessonRun accent = renderLesson("tutorial11_2d_text", GetParam(), "--text \"\xc3\xa9\"");
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    ASSERT_EQ(accent.exitCode, 0) << accent.output;
    Diff d = diffAround(plain.image, accent.image, {10, 400, 10 + 30, 430});
    EXPECT_EQ(d.outside, 0);
    EXPECT_GT(d.inside, 10);
}

TEST_P(TextOverlay, TextPassRunsInEveryFrameAndNotInALessonWithoutText) {
    LessonRun text = runCommand(lessonPath("tutorial11_2d_text") + " --backend " + GetParam() +
                                " --size 64x48 --frames 3 --stats");
    LessonRun none = runCommand(lessonPath("tutorial09_vbo_indexing") + " --backend " + GetParam() +
                                " --size 64x48 --frames 3 --stats");
    ASSERT_EQ(text.exitCode, 0) << text.output;
    ASSERT_EQ(none.exitCode, 0) << none.output;
    for (int f = 0; f < 3; ++f) {
        std::string line = "stats: frame " + std::to_string(f) + ": scene ";
        size_t at = text.output.find(line);
        ASSERT_NE(at, std::string::npos) << text.output;
        std::string rest = text.output.substr(at, text.output.find('\n', at) - at);
        EXPECT_NE(rest.find(", text "), std::string::npos) << rest;
    }
    EXPECT_NE(none.output.find("stats: frame 2: scene "), std::string::npos) << none.output;
    EXPECT_EQ(none.output.find("text "), std::string::npos) << none.output;
}

TEST_P(TextOverlay, MissingFontFailsWithItsName) {
    LessonRun run = runCommand(lessonPath("tutorial11_2d_text") + " --backend " + GetParam() +
                               " --size 64x48 --font no_such_font.tga");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("no_such_font.tga"), std::string::npos) << run.output;
}

INSTANTIATE_TEST_SUITE_P(Headless, TextOverlay, ::testing::Values("egl", "osmesa"));
