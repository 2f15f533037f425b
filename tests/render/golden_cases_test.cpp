// Every render case must differ from its base by far more than the golden comparison lets
// through, so that no case can pass with its flag ignored (issue 26). A case's base (cases.hpp)
// is the case of the same lesson whose flags are the largest proper subset of its own; where
// cases.txt has none, the lesson run with only the case's pose and time flags (--camera, --frames,
// --dt), rendered here. A case with only those flags is a base itself and is not listed.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "cases.hpp"
#include "common/framework/image.hpp"
#include "lesson_runner.hpp"

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

namespace {

const std::vector<GoldenCase>& allCases() {
    static const std::vector<GoldenCase> cases = readCases(OGL_SOURCE_DIR, OGL_BUILD_DIR);
    return cases;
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
    const GoldenCase* base = findBase(allCases(), c);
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
