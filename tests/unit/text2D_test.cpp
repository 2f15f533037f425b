// common/text2D: the text's quad and UV geometry by hand-computed values, Latin-1 from UTF-8, the
// generated Holstein.DDS atlas, and the GL side (no work when empty, state put back, pixels).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/framework/resources.hpp"
#include "common/text2D.hpp"
#include "common/texture.hpp"
#include "gl_fixture.hpp"

namespace {

using glm::vec2;

void expectVec2(vec2 got, vec2 want, const char* what, size_t i) {
    EXPECT_FLOAT_EQ(got.x, want.x) << what << " " << i;
    EXPECT_FLOAT_EQ(got.y, want.y) << what << " " << i;
}

// The six corners of one character's quad in the text's order.
std::vector<vec2> quad(float left, float bottom, float right, float top) {
    vec2 up_left(left, top), up_right(right, top), down_right(right, bottom), down_left(left, bottom);
    return {up_left, down_left, up_right, down_right, up_right, down_left};
}

void expectQuad(const std::vector<vec2>& v, size_t first, std::vector<vec2> want, const char* what) {
    ASSERT_GE(v.size(), first + 6);
    for (size_t k = 0; k < 6; ++k) expectVec2(v[first + k], want[k], what, first + k);
}

}  // namespace

TEST(BuildText2D, LetterAIsColumnOneRowFourOfTheAtlas) {
    std::vector<vec2> vertices, uvs;
    ogl::buildText2D("A", 10, 20, 30, vertices, uvs);
    ASSERT_EQ(vertices.size(), 6u);
    ASSERT_EQ(uvs.size(), 6u);
    expectQuad(vertices, 0, quad(10, 20, 40, 50), "vertex");
    // 65 % 16 = 1, 65 / 16 = 4: u in [1/16, 2/16], v from 1 - 4/16 (top) to 1 - 5/16 (bottom).
    expectQuad(uvs, 0, quad(0.0625f, 0.6875f, 0.125f, 0.75f), "uv");
}

TEST(BuildText2D, HiAtTheTimersPlaceAdvancesOneCellPerCharacter) {
    std::vector<vec2> vertices, uvs;
    ogl::buildText2D("Hi", 10, 500, 60, vertices, uvs);
    ASSERT_EQ(vertices.size(), 12u);
    ASSERT_EQ(uvs.size(), 12u);
    expectQuad(vertices, 0, quad(10, 500, 70, 560), "H vertex");
    expectQuad(vertices, 6, quad(70, 500, 130, 560), "i vertex");
    expectQuad(uvs, 0, quad(0.5f, 0.6875f, 0.5625f, 0.75f), "H uv");     // 72: column 8, row 4
    expectQuad(uvs, 6, quad(0.5625f, 0.5625f, 0.625f, 0.625f), "i uv");  // 105: column 9, row 6
}

TEST(BuildText2D, SixVerticesPerCharacterAppendedToWhatIsThere) {
    std::vector<vec2> vertices(3, vec2(7)), uvs(3, vec2(7));
    ogl::buildText2D("12.34 sec", 0, 0, 10, vertices, uvs);
    EXPECT_EQ(vertices.size(), 3u + 9u * 6u);
    EXPECT_EQ(uvs.size(), vertices.size());
    expectVec2(vertices[0], vec2(7), "kept", 0);
    expectQuad(vertices, 3 + 8 * 6, quad(80, 0, 90, 10), "last vertex");
}

TEST(BuildText2D, BytesFrom128UpUseTheirLatin1Cell) {
    std::vector<vec2> vertices, uvs;
    ogl::buildText2D("\xe9", 0, 0, 16, vertices, uvs);  // é: 233 = column 9, row 14
    ASSERT_EQ(uvs.size(), 6u);
    expectQuad(uvs, 0, quad(0.5625f, 0.0625f, 0.625f, 0.125f), "e-acute uv");

    // Every byte a C string can hold lands inside the atlas (a signed char would give negative UVs).
    std::string all;
    for (int c = 1; c < 256; ++c) all += char(c);
    uvs.clear(), vertices.clear();
    ogl::buildText2D(all.c_str(), 0, 0, 16, vertices, uvs);
    ASSERT_EQ(uvs.size(), 255u * 6u);
    for (size_t i = 0; i < uvs.size(); ++i) {
        EXPECT_GE(uvs[i].x, 0.0f) << i;
        EXPECT_LE(uvs[i].x, 1.0f) << i;
        EXPECT_GE(uvs[i].y, 0.0f) << i;
        EXPECT_LE(uvs[i].y, 1.0f) << i;
    }
    expectQuad(uvs, 254 * 6, quad(0.9375f, 0.0f, 1.0f, 0.0625f), "255 uv");
}

TEST(BuildText2D, EmptyNullAndNonPositiveSizesGiveNothing) {
    std::vector<vec2> vertices, uvs;
    ogl::buildText2D("", 10, 10, 20, vertices, uvs);
    ogl::buildText2D(nullptr, 10, 10, 20, vertices, uvs);
    ogl::buildText2D("abc", 10, 10, 0, vertices, uvs);
    ogl::buildText2D("abc", 10, 10, -5, vertices, uvs);
    EXPECT_TRUE(vertices.empty());
    EXPECT_TRUE(uvs.empty());
}

TEST(Latin1FromUtf8, TurnsTwoByteLatinLettersIntoOneByte) {
    EXPECT_EQ(ogl::latin1FromUtf8("Hello, world! \xc3\xa0\xc3\xa9\xc3\xa7"), "Hello, world! \xe0\xe9\xe7");
    EXPECT_EQ(ogl::latin1FromUtf8("\xc3\x9f"), "\xdf");  // ß
    EXPECT_EQ(ogl::latin1FromUtf8(""), "");
}

TEST(Latin1FromUtf8, CodePointsPastLatin1BecomeAQuestionMark) {
    EXPECT_EQ(ogl::latin1FromUtf8("\xe2\x82\xac 5"), "? 5");           // €
    EXPECT_EQ(ogl::latin1FromUtf8("\xf0\x9f\x98\x80!"), "?!");         // an emoji
    EXPECT_EQ(ogl::latin1FromUtf8("\xe4\xb8\xad\xe6\x96\x87"), "??");  // 中文
}

TEST(Latin1FromUtf8, BytesThatAreNotUtf8AreKept) {
    EXPECT_EQ(ogl::latin1FromUtf8("caf\xe9"), "caf\xe9");          // already Latin-1
    EXPECT_EQ(ogl::latin1FromUtf8("\xc3"), "\xc3");                // cut short at the end
    EXPECT_EQ(ogl::latin1FromUtf8("\xc3" "A"), "\xc3" "A");        // no continuation byte
    EXPECT_EQ(ogl::latin1FromUtf8("\xc0\xaf"), "\xc0\xaf");        // overlong '/'
    EXPECT_EQ(ogl::latin1FromUtf8("\xed\xa0\x80"), "\xed\xa0\x80");  // a surrogate
}

// ---- the generated atlas --------------------------------------------------------------------------

namespace {

// Holstein.DDS level 0 as alpha and RGB, top row first (as the atlas is laid out).
struct Atlas {
    ogl::DdsImage dds;
    int size = 0;
    std::vector<uint8_t> rgba;  // top row first
    uint8_t alpha(int x, int y) const { return rgba[(size_t(y) * size_t(size) + size_t(x)) * 4 + 3]; }
    const uint8_t* rgb(int x, int y) const { return &rgba[(size_t(y) * size_t(size) + size_t(x)) * 4]; }
};

bool loadAtlas(Atlas& a, std::string& error) {
    std::string path = std::string(OGL_BUILD_DIR) + "/assets/Holstein.DDS";
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) return error = path + ": missing (the build's assetgen writes it)", false;
    if (!ogl::decodeDDS(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), a.dds, error)) return false;
    const auto& level = a.dds.levels[0];
    std::vector<uint8_t> bottomUp;
    if (!ogl::decompressDXT(a.dds.format, level.bytes.data(), level.bytes.size(), level.width, level.height,
                            bottomUp))
        return error = "cannot decompress", false;
    a.size = level.width;
    a.rgba.resize(bottomUp.size());
    const size_t row = size_t(a.size) * 4;
    for (int y = 0; y < a.size; ++y)
        std::memcpy(&a.rgba[size_t(y) * row], &bottomUp[size_t(a.size - 1 - y) * row], row);
    return true;
}

// Sum of alpha and its centre of mass (in cell pixels, y down) over byte c's cell.
struct Ink {
    double total = 0, cx = 0, cy = 0;
};
Ink inkOf(const Atlas& a, int c) {
    int cell = a.size / 16, x0 = (c % 16) * cell, y0 = (c / 16) * cell;
    Ink ink;
    for (int y = 0; y < cell; ++y)
        for (int x = 0; x < cell; ++x) {
            double v = a.alpha(x0 + x, y0 + y);
            ink.total += v, ink.cx += v * x, ink.cy += v * y;
        }
    if (ink.total > 0) ink.cx /= ink.total, ink.cy /= ink.total;
    return ink;
}

}  // namespace

TEST(HolsteinAtlas, IsDxt5512WithAFullMipChain) {
    Atlas a;
    std::string error;
    ASSERT_TRUE(loadAtlas(a, error)) << error;
    EXPECT_EQ(a.dds.format, ogl::DdsImage::Format::DXT5);
    EXPECT_EQ(a.dds.width, 512);
    EXPECT_EQ(a.dds.height, 512);
    EXPECT_EQ(a.dds.levels.size(), 10u);  // 512 .. 1
}

TEST(HolsteinAtlas, PrintableCellsHaveInkAndControlCodesNone) {
    Atlas a;
    std::string error;
    ASSERT_TRUE(loadAtlas(a, error)) << error;
    for (int c = 0; c < 256; ++c) {
        bool control = c < 32 || (c >= 127 && c < 160);
        bool blank = control || c == ' ' || c == 0xA0;  // spaces have no ink either
        if (blank) EXPECT_EQ(inkOf(a, c).total, 0.0) << "byte " << c;
        else EXPECT_GT(inkOf(a, c).total, 255.0 * 8) << "byte " << c;
    }
}

TEST(HolsteinAtlas, GlyphsAreWhiteAndKeepClearOfTheirCellEdges) {
    Atlas a;
    std::string error;
    ASSERT_TRUE(loadAtlas(a, error)) << error;
    const int cell = a.size / 16;
    int edgeInk = 0, notWhite = 0;
    for (int y = 0; y < a.size; ++y)
        for (int x = 0; x < a.size; ++x) {
            bool edge = x % cell == 0 || x % cell == cell - 1 || y % cell == 0 || y % cell == cell - 1;
            if (edge && a.alpha(x, y) != 0) ++edgeInk;
            const uint8_t* p = a.rgb(x, y);
            if (p[0] != 255 || p[1] != 255 || p[2] != 255) ++notWhite;  // transparent texels too: no dark fringe
        }
    EXPECT_EQ(edgeInk, 0) << "a glyph touches its cell's border: clipped, and it bleeds when filtered";
    EXPECT_EQ(notWhite, 0);
}

TEST(HolsteinAtlas, RowsCountFromTheTopAndGlyphsAreUpright) {
    Atlas a;
    std::string error;
    ASSERT_TRUE(loadAtlas(a, error)) << error;
    const double half = a.size / 32.0;
    // '_' sits low in its cell, '^' and the macron high: a flipped atlas swaps them.
    EXPECT_GT(inkOf(a, '_').cy, half);
    EXPECT_LT(inkOf(a, '^').cy, half);
    EXPECT_LT(inkOf(a, 0xAF).cy, half);
    // 'L' leans left, 'J' right: a mirrored atlas swaps them.
    EXPECT_LT(inkOf(a, 'L').cx, inkOf(a, 'J').cx);
}

// ---- GL ---------------------------------------------------------------------------------------------

namespace {

class Text2DGL : public GLTest {
protected:
    void SetUp() override {
        GLTest::SetUp();
        ogl::setResourceDirs({std::string(OGL_BUILD_DIR) + "/assets", std::string(OGL_SOURCE_DIR) + "/tutorial11_2d_text"});
        glBindFramebuffer(GL_FRAMEBUFFER, context->screenFramebuffer());
        glViewport(0, 0, context->width(), context->height());
        glDisable(GL_SCISSOR_TEST);  // other suites share this context
        initText2D("Holstein.DDS");
        ASSERT_TRUE(ogl::text2DReady());
        while (glGetError() != GL_NO_ERROR) {
        }
    }
    void TearDown() override {
        cleanupText2D();
        EXPECT_FALSE(ogl::text2DReady());
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    }
    // Triangles drawn by flushText2D.
    static GLuint trianglesOfFlush() {
        GLuint query = 0, n = 0;
        glGenQueries(1, &query);
        glBeginQuery(GL_PRIMITIVES_GENERATED, query);
        ogl::flushText2D();
        glEndQuery(GL_PRIMITIVES_GENERATED);
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
        glDeleteQueries(1, &query);
        return n;
    }
    std::vector<uint8_t> readBack() {
        std::vector<uint8_t> px(size_t(context->width()) * size_t(context->height()) * 4);
        glReadPixels(0, 0, context->width(), context->height(), GL_RGBA, GL_UNSIGNED_BYTE, px.data());
        return px;
    }
};

GLint integer(GLenum e) {
    GLint v = 0;
    glGetIntegerv(e, &v);
    return v;
}

}  // namespace

TEST_F(Text2DGL, DrawsTwoTrianglesPerCharacterAndNothingWhenNothingWasPrinted) {
    EXPECT_EQ(trianglesOfFlush(), 0u);
    printText2D("", 0, 0, 50);
    printText2D(nullptr, 0, 0, 50);
    EXPECT_EQ(trianglesOfFlush(), 0u);
    printText2D("Hi", 0, 0, 50);
    printText2D("abc", 0, 100, 50);
    EXPECT_EQ(trianglesOfFlush(), 10u);  // both strings in one draw
    EXPECT_EQ(trianglesOfFlush(), 0u);   // and the batch is empty again
}

TEST_F(Text2DGL, FlushIssuesNoGlCallWhenTheBatchIsEmpty) {
    // An empty flush must not even bind its buffer or program (and opens no "text" pass: app_test).
    GLuint probe = 0;
    glGenBuffers(1, &probe);
    glBindBuffer(GL_ARRAY_BUFFER, probe);
    glUseProgram(0);
    ogl::flushText2D();
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), GLint(probe));
    EXPECT_EQ(integer(GL_CURRENT_PROGRAM), 0);
    glDeleteBuffers(1, &probe);
}

TEST_F(Text2DGL, PutsBackEveryPieceOfStateItChanges) {
    // A lesson's state, all different from what the overlay sets.
    GLuint vao = 0, buffer = 0, texture = 0, program = glCreateProgram();
    const char* vs = "#version 330 core\nvoid main(){ gl_Position = vec4(0.0); }\n";
    GLuint shader = glCreateShader(GL_VERTEX_SHADER);
    glShaderSource(shader, 1, &vs, nullptr);
    glCompileShader(shader);
    glAttachShader(program, shader);
    glLinkProgram(program);
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &buffer);
    glGenTextures(1, &texture);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    glActiveTexture(GL_TEXTURE3);
    glUseProgram(program);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_DST_COLOR, GL_SRC_COLOR);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
    glViewport(1, 2, 30, 20);

    printText2D("state", 10, 10, 40);
    ASSERT_EQ(trianglesOfFlush(), 10u);

    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
    EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
    EXPECT_FALSE(glIsEnabled(GL_BLEND));
    EXPECT_EQ(integer(GL_BLEND_SRC_RGB), GL_ONE);
    EXPECT_EQ(integer(GL_BLEND_DST_RGB), GL_ZERO);
    EXPECT_EQ(integer(GL_BLEND_SRC_ALPHA), GL_DST_COLOR);
    EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GL_SRC_COLOR);
    EXPECT_EQ(integer(GL_BLEND_EQUATION_RGB), GL_FUNC_SUBTRACT);
    EXPECT_EQ(integer(GL_BLEND_EQUATION_ALPHA), GL_MAX);
    EXPECT_EQ(integer(GL_CURRENT_PROGRAM), GLint(program));
    EXPECT_EQ(integer(GL_VERTEX_ARRAY_BINDING), GLint(vao));
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), GLint(buffer));
    EXPECT_EQ(integer(GL_ACTIVE_TEXTURE), GL_TEXTURE3);
    glActiveTexture(GL_TEXTURE0);
    EXPECT_EQ(integer(GL_TEXTURE_BINDING_2D), GLint(texture));
    EXPECT_EQ(integer(GL_DRAW_FRAMEBUFFER_BINDING), GLint(context->screenFramebuffer()));
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[0], 1);
    EXPECT_EQ(viewport[1], 2);
    EXPECT_EQ(viewport[2], 30);
    EXPECT_EQ(viewport[3], 20);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    glUseProgram(0);
    glBindVertexArray(0);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glViewport(0, 0, context->width(), context->height());
    glDeleteProgram(program);
    glDeleteShader(shader);
    glDeleteVertexArrays(1, &vao);
    glDeleteBuffers(1, &buffer);
    glDeleteTextures(1, &texture);
}

TEST_F(Text2DGL, InkLandsInsideTheCharactersRectangleEvenBehindTheDepthBuffer) {
    const int w = context->width(), h = context->height();
    glClearColor(0, 0, 0, 1);
    glClearDepth(0.0);  // every fragment fails GL_LESS: only an overlay without depth test shows
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    // One "W" over the left half of the virtual screen: x [0, 400), y [150, 550).
    printText2D("W", 0, 150, 400);
    ogl::flushText2D();
    std::vector<uint8_t> px = readBack();
    glDisable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    int inkInside = 0, inkOutside = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool lit = px[(size_t(y) * size_t(w) + size_t(x)) * 4] > 0;  // GL rows: y = 0 at the bottom
            float vx = (x + 0.5f) * 800.0f / float(w), vy = (y + 0.5f) * 600.0f / float(h);
            bool inside = vx < 400 && vy >= 150 && vy < 550;
            (inside ? inkInside : inkOutside) += lit;
        }
    EXPECT_GT(inkInside, w * h / 40);
    EXPECT_EQ(inkOutside, 0);
}

TEST_F(Text2DGL, FailedInitLeavesTheTextOffAndPrintingHarmless) {
    ::testing::internal::CaptureStderr();
    initText2D("no_such_font.DDS");
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(ogl::text2DReady());
    EXPECT_NE(err.find("no_such_font.DDS"), std::string::npos) << err;
    printText2D("ignored", 0, 0, 50);
    EXPECT_EQ(trianglesOfFlush(), 0u);

    ::testing::internal::CaptureStderr();
    initText2D("font.png");
    err = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(ogl::text2DReady());
    EXPECT_NE(err.find(".DDS, .tga or .bmp"), std::string::npos) << err;
}
