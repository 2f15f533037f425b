#include "lesson_runner.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

std::string lessonPath(const std::string& lesson) { return std::string(OGL_BUILD_DIR) + "/" + lesson + "/" + lesson; }

std::string tempPath(const std::string& name) {
    auto dir = std::filesystem::temp_directory_path() / ("ogl_render_checks_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

double benchmarkPassNumber(const std::string& output, const std::string& pass, const std::string& field) {
    size_t at = output.find("\"" + pass + "\":{");
    if (at == std::string::npos) return -1;
    size_t end = output.find('}', at), value = output.find("\"" + field + "\":", at);
    if (value == std::string::npos || value > end) return -1;
    return std::atof(output.c_str() + value + field.size() + 3);
}

LessonRun renderLesson(const std::string& lesson, const std::string& backend, const std::string& flags) {
    static int counter = 0;
    std::string png = tempPath(lesson + "_" + backend + "_" + std::to_string(counter++) + ".png");
    LessonRun run = runCommand(lessonPath(lesson) + " --backend " + backend + " --size 512x384 --screenshot " + png +
                               " " + flags);
    std::string error;
    // A run that succeeded must have left a picture: a test never compares a missing one.
    if (run.exitCode == 0 && !ogl::readPNG(png, run.image, error)) {
        run.output += error;
        ADD_FAILURE() << lesson << " " << flags << ": exit 0 but no screenshot: " << error;
    }
    std::filesystem::remove(png);
    return run;
}
