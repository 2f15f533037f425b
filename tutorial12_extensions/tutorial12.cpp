// Tutorial 12: OpenGL extensions. Lists the context's extensions, finds one the hard way
// (glGetStringi) and the easy way (GLEW), picks each feature by availability with a working
// fallback, and installs the ARB_debug_output callback; --demo-errors makes the lesson's
// deliberate mistakes and shows each one caught. The scene is lesson 9's Suzanne.
#include <GL/glew.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/controls.hpp"
#include "common/objloader.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"

// The hard way: ask the driver for every extension and compare the names.
static bool isExtensionSupported(const char* name) {
    GLint NumberOfExtensions = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &NumberOfExtensions);
    for (GLint i = 0; i < NumberOfExtensions; i++) {
        const char* ccc = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (ccc && std::strcmp(ccc, name) == 0) return true;  // the text compares GLubyte* with strcmp
    }
    return false;
}

static const char* sourceName(GLenum s) {
    switch (s) {
        case GL_DEBUG_SOURCE_API: return "API";
        case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "window system";
        case GL_DEBUG_SOURCE_SHADER_COMPILER: return "shader compiler";
        case GL_DEBUG_SOURCE_THIRD_PARTY: return "third party";
        case GL_DEBUG_SOURCE_APPLICATION: return "application";
    }
    return "other";
}

static const char* typeName(GLenum t) {
    switch (t) {
        case GL_DEBUG_TYPE_ERROR: return "error";
        case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated behaviour";
        case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
        case GL_DEBUG_TYPE_PORTABILITY: return "portability";
        case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    }
    return "other";
}

static const char* severityName(GLenum s) {
    switch (s) {
        case GL_DEBUG_SEVERITY_HIGH: return "high";
        case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
        case GL_DEBUG_SEVERITY_LOW: return "low";
    }
    return "notification";
}

static int g_caughtErrors = 0;

// Called by the driver, inside the faulty call (GL_DEBUG_OUTPUT_SYNCHRONOUS).
static void GLAPIENTRY DebugOutputCallback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei,
                                           const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    if (type == GL_DEBUG_TYPE_ERROR && source == GL_DEBUG_SOURCE_API) g_caughtErrors++;
    std::fprintf(stderr, "OpenGL debug output: source %s, type %s, severity %s, id %u: %s\n", sourceName(source),
                 typeName(type), severityName(severity), id, message);
}

// Feature 1, error reports: the debug-output callback (it needs a debug context, which the App
// asks for), else glGetError after each call that may fail. Returns whether the callback is on.
static bool pickErrorReports(bool fallback) {
    bool haveCallback = !fallback && (GLEW_ARB_debug_output || GLEW_KHR_debug);
    if (haveCallback) {
        if (GLEW_KHR_debug) glEnable(GL_DEBUG_OUTPUT);  // back on after --fallback turned it off
        if (GLEW_ARB_debug_output) glDebugMessageCallbackARB(DebugOutputCallback, nullptr);
        else glDebugMessageCallback(DebugOutputCallback, nullptr);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS_ARB);
        std::printf("path: errors reported by the %s callback\n",
                    GLEW_ARB_debug_output ? "ARB_debug_output" : "KHR_debug");
    } else {
        if (GLEW_KHR_debug) glDisable(GL_DEBUG_OUTPUT);  // --fallback: as if there were no such extension
        std::printf("path: no debug-output extension; errors read with glGetError\n");
    }
    return haveCallback;
}

// Feature 2, sharper textures at grazing angles: anisotropic filtering, else trilinear (what
// --texture-filter anisotropic falls back to here); the other filters as asked.
static bool pickTextureFilter(ogl::App& app, GLuint Texture, bool fallback) {
    std::string filter = app.knob("texture-filter"), error;
    if (filter == "anisotropic" && (fallback || !GLEW_EXT_texture_filter_anisotropic)) {
        filter = "trilinear";
        std::printf("path: no anisotropic filtering; trilinear\n");
    } else if (filter == "anisotropic") {
        GLfloat maxAnisotropy = 1.0f;
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &maxAnisotropy);
        std::printf("path: anisotropic filtering, %gx\n", maxAnisotropy);
    }
    if (ogl::setTextureFilter(Texture, filter, error)) return true;
    app.fail("--texture-filter: " + error);
    return false;
}

// The lesson's deliberate mistakes, each a GL_INVALID_ENUM, and a shader with syntax errors;
// true when every one was noticed.
static bool demoErrors(bool haveCallback) {
    const int deliberate = 3;
    int caught = 0;
    g_caughtErrors = 0;
    auto check = [&](const char* call) {
        bool seen = haveCallback ? g_caughtErrors > caught : glGetError() != GL_NO_ERROR;
        if (seen) caught++;
        std::printf("%s: %s\n", call, seen ? "caught" : "NOT caught");
        g_caughtErrors = caught;
    };
    glEnable(GL_DEPTH);  // meant GL_DEPTH_TEST
    check("glEnable(GL_DEPTH)");
    glDepthFunc(GL_LEFT);  // meant GL_LESS
    check("glDepthFunc(GL_LEFT)");
    glEnable(GL_CULL_FACE_MODE);  // meant GL_CULL_FACE
    check("glEnable(GL_CULL_FACE_MODE)");
    while (glGetError() != GL_NO_ERROR) {
    }  // handled: the App must not count them again
    std::printf("caught %d of %d deliberate errors\n", caught, deliberate);
    // And a shader with syntax errors: LoadShaders names the file and the line.
    GLuint broken = LoadShaders("StandardShading.vertexshader", "StandardShading_WithSyntaxErrors.fragmentshader");
    std::printf("the shader with syntax errors was %s\n", broken ? "ACCEPTED" : "rejected");
    glDeleteProgram(broken);
    return caught == deliberate && !broken;
}

int main(int argc, char** argv) {
    ogl::Knob filterKnob = ogl::textureFilterKnob();
    filterKnob.defaultValue = "anisotropic";  // the lesson's feature 2, when the extension is there
    ogl::App app(argc, argv, "Tutorial 12 - Extensions",
                 {ogl::cameraKnob(),
                  ogl::Knob::flag("demo-errors", "make the lesson's deliberate GL errors and show each one caught"),
                  ogl::Knob::flag("fallback", "act as if no optional extension existed: take every fallback path"),
                  filterKnob});
    if (!app.ok()) return app.exitCode();

    // The context's extensions, as glGetStringi gives them.
    GLint NumberOfExtensions = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &NumberOfExtensions);
    std::printf("%d extensions:\n", NumberOfExtensions);
    for (GLint i = 0; i < NumberOfExtensions; i++)
        std::printf("  %s\n", reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))));

    // The easy way, GLEW's flags, must agree with the hard way.
    struct { const char* name; GLboolean glew; } known[] = {
        {"GL_ARB_debug_output", GLEW_ARB_debug_output},
        {"GL_KHR_debug", GLEW_KHR_debug},
        {"GL_EXT_texture_filter_anisotropic", GLEW_EXT_texture_filter_anisotropic},
        {"GL_AMD_seamless_cubemap_per_texture", GLEW_AMD_seamless_cubemap_per_texture},
    };
    for (const auto& k : known) {
        bool hard = isExtensionSupported(k.name);
        std::printf("%s: %s (GLEW says %s)\n", k.name, hard ? "yes" : "no", k.glew ? "yes" : "no");
        if (hard != bool(k.glew)) return app.fail(std::string("GLEW and glGetStringi disagree on ") + k.name);
    }

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("StandardShading.vertexshader", "StandardShading.fragmentshader");
    if (!programID) return app.fail("cannot build the shader program");
    GLuint MatrixID = glGetUniformLocation(programID, "MVP");
    GLuint ViewMatrixID = glGetUniformLocation(programID, "V");
    GLuint ModelMatrixID = glGetUniformLocation(programID, "M");
    GLuint LightID = glGetUniformLocation(programID, "LightPosition_worldspace");
    GLuint LightColorID = glGetUniformLocation(programID, "LightColor");
    GLuint LightPowerID = glGetUniformLocation(programID, "LightPower");
    GLuint TextureID = glGetUniformLocation(programID, "myTextureSampler");

    GLuint Texture = loadDDS("uvmap.DDS");
    if (!Texture) return app.fail("cannot load the texture");

    std::vector<glm::vec3> vertices, normals;
    std::vector<glm::vec2> uvs;
    if (!loadOBJ("suzanne.obj", vertices, uvs, normals)) return app.fail("cannot load the model");
    std::vector<unsigned int> indices;
    std::vector<glm::vec3> indexed_vertices, indexed_normals;
    std::vector<glm::vec2> indexed_uvs;
    indexVBO(vertices, uvs, normals, indices, indexed_vertices, indexed_uvs, indexed_normals);
    std::vector<uint8_t> indexBytes;
    GLenum indexType = ogl::packIndices(indices, indexBytes);

    GLuint vertexbuffer, uvbuffer, normalbuffer, elementbuffer;
    glGenBuffers(1, &vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_vertices.size() * sizeof(glm::vec3), &indexed_vertices[0], GL_STATIC_DRAW);
    glGenBuffers(1, &uvbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_uvs.size() * sizeof(glm::vec2), &indexed_uvs[0], GL_STATIC_DRAW);
    glGenBuffers(1, &normalbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
    glBufferData(GL_ARRAY_BUFFER, indexed_normals.size() * sizeof(glm::vec3), &indexed_normals[0], GL_STATIC_DRAW);
    glGenBuffers(1, &elementbuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes.size(), indexBytes.data(), GL_STATIC_DRAW);

    bool haveCallback = false;
    while (app.frame()) {
        // The features, picked again when --fallback changes; the demonstration when it is
        // switched on (at the start with --demo-errors).
        if (app.changed("fallback")) haveCallback = pickErrorReports(app.knobOn("fallback"));
        if (app.changed({"fallback", "texture-filter"}) && !pickTextureFilter(app, Texture, app.knobOn("fallback")))
            break;
        if (app.changed("demo-errors") && app.knobOn("demo-errors") && !demoErrors(haveCallback)) {
            app.fail("a deliberate error went unnoticed");
            break;
        }
        auto pass = app.pass("scene");
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(programID);

        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::mat4 ModelMatrix = glm::mat4(1.0);
        glm::mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
        glUniformMatrix4fv(ModelMatrixID, 1, GL_FALSE, &ModelMatrix[0][0]);
        glUniformMatrix4fv(ViewMatrixID, 1, GL_FALSE, &ViewMatrix[0][0]);
        glUniform3f(LightID, 4, 4, 4);
        glUniform3f(LightColorID, 1, 1, 1);
        glUniform1f(LightPowerID, 50.0f);

        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);

        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, uvbuffer);
        glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(2);
        glBindBuffer(GL_ARRAY_BUFFER, normalbuffer);
        glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elementbuffer);
        glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), indexType, (void*)0);
        glDisableVertexAttribArray(0);
        glDisableVertexAttribArray(1);
        glDisableVertexAttribArray(2);
    }

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteBuffers(1, &normalbuffer);
    glDeleteBuffers(1, &elementbuffer);
    glDeleteProgram(programID);
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
