#include "app.hpp"

#include <GL/glew.h>
#include <GLFW/glfw3.h>  // key codes only

#include <algorithm>
#include <chrono>
#include <cmath>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <sys/stat.h>

#include "context.hpp"
#include "gldebug.hpp"
#include "glnames.hpp"
#include "image.hpp"
#include "resources.hpp"
#ifdef __EMSCRIPTEN__
#include "page_web.hpp"
#endif

namespace ogl {

static double clockSeconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

static bool haveDisplay() {
    const char* x = std::getenv("DISPLAY");
    const char* w = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (w && *w);
}

// Found with perf on lesson 18: llvmpipe mallocs each frame's binned triangles and vertices as it
// draws and frees them at the frame's end; glibc hands the top of the heap back to the kernel
// once 128 KiB of it is free, so the next frame page-faults it all in again (29 % of the
// fountain's frame). Keeping up to 512 MiB of freed heap costs nothing until a lesson frees that
// much, and makes the fountain 1.5x faster. OGL_NO_MALLOPT=1 turns it off, to measure it.
static void keepFreedHeap() {
#ifndef __EMSCRIPTEN__  // emscripten's malloc never gives memory back to the page
    if (const char* off = std::getenv("OGL_NO_MALLOPT"); off && *off) return;
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

static App* g_current = nullptr;
App* App::current() { return g_current; }

App::App(int argc, char** argv, std::string title, std::vector<Knob> knobs, const char* lessonDir)
    : title_(std::move(title)), knobs_(knobs) {
    g_current = this;
    keepFreedHeap();
    name_ = argc > 0 ? argv[0] : "lesson";
    if (size_t slash = name_.rfind('/'); slash != std::string::npos) name_ = name_.substr(slash + 1);

    std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
    ParseResult parsed = parseArgs(args, knobs, haveDisplay());
    if (!parsed.ok) {
        std::fprintf(stderr, "%s: %s\n\n%s", name_.c_str(), parsed.error.c_str(),
                     usage(name_, title_, knobs).c_str());
        exitCode_ = 2;
        return;
    }
    options_ = parsed.options;
    if (options_.help || options_.listKnobs || options_.helpMarkdown) {
        std::printf("%s", options_.help       ? usage(name_, title_, knobs).c_str()
                          : options_.listKnobs ? knobList(knobs).c_str()
                                               : knobMarkdown(knobs).c_str());
        return;
    }
    struct stat st;
    if (!options_.assets.empty() && (stat(options_.assets.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))) {
        std::fprintf(stderr, "%s: --assets %s: not a folder\n", name_.c_str(), options_.assets.c_str());
        exitCode_ = 2;
        return;
    }
    if (options_.backend == Backend::OSMesa) {
        std::string error;
        if (!prepareOSMesaProcess(argv, error)) {  // returns here only after the re-exec, or on failure
            fail(error);
            return;
        }
    }
    setResourceDirs(lessonResourceDirs(options_.assets, lessonDir ? lessonDir : ""));

    // The web page is a window: it runs until closed, with the clock, MSAA and input.
    bool window = options_.backend == Backend::Window || options_.backend == Backend::Web;
    bool web = options_.backend == Backend::Web;
    ContextConfig config;
    config.backend = options_.backend;
    config.gpu = options_.gpu;
    config.software = options_.software;
    config.verbose = options_.verbose;
    config.width = options_.width;
    config.height = options_.height;
    config.samples = options_.msaa >= 0 ? options_.msaa : (window ? 4 : 0);
    config.title = title_;
    config.vsync = options_.vsync >= 0 ? options_.vsync == 1 : !options_.benchmark;
    std::string error;
    context_ = createContext(config, error);
    if (!context_) {
        fail(error);
        return;
    }
    trackGLNames();  // from here on, every name handed out is one the leak check at exit looks at
    framesWanted_ = options_.frames > 0 ? options_.frames : options_.benchmark ? kBenchmarkFrames : (window ? 0 : 1);
    uiShown_ = options_.ui == 1 || (options_.ui == -1 && window && !web);  // the page shows what the overlay would
    if (passesTimed()) passes_.enable(true);
    realClock_ = window && !options_.dtGiven;

    resetGLErrorCount();
    bool debug = installGLDebugOutput(options_.verbose);
    if (options_.verbose) {
        auto str = [](GLenum e) {
            const GLubyte* s = glGetString(e);
            return s ? reinterpret_cast<const char*>(s) : "?";
        };
        std::printf("backend: %s\nvendor: %s\nrenderer: %s\nversion: %s\nglsl: %s\n"
                    "size: %dx%d, msaa %d, error checks: %s\n",
                    context_->description().c_str(), str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION),
                    str(GL_SHADING_LANGUAGE_VERSION), width(), height(), context_->samples(),
                    debug ? "KHR_debug output" : "glGetError");
        if (window) std::printf("vsync: %s\n", config.vsync ? "on" : "off");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, context_->screenFramebuffer());
    glViewport(0, 0, width(), height());
    checkGLErrors();
    clockStart_ = clockSeconds();
    frameStart_ = clockStart_;
}

// One line per frame, once the GPU times of its passes are in (a few frames later).
void App::printStats(bool all) {
    for (; nextStatsFrame_ < frameIndex_ + (all ? 1 : 0); ++nextStatsFrame_) {
        if (!all && !passes_.frameComplete(nextStatsFrame_)) break;
        std::printf("stats: frame %d: %s\n", nextStatsFrame_, passes_.describeFrame(nextStatsFrame_).c_str());
    }
    std::fflush(stdout);  // whole lines, as they come: a test may be reading them
}

static std::string jsonNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", std::isfinite(v) ? v : 0.0);
    return buf;
}

// The one JSON line of --benchmark (DESIGN §7): medians over the timed frames, in ms.
void App::printBenchmark() const {
    int warmup = options_.warmup;
    // The frame times of the frames without GPU timer queries (all of them when there are none).
    std::vector<double> timed, all;
    for (size_t i = std::min<size_t>(size_t(warmup), frameMs_.size()); i < frameMs_.size(); ++i) {
        all.push_back(frameMs_[i].first);
        if (!frameMs_[i].second) timed.push_back(frameMs_[i].first);
    }
    if (timed.empty()) timed = all;
    const GLubyte* renderer = glGetString(GL_RENDERER);
    std::string json = "{\"lesson\":" + jsonString(name_);
    json += ",\"variant\":" + jsonString(hasKnob("variant") ? knob("variant") : "");
    json += ",\"backend\":" + jsonString(backendName(options_.backend));
    json += ",\"renderer\":" + jsonString(renderer ? reinterpret_cast<const char*>(renderer) : "?");
    json += ",\"size\":[" + std::to_string(width()) + "," + std::to_string(height()) + "]";
    json += ",\"frames\":" + std::to_string(all.size()) + ",\"warmup\":" + std::to_string(warmup);
    json += ",\"frame_ms\":{\"median\":" + jsonNumber(percentile(timed, 0.5)) +
            ",\"p95\":" + jsonNumber(percentile(timed, 0.95)) + ",\"min\":" + jsonNumber(percentile(timed, 0)) +
            ",\"max\":" + jsonNumber(percentile(timed, 1)) + "}";
    std::vector<double> app(appMs_.begin() + std::min<size_t>(size_t(warmup), appMs_.size()), appMs_.end());
    json += ",\"app_ms\":{\"median\":" + jsonNumber(percentile(app, 0.5)) +
            ",\"p95\":" + jsonNumber(percentile(app, 0.95)) + "}";
    json += ",\"passes\":{";
    bool first = true;
    for (const PassTimer::PassStats& p : passes_.passes()) {
        std::vector<double> cpu, gpu, fragments;
        for (const PassTimer::Sample& s : p.samples)
            if (s.frame >= warmup) {
                cpu.push_back(s.cpuMs);
                if (s.gpuMs >= 0) gpu.push_back(s.gpuMs);
                if (s.fragments >= 0) fragments.push_back(s.fragments);
            }
        if (cpu.empty()) continue;
        json += std::string(first ? "" : ",") + jsonString(p.name) + ":{\"cpu_ms\":" + jsonNumber(percentile(cpu, 0.5)) +
                ",\"gpu_ms\":" + (gpu.empty() ? std::string("null") : jsonNumber(percentile(gpu, 0.5))) +
                ",\"frames\":" + std::to_string(cpu.size());
        if (!fragments.empty()) json += ",\"fragments\":" + std::to_string(int64_t(percentile(fragments, 0.5)));
        json += "}";
        first = false;
    }
    json += "},\"settings\":{\"msaa\":" + std::to_string(context_ ? context_->samples() : 0);
    for (const Knob& k : knobs_) {
        const std::string& v = knob(k.name);
        double d;
        bool number = k.kind == Knob::Kind::Number && parseNumber(v, d);
        json += "," + jsonString(k.name) + ":" + (number ? v : jsonString(v));
    }
    json += "}}";
    std::printf("%s\n", json.c_str());
    std::fflush(stdout);
}

App::~App() {
    if (context_) {
        overlay_.shutdown();
        passes_.collect(true);  // deletes the timer queries while the context lives
    }
    context_.reset();
    if (g_current == this) g_current = nullptr;
#ifdef __EMSCRIPTEN__
    web::lessonEnded(returnedExitCode_ >= 0 ? returnedExitCode_ : exitCode_);  // main() returns it next
#endif
}

double App::wallClock() const { return clockSeconds() - clockStart_; }

int App::width() const {
    if (!context_) return options_.width;
    return frameIndex_ >= 0 ? frameWidth_ : context_->width();
}
int App::height() const {
    if (!context_) return options_.height;
    return frameIndex_ >= 0 ? frameHeight_ : context_->height();
}
unsigned int App::screenFramebuffer() const { return context_ ? context_->screenFramebuffer() : 0; }
bool App::headless() const { return !context_ || context_->headless(); }
void* App::nativeWindow() const { return context_ ? context_->nativeWindow() : nullptr; }

const std::string& App::knob(const std::string& name) const {
    static const std::string none;
    auto it = options_.knobs.find(name);
    if (it == options_.knobs.end()) {
        std::fprintf(stderr, "%s: no knob named '%s'\n", name_.c_str(), name.c_str());
        return none;
    }
    return it->second;
}

double App::knobNumber(const std::string& name) const {
    double v = 0;
    parseNumber(knob(name), v);
    return v;
}

bool App::knobOn(const std::string& name) const { return knob(name) == "on"; }

bool App::changed(const std::string& name) const { return frameIndex_ == 0 || changedKnobs_.count(name) > 0; }

bool App::changed(std::initializer_list<const char*> names) const {
    for (const char* n : names)
        if (changed(n)) return true;
    return false;
}

bool App::set(const std::string& name, const std::string& value, std::string* error) {
    for (const Knob& k : knobs_) {
        if (k.name != name) continue;
        std::string why = checkKnobValue(k, value);
        if (!why.empty()) {
            if (error) *error = "--" + name + " " + why;
            return false;
        }
        pendingSets_.emplace_back(name, value);
        return true;
    }
    if (error) *error = "no knob named '" + name + "'";
    return false;
}

// At a frame's start: the --set changes due now, then those asked for since the last frame, in
// order. A knob is "changed" when its value differs from the last frame's.
// Only the knobs set this frame are looked at: most frames set none, and copying every knob's
// value to compare was a lesson's largest piece of the App's work in a frame (issue 25).
void App::applyKnobChanges() {
    changedKnobs_.clear();
    std::vector<std::pair<std::string, std::string>> before;  // each knob set this frame, its value before
    auto set = [&](const std::string& name, const std::string& value) {
        std::string& current = options_.knobs[name];
        if (std::none_of(before.begin(), before.end(), [&](const auto& b) { return b.first == name; }))
            before.emplace_back(name, current);
        current = value;
    };
    for (const ScheduledSet& s : options_.sets)
        if (s.frame == frameIndex_) set(s.name, s.value);
    for (const auto& [name, value] : pendingSets_) set(name, value);
    pendingSets_.clear();
    if (before.empty()) return;
    std::sort(before.begin(), before.end());  // --verbose lists them by name
    for (const auto& [name, value] : before)
        if (options_.knobs[name] != value) {
            changedKnobs_.insert(name);
            if (options_.verbose)
                std::printf("%s: frame %d: --%s %s\n", name_.c_str(), frameIndex_, name.c_str(),
                            options_.knobs[name].c_str());
        }
}

glm::vec3 App::knobVec3(const std::string& name) const {
    std::vector<double> v;
    if (!parseNumberList(knob(name), v, 3)) return glm::vec3(0.0f);
    return glm::vec3(float(v[0]), float(v[1]), float(v[2]));
}

int App::fail(const std::string& message) {
    std::fprintf(stderr, "%s: %s\n", name_.c_str(), message.c_str());
    exitCode_ = 1;
    return 1;
}

// The lesson's GL objects still alive after its clean-up, as "2 buffers (3, 4), 1 texture (1)".
static std::string liveGLObjects(const std::vector<unsigned int>& ownFramebuffers,
                                 const std::vector<unsigned int>& ownRenderbuffers) {
    glUseProgram(0);  // a deleted program stays alive while it is current
    struct Kind {
        const char* name;
        GLboolean (*alive)(GLuint);
        const std::vector<unsigned int>* own;
        GLNameKind names;  // every name up to the highest handed out is looked at (glnames.hpp)
    };
    static const std::vector<unsigned int> none;
    const Kind kinds[] = {
        {"buffer", [](GLuint n) { return glIsBuffer(n); }, &none, GLNameKind::Buffer},
        {"texture", [](GLuint n) { return glIsTexture(n); }, &none, GLNameKind::Texture},
        {"vertex array", [](GLuint n) { return glIsVertexArray(n); }, &none, GLNameKind::VertexArray},
        {"framebuffer", [](GLuint n) { return glIsFramebuffer(n); }, &ownFramebuffers, GLNameKind::Framebuffer},
        {"renderbuffer", [](GLuint n) { return glIsRenderbuffer(n); }, &ownRenderbuffers, GLNameKind::Renderbuffer},
        {"program", [](GLuint n) { return glIsProgram(n); }, &none, GLNameKind::Program},
        {"shader", [](GLuint n) { return glIsShader(n); }, &none, GLNameKind::Program},
        {"sampler", [](GLuint n) { return glIsSampler(n); }, &none, GLNameKind::Sampler},
        {"query", [](GLuint n) { return glIsQuery(n); }, &none, GLNameKind::Query},
    };
    std::string report;
    for (const Kind& k : kinds) {
        std::string names;
        int count = 0;
        for (GLuint n = 1; n <= highestGLName(k.names); ++n)
            if (k.alive(n) && std::find(k.own->begin(), k.own->end(), n) == k.own->end()) {
                names += (count++ ? ", " : "") + std::to_string(n);
            }
        if (count)
            report += (report.empty() ? "" : ", ") + std::to_string(count) + " " + k.name + (count > 1 ? "s" : "") +
                      " (" + names + ")";
    }
    return report;
}

int App::exitCode() {
    returnedExitCode_ = checkedExitCode();
    return returnedExitCode_;
}

int App::checkedExitCode() {
    if (exitCode_ != 0 || !context_) return exitCode_;
    overlay_.shutdown();  // the App's own objects go before the check for the lesson's
    checkGLErrors();  // errors in the lesson's clean-up count too
    // Every GL object the lesson made must be deleted by the time it returns.
    std::vector<unsigned int> ownFramebuffers, ownRenderbuffers;
    context_->ownObjects(ownFramebuffers, ownRenderbuffers);
    std::string live = liveGLObjects(ownFramebuffers, ownRenderbuffers);
    if (!live.empty()) {
        std::fprintf(stderr, "%s: GL objects not deleted at exit: %s\n", name_.c_str(), live.c_str());
        return 1;
    }
    if (glErrorCount() > 0) {
        std::fprintf(stderr, "%s: %d GL error(s)\n", name_.c_str(), glErrorCount());
        return 1;
    }
    return 0;
}

bool App::frame() {
    if (!context_) return false;
    const double entered = clockSeconds();
    notAppS_ = 0;
    if (frameIndex_ >= 0) endFrame();
    if (stop_) return false;
    if (!waitUntilDrawable()) return false;
    ++frameIndex_;
    applyKnobChanges();
    setGLErrorFrame(frameIndex_);
    passes_.beginFrame(frameIndex_);
    gpuTimedThisFrame_ = gpuTimedFrame(frameIndex_);
    passes_.timeGpuThisFrame(gpuTimedThisFrame_);
    double now = clockSeconds();
    if (frameIndex_ > 0) {
        recentFrameMs_.push_back((now - lastFrameStart_) * 1000.0);
        if (recentFrameMs_.size() > 300) recentFrameMs_.erase(recentFrameMs_.begin());
    }
    lastFrameStart_ = now;
    if (options_.stats) printStats(false);
    double t = realClock_ ? clockSeconds() - clockStart_ : frameIndex_ * options_.dt;
    deltaTime_ = frameIndex_ == 0 ? options_.dt : t - time_;
    time_ = t;

    // The framebuffer's size, read once a frame, drives the viewport (the text never resizes;
    // a window can). Lessons size their own targets from it when sizeChanged().
    int w = context_->width(), h = context_->height();
    sizeChanged_ = frameIndex_ == 0 || w != frameWidth_ || h != frameHeight_;
    frameWidth_ = w;
    frameHeight_ = h;
    glBindFramebuffer(GL_FRAMEBUFFER, context_->screenFramebuffer());
    glViewport(0, 0, w, h);
    // The App's own work between two frames of the lesson: what frame() took, less the swap,
    // the poll and glFinish (a bare loop has them too), the overlay (a pass of its own), the
    // lesson's end-of-frame work and screenshots.
    if (options_.benchmark && frameIndex_ > 0) appMs_.push_back((clockSeconds() - entered - notAppS_) * 1000.0);
    return true;
}

// Runs work, and counts its time as not the App's own (app_ms of --benchmark).
template <typename F>
void App::notApp(F&& work) {
    const double start = clockSeconds();
    work();
    notAppS_ += clockSeconds() - start;
}

// A minimised window (or a 0x0 framebuffer) draws nothing: the loop waits here, the clock
// stops, and the lesson goes on where it was once the window is back. False if it was closed.
bool App::waitUntilDrawable() {
    if (context_->drawable()) return true;
    double pausedAt = clockSeconds();
    struct CountPause {  // the wait is not the App's work
        App& app;
        double since;
        ~CountPause() { app.notAppS_ += clockSeconds() - since; }
    } countPause{*this, pausedAt};
    if (options_.verbose) std::printf("%s: window minimised, waiting\n", name_.c_str());
    std::fflush(stdout);
    while (!context_->drawable()) {
        if (context_->closeRequested()) {
            stop_ = true;
            finish();
            return false;
        }
        context_->waitEvents(0.1);
    }
    clockStart_ += clockSeconds() - pausedAt;
    frameStart_ = clockSeconds();
    if (options_.verbose) std::printf("%s: window restored\n", name_.c_str());
    std::fflush(stdout);
    return true;
}

bool App::saveScreenshot(const std::string& path) {
    std::vector<uint8_t> rgba;
    std::string error;
    if (!context_->readPixels(rgba) ||
        !writePNG(path, imageFromRGBA(context_->width(), context_->height(), rgba), error)) {
        fail(error.empty() ? path + ": cannot read the frame back" : error);
        return false;
    }
    char full[PATH_MAX];
    std::printf("wrote %s\n", realpath(path.c_str(), full) ? full : path.c_str());
    std::fflush(stdout);
    return true;
}

int App::onEndOfFrame(std::function<void()> work) {
    endOfFrame_.emplace_back(nextEndOfFrameId_, std::move(work));
    return nextEndOfFrameId_++;
}

void App::removeEndOfFrame(int id) {
    for (size_t i = 0; i < endOfFrame_.size(); ++i)
        if (endOfFrame_[i].first == id) endOfFrame_.erase(endOfFrame_.begin() + long(i));
}

void App::endFrame() {
    passes_.end();  // a pass left open by the last statement of the loop
    notApp([&] {
        for (size_t i = 0; i < endOfFrame_.size(); ++i) endOfFrame_[i].second();
        if (uiShown_) drawOverlay();
    });
    shownValues_.clear();
    checkGLErrors();
    bool last = (framesWanted_ > 0 && frameIndex_ + 1 >= framesWanted_) || context_->closeRequested();
    notApp([&] {
        if (!context_->headless() && context_->keyPressedOnce(GLFW_KEY_F12))
            saveScreenshot(name_ + "-" + std::to_string(frameIndex_) + ".png");  // in the working folder
        if (last && !options_.screenshot.empty()) saveScreenshot(options_.screenshot);
        if (!requestedScreenshot_.empty()) {
            saveScreenshot(requestedScreenshot_);
            requestedScreenshot_.clear();
        }
    });
    if (!context_->headless() && context_->keyPressedOnce(GLFW_KEY_F1)) {
        uiShown_ = !uiShown_;
        passes_.enable(passesTimed());
    }
    notApp([&] {
        context_->present();
        // The frame's time includes the GPU's work: measured (--benchmark) or plotted (the overlay).
        // Without it a deferred renderer (llvmpipe) shows the CPU's few milliseconds of queuing.
        if (options_.benchmark || uiShown_) context_->finish();
    });
    if (options_.benchmark) {
        double now = clockSeconds();
        frameMs_.emplace_back((now - frameStart_) * 1000.0, gpuTimedThisFrame_);
        frameStart_ = now;
    }
    checkGLErrors();
    if (last) {
        stop_ = true;
        finish();
    }
}

// The overlay's pass, at the very end of the frame: made the first time it is shown.
void App::drawOverlay() {
    if (!overlay_.ready()) {
        std::string error;
        if (!overlay_.init(context_->nativeWindow(), error)) {
            std::fprintf(stderr, "%s: no overlay: %s\n", name_.c_str(), error.c_str());
            uiShown_ = false;
            return;
        }
    }
    auto pass = this->pass("ui");
    glBindFramebuffer(GL_FRAMEBUFFER, context_->screenFramebuffer());
    overlay_.draw(*this, width(), height(), deltaTime_, options_.verbose);
}

// --benchmark alone times the passes on the GPU every other frame and the frames between: a
// timer query costs llvmpipe 20-30 us (it visits every tile), 5 % of lesson 1's window frame,
// which the bare loop it is compared with does not pay (issue 25). --stats, the overlay and the
// page show every frame's GPU times.
bool App::gpuTimedFrame(int frame) const {
    if (!options_.benchmark || options_.stats || uiShown_ || options_.backend == Backend::Web) return true;
    return (frame - options_.warmup) % 2 == 0;  // the first timed frame has them: it may be the only one
}

// Who reads the passes' times: --benchmark, --stats, the overlay, and the web page's table.
bool App::passesTimed() const {
    return options_.benchmark || options_.stats || uiShown_ || options_.backend == Backend::Web;
}

void App::showValue(const std::string& label, const std::string& text) {
    if (uiShown_) shownValues_.emplace_back(label, text);
    if (options_.stats) std::printf("value: frame %d: %s: %s\n", frameIndex_, label.c_str(), text.c_str());
}

void App::finish() {
    overlay_.shutdown();
    passes_.collect(true);
    if (options_.stats) printStats(true);
    if (options_.benchmark) printBenchmark();
    // The hint, but never after --benchmark's JSON, which must be stdout's last line.
    if (context_->headless() && options_.screenshot.empty() && options_.frames == 0 && !options_.benchmark)
        std::printf("%s: rendered %d frame headless (%s); add --screenshot F.png to keep it\n", name_.c_str(),
                    frameIndex_ + 1, backendName(options_.backend));
}

}  // namespace ogl
