// nearer_than_base: a window's picture of a render case must be nearer its own golden than its
// base's golden (cases.hpp), pixel for pixel at the golden tolerance. The window's budget
// (common/framework/image.hpp) lets through more than some flags change (early-bail: 79 pixels), so this is
// what fails a window run that ignored such a flag. Measured: every window picture is within
// 3/255 of its golden in all but at most 66 pixels, and farther from its base's by 79 or more.
//   usage: nearer_than_base SOURCE_DIR BUILD_DIR NAME ACTUAL.png
#include <cstdio>
#include <string>

#include "cases.hpp"
#include "common/framework/image.hpp"

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: nearer_than_base SOURCE_DIR BUILD_DIR NAME ACTUAL.png\n");
        return 2;
    }
    const std::string source = argv[1], build = argv[2], name = argv[3], actualPath = argv[4];
    std::vector<GoldenCase> cases = readCases(source, build);
    const GoldenCase* c = nullptr;
    for (const GoldenCase& k : cases)
        if (k.name == name) c = &k;
    if (!c) {
        std::fprintf(stderr, "nearer_than_base: no case %s in %s/tests/render/cases.txt\n", name.c_str(), source.c_str());
        return 2;
    }
    const GoldenCase* base = findBase(cases, *c);
    if (!base) {
        std::printf("nearer_than_base: %s has no base case\n", name.c_str());
        return 0;
    }
    ogl::Image own, theirs, actual;
    std::string error;
    if (!ogl::readPNG(source + "/tests/golden/" + name + ".png", own, error) ||
        !ogl::readPNG(source + "/tests/golden/" + base->name + ".png", theirs, error) ||
        !ogl::readPNG(actualPath, actual, error)) {
        std::fprintf(stderr, "nearer_than_base: %s\n", error.c_str());
        return 2;
    }
    const size_t goldensApart = ogl::compareImages(own, theirs, ogl::kGoldenTolerance).failing;
    const size_t fromOwn = ogl::compareImages(own, actual, ogl::kGoldenTolerance).failing;
    const size_t fromBase = ogl::compareImages(theirs, actual, ogl::kGoldenTolerance).failing;
    if (goldensApart == 0) {  // the same picture by design (or a default): nothing to tell apart
        std::printf("nearer_than_base: %s draws its base %s's picture\n", name.c_str(), base->name.c_str());
        return 0;
    }
    bool nearer = fromOwn < fromBase;
    std::printf("nearer_than_base: %s %s: %zu pixels over %d/255 from its golden, %zu from its base %s's\n",
                nearer ? "PASS" : "FAIL", name.c_str(), fromOwn, ogl::kGoldenTolerance, fromBase, base->name.c_str());
    return nearer ? 0 : 1;
}
