// The overlay headless (--ui on): drawn only inside its own window's rectangle, over a scene it
// leaves untouched; its golden; its pass, there only when it is shown.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "common/image.hpp"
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

TEST(Overlay, MatchesItsGoldensWhereverItsNumbersAreNot) {
    // The frame-time plot and the passes' times change from run to run (they are measured), so
    // up to 2 % of the pixels may differ from the golden, where the text and plot lines are.
    struct Golden {
        std::string name, lesson, flags;
    };
    for (const Golden& g : {Golden{"tutorial16_shadowmaps-ui", "tutorial16_shadowmaps", kPose},
                            Golden{"tutorial17_rotations-ui", "tutorial17_rotations", " --frames 30"}}) {
        LessonRun run = renderLesson(g.lesson, "egl", "--ui on" + g.flags);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        ogl::Image golden;
        std::string error;
        ASSERT_TRUE(ogl::readPNG(std::string(OGL_SOURCE_DIR) + "/tests/golden/" + g.name + ".png", golden, error))
            << error;
        ogl::ImageDiff d = ogl::compareImages(golden, run.image, 8);
        EXPECT_TRUE(d.sameSize) << g.name;
        EXPECT_LE(d.failFraction(), 0.02) << g.name << ": " << d.failing << " pixels differ";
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
