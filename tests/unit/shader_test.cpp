#include <GL/glew.h>

#include <filesystem>
#include <fstream>

#include "common/framework/resources.hpp"
#include "common/shader.hpp"
#include "gl_fixture.hpp"

namespace fs = std::filesystem;

namespace {
class ShaderTest : public GLTest {
protected:
    fs::path dir;
    void SetUp() override {
        GLTest::SetUp();
        dir = fs::temp_directory_path() / ("ogl_shader_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        ogl::setResourceDirs({dir.string()});
        write("good.vertexshader",
              "#version 330 core\nlayout(location = 0) in vec3 p;\nout vec3 v;\nvoid main(){ v = p; gl_Position = "
              "vec4(p, 1); }\n");
        write("good.fragmentshader", "#version 330 core\nin vec3 v;\nout vec3 color;\nvoid main(){ color = v; }\n");
    }
    void TearDown() override {
        fs::remove_all(dir);
        ogl::setResourceDirs({});
    }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
    GLuint load(const char* vs, const char* fs, std::string& err) {
        ::testing::internal::CaptureStderr();
        ::testing::internal::CaptureStdout();
        GLuint id = LoadShaders(vs, fs);
        ::testing::internal::GetCapturedStdout();
        err = ::testing::internal::GetCapturedStderr();
        return id;
    }
};
}  // namespace

TEST_F(ShaderTest, GoodPairLinks) {
    std::string err;
    GLuint id = load("good.vertexshader", "good.fragmentshader", err);
    EXPECT_NE(id, 0u) << err;
    EXPECT_EQ(err, "");
    glDeleteProgram(id);
}

TEST_F(ShaderTest, MissingFileGivesZeroAndNamesTheFile) {
    std::string err;
    EXPECT_EQ(load("missing.vertexshader", "good.fragmentshader", err), 0u);
    EXPECT_NE(err.find("missing.vertexshader: not found (tried " + (dir / "missing.vertexshader").string() + ")"),
              std::string::npos)
        << err;
}

TEST_F(ShaderTest, CompileErrorGivesZeroAndNamesFileAndLine) {
    write("broken.fragmentshader", "#version 330 core\nout vec3 color;\nvoid main(){\n  color = vec3(1,0,0)\n}\n");
    std::string err;
    EXPECT_EQ(load("good.vertexshader", "broken.fragmentshader", err), 0u);
    std::string file = (dir / "broken.fragmentshader").string();
    EXPECT_NE(err.find(file + ": does not compile"), std::string::npos) << err;
    // The missing ';' is reported on line 4 or 5 (where the parser notices), with the file name.
    bool named = err.find(file + ":4:") != std::string::npos || err.find(file + ":5:") != std::string::npos;
    EXPECT_TRUE(named) << err;
}

TEST_F(ShaderTest, EmptyFileIsRefused) {
    write("empty.vertexshader", "");
    std::string err;
    EXPECT_EQ(load("empty.vertexshader", "good.fragmentshader", err), 0u);
    EXPECT_NE(err.find("empty.vertexshader: the shader file is empty"), std::string::npos) << err;
}

TEST_F(ShaderTest, LinkErrorGivesZeroAndNamesBothFiles) {
    // The fragment shader reads a vec4 where the vertex shader writes a vec3: compiles, cannot link.
    write("mismatch.fragmentshader", "#version 330 core\nin vec4 v;\nout vec4 color;\nvoid main(){ color = v; }\n");
    std::string err;
    EXPECT_EQ(load("good.vertexshader", "mismatch.fragmentshader", err), 0u);
    EXPECT_NE(err.find("good.vertexshader + mismatch.fragmentshader: does not link"), std::string::npos) << err;
    GLint current = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    EXPECT_EQ(current, 0);
}

TEST_F(ShaderTest, DefinesPickTheCodeAndErrorsKeepTheFilesLineNumbers) {
    // Line 4 is only compiled when BROKEN is 1; the error must still name line 4.
    write("pick.fragmentshader",
          "#version 330 core\nout vec3 color;\n#if BROKEN\nthis is not glsl;\n"
          "#endif\nvoid main(){ color = vec3(COLOR); }\n");
    ::testing::internal::CaptureStderr();
    ::testing::internal::CaptureStdout();
    GLuint good = LoadShaders("good.vertexshader", "pick.fragmentshader", {{"BROKEN", 0}, {"COLOR", 1}});
    GLuint bad = LoadShaders("good.vertexshader", "pick.fragmentshader", {{"BROKEN", 1}, {"COLOR", 1}});
    std::string out = ::testing::internal::GetCapturedStdout();
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(good, 0u) << err;
    EXPECT_EQ(bad, 0u);
    EXPECT_NE(err.find("pick.fragmentshader:4:"), std::string::npos) << err;
    EXPECT_NE(out.find("pick.fragmentshader (BROKEN 1, COLOR 1)"), std::string::npos) << out;
    glDeleteProgram(good);
}

TEST_F(ShaderTest, VariantsAreBuiltOncePerSetOfDefines) {
    write("v.fragmentshader", "#version 330 core\nout vec3 color;\nvoid main(){ color = vec3(SHADE); }\n");
    ogl::ShaderVariants variants("good.vertexshader", "v.fragmentshader");
    ::testing::internal::CaptureStdout();
    GLuint a = variants.get({{"SHADE", 0}});
    GLuint b = variants.get({{"SHADE", 1}});
    GLuint again = variants.get({{"SHADE", 0}});
    std::string out = ::testing::internal::GetCapturedStdout();
    EXPECT_NE(a, 0u);
    EXPECT_NE(b, 0u);
    EXPECT_NE(a, b);
    EXPECT_EQ(again, a);
    EXPECT_EQ(variants.built(), 2u);
    size_t compiles = 0;
    for (size_t at = out.find("v.fragmentshader"); at != std::string::npos; at = out.find("v.fragmentshader", at + 1))
        ++compiles;
    EXPECT_EQ(compiles, 2u) << out;
    variants.deleteAll();
    EXPECT_FALSE(glIsProgram(a));
    EXPECT_FALSE(glIsProgram(b));
    EXPECT_EQ(variants.built(), 0u);
}

TEST(ShaderDefines, GoAfterVersionWithALineDirective) {
    EXPECT_EQ(ogl::insertDefines("#version 330 core\nvoid main(){}\n", {{"A", 1}, {"B", 2}}),
              "#version 330 core\n#define A 1\n#define B 2\n#line 2\nvoid main(){}\n");
    EXPECT_EQ(ogl::insertDefines("// c\n\n#version 330 core\nx\n", {{"A", 1}}),
              "// c\n\n#version 330 core\n#define A 1\n#line 4\nx\n");
    EXPECT_EQ(ogl::insertDefines("void main(){}\n", {{"A", 1}}), "#define A 1\n#line 1\nvoid main(){}\n");
    EXPECT_EQ(ogl::insertDefines("#version 330 core\nx\n", {}), "#version 330 core\nx\n");
}

TEST(ShaderToGLSLES, VersionBecomesEsWithPrecisionsAndTheFilesLineNumbers) {
    std::string es = ogl::toGLSLES("// a comment\n#version 330 core\nin vec3 p;\n");
    EXPECT_EQ(es.rfind("// a comment\n#version 300 es\nprecision highp float; precision highp int;", 0), 0u) << es;
    for (const char* sampler : {"sampler2D", "samplerCube", "sampler3D", "sampler2DArray", "sampler2DShadow",
                                "samplerCubeShadow", "sampler2DArrayShadow"})
        EXPECT_NE(es.find(std::string("precision highp ") + sampler + ";"), std::string::npos) << sampler;
    // GLSL ES 3.00's #line N numbers the next line N: "in vec3 p;" is line 3 of the file.
    EXPECT_NE(es.find("\n#line 3\nin vec3 p;\n"), std::string::npos) << es;
    EXPECT_EQ(ogl::toGLSLES("void main() {}\n"), "void main() {}\n");  // no #version 330: as it is
    // Defines go in after the translation, and keep the numbering (the web build's order).
    std::string both = ogl::insertDefines(ogl::toGLSLES("#version 330 core\nx\n"), {{"A", 1}});
    EXPECT_EQ(both.rfind("#version 300 es\n#define A 1\n#line 2\nprecision", 0), 0u) << both;
    EXPECT_NE(both.find(";\n#line 2\nx\n"), std::string::npos) << both;
}

TEST(ShaderLog, MesaNvidiaAndAmdLinesGetTheFileAndLine) {
    std::string out = ogl::annotateShaderLog("f.glsl",
                                             "0:12(5): error: syntax error, unexpected '}'\n"
                                             "0(7) : error C0000: syntax error\n"
                                             "ERROR: 0:3: 'x' : undeclared identifier\n"
                                             "some other line\n");
    EXPECT_EQ(out,
              "f.glsl:12: error: syntax error, unexpected '}'\n"
              "f.glsl:7: error C0000: syntax error\n"
              "f.glsl:3: 'x' : undeclared identifier\n"
              "f.glsl: some other line\n");
}

TEST(ShaderLog, AHugeLineNumberIsNotALineNumber) {
    // Found by fuzz_shader: std::stol threw on a 30-digit "line" (tests/fuzz/regressions/shader).
    std::string out = ogl::annotateShaderLog("f.glsl", "0:123456789012345678901234567890(1): error: x\n");
    EXPECT_EQ(out, "f.glsl: 0:123456789012345678901234567890(1): error: x\n");
}
