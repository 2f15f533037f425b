// ogl::App: what every lesson shares — the command line, the context, the frame loop with
// simulated time, GL error checks and screenshots — so that a lesson's main() reads like the
// tutorial: set up, `while (app.frame()) { draw }`, clean up, `return app.exitCode();`.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "args.hpp"
#include "passes.hpp"

// Each lesson target defines OGL_LESSON_DIR (its source folder, the last place files are
// looked for). The default argument below expands in the lesson, so it sees the lesson's value.
#ifndef OGL_LESSON_DIR
#define OGL_LESSON_DIR ""
#endif

namespace ogl {

class Context;

class App {
public:
    App(int argc, char** argv, std::string title, std::vector<Knob> knobs = {},
        const char* lessonDir = OGL_LESSON_DIR);
    ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    // False after --help, a bad flag or a context that could not be made; return exitCode().
    bool ok() const { return context_ != nullptr; }

    // Ends the previous frame (error check, screenshot, swap) and starts the next one.
    // False when the lesson should stop: --frames reached, ESC or the window closed.
    bool frame();

    // Simulated time headless (frame × dt), the clock in a window unless --dt is given.
    double time() const { return time_; }
    double deltaTime() const { return deltaTime_; }
    // Real seconds since the App started, whatever the backend (for timing, never for animation).
    double wallClock() const;
    int frameIndex() const { return frameIndex_; }
    // The framebuffer's size this frame (not the window's: they differ on HiDPI screens).
    int width() const;
    int height() const;
    // True on the first frame and on each frame whose framebuffer size differs from the last
    // one's (a resized window): rebuild screen-sized targets then.
    bool sizeChanged() const { return sizeChanged_; }
    // Bind this where the tutorial binds framebuffer 0.
    unsigned int screenFramebuffer() const;
    bool headless() const;
    void* nativeWindow() const;  // the GLFWwindow, for common/controls; nullptr headless

    const Options& options() const { return options_; }
    uint32_t seed() const { return options_.seed; }
    bool verbose() const { return options_.verbose; }
    // Opens a named pass for its scope: `auto pass = app.pass("scene");` (timed with
    // --stats/--benchmark, free otherwise). Open only the passes the scene needs.
    Pass pass(const char* name) { return Pass(&passes_, name); }

    // A lesson knob by name: its text, as a number, or whether a Flag is on.
    const std::string& knob(const std::string& name) const;
    double knobNumber(const std::string& name) const;
    bool knobOn(const std::string& name) const;
    glm::vec3 knobVec3(const std::string& name) const;  // a Knob::vec3

    // Prints "<lesson>: message" and makes the exit status 1; returns 1 for `return app.fail(...)`.
    int fail(const std::string& message);
    // 0 when everything went well (including --help), 2 for bad flags, 1 for anything else.
    int exitCode() const;
    const std::string& name() const { return name_; }
    bool hasKnob(const std::string& name) const { return options_.knobs.count(name) > 0; }

    // The App of this process, for the text's global helpers (computeMatricesFromInputs).
    static App* current();

    // Work that must run at the end of every frame, before the error check and the screenshot
    // (text2D draws its batched text there). Returns an id for removeEndOfFrame.
    int onEndOfFrame(std::function<void()> work);
    void removeEndOfFrame(int id);

private:
    void endFrame();
    bool waitUntilDrawable();
    void finish();
    bool saveScreenshot(const std::string& path);
    void printStats(bool all);
    void printBenchmark() const;

    std::string name_, title_;
    Options options_;
    std::vector<Knob> knobs_;
    PassTimer passes_;
    std::vector<std::pair<int, std::function<void()>>> endOfFrame_;
    int nextEndOfFrameId_ = 1;
    std::vector<double> frameMs_;  // wall time of every frame, with --benchmark
    double frameStart_ = 0;
    int nextStatsFrame_ = 0;
    std::unique_ptr<Context> context_;
    int exitCode_ = 0;
    int frameIndex_ = -1;
    int framesWanted_ = 0;  // 0: until closed
    bool stop_ = false;
    bool realClock_ = false;
    bool sizeChanged_ = false;
    int frameWidth_ = 0, frameHeight_ = 0;
    double time_ = 0, deltaTime_ = 0, clockStart_ = 0;
};

}  // namespace ogl
