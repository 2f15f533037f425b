// A small headless EGL context (llvmpipe) shared by the unit tests that need GL.
#pragma once
#include <GL/glew.h>
#include <gtest/gtest.h>

#include <memory>

#include "common/framework/context.hpp"

class GLTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (context) return;
        ogl::ContextConfig config;
        config.backend = ogl::Backend::Egl;
        config.software = true;
        config.width = 64;
        config.height = 48;
        std::string error;
        context = ogl::createContext(config, error).release();
        if (!context) std::fprintf(stderr, "GLTest: %s\n", error.c_str());
    }
    void SetUp() override { ASSERT_NE(context, nullptr) << "no headless GL context"; }
    static ogl::Context* context;  // lives for the whole test program
};
