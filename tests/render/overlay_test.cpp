// The overlay headless (--ui on): drawn only inside its own window's rectangle, over a scene it
// leaves untouched; its golden; its pass, there only when it is shown.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "common/framework/image.hpp"
#include "lesson_runner.hpp"

namespace {

struct Rect {
    int x = 0, y = 0, w = 0, h = 0;
    bool inside(int px, int py) const { return px >= x && px < x + w && py >= y && py < y + h; }
};

// "ui: window at 8,8 340x378", which --verbose prints once the overlay's layout has settled.
bool overlayWindow(const std::string& output, Rect& r) {
    size_t at = output.find("ui: window at ");
    return at != std::string::npos &&
           std::sscanf(output.c_str() + at, "ui: window at %d,%d %dx%d", &r.x, &r.y, &r.w, &r.h) == 4;
}

// Pixels off by more than 8/255, inside and outside the rectangle.
void differences(const ogl::Image& a, const ogl::Image& b, const Rect& r, size_t& in, size_t& out) {
    in = out = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            bool differs = false;
            for (int c = 0; c < 3; ++c) differs |= std::abs(int(p[c]) - int(q[c])) > 8;
            (r.inside(x, y) ? in : out) += differs;
        }
}

const char* kPose = " --camera 11,7,3,-110,-32 --frames 5";

}  // namespace

TEST(Overlay, DrawsOnlyInsideItsWindowOnEveryBackend) {
    for (const char* backend : {"egl", "osmesa"}) {
        LessonRun shown = renderLesson("tutorial16_shadowmaps", backend, std::string("--ui on --verbose") + kPose);
        LessonRun hidden = renderLesson("tutorial16_shadowmaps", backend, std::string("--ui off") + kPose);
        ASSERT_EQ(shown.exitCode, 0) << shown.output;
        ASSERT_EQ(hidden.exitCode, 0) << hidden.output;
        Rect r;
        ASSERT_TRUE(overlayWindow(shown.output, r)) << shown.output;
        EXPECT_GT(r.w, 100);
        EXPECT_GT(r.h, 100);
        size_t in = 0, out = 0;
        differences(shown.image, hidden.image, r, in, out);
        EXPECT_EQ(out, 0u) << backend << ": the scene outside the overlay must be untouched";
        EXPECT_GT(double(in), 0.3 * r.w * std::min(r.h, shown.image.height - r.y)) << backend << ": overlay not drawn";
    }
}

// The overlay against its goldens within 2/255 in every pixel but those of the numbers that are
// measured anew in each run: the frame-time plot with its median, and the passes' times (the
// table's columns right of the pass names). Where those are, in the goldens' layout, measured
// over three runs each: all the pixels that differ (1400 to 1800 at 2/255) lie inside these boxes.
TEST(Overlay, MatchesItsGoldensWhereverItsNumbersAreNot) {
    struct Golden {
        std::string name, lesson, flags;
        Rect plot, times;
    };
    for (const Golden& g : {Golden{"tutorial16_shadowmaps-ui", "tutorial16_shadowmaps", kPose, {16, 64, 312, 56},
                                   {104, 140, 128, 56}},
                            Golden{"tutorial17_rotations-ui", "tutorial17_rotations", " --frames 30", {16, 64, 312, 56},
                                   {56, 140, 128, 40}}}) {
        LessonRun run = renderLesson(g.lesson, "egl", "--ui on" + g.flags);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        ogl::Image golden;
        std::string error;
        ASSERT_TRUE(ogl::readPNG(std::string(OGL_SOURCE_DIR) + "/tests/golden/" + g.name + ".png", golden, error))
            << error;
        ASSERT_TRUE(ogl::compareImages(golden, run.image, 2).sameSize) << g.name;
        size_t failing = 0, masked = 0;
        for (int y = 0; y < golden.height; ++y)
            for (int x = 0; x < golden.width; ++x) {
                if (g.plot.inside(x, y) || g.times.inside(x, y)) {
                    ++masked;
                    continue;
                }
                const uint8_t *p = golden.at(x, y), *q = run.image.at(x, y);
                for (int c = 0; c < 3; ++c)
                    if (std::abs(int(p[c]) - int(q[c])) > 2) {
                        ++failing;
                        break;
                    }
            }
        EXPECT_LT(masked, size_t(golden.width * golden.height) / 6) << g.name << ": the numbers are a small part";
        EXPECT_EQ(failing, 0u) << g.name << ": pixels off by more than 2/255 outside the numbers";
    }
}

TEST(Overlay, ItsPassRunsOnlyWhileItIsShown) {
    LessonRun shown = runCommand(lessonPath("tutorial04_colored_cube") + " --backend egl --ui on --stats --frames 4");
    LessonRun hidden = runCommand(lessonPath("tutorial04_colored_cube") + " --backend egl --stats --frames 4");
    ASSERT_EQ(shown.exitCode, 0) << shown.output;
    ASSERT_EQ(hidden.exitCode, 0) << hidden.output;
    int withUi = 0, frames = 0;
    std::istringstream lines(shown.output);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("stats: frame ", 0) == 0) ++frames, withUi += line.find(" ui ") != std::string::npos;
    EXPECT_EQ(frames, 4) << shown.output;
    EXPECT_EQ(withUi, 4) << shown.output;
    EXPECT_EQ(hidden.output.find(" ui "), std::string::npos) << "hidden (headless default): no ui pass\n" << hidden.output;
}
