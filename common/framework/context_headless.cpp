// GL loading shared by every backend, and the headless context: an EGL or OSMesa context that
// renders into a framebuffer object the App owns (RGBA8 + 24-bit depth + 8-bit stencil,
// multisampled with --msaa N and resolved before read-back).
#include <GL/glew.h>

#include <cstdio>
#include <cstring>

#include "context_internal.hpp"

namespace ogl {

bool loadGL(bool headless, bool gpuRequired, std::string& error) {
    glewExperimental = GL_TRUE;  // needed in a core profile
    GLenum r = glewInit();
    // Headless, GLEW also tries GLX and reports that (4: no GLX display under EGL, 3 under
    // OSMesa) after it loaded every GL function; what counts is that the functions are there.
    bool glxOnly = headless && (r == GLEW_ERROR_NO_GLX_DISPLAY || r == GLEW_ERROR_GLX_VERSION_11_ONLY);
    if (r != GLEW_OK && !glxOnly) {
        error = std::string("Failed to initialize GLEW: ") + reinterpret_cast<const char*>(glewGetErrorString(r));
        return false;
    }
    while (glGetError() != GL_NO_ERROR) {
    }  // glewInit may leave GL_INVALID_ENUM in a core context
    if (!glGenVertexArrays || !glBindFramebuffer || !glGetStringi || !glBlitFramebuffer) {
        error = "GLEW loaded no OpenGL 3 functions";
        return false;
    }
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    if (major * 10 + minor < 33 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT)) {
        error = "got OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                ((profile & GL_CONTEXT_CORE_PROFILE_BIT) ? " core" : " (not core)") + ", need 3.3 core";
        return false;
    }
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (gpuRequired && renderer &&
        (std::strstr(renderer, "llvmpipe") || std::strstr(renderer, "softpipe") || std::strstr(renderer, "swrast"))) {
        error = std::string("--gpu: the renderer is software (") + renderer + ")";
        return false;
    }
    return true;
}

namespace {

class HeadlessContext : public Context {
public:
    std::unique_ptr<NativeContext> native;
    int w = 0, h = 0, sampleCount = 0;
    GLuint drawFbo = 0, resolveFbo = 0;  // resolveFbo == drawFbo without MSAA
    GLuint renderbuffers_[4] = {0, 0, 0, 0};

    ~HeadlessContext() override {
        if (native) {
            if (drawFbo != resolveFbo) glDeleteFramebuffers(1, &resolveFbo);
            glDeleteFramebuffers(1, &drawFbo);
            glDeleteRenderbuffers(4, renderbuffers_);
        }
        native.reset();
    }

    bool createFramebuffers(std::string& error) {
        GLint maxSamples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        if (sampleCount > maxSamples) {
            error = "--msaa " + std::to_string(sampleCount) + ": this renderer offers at most " +
                    std::to_string(maxSamples) + " samples";
            return false;
        }
        glGenRenderbuffers(4, renderbuffers_);
        auto make = [&](GLuint colour, GLuint depth, int n, GLuint& fbo) {
            glGenFramebuffers(1, &fbo);
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            glBindRenderbuffer(GL_RENDERBUFFER, colour);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, w, h);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
            glBindRenderbuffer(GL_RENDERBUFFER, depth);
            glRenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_DEPTH24_STENCIL8, w, h);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
            return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        };
        bool ok = make(renderbuffers_[0], renderbuffers_[1], sampleCount, drawFbo);
        if (ok && sampleCount > 0) {  // the driver may round up (llvmpipe makes 2 samples 4): report what it made
            GLint actual = sampleCount;
            glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
            glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
            sampleCount = actual;
        }
        resolveFbo = drawFbo;
        if (ok && sampleCount > 0) ok = make(renderbuffers_[2], renderbuffers_[3], 0, resolveFbo);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, drawFbo);
        glViewport(0, 0, w, h);
        if (!ok) error = "the offscreen framebuffer is incomplete";
        return ok;
    }

    unsigned int screenFramebuffer() const override { return drawFbo; }
    int width() const override { return w; }
    int height() const override { return h; }
    bool headless() const override { return true; }
    bool closeRequested() override { return false; }
    bool keyPressedOnce(int) override { return false; }
    std::string description() const override { return native->description; }
    int samples() const override { return sampleCount; }
    void ownObjects(std::vector<unsigned int>& framebuffers, std::vector<unsigned int>& renderbuffers) const override {
        framebuffers = {drawFbo, resolveFbo};
        renderbuffers.assign(renderbuffers_, renderbuffers_ + 4);
    }

    void present() override {
        if (sampleCount > 0) resolve();
        glFlush();
    }

    void resolve() {
        GLint read = 0, draw = 0;
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
        glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
    }

    bool readPixels(std::vector<uint8_t>& rgba) override {
        if (sampleCount > 0) resolve();
        return readFramebuffer(resolveFbo, w, h, rgba);
    }

    static bool readFramebuffer(GLuint fbo, int w, int h, std::vector<uint8_t>& rgba);
};

}  // namespace

bool HeadlessContext::readFramebuffer(GLuint fbo, int w, int h, std::vector<uint8_t>& rgba) {
    return readFramebufferTopDown(fbo, false, w, h, rgba);
}

std::unique_ptr<Context> createHeadlessContext(const ContextConfig& config, std::string& error) {
    auto c = std::make_unique<HeadlessContext>();
    c->w = config.width;
    c->h = config.height;
    c->sampleCount = config.samples;
    c->native = config.backend == Backend::OSMesa ? makeOSMesaContext(config, error) : makeEglContext(config, error);
    if (!c->native) return nullptr;
    if (!loadGL(true, config.gpu, error)) {
        c->native.reset();
        return nullptr;
    }
    if (!c->createFramebuffers(error)) return nullptr;
    return c;
}

std::unique_ptr<Context> createContext(const ContextConfig& config, std::string& error) {
    if (config.backend == Backend::Window) return createWindowContext(config, error);
    return createHeadlessContext(config, error);
}

}  // namespace ogl
