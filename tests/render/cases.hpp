// The render cases of tests/render/cases.txt and each one's base: the case of the same lesson
// whose flags are the largest proper subset of its own (poisson16-early-bail's is poisson16), a
// flag set to its knob's default (the lesson's --list-knobs) not counting. For the test that
// every case differs from its base, and for the window's check that it is nearer its own golden.
#pragma once
#include <set>
#include <string>
#include <vector>

struct GoldenCase {
    std::string name, lesson;
    std::vector<std::string> flags;     // as in cases.txt
    std::set<std::string> pairs;        // "--flag value" or "--flag", for the subset test
    std::string sameAsBase;             // why its picture equals its base, when it does by design
};

std::vector<GoldenCase> readCases(const std::string& sourceDir, const std::string& buildDir);
// Its base among `cases`, or nullptr where cases.txt has none.
const GoldenCase* findBase(const std::vector<GoldenCase>& cases, const GoldenCase& c);
// --camera, --frames, --dt: where and when, not what.
bool isPose(const std::string& pair);
