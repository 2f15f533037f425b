#include "text2D.hpp"

#include <GL/glew.h>

#include <cstdio>
#include <cstring>
#include <optional>

#include "framework/app.hpp"
#include "shader.hpp"
#include "texture.hpp"

namespace {

struct Text2D {
    GLuint Text2DTextureID = 0;
    GLuint Text2DShaderID = 0;
    GLuint Text2DBufferID = 0;  // positions then UVs, refilled once a frame
    GLuint Text2DVertexArrayID = 0;
    GLint Text2DUniformID = -1;
    std::vector<glm::vec2> vertices, uvs;  // this frame's text so far
    std::vector<glm::vec2> staging;        // both, back to back, for one upload
    ogl::App* app = nullptr;               // whose end-of-frame hook draws the text
    int hook = 0;
};
Text2D g_text;

bool endsWith(const std::string& s, const char* suffix) {
    size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

GLuint loadAtlas(const char* path) {
    std::string p = path;
    if (endsWith(p, ".DDS") || endsWith(p, ".dds")) return loadDDS(path);
    if (endsWith(p, ".tga") || endsWith(p, ".TGA")) return loadTGA_glfw(path);
    if (endsWith(p, ".bmp") || endsWith(p, ".BMP")) return loadBMP_custom(path);
    std::fprintf(stderr, "%s: initText2D reads .DDS, .tga or .bmp font textures\n", path);
    return 0;
}

// The state the overlay changes, read before and put back after, so the lesson's next frame
// starts as it left this one.
struct SavedState {
    GLboolean blend, depthTest, cullFace, scissorTest;
    GLint blendSrcRGB, blendDstRGB, blendSrcAlpha, blendDstAlpha, blendEqRGB, blendEqAlpha;
    GLint program, vertexArray, arrayBuffer, activeTexture, texture0, drawFramebuffer;
    GLint viewport[4];

    SavedState() {
        blend = glIsEnabled(GL_BLEND), depthTest = glIsEnabled(GL_DEPTH_TEST), cullFace = glIsEnabled(GL_CULL_FACE);
        scissorTest = glIsEnabled(GL_SCISSOR_TEST);
        glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRGB);
        glGetIntegerv(GL_BLEND_DST_RGB, &blendDstRGB);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha);
        glGetIntegerv(GL_BLEND_EQUATION_RGB, &blendEqRGB);
        glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEqAlpha);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture0);
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
        glGetIntegerv(GL_VIEWPORT, viewport);
    }
    ~SavedState() {
        auto set = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
        set(GL_BLEND, blend), set(GL_DEPTH_TEST, depthTest), set(GL_CULL_FACE, cullFace);
        set(GL_SCISSOR_TEST, scissorTest);
        glBlendFuncSeparate(GLenum(blendSrcRGB), GLenum(blendDstRGB), GLenum(blendSrcAlpha), GLenum(blendDstAlpha));
        glBlendEquationSeparate(GLenum(blendEqRGB), GLenum(blendEqAlpha));
        glUseProgram(GLuint(program));
        glBindVertexArray(GLuint(vertexArray));
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer));
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, GLuint(texture0));
        glActiveTexture(GLenum(activeTexture));
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFramebuffer));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    }
};

}  // namespace

namespace ogl {

void buildText2D(const char* text, int x, int y, int size, std::vector<glm::vec2>& vertices,
                 std::vector<glm::vec2>& uvs) {
    if (!text || size <= 0) return;
    const float s = float(size), cell = 1.0f / 16.0f;
    for (size_t i = 0; text[i] != '\0'; ++i) {
        float left = float(x) + float(i) * s, bottom = float(y);
        glm::vec2 vertex_up_left(left, bottom + s);
        glm::vec2 vertex_up_right(left + s, bottom + s);
        glm::vec2 vertex_down_right(left + s, bottom);
        glm::vec2 vertex_down_left(left, bottom);
        vertices.insert(vertices.end(), {vertex_up_left, vertex_down_left, vertex_up_right, vertex_down_right,
                                         vertex_up_right, vertex_down_left});

        // unsigned: with the text's `char character`, é (0xE9) is -23 and lands outside the atlas.
        unsigned char character = static_cast<unsigned char>(text[i]);
        float uv_x = float(character % 16) / 16.0f;
        float uv_y = float(character / 16) / 16.0f;  // row from the top, hence the 1 - below
        glm::vec2 uv_up_left(uv_x, 1.0f - uv_y);
        glm::vec2 uv_up_right(uv_x + cell, 1.0f - uv_y);
        glm::vec2 uv_down_right(uv_x + cell, 1.0f - (uv_y + cell));
        glm::vec2 uv_down_left(uv_x, 1.0f - (uv_y + cell));
        uvs.insert(uvs.end(), {uv_up_left, uv_down_left, uv_up_right, uv_down_right, uv_up_right, uv_down_left});
    }
}

bool text2DReady() { return g_text.Text2DShaderID != 0; }

void flushText2D() {
    Text2D& t = g_text;
    if (t.vertices.empty()) return;  // no pass, no GL call: the text pass is simply not there
    std::optional<Pass> pass;
    if (t.app && t.app == App::current()) pass.emplace(t.app->pass("text"));
    SavedState saved;

    const size_t n = t.vertices.size();
    t.staging.assign(t.vertices.begin(), t.vertices.end());
    t.staging.insert(t.staging.end(), t.uvs.begin(), t.uvs.end());
    const GLsizeiptr bytes = GLsizeiptr(t.staging.size() * sizeof(glm::vec2));
    glBindVertexArray(t.Text2DVertexArrayID);
    glBindBuffer(GL_ARRAY_BUFFER, t.Text2DBufferID);
    // Orphan last frame's storage so the driver need not wait for it, then one upload.
    glBufferData(GL_ARRAY_BUFFER, bytes, nullptr, GL_STREAM_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, t.staging.data());
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)(n * sizeof(glm::vec2)));

    // The overlay covers the whole screen framebuffer, whatever the lesson bound last.
    if (t.app && t.app == App::current()) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, t.app->screenFramebuffer());
        glViewport(0, 0, t.app->width(), t.app->height());
    }
    glUseProgram(t.Text2DShaderID);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t.Text2DTextureID);
    glUniform1i(t.Text2DUniformID, 0);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_FUNC_ADD);
    // The text keeps the depth test on; then Suzanne, nearer than z = 0, could hide the text.
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);  // the quads face the viewer, but a lesson may cull front faces
    glDisable(GL_SCISSOR_TEST);  // the overlay is for the whole screen
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(n));

    t.vertices.clear();
    t.uvs.clear();
}

std::string latin1FromUtf8(const std::string& utf8) {
    std::string out;
    const auto* s = reinterpret_cast<const unsigned char*>(utf8.data());
    const size_t size = utf8.size();
    for (size_t i = 0; i < size;) {
        unsigned char b = s[i];
        size_t extra = b >= 0xC2 && b <= 0xDF ? 1 : b >= 0xE0 && b <= 0xEF ? 2 : b >= 0xF0 && b <= 0xF4 ? 3 : 0;
        unsigned long cp = b & (0x3Fu >> extra);
        bool valid = extra > 0 && i + extra < size;
        for (size_t k = 1; valid && k <= extra; ++k) {
            valid = (s[i + k] & 0xC0u) == 0x80u;
            cp = cp << 6 | (s[i + k] & 0x3Fu);
        }
        // Overlong forms, surrogates and values past U+10FFFF are not UTF-8 either.
        if (valid && ((extra == 2 && cp < 0x800) || (extra == 3 && (cp < 0x10000 || cp > 0x10FFFF)) ||
                      (cp >= 0xD800 && cp <= 0xDFFF)))
            valid = false;
        if (!valid) {
            out += char(b);  // ASCII, or a byte of Latin-1 (or broken) text: kept as it is
            ++i;
            continue;
        }
        out += cp <= 0xFF ? char(cp) : '?';
        i += extra + 1;
    }
    return out;
}

}  // namespace ogl

void initText2D(const char* texturePath) {
    cleanupText2D();  // a second init replaces the first
    Text2D& t = g_text;
    if (!texturePath || !*texturePath) {
        std::fprintf(stderr, "initText2D: no font texture given\n");
        return;
    }
    t.Text2DTextureID = loadAtlas(texturePath);
    if (!t.Text2DTextureID) {
        std::fprintf(stderr, "%s: initText2D: no font texture, the text is off\n", texturePath);
        return;
    }
    GLuint program = LoadShaders("TextVertexShader.vertexshader", "TextVertexShader.fragmentshader");
    if (!program) {
        std::fprintf(stderr, "TextVertexShader: initText2D: no text shaders, the text is off\n");
        cleanupText2D();
        return;
    }
    t.Text2DUniformID = glGetUniformLocation(program, "myTextureSampler");

    // The overlay's own vertex array, so the lesson's attribute arrays are never touched.
    GLint vertexArray = 0, arrayBuffer = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
    glGenVertexArrays(1, &t.Text2DVertexArrayID);
    glGenBuffers(1, &t.Text2DBufferID);
    glBindVertexArray(t.Text2DVertexArrayID);
    glBindBuffer(GL_ARRAY_BUFFER, t.Text2DBufferID);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glBindVertexArray(GLuint(vertexArray));
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer));
    t.Text2DShaderID = program;  // ready from here on

    t.app = ogl::App::current();
    if (t.app) t.hook = t.app->onEndOfFrame(ogl::flushText2D);
}

void printText2D(const char* text, int x, int y, int size) {
    if (!ogl::text2DReady()) return;
    ogl::buildText2D(text, x, y, size, g_text.vertices, g_text.uvs);
}

void cleanupText2D() {
    Text2D& t = g_text;
    // The App may be gone already (a lesson that returned early); then so is its hook.
    if (t.app && t.hook && t.app == ogl::App::current()) t.app->removeEndOfFrame(t.hook);
    if (t.Text2DBufferID) glDeleteBuffers(1, &t.Text2DBufferID);
    if (t.Text2DVertexArrayID) glDeleteVertexArrays(1, &t.Text2DVertexArrayID);
    if (t.Text2DTextureID) glDeleteTextures(1, &t.Text2DTextureID);
    if (t.Text2DShaderID) glDeleteProgram(t.Text2DShaderID);
    t = Text2D{};
}
