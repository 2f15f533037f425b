// Every render case must differ from its base by far more than the golden comparison lets
// through, so that no case can pass with its flag ignored (issue 26). A case's base is the case of
// the same lesson whose flags are the largest proper subset of its own (poisson16-early-bail's is
// poisson16); where cases.txt has none, the lesson run with only the case's pose and time flags
// (--camera, --frames, --dt), rendered here. A case with only those flags is a base itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/image.hpp"
#include "lesson_runner.hpp"

namespace {

struct GoldenCase {
    std::string name, lesson;
    std::vector<std::string> flags;     // as in cases.txt
    std::set<std::string> pairs;        // "--flag value" or "--flag", for the subset test
    std::string sameAsBase;             // why its picture equals its base, when it does by design
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

// "--name default" for each knob of the lesson (its --list-knobs).
const std::set<std::string>& knobDefaults(const std::string& lesson) {
    static std::map<std::string, std::set<std::string>> cache;
    auto [it, fresh] = cache.try_emplace(lesson);
    if (!fresh) return it->second;
    std::istringstream lines(runCommand(lessonPath(lesson) + " --list-knobs").output);
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream fields(line);
        std::string name, kind, def;
        std::getline(fields, name, '\t');
        std::getline(fields, kind, '\t');
        std::getline(fields, def, '\t');
        it->second.insert(kind == "flag" ? "--" + name + (def == "on" ? "" : " off") : "--" + name + " " + def);
    }
    return it->second;
}

std::vector<GoldenCase> readCases() {
    std::vector<GoldenCase> cases;
    std::ifstream in(std::string(OGL_SOURCE_DIR) + "/tests/render/cases.txt");
    std::string line;
    std::map<std::string, std::string> sameAsBase;
    while (std::getline(in, line)) {
        const std::string marker = "# same-as-base ";
        if (line.rfind(marker, 0) == 0) {
            size_t colon = line.find(':');
            sameAsBase[line.substr(marker.size(), colon - marker.size())] = line.substr(colon + 2);
        }
        if (line.empty() || line[0] == '#') continue;
        // cases.txt quotes only one value ("Hello, world! àéç"): split on spaces outside quotes.
        std::vector<std::string> words;
        std::string word;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            else if (c == ' ' && !quoted) {
                if (!word.empty()) words.push_back(word);
                word.clear();
            } else word += c;
        }
        if (!word.empty()) words.push_back(word);
        GoldenCase c{words[0], words[1], {words.begin() + 2, words.end()}, {}, sameAsBase[words[0]]};
        const std::set<std::string>& defaults = knobDefaults(c.lesson);
        for (size_t i = 0; i < c.flags.size(); ++i) {
            bool hasValue = i + 1 < c.flags.size() && c.flags[i + 1].rfind("--", 0) != 0;
            std::string pair = hasValue ? c.flags[i] + " " + c.flags[i + 1] : c.flags[i];
            if (!defaults.count(pair)) c.pairs.insert(pair);  // a knob set to its default changes nothing
            if (hasValue) ++i;
        }
        cases.push_back(c);
    }
    return cases;
}

const std::vector<GoldenCase>& allCases() {
    static const std::vector<GoldenCase> cases = readCases();
    return cases;
}

bool isPose(const std::string& pair) {
    for (const char* f : {"--camera ", "--frames ", "--dt "})
        if (pair.rfind(f, 0) == 0) return true;
    return false;
}

// The cases that set a flag beyond the pose (the others are their lessons' bases).
std::vector<GoldenCase> casesWithFlags() {
    std::vector<GoldenCase> cases;
    for (const GoldenCase& c : allCases())
        if (!std::all_of(c.pairs.begin(), c.pairs.end(), isPose)) cases.push_back(c);
    return cases;
}

class GoldenCaseBase : public ::testing::TestWithParam<GoldenCase> {};

}  // namespace

TEST_P(GoldenCaseBase, DiffersFromItsBaseByTenTimesWhatTheComparisonLetsThrough) {
    const GoldenCase& c = GetParam();
    const GoldenCase* base = nullptr;
    for (const GoldenCase& other : allCases()) {
        if (other.lesson != c.lesson || other.pairs.size() >= c.pairs.size()) continue;
        if (!std::includes(c.pairs.begin(), c.pairs.end(), other.pairs.begin(), other.pairs.end())) continue;
        if (!base || other.pairs.size() > base->pairs.size()) base = &other;
    }
    ogl::Image golden, baseImage;
    std::string error, baseName;
    ASSERT_TRUE(ogl::readPNG(std::string(OGL_SOURCE_DIR) + "/tests/golden/" + c.name + ".png", golden, error)) << error;
    if (base) {
        baseName = base->name;
        ASSERT_TRUE(ogl::readPNG(std::string(OGL_SOURCE_DIR) + "/tests/golden/" + base->name + ".png", baseImage, error))
            << error;
    } else {
        std::string pose;
        for (const std::string& p : c.pairs)
            if (isPose(p)) pose += " " + p;
        baseName = c.lesson + pose;
        LessonRun run = renderLesson(c.lesson, "egl", pose);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        baseImage = run.image;
    }
    ogl::ImageDiff d = ogl::compareImages(golden, baseImage, ogl::kGoldenTolerance);
    ASSERT_TRUE(d.sameSize) << baseName;
    if (!c.sameAsBase.empty()) {  // by design: then it must be its base's picture, no more, no less
        EXPECT_LE(d.failing, ogl::kGoldenMaxFailing) << c.name << " was declared the same as " << baseName;
        return;
    }
    const size_t needed = 10 * std::max<size_t>(ogl::kGoldenMaxFailing, 1);
    std::printf("%s: %zu pixels over %d/255 from its base %s\n", c.name.c_str(), d.failing, ogl::kGoldenTolerance,
                baseName.c_str());
    EXPECT_GE(d.failing, needed) << c.name << " differs from its base " << baseName << " in only " << d.failing
                                 << " pixels over " << ogl::kGoldenTolerance << "/255: with its flag ignored it "
                                 << "could still pass (needed: " << needed << ")";
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenCaseBase, ::testing::ValuesIn(casesWithFlags()),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) {
                             std::string n = info.param.name;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });
