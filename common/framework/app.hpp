// ogl::App: what every lesson shares — the command line, the context, the frame loop with
// simulated time, GL error checks and screenshots — so that a lesson's main() reads like the
// tutorial: set up, `while (app.frame()) { draw }`, clean up, `return app.exitCode();`.
#pragma once
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "args.hpp"
#include "overlay.hpp"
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
    // The index of the run's last frame (--frames, --benchmark's or headless's one), or -1 for a
    // window that runs until it is closed.
    int lastFrame() const { return framesWanted_ - 1; }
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
    // The same, also counting the fragments (samples) its draws make, for the benchmark's JSON.
    Pass fragmentCountingPass(const char* name) { return Pass(&passes_, name, true); }

    // A lesson knob by name, as it is this frame: its text, as a number, or whether a Flag is on.
    const std::string& knob(const std::string& name) const;
    double knobNumber(const std::string& name) const;
    bool knobOn(const std::string& name) const;
    glm::vec3 knobVec3(const std::string& name) const;  // a Knob::vec3
    // True on the first frame, and on the frame a change of the knob took effect: the one place a
    // lesson rebuilds what the knob's value made (`if (app.changed("shadow-size")) ...`).
    bool changed(const std::string& name) const;
    bool changed(std::initializer_list<const char*> names) const;
    // Changes a knob from the next frame on, whoever asks (the overlay, --set): false, with the
    // reason in `error`, for a value the knob does not allow.
    bool set(const std::string& name, const std::string& value, std::string* error = nullptr);
    const std::vector<Knob>& knobs() const { return knobs_; }

    // Saves the end of the next frame as a PNG at `path` (the web page's screenshots).
    void requestScreenshot(std::string path) { requestedScreenshot_ = std::move(path); }

    // Prints "<lesson>: message" and makes the exit status 1; returns 1 for `return app.fail(...)`.
    int fail(const std::string& message);
    // 0 when everything went well (including --help), 2 for bad flags, 1 for anything else.
    // Call it after the lesson's clean-up: it also fails on GL objects the lesson left alive.
    int exitCode();
    const std::string& name() const { return name_; }
    const std::string& title() const { return title_; }

    // The overlay (F1, --ui): whether it is shown, and whether it has the mouse or the keyboard
    // this frame (then the camera leaves them alone).
    bool uiShown() const { return uiShown_; }
    bool uiWantsMouse() const { return uiShown_ && overlay_.wantsMouse(); }
    bool uiWantsKeyboard() const { return uiShown_ && overlay_.wantsKeyboard(); }
    bool uiCovers(double x, double y) const { return uiShown_ && overlay_.covers(x, y); }
    // A value the lesson shows in the overlay this frame (lesson 17's quaternion), and prints as
    // "value: frame N: label: text" with --stats (the knob walks read lesson 18's counts there);
    // nothing when neither is on, which showsValues() tells before the lesson computes one.
    void showValue(const std::string& label, const std::string& text);
    bool showsValues() const { return uiShown_ || options_.stats; }
    const std::vector<std::pair<std::string, std::string>>& shownValues() const { return shownValues_; }
    // The last few hundred frames' wall times (ms), oldest first, and the passes' times.
    const std::vector<double>& recentFrameMs() const { return recentFrameMs_; }
    const PassTimer& passTimer() const { return passes_; }
    bool hasKnob(const std::string& name) const { return options_.knobs.count(name) > 0; }

    // The App of this process, for the text's global helpers (computeMatricesFromInputs).
    static App* current();

    // Work that must run at the end of every frame, before the error check and the screenshot
    // (text2D draws its batched text there). Returns an id for removeEndOfFrame.
    int onEndOfFrame(std::function<void()> work);
    void removeEndOfFrame(int id);

private:
    int checkedExitCode();
    bool passesTimed() const;
    void endFrame();
    void drawOverlay();
    void applyKnobChanges();
    bool waitUntilDrawable();
    void finish();
    bool saveScreenshot(const std::string& path);
    void printStats(bool all);
    void printBenchmark() const;

    std::string name_, title_;
    std::string requestedScreenshot_;
    Options options_;
    std::vector<Knob> knobs_;
    PassTimer passes_;
    std::vector<std::pair<int, std::function<void()>>> endOfFrame_;
    int nextEndOfFrameId_ = 1;
    std::vector<std::pair<double, bool>> frameMs_;  // wall time of every frame, with --benchmark; GPU-timed?
    std::vector<double> appMs_;    // the App's own work between two frames, with --benchmark
    double notAppS_ = 0;           // this frame() call's time that was not the App's own
    template <typename F>
    void notApp(F&& work);
    bool gpuTimedFrame(int frame) const;
    bool gpuTimedThisFrame_ = true;
    double frameStart_ = 0;
    int nextStatsFrame_ = 0;
    std::unique_ptr<Context> context_;
    Overlay overlay_;
    bool uiShown_ = false;
    std::vector<std::pair<std::string, std::string>> shownValues_;
    std::vector<double> recentFrameMs_;
    double lastFrameStart_ = 0;
    int exitCode_ = 0;
    int returnedExitCode_ = -1;  // what exitCode() last returned, -1 before it was asked
    int frameIndex_ = -1;
    int framesWanted_ = 0;  // 0: until closed
    bool stop_ = false;
    bool realClock_ = false;
    bool sizeChanged_ = false;
    std::vector<std::pair<std::string, std::string>> pendingSets_;  // set() since the last frame started
    std::set<std::string> changedKnobs_;                           // changed at this frame's start
    int frameWidth_ = 0, frameHeight_ = 0;
    double time_ = 0, deltaTime_ = 0, clockStart_ = 0;
};

}  // namespace ogl
