#include <GL/glew.h>

#include <cstring>

#include "gl_fixture.hpp"

ogl::Context* GLTest::context = nullptr;

TEST_F(GLTest, EglContextIsCoreThreeThreeOnLlvmpipe) {
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_NE(std::strstr(reinterpret_cast<const char*>(glGetString(GL_RENDERER)), "llvmpipe"), nullptr);
    EXPECT_TRUE(context->headless());
    EXPECT_NE(context->screenFramebuffer(), 0u);
}

TEST_F(GLTest, ClearedPixelReadsBackTopRowFirst) {
    glBindFramebuffer(GL_FRAMEBUFFER, context->screenFramebuffer());
    glViewport(0, 0, context->width(), context->height());
    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // A green band over the top 8 rows: GL's y grows upwards, our images' y downwards.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, context->height() - 8, context->width(), 8);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    std::vector<uint8_t> rgba;
    ASSERT_TRUE(context->readPixels(rgba));
    ASSERT_EQ(rgba.size(), size_t(context->width() * context->height() * 4));
    EXPECT_EQ(rgba[1], 255);  // top-left: green
    EXPECT_EQ(rgba[2], 0);
    size_t last = rgba.size() - 4;  // bottom-right: the dark blue
    EXPECT_EQ(rgba[last + 0], 0);
    EXPECT_EQ(rgba[last + 1], 0);
    EXPECT_EQ(rgba[last + 2], 102);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GLTest, OSMesaRefusesToRunWithoutTakingPrecedenceOverLibGL) {
    // This test program is not re-executed with libOSMesa preloaded, so glClear is libGL's:
    // the OSMesa backend must say so instead of rendering black frames.
    ogl::ContextConfig config;
    config.backend = ogl::Backend::OSMesa;
    config.width = 8;
    config.height = 8;
    std::string error;
    EXPECT_EQ(ogl::createContext(config, error), nullptr);
    EXPECT_NE(error.find("glClear is not OSMesa's"), std::string::npos) << error;
}
