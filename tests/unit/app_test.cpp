// ogl::App on a real headless context: the frame loop, simulated time, GL errors, exit status.
// Its own program, since each App makes and destroys its own current context.
#include <GL/glew.h>
#include <gtest/gtest.h>

#include "common/app.hpp"
#include "common/gldebug.hpp"

namespace {
struct Argv {
    std::vector<std::string> args;
    std::vector<char*> ptrs;
    explicit Argv(std::vector<std::string> a) : args(std::move(a)) {
        for (auto& s : args) ptrs.push_back(s.data());
        ptrs.push_back(nullptr);
    }
    int argc() const { return int(args.size()); }
    char** argv() { return ptrs.data(); }
};
}  // namespace

TEST(App, RunsExactlyTheFramesAskedWithSimulatedTime) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "32x16", "--frames", "5", "--dt", "0.25"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    EXPECT_EQ(app.width(), 32);
    EXPECT_EQ(app.height(), 16);
    EXPECT_NE(app.screenFramebuffer(), 0u);
    std::vector<double> times;
    while (app.frame()) {
        times.push_back(app.time());
        EXPECT_DOUBLE_EQ(app.deltaTime(), 0.25);
    }
    EXPECT_EQ(times, (std::vector<double>{0, 0.25, 0.5, 0.75, 1.0}));
    EXPECT_FALSE(app.frame());  // stays stopped
    EXPECT_EQ(app.exitCode(), 0);
}

TEST(App, AGlErrorIsReportedWithItsFrameAndFailsTheExitStatus) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "8x8", "--frames", "3"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    int before = ogl::glErrorCount();
    ::testing::internal::CaptureStderr();
    while (app.frame())
        if (app.frameIndex() == 1) glEnable(0xDEAD);  // GL_INVALID_ENUM
    int code = app.exitCode();
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(ogl::glErrorCount(), before + 1) << err;
    EXPECT_NE(err.find("GL error in frame 1"), std::string::npos) << err;
    EXPECT_EQ(code, 1);
}

TEST(App, GlGetErrorCatchesErrorsWhenThereIsNoDebugOutput) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "8x8"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    glDebugMessageCallback(nullptr, nullptr);  // as on a context without KHR_debug
    glDisable(GL_DEBUG_OUTPUT);
    int before = ogl::glErrorCount();
    ::testing::internal::CaptureStderr();
    ASSERT_TRUE(app.frame());
    glBindBuffer(0xBEEF, 0);
    bool more = app.frame();
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(more);
    EXPECT_NE(err.find("GL error in frame 0: GL_INVALID_ENUM"), std::string::npos) << err;
    EXPECT_GT(ogl::glErrorCount(), before);
}

TEST(App, BadFlagGivesExitStatusTwoAndNoContext) {
    Argv a({"app_test", "--size", "banana"});
    ::testing::internal::CaptureStderr();
    ogl::App app(a.argc(), a.argv(), "test");
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(app.ok());
    EXPECT_EQ(app.exitCode(), 2);
    EXPECT_FALSE(app.frame());
    EXPECT_NE(err.find("app_test: --size expects"), std::string::npos) << err;
    EXPECT_NE(err.find("usage: app_test"), std::string::npos) << err;
}

TEST(App, HelpExitsWithZeroWithoutAContext) {
    Argv a({"app_test", "--help"});
    ::testing::internal::CaptureStdout();
    ogl::App app(a.argc(), a.argv(), "test", {ogl::Knob::flag("shiny", "makes it shine")});
    std::string out = ::testing::internal::GetCapturedStdout();
    EXPECT_FALSE(app.ok());
    EXPECT_EQ(app.exitCode(), 0);
    EXPECT_NE(out.find("--shiny"), std::string::npos) << out;
}

TEST(App, KnobsReadBackByName) {
    Argv a({"app_test", "--backend", "egl", "--size", "8x8", "--power", "12.5", "--shiny"});
    ogl::App app(a.argc(), a.argv(), "test",
                 {ogl::Knob::number("power", 50, "p", 0, 100), ogl::Knob::flag("shiny", "s"),
                  ogl::Knob::choice("mode", "a", "m", {"a", "b"})});
    ASSERT_TRUE(app.ok());
    EXPECT_DOUBLE_EQ(app.knobNumber("power"), 12.5);
    EXPECT_TRUE(app.knobOn("shiny"));
    EXPECT_EQ(app.knob("mode"), "a");
}
