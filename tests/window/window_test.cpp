// The lessons in a real window, used the way a learner uses them: the pointer moved, keys held,
// the wheel turned, the window resized, hidden and shown again, focus taken away and given back.
// Each test has an Xvfb server of its own; each picture is compared with the headless render
// of what the input should have produced (golden tolerance: 8/255, at most 0.1 % of pixels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "common/controls.hpp"
#include "common/framework/image.hpp"
#include "tests/render/lesson_runner.hpp"
#include "xsession.hpp"

namespace {

const char* kDt = "0.016666666666666666";  // 1/60, the headless default, to 17 digits

// A fresh folder for one test (the lesson's working folder: F12 writes there).
std::string scratch(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("ogl_window_checks_" + std::to_string(::getpid())) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

std::string testName() {
    std::string n = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : n)
        if (c == '/') c = '_';
    return std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) + "." + n;
}

ogl::Image load(const std::string& path) {
    ogl::Image image;
    std::string error;
    EXPECT_TRUE(ogl::readPNG(path, image, error)) << error;
    return image;
}

// The window's golden rule (common/framework/image.hpp: kGoldenWindow*, measured).
::testing::AssertionResult sameWithinGoldenTolerance(const ogl::Image& a, const ogl::Image& b) {
    ogl::ImageDiff d = ogl::compareImages(a, b, ogl::kGoldenWindowTolerance);
    if (!d.sameSize)
        return ::testing::AssertionFailure() << "sizes differ: " << a.width << "x" << a.height << " vs " << b.width
                                             << "x" << b.height;
    if (d.failing > ogl::kGoldenWindowMaxFailing)
        return ::testing::AssertionFailure() << d.failing << " of " << d.pixels << " pixels differ (PSNR " << d.psnr
                                             << " dB, max " << d.maxChannelDiff << ")";
    return ::testing::AssertionSuccess();
}

// The headless render of the same lesson and flags (EGL on llvmpipe), at --size (default 512x384).
ogl::Image headless(const std::string& lesson, const std::string& flags) {
    LessonRun run = renderLesson(lesson, "egl", flags);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    return run.image;
}

bool isBackground(const uint8_t* p) { return p[0] < 8 && p[1] < 8 && std::abs(int(p[2]) - 102) < 8; }

size_t coveredPixels(const ogl::Image& image) {
    size_t n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) n += !isBackground(image.at(x, y));
    return n;
}

// Width of the columns that hold anything but the clear colour.
int coveredWidth(const ogl::Image& image) {
    int lo = image.width, hi = -1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (!isBackground(image.at(x, y))) {
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
    return hi < lo ? 0 : hi - lo + 1;
}

// Window flags every test uses: the golden size, no MSAA, no overlay (it has tests of its own),
// frames reported (the waits count them), context details printed.
std::string windowFlags(const std::string& more) {
    return std::string("--size 512x384 --msaa 0 --ui off --stats --verbose ") + more;
}

struct Session {
    XServer x;
    std::string dir = scratch(testName());
};

// Lesson 6 running until ESC, its first frames (the cursor's capture) behind it.
struct Lesson6 : Session {
    WindowLesson lesson{x, lessonPath("tutorial06_keyboard_and_mouse"),
                        windowFlags(std::string("--dt ") + kDt + " --screenshot final.png"), dir};
    Lesson6() {
        EXPECT_TRUE(x.ok());
        EXPECT_TRUE(lesson.waitFor("stats: frame 10:")) << lesson.log();
    }
    // ESC, then the exit status; the last frame is in final.png.
    ogl::Image quit() {
        EXPECT_TRUE(lesson.xdotool("key Escape"));
        EXPECT_EQ(lesson.waitExit(), 0) << lesson.log();
        EXPECT_EQ(lesson.log().find("GL error"), std::string::npos) << lesson.log();
        return load(dir + "/final.png");
    }
};

std::string degrees(double radians) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10f", radians * 180.0 / M_PI);
    return buf;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Input (lesson 6's FPS camera).

TEST(WindowInput, MouseTurnsByMouseSpeedPerPixel) {
    Lesson6 s;
    ASSERT_TRUE(s.lesson.xdotool("mousemove_relative -- 100 40"));
    ASSERT_TRUE(s.lesson.waitFrames(3)) << s.lesson.log();
    ogl::Image window = s.quit();

    // +100 px right turns the yaw by -100 * mouseSpeed, +40 px down the pitch by -40 * mouseSpeed.
    const float mouseSpeed = ogl::Controls().mouseSpeed;
    float yaw = float(M_PI) + mouseSpeed * -100.0f;
    float pitch = mouseSpeed * -40.0f;
    ogl::Image expected = headless("tutorial06_keyboard_and_mouse",
                                   "--camera 0,0,5," + degrees(yaw) + "," + degrees(pitch));
    EXPECT_TRUE(sameWithinGoldenTolerance(window, expected));
    // And it did turn: the start pose looks different.
    EXPECT_FALSE(sameWithinGoldenTolerance(window, headless("tutorial06_keyboard_and_mouse", "")));
}

TEST(WindowInput, HoldingWMovesTheCameraForward) {
    // Frames come as fast as llvmpipe draws them (Xvfb has no vertical sync), so W is held for
    // an unknown number of frames, at least 5: small steps (0.005 s x 3 units/s) keep the
    // camera in front of the cube for any hold shorter than 260 frames.
    Session s;
    ASSERT_TRUE(s.x.ok());
    WindowLesson lesson(s.x, lessonPath("tutorial06_keyboard_and_mouse"),
                        windowFlags("--dt 0.005 --screenshot final.png"), s.dir);
    ASSERT_TRUE(lesson.waitFor("stats: frame 10:")) << lesson.log();
    ASSERT_TRUE(lesson.xdotool("keydown w"));
    ASSERT_TRUE(lesson.waitFrames(5));
    ASSERT_TRUE(lesson.xdotool("keyup w"));
    ASSERT_TRUE(lesson.waitFrames(3));
    ASSERT_TRUE(lesson.xdotool("key Escape"));
    ASSERT_EQ(lesson.waitExit(), 0) << lesson.log();
    // 5 frames forward bring the cube's front face from 4 to 3.925 units: 3.9 % more pixels.
    size_t before = coveredPixels(headless("tutorial06_keyboard_and_mouse", ""));
    size_t after = coveredPixels(load(s.dir + "/final.png"));
    EXPECT_GT(after, before + before / 100) << "the cube should have grown";
}

TEST(WindowInput, WheelNarrowsTheFieldOfViewByFiveDegrees) {
    Lesson6 s;
    ASSERT_TRUE(s.lesson.xdotool("click 4"));  // one step up: FoV 45 -> 40 degrees
    ASSERT_TRUE(s.lesson.waitFrames(3));
    ogl::Image window = s.quit();
    // Only the projection's scale changes, so the cube's width grows by tan(22.5°) / tan(20°).
    int before = coveredWidth(headless("tutorial06_keyboard_and_mouse", ""));
    double expected = before * std::tan(22.5 * M_PI / 180) / std::tan(20.0 * M_PI / 180);
    EXPECT_NEAR(coveredWidth(window), expected, 2.0) << "width before: " << before;
}

// The last value a knob was set to while the lesson ran ("--verbose": "<lesson>: frame N: --NAME V").
std::string lastSetValue(const std::string& log, const std::string& knob) {
    const std::string key = ": --" + knob + " ";
    std::string value;
    for (size_t at = log.find(key); at != std::string::npos; at = log.find(key, at + 1)) {
        size_t end = log.find('\n', at);
        value = log.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
    }
    return value;
}

TEST(WindowInput, OrbitExerciseTheWheelAndTheKeysDriveTheOrbitsKnobs) {
    // Lesson 6's exercise: with --orbit the wheel steps the radius by 0.5 and Up raises the orbit
    // by 2 units/s, through the knobs; the window's last picture is then the headless one of those
    // knob values. Speed 0 holds the camera at angle 0, so the frame count does not matter.
    Session s;
    ASSERT_TRUE(s.x.ok());
    const std::string orbit = "--orbit --orbit-speed 0 ";
    WindowLesson lesson(s.x, lessonPath("tutorial06_keyboard_and_mouse"),
                        windowFlags(orbit + "--dt 0.005 --screenshot final.png"), s.dir);
    ASSERT_TRUE(lesson.waitFor("stats: frame 10:")) << lesson.log();
    // One wheel step up (in by 0.5), then Up held for at least 5 frames; each followed by frames.
    const std::pair<const char*, int> input[] = {{"click 4", 3}, {"keydown Up", 5}, {"keyup Up", 3}};
    for (const auto& [command, frames] : input) {
        ASSERT_TRUE(lesson.xdotool(command)) << command;
        ASSERT_TRUE(lesson.waitFrames(frames)) << command;
    }
    ASSERT_TRUE(lesson.xdotool("key Escape"));
    ASSERT_EQ(lesson.waitExit(), 0) << lesson.log();
    const std::string radius = lastSetValue(lesson.log(), "orbit-radius");
    const std::string height = lastSetValue(lesson.log(), "orbit-height");
    ASSERT_FALSE(radius.empty()) << lesson.log();
    ASSERT_FALSE(height.empty()) << lesson.log();
    EXPECT_DOUBLE_EQ(std::stod(radius), 4.5);
    EXPECT_GT(std::stod(height), 2.0 + 2 * 0.005 * 4) << "held for at least 5 frames";
    EXPECT_EQ(lastSetValue(lesson.log(), "orbit-speed"), "") << "no Left/Right, no change of speed";
    ogl::Image window = load(s.dir + "/final.png");
    EXPECT_TRUE(sameWithinGoldenTolerance(
        window, headless("tutorial06_keyboard_and_mouse", orbit + "--orbit-radius " + radius + " --orbit-height " + height)));
    EXPECT_FALSE(sameWithinGoldenTolerance(window, headless("tutorial06_keyboard_and_mouse", orbit)))
        << "the orbit should have moved";
}

TEST(WindowInput, EscQuitsWithStatus0AndTheTitleIsTheLessons) {
    Lesson6 s;
    std::string name;
    ASSERT_TRUE(s.x.run("xdotool getwindowname " + s.lesson.windowId(), &name));
    EXPECT_EQ(name, "Tutorial 06 - Keyboard and Mouse\n");
    ogl::Image window = s.quit();  // exit status 0, checked there
    EXPECT_TRUE(sameWithinGoldenTolerance(window, headless("tutorial06_keyboard_and_mouse", "")))
        << "no input, no turn";
}

TEST(WindowInput, F12WritesAPngAndSaysWhere) {
    Lesson6 s;
    ASSERT_TRUE(s.lesson.xdotool("key F12"));
    ASSERT_TRUE(s.lesson.waitFor("wrote ")) << s.lesson.log();
    std::string log = s.lesson.log();
    size_t at = log.find("wrote ");
    std::string path = log.substr(at + 6, log.find('\n', at) - at - 6);
    EXPECT_EQ(std::filesystem::path(path).parent_path(), std::filesystem::path(s.dir));
    EXPECT_EQ(std::filesystem::path(path).filename().string().rfind("tutorial06_keyboard_and_mouse-", 0), 0u) << path;
    ogl::Image f12 = load(path);
    EXPECT_EQ(f12.width, 512);
    EXPECT_EQ(f12.height, 384);
    EXPECT_TRUE(sameWithinGoldenTolerance(f12, s.quit()));
}

TEST(WindowInput, RegainingFocusDoesNotTurn) {
    Lesson6 s;
    std::string lesson6 = s.lesson.windowId();
    ASSERT_FALSE(lesson6.empty());
    {
        // Another window takes the focus, as a window manager gives it on a click...
        WindowLesson other(s.x, lessonPath("playground"), windowFlags("--frames 100000"), s.dir);
        ASSERT_TRUE(other.waitFor("stats: frame 5:")) << other.log();
        std::string playground = other.windowId(), focused;
        ASSERT_TRUE(s.x.run("xdotool windowfocus --sync " + playground));
        ASSERT_TRUE(s.x.run("xdotool getwindowfocus", &focused));
        EXPECT_EQ(focused, playground + "\n");
        ASSERT_TRUE(s.lesson.waitFrames(5));
        // ... and gives it back.
        ASSERT_TRUE(s.lesson.xdotool("windowfocus --sync " + lesson6));
        ASSERT_TRUE(s.lesson.waitFrames(5));
    }  // the playground is stopped here
    ASSERT_TRUE(s.lesson.xdotool("windowfocus --sync " + lesson6));
    ASSERT_TRUE(s.lesson.waitFrames(5));
    EXPECT_TRUE(sameWithinGoldenTolerance(s.quit(), headless("tutorial06_keyboard_and_mouse", "")));
}

// No input, no turn: every lesson with the FPS camera, 30 frames in a window, equals 30 frames
// headless (the camera used to jump on the second frame).
class WindowStill : public ::testing::TestWithParam<std::string> {};

TEST_P(WindowStill, ThirtyFramesWithoutInputEqualHeadless) {
    Session s;
    ASSERT_TRUE(s.x.ok());
    std::string flags = std::string("--frames 30 --dt ") + kDt;
    WindowLesson lesson(s.x, lessonPath(GetParam()), windowFlags(flags + " --screenshot final.png"), s.dir);
    ASSERT_EQ(lesson.waitExit(), 0) << lesson.log();
    EXPECT_EQ(lesson.log().find("GL error"), std::string::npos) << lesson.log();
    EXPECT_TRUE(sameWithinGoldenTolerance(load(s.dir + "/final.png"), headless(GetParam(), flags)));
}

INSTANTIATE_TEST_SUITE_P(CameraLessons, WindowStill,
                         ::testing::Values("tutorial06_keyboard_and_mouse", "tutorial07_model_loading",
                                           "tutorial08_basic_shading", "tutorial09_vbo_indexing",
                                           "tutorial10_transparency", "tutorial11_2d_text",
                                           "tutorial12_extensions", "tutorial13_normal_mapping",
                                           "tutorial14_render_to_texture", "tutorial15_lightmaps",
                                           "tutorial16_shadowmaps", "tutorial18_particles"));

// ---------------------------------------------------------------------------------------------
// Resizing: the framebuffer's size drives the viewport, the projection and every screen-sized
// target. Resized to 800x450, 300x500 and back, each F12 picture equals the headless render at
// that --size; hidden (unmapped, as a window manager does on minimise) and shown again, the
// lesson waits, then goes on without a GL error. Time is frozen (--dt 0) so that the frame at
// which a picture is taken does not matter.

struct ResizeCase {
    std::string name, lesson, flags;
};

void PrintTo(const ResizeCase& c, std::ostream* os) { *os << c.name; }

class WindowResize : public ::testing::TestWithParam<ResizeCase> {};

TEST_P(WindowResize, FollowsTheFramebuffer) {
    const ResizeCase& c = GetParam();
    Session s;
    ASSERT_TRUE(s.x.ok());
    WindowLesson lesson(s.x, lessonPath(c.lesson), windowFlags("--dt 0 --screenshot final.png " + c.flags), s.dir);
    ASSERT_TRUE(lesson.waitFor("stats: frame 5:")) << lesson.log();
    std::string id = lesson.windowId();
    ASSERT_FALSE(id.empty());

    int shots = 0;
    for (auto [w, h] : {std::pair{800, 450}, std::pair{300, 500}}) {
        ASSERT_TRUE(lesson.xdotool("windowsize --sync " + id + " " + std::to_string(w) + " " + std::to_string(h)));
        ASSERT_TRUE(lesson.waitFrames(3)) << lesson.log();
        ASSERT_TRUE(lesson.xdotool("key F12"));
        ASSERT_TRUE(lesson.waitFor("wrote ", ++shots)) << lesson.log();
        std::string log = lesson.log();
        size_t at = log.rfind("wrote ");
        std::string path = log.substr(at + 6, log.find('\n', at) - at - 6);
        std::string size = std::to_string(w) + "x" + std::to_string(h);
        EXPECT_TRUE(sameWithinGoldenTolerance(load(path), headless(c.lesson, "--dt 0 --size " + size + " " + c.flags)))
            << "at " << size;
    }
    ASSERT_TRUE(lesson.xdotool("windowsize --sync " + id + " 512 384"));
    ASSERT_TRUE(lesson.waitFrames(3));

    ASSERT_TRUE(lesson.xdotool("windowunmap --sync " + id));
    ASSERT_TRUE(lesson.waitFor("window minimised, waiting")) << lesson.log();
    ASSERT_TRUE(lesson.xdotool("windowmap --sync " + id));
    ASSERT_TRUE(lesson.waitFor("window restored")) << lesson.log();
    ASSERT_TRUE(lesson.xdotool("windowfocus --sync " + id));  // what a window manager does on restore
    ASSERT_TRUE(lesson.waitFrames(3));
    ASSERT_TRUE(lesson.xdotool("key Escape"));
    ASSERT_EQ(lesson.waitExit(), 0) << lesson.log();
    EXPECT_EQ(lesson.log().find("GL error"), std::string::npos) << lesson.log();
    EXPECT_TRUE(sameWithinGoldenTolerance(load(s.dir + "/final.png"), headless(c.lesson, "--dt 0 " + c.flags)));
}

INSTANTIATE_TEST_SUITE_P(
    Lessons, WindowResize,
    ::testing::Values(ResizeCase{"tutorial04", "tutorial04_colored_cube", ""},
                      ResizeCase{"tutorial09", "tutorial09_vbo_indexing", ""},
                      ResizeCase{"tutorial11", "tutorial11_2d_text", "--text \"Hello, resized world\""},
                      ResizeCase{"tutorial14_color", "tutorial14_render_to_texture", "--variant color"},
                      ResizeCase{"tutorial14_depth", "tutorial14_render_to_texture", "--variant depth"},
                      ResizeCase{"tutorial14_msaa", "tutorial14_render_to_texture", "--variant msaa"},
                      ResizeCase{"tutorial14_mrt", "tutorial14_render_to_texture", "--variant mrt"},
                      ResizeCase{"tutorial16", "tutorial16_shadowmaps", "--camera 11,7,3,-110,-32"}),
    [](const ::testing::TestParamInfo<ResizeCase>& info) { return info.param.name; });

// ---------------------------------------------------------------------------------------------
// The floors of scripts/bench-lessons.sh --window (bench/bare_loops): each of the text's bare
// loops draws its lesson's picture, so that a lesson's time over its loop's is the App's and
// nothing the lesson draws differently.

struct FloorCase {
    std::string loop, lesson, flags;
};

void PrintTo(const FloorCase& c, std::ostream* os) { *os << c.loop; }

class BareLoop : public ::testing::TestWithParam<FloorCase> {};

TEST_P(BareLoop, DrawsItsLessonsPicture) {
    const FloorCase& c = GetParam();
    Session s;
    ASSERT_TRUE(s.x.ok());
    WindowLesson bare(s.x, std::string(OGL_BUILD_DIR) + "/bench/bare_loops",
                      "--loop " + c.loop + " --size 512x384 --frames 40 --warmup 30 --screenshot bare.png", s.dir);
    ASSERT_EQ(bare.waitExit(), 0) << bare.log();
    EXPECT_NE(bare.log().find("\"frame_ms\":{\"median\":"), std::string::npos) << bare.log();
    WindowLesson lesson(s.x, lessonPath(c.lesson),
                        windowFlags(std::string("--frames 40 --dt ") + kDt + " --screenshot final.png " + c.flags), s.dir);
    ASSERT_EQ(lesson.waitExit(), 0) << lesson.log();
    ogl::Image floor = load(s.dir + "/bare.png");
    EXPECT_TRUE(sameWithinGoldenTolerance(floor, load(s.dir + "/final.png")));
    if (c.loop != "01") {
        EXPECT_GT(coveredPixels(floor), 1000u) << "the loop drew nothing";
    }
}

INSTANTIATE_TEST_SUITE_P(Floors, BareLoop,
                         ::testing::Values(FloorCase{"01", "tutorial01_window", ""},
                                           FloorCase{"02", "tutorial02_red_triangle", ""},
                                           FloorCase{"03", "tutorial03_matrices", ""},
                                           FloorCase{"04", "tutorial04_colored_cube", ""},
                                           FloorCase{"18", "tutorial18_particles", "--variant billboards"}),
                         [](const ::testing::TestParamInfo<FloorCase>& info) { return "loop" + info.param.loop; });

// ---------------------------------------------------------------------------------------------
// The window's defaults: 4x MSAA on every lesson (its F12 picture resolved as the window shows
// it), vsync on unless measuring.

class WindowMsaa : public ::testing::TestWithParam<std::string> {};

TEST_P(WindowMsaa, DefaultFourSamplesMatchHeadlessFourSamples) {
    Session s;
    ASSERT_TRUE(s.x.ok());
    std::string flags = std::string("--frames 3 --dt ") + kDt;
    WindowLesson lesson(s.x, lessonPath(GetParam()),
                        "--size 512x384 --ui off --verbose --screenshot final.png " + flags, s.dir);
    ASSERT_EQ(lesson.waitExit(), 0) << lesson.log();
    EXPECT_NE(lesson.log().find("msaa 4"), std::string::npos) << lesson.log();
    EXPECT_EQ(lesson.log().find("GL error"), std::string::npos) << lesson.log();
    // The window's 4 samples do not sit where the offscreen renderbuffer's do, so an edge pixel
    // may differ by one sample of four (64/255); without MSAA an edge differs by up to 191.
    ogl::ImageDiff d = ogl::compareImages(load(s.dir + "/final.png"), headless(GetParam(), flags + " --msaa 4"), 8);
    EXPECT_LE(d.maxChannelDiff, 64);
    EXPECT_LE(d.failFraction(), 0.01) << d.failing << " pixels";
}

INSTANTIATE_TEST_SUITE_P(
    EveryLesson, WindowMsaa,
    ::testing::Values("playground", "tutorial01_window", "tutorial02_red_triangle", "tutorial03_matrices",
                      "tutorial04_colored_cube", "tutorial05_textured_cube", "tutorial06_keyboard_and_mouse",
                      "tutorial07_model_loading", "tutorial08_basic_shading", "tutorial09_vbo_indexing",
                      "tutorial10_transparency", "tutorial11_2d_text", "tutorial12_extensions",
                      "tutorial13_normal_mapping", "tutorial14_render_to_texture", "tutorial15_lightmaps",
                      "tutorial16_shadowmaps", "tutorial17_rotations", "tutorial18_particles"));

TEST(WindowVsync, OnByDefaultOffWhenAskedOrMeasuring) {
    Session s;
    ASSERT_TRUE(s.x.ok());
    struct Want {
        std::string flags, line;
    };
    for (const Want& w : {Want{"", "vsync: on"}, Want{"--vsync off", "vsync: off"},
                          Want{"--benchmark --frames 3 --warmup 1", "vsync: off"},
                          Want{"--benchmark --frames 3 --warmup 1 --vsync on", "vsync: on"}}) {
        WindowLesson lesson(s.x, lessonPath("tutorial02_red_triangle"),
                            "--size 64x64 --frames 3 --ui off --verbose " + w.flags, s.dir);
        ASSERT_EQ(lesson.waitExit(), 0) << lesson.log();
        EXPECT_NE(lesson.log().find(w.line), std::string::npos) << w.flags << "\n" << lesson.log();
    }
}

// ---------------------------------------------------------------------------------------------
// The overlay in a window (shown by default): clicks change knobs through it, F1 hides it (and
// its pass), and only a right-button drag begun outside it turns the camera.

namespace {

struct Box {
    int x = 0, y = 0, w = 0, h = 0;
};

// "ui: --NAME widget at X,Y WxH" (or "ui: window at ..." for NAME == "window"), printed by
// --verbose once the overlay's layout has settled.
bool overlayBox(const std::string& log, const std::string& name, Box& b) {
    std::string key = name == "window" ? "ui: window at " : "ui: --" + name + " widget at ";
    size_t at = log.find(key);
    return at != std::string::npos &&
           std::sscanf(log.c_str() + at + key.size(), "%d,%d %dx%d", &b.x, &b.y, &b.w, &b.h) == 4;
}

// The golden rule, over the columns from x0 on (right of the overlay).
::testing::AssertionResult sameRightOf(int x0, const ogl::Image& a, const ogl::Image& b) {
    if (a.width != b.width || a.height != b.height) return ::testing::AssertionFailure() << "sizes differ";
    size_t failing = 0, pixels = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = x0; x < a.width; ++x, ++pixels)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])) > 8) {
                    ++failing;
                    break;
                }
    if (double(failing) > 0.001 * double(pixels))
        return ::testing::AssertionFailure() << failing << " of " << pixels << " pixels differ";
    return ::testing::AssertionSuccess();
}

std::string lastWrote(const std::string& log) {
    size_t at = log.rfind("wrote ");
    return log.substr(at + 6, log.find('\n', at) - at - 6);
}

}  // namespace

TEST(WindowOverlay, AClickOnACheckboxChangesTheKnobAndTheImageAndF1HidesIt) {
    Session s;
    ASSERT_TRUE(s.x.ok());
    const std::string pose = "--camera 11,7,3,-110,-32 --dt 0";
    WindowLesson lesson(s.x, lessonPath("tutorial16_shadowmaps"), "--size 1024x768 --msaa 0 --stats --verbose " + pose,
                        s.dir);
    ASSERT_TRUE(lesson.waitFor("ui: window at")) << lesson.log();
    Box box;
    ASSERT_TRUE(overlayBox(lesson.log(), "show-shadowmap", box)) << lesson.log();
    // The checkbox's square is at the widget's left end. ImGui reads the pointer's place once a
    // frame, so the pointer gets there a frame or two before the click: sent together, a slow
    // frame saw the click where the pointer had moved on to (it failed so under a loaded ctest).
    ASSERT_TRUE(lesson.xdotool("mousemove " + std::to_string(box.x + box.h / 2) + " " + std::to_string(box.y + box.h / 2)));
    ASSERT_TRUE(lesson.waitFrames(2));
    ASSERT_TRUE(lesson.xdotool("click 1"));
    ASSERT_TRUE(lesson.waitFor("--show-shadowmap on")) << lesson.log();
    ASSERT_TRUE(lesson.xdotool("mousemove 900 700"));  // then away: no tooltip
    ASSERT_TRUE(lesson.waitFrames(3));

    // F1: the overlay goes, and with it the ui pass; the whole picture is then headless's with the
    // map in the bottom-left corner (the overlay, tall with lesson 16's knobs, covered most of it).
    ASSERT_TRUE(lesson.xdotool("key F1"));
    ASSERT_TRUE(lesson.waitFrames(8));
    std::string log = lesson.log();
    std::string last = log.substr(log.rfind("stats: frame "));
    last = last.substr(0, last.find('\n'));
    EXPECT_NE(log.find(", ui "), std::string::npos) << "shown, it had a pass";
    EXPECT_EQ(last.find(" ui "), std::string::npos) << last;
    ASSERT_TRUE(lesson.xdotool("key F12"));
    ASSERT_TRUE(lesson.waitFor("wrote ")) << lesson.log();
    ogl::Image window = load(lastWrote(lesson.log()));
    LessonRun shown = renderLesson("tutorial16_shadowmaps", "egl", "--size 1024x768 --show-shadowmap " + pose);
    LessonRun plain = renderLesson("tutorial16_shadowmaps", "egl", "--size 1024x768 " + pose);
    ASSERT_EQ(shown.exitCode, 0) << shown.output;
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    EXPECT_TRUE(sameWithinGoldenTolerance(window, shown.image));
    EXPECT_FALSE(sameWithinGoldenTolerance(window, plain.image)) << "the click changed nothing";
    ASSERT_TRUE(lesson.xdotool("key Escape"));
    EXPECT_EQ(lesson.waitExit(), 0) << lesson.log();
    EXPECT_EQ(lesson.log().find("GL error"), std::string::npos) << lesson.log();
}

TEST(WindowOverlay, OnlyARightDragBegunOutsideTheOverlayTurnsTheCamera) {
    Session s;
    ASSERT_TRUE(s.x.ok());
    WindowLesson lesson(s.x, lessonPath("tutorial06_keyboard_and_mouse"),
                        std::string("--size 1024x768 --msaa 0 --stats --verbose --dt ") + kDt, s.dir);
    ASSERT_TRUE(lesson.waitFor("ui: window at")) << lesson.log();
    Box overlay;
    ASSERT_TRUE(overlayBox(lesson.log(), "window", overlay));
    const int right = overlay.x + overlay.w + 4;
    ogl::Image start = headless("tutorial06_keyboard_and_mouse", "--size 1024x768");

    // A right-button drag that starts on the overlay, and the plain motion of a free cursor: no turn.
    ASSERT_TRUE(lesson.xdotool("mousemove " + std::to_string(overlay.x + 60) + " " + std::to_string(overlay.y + 80) +
                               " mousedown 3"));
    ASSERT_TRUE(lesson.waitFrames(5));
    ASSERT_TRUE(lesson.xdotool("mousemove_relative -- 100 40"));
    ASSERT_TRUE(lesson.waitFrames(3));
    ASSERT_TRUE(lesson.xdotool("mouseup 3 mousemove 700 500"));
    ASSERT_TRUE(lesson.waitFrames(5));
    ASSERT_TRUE(lesson.xdotool("key F12"));
    ASSERT_TRUE(lesson.waitFor("wrote ")) << lesson.log();
    EXPECT_TRUE(sameRightOf(right, load(lastWrote(lesson.log())), start)) << "the camera turned";

    // The same drag begun beside the overlay turns it by exactly mouseSpeed per pixel.
    ASSERT_TRUE(lesson.xdotool("mousedown 3"));
    ASSERT_TRUE(lesson.waitFrames(5));  // the capture's settling frames
    ASSERT_TRUE(lesson.xdotool("mousemove_relative -- 100 40"));
    ASSERT_TRUE(lesson.waitFrames(3));
    ASSERT_TRUE(lesson.xdotool("mouseup 3"));
    ASSERT_TRUE(lesson.waitFrames(3));
    ASSERT_TRUE(lesson.xdotool("key F12"));
    ASSERT_TRUE(lesson.waitFor("wrote ", 2)) << lesson.log();
    const float mouseSpeed = ogl::Controls().mouseSpeed;
    float yaw = float(M_PI) + mouseSpeed * -100.0f, pitch = mouseSpeed * -40.0f;
    ogl::Image turned = headless("tutorial06_keyboard_and_mouse",
                                 "--size 1024x768 --camera 0,0,5," + degrees(yaw) + "," + degrees(pitch));
    EXPECT_TRUE(sameRightOf(right, load(lastWrote(lesson.log())), turned));
    ASSERT_TRUE(lesson.xdotool("key Escape"));
    EXPECT_EQ(lesson.waitExit(), 0) << lesson.log();
}

// ---------------------------------------------------------------------------------------------
// Picking (misc05_picking): a left click beside the overlay names the head under the cursor,
// the one a headless --pick at that pixel names, on stdout and in the overlay's value.

TEST(WindowPicking, AClickOnAHeadNamesIt) {
    Session s;
    ASSERT_TRUE(s.x.ok());
    WindowLesson lesson(s.x, lessonPath("misc05_picking"), "--size 1024x768 --msaa 0 --stats --verbose --dt 0", s.dir);
    ASSERT_TRUE(lesson.waitFor("ui: window at")) << lesson.log();
    Box ui;
    ASSERT_TRUE(overlayBox(lesson.log(), "window", ui)) << lesson.log();
    // A pixel on a head, right of the overlay: the first of a row of headless picks that hits.
    std::string flags = "--size 1024x768 --frames 1";
    std::vector<std::pair<int, int>> candidates;
    for (int x = ui.x + ui.w + 20; x < 1004; x += 24)
        for (int y = 200; y < 700; y += 60) candidates.push_back({x, y});
    for (auto [x, y] : candidates) flags += " --pick " + std::to_string(x) + "," + std::to_string(y);
    LessonRun headless = runCommand(lessonPath("misc05_picking") + " --backend egl " + flags);
    ASSERT_EQ(headless.exitCode, 0) << headless.output;
    int px = -1, py = -1, id = -1;
    size_t at = 0;
    while ((at = headless.output.find("{\"pick\":[", at)) != std::string::npos) {
        int x = 0, y = 0, i = -1;
        if (std::sscanf(headless.output.c_str() + at, "{\"pick\":[%d,%d],\"method\":\"color\",\"id\":%d", &x, &y, &i) == 3) {
            px = x, py = y, id = i;
            break;
        }
        ++at;
    }
    ASSERT_GE(id, 0) << "no head right of the overlay\n" << headless.output;

    // The pointer first, a frame or two before the click (the overlay reads it once a frame).
    ASSERT_TRUE(lesson.xdotool("mousemove " + std::to_string(px) + " " + std::to_string(py)));
    ASSERT_TRUE(lesson.waitFrames(2));
    ASSERT_TRUE(lesson.xdotool("click 1"));
    std::string line = "{\"pick\":[" + std::to_string(px) + "," + std::to_string(py) + "],\"method\":\"color\",\"id\":" +
                       std::to_string(id) + ",";
    EXPECT_TRUE(lesson.waitFor(line)) << line << "\n" << lesson.log();
    EXPECT_TRUE(lesson.waitFor("picked: head " + std::to_string(id) + " (color)")) << lesson.log();
    // A click on the overlay is the overlay's: no pick.
    ASSERT_TRUE(lesson.xdotool("mousemove " + std::to_string(ui.x + ui.w / 2) + " " + std::to_string(ui.y + 8)));
    ASSERT_TRUE(lesson.waitFrames(2));
    ASSERT_TRUE(lesson.xdotool("click 1"));
    ASSERT_TRUE(lesson.waitFrames(4));
    ASSERT_TRUE(lesson.xdotool("key Escape"));
    EXPECT_EQ(lesson.waitExit(), 0) << lesson.log();
    std::string log = lesson.log();
    size_t picks = 0;
    for (size_t p = log.find("{\"pick\":"); p != std::string::npos; p = log.find("{\"pick\":", p + 1)) ++picks;
    EXPECT_EQ(picks, 1u) << log;
    EXPECT_EQ(log.find("GL error"), std::string::npos) << log;
}
