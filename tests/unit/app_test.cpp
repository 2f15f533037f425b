// ogl::App on a real headless context: the frame loop, simulated time, GL errors, exit status.
// Its own program, since each App makes and destroys its own current context.
#include <GL/glew.h>
#include <gtest/gtest.h>

#include "common/framework/app.hpp"
#include "common/framework/gldebug.hpp"

#include <algorithm>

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

TEST(App, EachFrameStartsOnTheScreenWithAFullViewportAndSaysWhenTheSizeChanged) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "40x30", "--frames", "3"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    std::vector<bool> changed;
    while (app.frame()) {
        GLint draw = -1, viewport[4] = {-1, -1, -1, -1};
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
        glGetIntegerv(GL_VIEWPORT, viewport);
        EXPECT_EQ(GLuint(draw), app.screenFramebuffer());
        EXPECT_EQ(viewport[0], 0);
        EXPECT_EQ(viewport[1], 0);
        EXPECT_EQ(viewport[2], 40);
        EXPECT_EQ(viewport[3], 30);
        changed.push_back(app.sizeChanged());
        // What a lesson leaves at the end of its frame does not carry into the next one.
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glViewport(1, 2, 3, 4);
    }
    EXPECT_EQ(changed, (std::vector<bool>{true, false, false}));  // a headless size never changes
    glDeleteFramebuffers(1, &fbo);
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

TEST(App, BenchmarkPrintsOneJsonLineWithThePassesThatRan) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "16x8", "--benchmark", "--frames", "6",
            "--warmup", "2", "--mode", "b"});
    ::testing::internal::CaptureStdout();
    {
        ogl::App app(a.argc(), a.argv(), "test", {ogl::Knob::choice("mode", "a", "m", {"a", "b"})});
        ASSERT_TRUE(app.ok());
        while (app.frame()) {
            { auto p = app.pass("always"); glClear(GL_COLOR_BUFFER_BIT); }
            if (app.frameIndex() == 4) { auto p = app.pass("once"); glClear(GL_COLOR_BUFFER_BIT); }
        }
        EXPECT_EQ(app.exitCode(), 0);
    }
    std::string out = ::testing::internal::GetCapturedStdout();
    size_t start = out.rfind("{\"lesson\":");
    ASSERT_NE(start, std::string::npos) << out;
    std::string json = out.substr(start);
    EXPECT_EQ(json.back(), '\n');
    EXPECT_EQ(std::count(json.begin(), json.end(), '\n'), 1);
    for (const char* key : {"\"lesson\":\"app_test\"", "\"variant\":\"\"", "\"backend\":\"egl\"", "\"renderer\":\"llvmpipe",
                            "\"size\":[16,8]", "\"frames\":4", "\"warmup\":2", "\"frame_ms\":{\"median\":",
                            "\"p95\":", "\"always\":{\"cpu_ms\":", "\"frames\":4}", "\"once\":{\"cpu_ms\":",
                            "\"frames\":1}", "\"settings\":{\"msaa\":0,\"mode\":\"b\"}"})
        EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
    // The App's own work between frames: a part of the frame, never more.
    auto number = [&](const std::string& key) {
        size_t at = json.find(key);
        return at == std::string::npos ? -1.0 : std::strtod(json.c_str() + at + key.size(), nullptr);
    };
    double app = number("\"app_ms\":{\"median\":"), frame = number("\"frame_ms\":{\"median\":");
    EXPECT_GE(app, 0.0) << json;
    EXPECT_LT(app, frame) << json;
}

TEST(App, BenchmarkWithoutFramesEndsStdoutWithItsJsonLine) {
    // Without --frames and --screenshot a headless run hints at --screenshot; not after the JSON,
    // which scripts read as stdout's last line (the default 330 frames here).
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "8x8", "--benchmark"});
    ::testing::internal::CaptureStdout();
    {
        ogl::App app(a.argc(), a.argv(), "test");
        ASSERT_TRUE(app.ok());
        while (app.frame()) glClear(GL_COLOR_BUFFER_BIT);
        EXPECT_EQ(app.exitCode(), 0);
    }
    std::string out = ::testing::internal::GetCapturedStdout();
    size_t start = out.rfind("{\"lesson\":");
    ASSERT_NE(start, std::string::npos) << out;
    EXPECT_EQ(out.find('\n', start), out.size() - 1) << out.substr(start);
    EXPECT_NE(out.find("\"frames\":300"), std::string::npos) << out.substr(start);
}

TEST(App, StatsListOnlyThePassesOpenedInEachFrame) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "16x8", "--stats", "--frames", "3"});
    ::testing::internal::CaptureStdout();
    {
        ogl::App app(a.argc(), a.argv(), "test");
        ASSERT_TRUE(app.ok());
        while (app.frame()) {
            if (app.frameIndex() != 1) { auto p = app.pass("scene"); glClear(GL_COLOR_BUFFER_BIT); }
        }
    }
    std::string out = ::testing::internal::GetCapturedStdout();
    EXPECT_NE(out.find("stats: frame 0: scene "), std::string::npos) << out;
    EXPECT_NE(out.find("stats: frame 1: no passes\n"), std::string::npos) << out;
    EXPECT_NE(out.find("stats: frame 2: scene "), std::string::npos) << out;
}

TEST(App, WithoutStatsOrBenchmarkPassesIssueNoQueries) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "8x8", "--frames", "2"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    while (app.frame()) {
        auto p = app.pass("scene");
        GLint current = -1;
        glGetQueryiv(GL_TIME_ELAPSED, GL_CURRENT_QUERY, &current);
        EXPECT_EQ(current, 0);
    }
    EXPECT_EQ(app.exitCode(), 0);
}

TEST(App, LastFrameIsTheIndexOfTheRunsFinalFrame) {
    for (auto [flags, last] : std::vector<std::pair<std::vector<std::string>, int>>{
             {{}, 0}, {{"--frames", "3"}, 2}, {{"--benchmark", "--warmup", "1"}, ogl::kBenchmarkFrames - 1}}) {
        std::vector<std::string> args = {"app_test", "--backend", "egl", "--software", "--size", "8x8"};
        args.insert(args.end(), flags.begin(), flags.end());
        Argv a(args);
        ogl::App app(a.argc(), a.argv(), "test");
        ASSERT_TRUE(app.ok());
        EXPECT_EQ(app.lastFrame(), last);
        int seen = -1;
        while (app.frame() && seen < 5) seen = app.frameIndex();
        if (last < 5) {
            EXPECT_EQ(seen, last);  // the loop really ends there
        }
    }
}

TEST(App, EndOfFrameWorkRunsEveryFrameUntilRemoved) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "8x8", "--frames", "4"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    int runs = 0;
    int id = app.onEndOfFrame([&] { ++runs; });
    while (app.frame())
        if (app.frameIndex() == 2) app.removeEndOfFrame(id);
    EXPECT_EQ(runs, 2);  // the ends of frames 0 and 1
}

TEST(App, ObjectsLeftAliveAtExitFailTheExitStatus) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "8x8"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    GLuint kept, deleted;
    glGenBuffers(1, &kept);
    glBindBuffer(GL_ARRAY_BUFFER, kept);
    glGenBuffers(1, &deleted);
    glBindBuffer(GL_ARRAY_BUFFER, deleted);
    glDeleteBuffers(1, &deleted);
    while (app.frame()) {
    }
    ::testing::internal::CaptureStderr();
    int code = app.exitCode();
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 1);
    EXPECT_NE(err.find("GL objects not deleted at exit: 1 buffer (" + std::to_string(kept) + ")"), std::string::npos) << err;
    glDeleteBuffers(1, &kept);
    ::testing::internal::CaptureStderr();
    code = app.exitCode();
    err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 0) << err;
}

// Mesa hands out ever higher names: a lesson that rebuilds its objects often holds names far past
// any fixed bound. The check looks at every name up to the highest one handed out, of each kind.
TEST(App, ObjectsLeftAliveFarPastTheFirstNamesAreFoundToo) {
    Argv a({"app_test", "--backend", "egl", "--software", "--size", "8x8"});
    ogl::App app(a.argc(), a.argv(), "test");
    ASSERT_TRUE(app.ok());
    std::vector<GLuint> textures(5000), buffers(5000);
    glGenTextures(GLsizei(textures.size()), textures.data());
    glGenBuffers(GLsizei(buffers.size()), buffers.data());
    for (GLuint t : textures) glBindTexture(GL_TEXTURE_2D, t);  // a name is an object once bound
    for (GLuint b : buffers) glBindBuffer(GL_ARRAY_BUFFER, b);
    GLuint lastTexture = textures.back(), lastBuffer = buffers.back();
    ASSERT_GT(lastTexture, 4096u);
    ASSERT_GT(lastBuffer, 4096u);
    glDeleteTextures(GLsizei(textures.size() - 1), textures.data());
    glDeleteBuffers(GLsizei(buffers.size() - 1), buffers.data());
    while (app.frame()) {
    }
    ::testing::internal::CaptureStderr();
    int code = app.exitCode();
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 1);
    EXPECT_NE(err.find("1 buffer (" + std::to_string(lastBuffer) + ")"), std::string::npos) << err;
    EXPECT_NE(err.find("1 texture (" + std::to_string(lastTexture) + ")"), std::string::npos) << err;
    glDeleteTextures(1, &lastTexture);
    glDeleteBuffers(1, &lastBuffer);
    ::testing::internal::CaptureStderr();
    code = app.exitCode();
    err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 0) << err;
}
