#include "xsession.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using Clock = std::chrono::steady_clock;

void nap() { std::this_thread::sleep_for(std::chrono::milliseconds(20)); }

// Kills a child, then reaps it.
void stop(pid_t pid) {
    if (pid <= 0) return;
    kill(pid, SIGTERM);
    for (int i = 0; i < 250; ++i) {
        if (waitpid(pid, nullptr, WNOHANG) == pid) return;
        nap();
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

size_t countOf(const std::string& haystack, const std::string& needle) {
    size_t n = 0;
    for (size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
    return n;
}

}  // namespace

XServer::XServer(int width, int height) {
    // -displayfd: the server picks a free display and writes its number to the pipe.
    int fds[2];
    if (pipe(fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
        close(fds[0]);
        int null = open("/dev/null", O_WRONLY);
        dup2(null, 1);
        dup2(null, 2);
        std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
        std::string fd = std::to_string(fds[1]);
        execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", screen.c_str(), "-nolisten", "tcp",
               (char*)nullptr);
        _exit(127);
    }
    close(fds[1]);
    std::string number;
    char c;
    while (read(fds[0], &c, 1) == 1 && c != '\n') number += c;
    close(fds[0]);
    if (!number.empty()) display_ = std::atoi(number.c_str());
}

XServer::~XServer() { stop(pid_); }

bool XServer::run(const std::string& command, std::string* output) const {
    std::string full = "DISPLAY=" + display() + " timeout 60 " + command + " 2>&1";
    FILE* pipe = popen(full.c_str(), "r");
    if (!pipe) return false;
    std::string out;
    char buf[1024];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
    int status = pclose(pipe);
    if (output) *output = out;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

WindowLesson::WindowLesson(const XServer& server, const std::string& lesson, const std::string& flags,
                           const std::string& dir)
    : server_(server), dir_(dir), logPath_(dir + "/lesson.log") {
    pid_ = fork();
    if (pid_ == 0) {
        if (chdir(dir_.c_str()) != 0) _exit(127);
        int log = open(logPath_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(log, 1);
        dup2(log, 2);
        setenv("DISPLAY", server.display().c_str(), 1);
        setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
        setenv("GALLIUM_DRIVER", "llvmpipe", 1);
        std::string command = "exec " + lesson + " --backend window " + flags;
        execl("/bin/sh", "sh", "-c", command.c_str(), (char*)nullptr);
        _exit(127);
    }
}

WindowLesson::~WindowLesson() {
    if (!exited()) stop(pid_);
}

bool WindowLesson::exited() {
    int status = 0;
    if (!done_ && waitpid(pid_, &status, WNOHANG) == pid_) {
        done_ = true;
        status_ = status;
    }
    return done_;
}

std::string WindowLesson::log() const { return readAll(logPath_); }

bool WindowLesson::waitFor(const std::string& text, int count, int seconds) {
    auto end = Clock::now() + std::chrono::seconds(seconds);
    while (Clock::now() < end) {
        if (countOf(log(), text) >= size_t(count)) return true;
        if (exited()) return countOf(log(), text) >= size_t(count);
        nap();
    }
    return false;
}

int WindowLesson::lastStatsFrame() const {
    std::string text = log();
    size_t at = text.rfind("stats: frame ");
    return at == std::string::npos ? -1 : std::atoi(text.c_str() + at + 13);
}

bool WindowLesson::waitFrames(int frames, int seconds) {
    int target = lastStatsFrame() + frames;
    auto end = Clock::now() + std::chrono::seconds(seconds);
    while (Clock::now() < end) {
        if (lastStatsFrame() >= target) return true;
        if (exited()) return false;
        nap();
    }
    return false;
}

std::string WindowLesson::windowId() {
    if (window_.empty()) {
        std::string out;
        if (server_.run("xdotool search --sync --onlyvisible --pid " + std::to_string(pid_), &out))
            window_ = out.substr(0, out.find('\n'));
    }
    return window_;
}

bool WindowLesson::xdotool(const std::string& args) { return server_.run("xdotool " + args); }

int WindowLesson::waitExit(int seconds) {
    auto end = Clock::now() + std::chrono::seconds(seconds);
    while (!exited() && Clock::now() < end) nap();
    if (!exited()) {
        stop(pid_);
        done_ = true;
        status_ = -1;
        return -1;
    }
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
}
