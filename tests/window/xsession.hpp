// The window tests' harness: an X server of the test's own (Xvfb), a lesson running in a GLFW
// window on it, and xdotool to move the pointer, press keys and resize the window, the way a
// learner does. Every wait is for something the lesson prints (a frame's stats line, "wrote"),
// never for a fixed time, so a test that passes once passes every time.
#pragma once
#include <string>
#include <sys/types.h>

// An Xvfb server on a free display, stopped by the destructor.
class XServer {
public:
    explicit XServer(int width = 1280, int height = 1024);
    ~XServer();
    XServer(const XServer&) = delete;
    XServer& operator=(const XServer&) = delete;
    bool ok() const { return display_ >= 0; }
    std::string display() const { return ":" + std::to_string(display_); }
    // Runs a command (xdotool ...) on this display; its output, and false on a non-zero status.
    bool run(const std::string& command, std::string* output = nullptr) const;

private:
    pid_t pid_ = -1;
    int display_ = -1;
};

// A lesson started in a window on `server`, in its own working folder (where F12 writes), with
// stdout and stderr going to a log the test reads while it runs.
class WindowLesson {
public:
    WindowLesson(const XServer& server, const std::string& lesson, const std::string& flags, const std::string& dir);
    ~WindowLesson();  // kills the lesson if it still runs
    WindowLesson(const WindowLesson&) = delete;
    WindowLesson& operator=(const WindowLesson&) = delete;

    // Waits until the log holds `text` `count` times; false if the lesson exits first or after
    // `seconds`.
    bool waitFor(const std::string& text, int count = 1, int seconds = 120);
    // The highest N of the "stats: frame N:" lines so far (the lesson runs with --stats), -1 if none.
    int lastStatsFrame() const;
    // Waits for `frames` more frames to be reported.
    bool waitFrames(int frames, int seconds = 120);
    // The X window id of the lesson's window (found by its process id).
    std::string windowId();
    // xdotool with these arguments on the lesson's display.
    bool xdotool(const std::string& args);
    // Waits for the lesson to end; its exit status, or -1 when it had to be killed.
    int waitExit(int seconds = 120);
    std::string log() const;
    const std::string& dir() const { return dir_; }

private:
    bool exited();  // reaps the lesson once it has ended

    const XServer& server_;
    std::string dir_, logPath_, window_;
    pid_t pid_ = -1;
    bool done_ = false;
    int status_ = 0;  // waitpid's status, once done_
};
