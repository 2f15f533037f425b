// Tutorial 14: render to texture. Suzanne is drawn into a texture of our own framebuffer, then
// a full-screen quad shows that texture with a wobble. --variant shows the lesson's "going
// further" items: a depth texture, a multisampled framebuffer, two render targets.
#include <GL/glew.h>

#include <cstdio>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
using namespace glm;

#include "common/framework/app.hpp"
#include "common/controls.hpp"
#include "common/framework/gldebug.hpp"
#include "common/objloader.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "common/vboindexer.hpp"
#include "multisample.hpp"

// An empty texture of the framebuffer's size. "Poor filtering. Needed !": a render target has
// no mipmaps, so the minification filter must not ask for them.
static GLuint emptyTexture(GLint internalFormat, GLenum format, GLenum type, int width, int height) {
    GLuint texture;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, width, height, 0, format, type, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

// The framebuffer and everything attached to it, all of the screen's size.
struct RenderTargets {
    std::string variant;
    GLint samples = 4;
    int width = 0, height = 0;
    GLuint FramebufferName = 0;  // the framebuffer, which regroups 0, 1, or more textures, and 0 or 1 depth buffer
    GLuint renderedTexture = 0, normalTexture = 0, depthTexture = 0, depthrenderbuffer = 0;
    MultisampledFramebuffer msaa;  // --variant msaa only (multisample.cpp)
};

// Makes the targets at width x height; returns what is wrong when a framebuffer is incomplete.
static std::string makeTargets(RenderTargets& t, int width, int height) {
    t.width = width;
    t.height = height;
    glGenFramebuffers(1, &t.FramebufferName);
    glBindFramebuffer(GL_FRAMEBUFFER, t.FramebufferName);

    // The texture we're going to render to (and, for mrt, a second one for the normals).
    t.renderedTexture = emptyTexture(GL_RGB, GL_RGB, GL_UNSIGNED_BYTE, width, height);
    if (t.variant == "depth") {  // depth into a texture we can sample, instead of a renderbuffer
        t.depthTexture = emptyTexture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_FLOAT, width, height);
        glFramebufferTexture(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, t.depthTexture, 0);
    } else {  // the depth buffer: Suzanne needs the depth test
        glGenRenderbuffers(1, &t.depthrenderbuffer);
        glBindRenderbuffer(GL_RENDERBUFFER, t.depthrenderbuffer);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depthrenderbuffer);
    }
    // Set "renderedTexture" as our colour attachment #0 (the last 0 is the mip level).
    glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t.renderedTexture, 0);
    // Set the list of draw buffers. Only colour attachments may be listed: the text's
    // example with GL_DEPTH_ATTACHMENT in it is GL_INVALID_ENUM.
    std::vector<GLenum> DrawBuffers = {GL_COLOR_ATTACHMENT0};
    if (t.variant == "mrt") {
        t.normalTexture = emptyTexture(GL_RGB, GL_RGB, GL_UNSIGNED_BYTE, width, height);
        glFramebufferTexture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, t.normalTexture, 0);
        DrawBuffers.push_back(GL_COLOR_ATTACHMENT1);
    }
    glDrawBuffers(GLsizei(DrawBuffers.size()), DrawBuffers.data());
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return std::string("the render-to-texture framebuffer is incomplete: ") + ogl::glFramebufferStatusName(status);

    // --variant msaa: Suzanne is drawn multisampled, then resolved into renderedTexture.
    if (t.variant == "msaa") return t.msaa.make(t.samples, width, height);
    return "";
}

static void deleteTargets(RenderTargets& t) {
    glDeleteFramebuffers(1, &t.FramebufferName);
    t.msaa.destroy();
    glDeleteRenderbuffers(1, &t.depthrenderbuffer);
    glDeleteTextures(1, &t.renderedTexture);
    glDeleteTextures(1, &t.normalTexture);
    glDeleteTextures(1, &t.depthTexture);
    RenderTargets empty;
    empty.variant = t.variant;
    empty.samples = t.samples;
    t = empty;
}

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 14 - Render To Texture",
                 {ogl::cameraKnob(),
                  ogl::Knob::choice("variant", "color",
                                    "colour texture + wobble, depth texture, multisampled framebuffer, two targets",
                                    {"color", "depth", "msaa", "mrt"}),
                  ogl::Knob::integer("samples", 4, "samples of --variant msaa", 2, 16), ogl::textureFilterKnob(),
                  ogl::Knob::choice("half-viewport", "none",
                                    "the exercise: glViewport(0,0,width/2,height) for the framebuffer, the screen or both",
                                    {"none", "framebuffer", "screen", "both"}),
                  ogl::Knob::choice("post-uv", "wobble",
                                    "the exercise: other UVs in the last shader (color, msaa): the text's wobble, "
                                    "plain, mirrored, tiled 2x2",
                                    {"wobble", "plain", "mirror", "tile"}),
                  ogl::Knob::choice("quad-transform", "none",
                                    "the exercise: the quad through a real matrix: none, a hard-coded one, the camera's MVP",
                                    {"none", "fixed", "camera"})});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);

    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    GLuint programID = LoadShaders("StandardShadingRTT.vertexshader", "StandardShadingRTT.fragmentshader");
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

    // ---------------------------------------------
    // Render to Texture - specific code begins here
    // ---------------------------------------------
    // The render targets have the framebuffer's size and --variant's attachments: they are made
    // in the loop, on the first frame and again when the window is resized or the knobs change
    // (makeTargets, above main). So is the quad's shader, which --variant picks.
    RenderTargets targets;
    GLuint quad_programID = 0, texID = 0, normalTexID = 0, timeID = 0, uvModeID = 0, quadMatrixID = 0;
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);

    // The fullscreen quad: 2 triangles covering clip space.
    static const GLfloat g_quad_vertex_buffer_data[] = {
        -1.0f, -1.0f, 0.0f,  1.0f, -1.0f, 0.0f,  -1.0f, 1.0f, 0.0f,
        -1.0f,  1.0f, 0.0f,  1.0f, -1.0f, 0.0f,   1.0f, 1.0f, 0.0f,
    };
    GLuint quad_vertexbuffer;
    glGenBuffers(1, &quad_vertexbuffer);
    glBindBuffer(GL_ARRAY_BUFFER, quad_vertexbuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(g_quad_vertex_buffer_data), g_quad_vertex_buffer_data, GL_STATIC_DRAW);

    while (app.frame()) {
        const std::string variant = app.knob("variant");
        if (app.changed("texture-filter") && !ogl::setTextureFilter(app, Texture)) break;
        if (app.changed("variant")) {
            glDeleteProgram(quad_programID);
            const char* quadShader = variant == "depth" ? "DepthTexture.fragmentshader"
                                     : variant == "mrt" ? "SplitTexture.fragmentshader"
                                                        : "WobblyTexture.fragmentshader";
            quad_programID = LoadShaders("Passthrough.vertexshader", quadShader);
            if (!quad_programID) {
                app.fail("cannot build the quad's shader program");
                break;
            }
            texID = glGetUniformLocation(quad_programID, variant == "depth" ? "depthTexture" : "renderedTexture");
            normalTexID = glGetUniformLocation(quad_programID, "normalTexture");
            timeID = glGetUniformLocation(quad_programID, "time");
            uvModeID = glGetUniformLocation(quad_programID, "uvMode");
            quadMatrixID = glGetUniformLocation(quad_programID, "quadMatrix");
        }
        if (app.sizeChanged() || app.changed({"variant", "samples"})) {
            targets.variant = variant;
            targets.samples = GLint(app.knobNumber("samples"));
            if (variant == "msaa" && targets.samples > maxSamples) {
                // Within the knob's range but past this renderer's: a slider moved there live must
                // not end the lesson, so it draws with the most there are, and says so.
                std::fprintf(stderr, "--samples %d: this renderer offers at most %d; drawing with %d\n",
                             int(targets.samples), int(maxSamples), int(maxSamples));
                targets.samples = maxSamples;
            }
            deleteTargets(targets);
            std::string error = makeTargets(targets, app.width(), app.height());
            if (!error.empty()) {
                deleteTargets(targets);
                app.fail(error);
                break;
            }
        }
        const int width = targets.width, height = targets.height;
        GLuint FramebufferName = targets.FramebufferName, msaaFramebuffer = targets.msaa.msaaFramebuffer;
        computeMatricesFromInputs();
        glm::mat4 ProjectionMatrix = getProjectionMatrix();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::mat4 ModelMatrix = glm::mat4(1.0);
        glm::mat4 MVP = ProjectionMatrix * ViewMatrix * ModelMatrix;
        // The exercises: half viewports, the last shader's UVs, the quad through a matrix.
        const std::string halfViewport = app.knob("half-viewport"), postUV = app.knob("post-uv");
        const bool halfFramebuffer = halfViewport == "framebuffer" || halfViewport == "both";
        const bool halfScreen = halfViewport == "screen" || halfViewport == "both";
        const int uvMode = postUV == "plain" ? 1 : postUV == "mirror" ? 2 : postUV == "tile" ? 3 : 0;
        glm::mat4 QuadMatrix(1.0f);  // the quad's corners are already in clip space
        if (app.knob("quad-transform") == "fixed")  // hard-coded: half size, turned 30 degrees, moved up-right
            QuadMatrix = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.1f, 0.0f)) *
                         glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 0, 1)) *
                         glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
        else if (app.knob("quad-transform") == "camera")  // a square 2 units wide at z=0, seen by the camera
            QuadMatrix = MVP;
        {
            auto pass = app.pass("scene");
            // Render to our framebuffer (the multisampled one for --variant msaa).
            glBindFramebuffer(GL_FRAMEBUFFER, msaaFramebuffer ? msaaFramebuffer : FramebufferName);
            glViewport(0, 0, halfFramebuffer ? width / 2 : width, height);  // Render on the whole framebuffer
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glUseProgram(programID);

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
            glDisableVertexAttribArray(1);
            glDisableVertexAttribArray(2);

            if (msaaFramebuffer) targets.msaa.resolveInto(FramebufferName, width, height);
        }
        {
            auto pass = app.pass("post");
            // Render to the screen: where the text binds framebuffer 0.
            glBindFramebuffer(GL_FRAMEBUFFER, app.screenFramebuffer());
            glViewport(0, 0, halfScreen ? app.width() / 2 : app.width(), app.height());
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glUseProgram(quad_programID);
            glUniformMatrix4fv(quadMatrixID, 1, GL_FALSE, &QuadMatrix[0][0]);

            // Bind our texture in Texture Unit 0 (and the normals in unit 1 for mrt).
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, variant == "depth" ? targets.depthTexture : targets.renderedTexture);
            glUniform1i(texID, 0);
            if (variant == "mrt") {
                glActiveTexture(GL_TEXTURE1);
                glBindTexture(GL_TEXTURE_2D, targets.normalTexture);
                glUniform1i(normalTexID, 1);
            }
            if (variant == "depth") {
                glUniform1f(glGetUniformLocation(quad_programID, "zNear"), 0.1f);
                glUniform1f(glGetUniformLocation(quad_programID, "zFar"), 100.0f);
                glUniform1f(glGetUniformLocation(quad_programID, "showNear"), 3.5f);
                glUniform1f(glGetUniformLocation(quad_programID, "showFar"), 6.5f);
            }
            glUniform1f(timeID, float(app.time() * 10.0));
            glUniform1i(uvModeID, uvMode);  // WobblyTexture only: the others have no uvMode

            glBindBuffer(GL_ARRAY_BUFFER, quad_vertexbuffer);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
            glDrawArrays(GL_TRIANGLES, 0, 6);  // 2*3 indices starting at 0 -> 2 triangles
            glDisableVertexAttribArray(0);
        }
    }

    deleteTargets(targets);
    glDeleteBuffers(1, &quad_vertexbuffer);
    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &uvbuffer);
    glDeleteBuffers(1, &normalbuffer);
    glDeleteBuffers(1, &elementbuffer);
    glDeleteProgram(programID);
    glDeleteProgram(quad_programID);
    glDeleteTextures(1, &Texture);
    glDeleteVertexArrays(1, &VertexArrayID);

    return app.exitCode();
}
