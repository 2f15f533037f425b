// Runs a command on llvmpipe with a time limit and keeps what it printed: for the render tests
// and the knob walks (tests/walk), which is not a GoogleTest program.
#pragma once
#include <string>

#include "common/framework/image.hpp"

struct LessonRun {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
    ogl::Image image;    // the screenshot, when one was written
};

// `s` as one word for the shell: single-quoted, its own single quotes kept.
std::string shellQuote(const std::string& s);
// Runs `command` through the shell with a time limit; exit code 124 means it timed out.
LessonRun runCommand(const std::string& command, int timeoutSeconds = 120);
