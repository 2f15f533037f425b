// Runs a lesson binary headless (llvmpipe) from a test and reads back its screenshot.
#pragma once
#include <string>
#include <vector>

#include "run_command.hpp"


std::string lessonPath(const std::string& lesson);
// Runs the lesson on `backend` at 512x384 with the extra flags and loads its screenshot; a run
// that exits 0 without a readable screenshot fails the calling test.
LessonRun renderLesson(const std::string& lesson, const std::string& backend, const std::string& flags = "");
std::string tempPath(const std::string& name);
// A number of one pass in a --benchmark JSON line ("passes":{"shadow":{"cpu_ms":..,"frames":N},...}):
// `field` of `pass`, or -1 where the pass did not run or has no such field.
double benchmarkPassNumber(const std::string& output, const std::string& pass, const std::string& field);
