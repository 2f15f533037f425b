// common/text2D inside an ogl::App: drawn by the end-of-frame hook in a "text" pass that exists
// only in frames that print, always onto the screen, with the lesson's state put back.
// Part of app_tests (an App makes and destroys its own context; see CMakeLists.txt).
#include <GL/glew.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "common/framework/app.hpp"
#include "common/framework/resources.hpp"
#include "common/text2D.hpp"

namespace {

struct TextArgv {
    std::vector<std::string> args;
    std::vector<char*> ptrs;
    explicit TextArgv(std::vector<std::string> a) : args(std::move(a)) {
        for (auto& s : args) ptrs.push_back(s.data());
        ptrs.push_back(nullptr);
    }
    int argc() const { return int(args.size()); }
    char** argv() { return ptrs.data(); }
};

std::string statsLine(const std::string& out, int frame) {
    std::istringstream in(out);
    std::string line, prefix = "stats: frame " + std::to_string(frame) + ": ";
    while (std::getline(in, line))
        if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
    return "(missing)";
}

bool hasRedInk(GLuint framebuffer, int w, int h) {
    std::vector<uint8_t> px(size_t(w) * size_t(h) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    for (size_t i = 0; i < px.size(); i += 4)
        if (px[i] > 0) return true;
    return false;
}

}  // namespace

TEST(Text2DApp, TextPassOnlyInFramesThatPrintDrawnOnTheScreenWithStatePutBack) {
    TextArgv a({"text2D_app_test", "--backend", "egl", "--software", "--size", "64x48", "--stats", "--frames", "4"});
    ::testing::internal::CaptureStdout();
    ogl::App app(a.argc(), a.argv(), "test");
    if (!app.ok()) {
        ::testing::internal::GetCapturedStdout();
        FAIL() << "no App";
    }
    ogl::setResourceDirs({std::string(OGL_BUILD_DIR) + "/assets", std::string(OGL_SOURCE_DIR) + "/tutorial11_2d_text"});
    initText2D("Holstein.DDS");
    bool ready = ogl::text2DReady();

    // A lesson's own render target, left bound with its own viewport at the end of frame 1.
    GLuint fbo = 0, target = 0;
    glGenTextures(1, &target);
    glBindTexture(GL_TEXTURE_2D, target);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
    glBindTexture(GL_TEXTURE_2D, 0);

    GLint drawAfter = -1, viewportAfter[4] = {0, 0, 0, 0};
    bool depthAfter = false, blendAfter = true, screenInk = false, targetInk = true;
    // Hooks run in the order they were added: this one sees the state text2D's hook left.
    app.onEndOfFrame([&] {
        if (app.frameIndex() != 1) return;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawAfter);
        glGetIntegerv(GL_VIEWPORT, viewportAfter);
        depthAfter = glIsEnabled(GL_DEPTH_TEST), blendAfter = glIsEnabled(GL_BLEND);
    });
    while (app.frame()) {
        int f = app.frameIndex();
        if (f == 2) {  // frame 1's end-of-frame hook has run
            screenInk = hasRedInk(app.screenFramebuffer(), app.width(), app.height());
            targetInk = hasRedInk(fbo, 16, 16);
        }
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (f == 1) {
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            glClear(GL_COLOR_BUFFER_BIT);
            glViewport(1, 2, 3, 4);
            glEnable(GL_DEPTH_TEST);
            printText2D("W", 0, 0, 600);
        }
        if (f == 3) printText2D("B", 0, 0, 100);
    }
    cleanupText2D();
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &target);
    int code = app.exitCode();
    std::string out = ::testing::internal::GetCapturedStdout();
    ASSERT_TRUE(ready) << out;
    EXPECT_EQ(code, 0) << out;

    EXPECT_EQ(statsLine(out, 0), "no passes") << out;
    EXPECT_EQ(statsLine(out, 1).rfind("text ", 0), 0u) << out;
    EXPECT_EQ(statsLine(out, 2), "no passes") << out;
    EXPECT_EQ(statsLine(out, 3).rfind("text ", 0), 0u) << out;

    EXPECT_TRUE(screenInk) << "the overlay goes to the screen framebuffer";
    EXPECT_FALSE(targetInk) << "not into the lesson's render target";
    EXPECT_EQ(drawAfter, GLint(fbo));
    EXPECT_EQ(viewportAfter[0], 1);
    EXPECT_EQ(viewportAfter[1], 2);
    EXPECT_EQ(viewportAfter[2], 3);
    EXPECT_EQ(viewportAfter[3], 4);
    EXPECT_TRUE(depthAfter);
    EXPECT_FALSE(blendAfter);
}

TEST(Text2DApp, CleanupRemovesTheHookSoLaterFramesDrawNoText) {
    TextArgv a({"text2D_app_test", "--backend", "egl", "--software", "--size", "32x24", "--stats", "--frames", "2"});
    ::testing::internal::CaptureStdout();
    ogl::App app(a.argc(), a.argv(), "test");
    if (!app.ok()) {
        ::testing::internal::GetCapturedStdout();
        FAIL() << "no App";
    }
    ogl::setResourceDirs({std::string(OGL_BUILD_DIR) + "/assets", std::string(OGL_SOURCE_DIR) + "/tutorial11_2d_text"});
    initText2D("Holstein.DDS");
    bool ready = ogl::text2DReady();
    while (app.frame()) {
        printText2D("x", 0, 0, 100);  // after the clean-up below, printing does nothing
        if (app.frameIndex() == 0) cleanupText2D();
    }
    int code = app.exitCode();
    std::string out = ::testing::internal::GetCapturedStdout();
    ASSERT_TRUE(ready) << out;
    EXPECT_EQ(code, 0) << out;
    EXPECT_EQ(statsLine(out, 0), "no passes") << out;
    EXPECT_EQ(statsLine(out, 1), "no passes") << out;
}
