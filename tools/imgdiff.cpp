// imgdiff: compares two PNGs as the render tests do (DESIGN §6).
//   imgdiff expected.png actual.png [--tolerance 8] [--max-fail 0.001 | --max-pixels N]
//           [--golden | --golden-window] [--diff out.png]
// A pixel fails when a channel differs by more than the tolerance (in 1/255); the comparison
// fails when more than max-fail of the pixels (or more than N pixels) fail. --golden and
// --golden-window are the render tests' comparisons, headless and in a window (their tolerances
// and the measurements behind them: common/framework/image.hpp). Prints PSNR and the failing pixels.
#include <cmath>
#include <cstdio>
#include <string>

#include "common/framework/args.hpp"
#include "common/framework/image.hpp"

static int usage() {
    std::fprintf(stderr,
                 "usage: imgdiff EXPECTED.png ACTUAL.png [--tolerance N (0-255, default 8)]\n"
                 "               [--max-fail F (fraction of pixels, default 0.001) | --max-pixels N]\n"
                 "               [--golden (tolerance %d, %zu pixels) | --golden-window (%d, %zu)] [--diff OUT.png]\n",
                 ogl::kGoldenTolerance, ogl::kGoldenMaxFailing, ogl::kGoldenWindowTolerance,
                 ogl::kGoldenWindowMaxFailing);
    return 2;
}

int main(int argc, char** argv) {
    std::string files[2], diffPath;
    int nFiles = 0;
    double tolerance = 8, maxFail = 0.001, maxPixels = -1;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        bool hasValue = i + 1 < argc;
        if (a == "--tolerance" && hasValue) {
            if (!ogl::parseNumber(argv[++i], tolerance) || tolerance < 0 || tolerance > 255) return usage();
        } else if (a == "--max-fail" && hasValue) {
            if (!ogl::parseNumber(argv[++i], maxFail) || maxFail < 0 || maxFail > 1) return usage();
        } else if (a == "--max-pixels" && hasValue) {
            if (!ogl::parseNumber(argv[++i], maxPixels) || maxPixels < 0) return usage();
        } else if (a == "--golden" || a == "--golden-window") {
            bool window = a == "--golden-window";
            tolerance = window ? ogl::kGoldenWindowTolerance : ogl::kGoldenTolerance;
            maxPixels = double(window ? ogl::kGoldenWindowMaxFailing : ogl::kGoldenMaxFailing);
        } else if (a == "--diff" && hasValue) {
            diffPath = argv[++i];
        } else if (a.rfind("--", 0) != 0 && nFiles < 2) {
            files[nFiles++] = a;
        } else {
            return usage();
        }
    }
    if (nFiles != 2) return usage();
    ogl::Image expected, actual;
    std::string error;
    if (!ogl::readPNG(files[0], expected, error) || !ogl::readPNG(files[1], actual, error)) {
        std::fprintf(stderr, "imgdiff: %s\n", error.c_str());
        return 2;
    }
    ogl::Image diff;
    ogl::ImageDiff d = ogl::compareImages(expected, actual, int(tolerance), diffPath.empty() ? nullptr : &diff);
    if (!d.sameSize) {
        std::printf("imgdiff: FAIL size %dx%d vs %dx%d\n", expected.width, expected.height, actual.width,
                    actual.height);
        return 1;
    }
    if (!diffPath.empty() && !ogl::writePNG(diffPath, diff, error)) std::fprintf(stderr, "imgdiff: %s\n", error.c_str());
    bool pass = maxPixels >= 0 ? double(d.failing) <= maxPixels : d.failFraction() <= maxFail;
    std::printf("imgdiff: %s psnr %s dB, %zu of %zu pixels (%.4f%%) over %g/255, max diff %d%s%s\n",
                pass ? "PASS" : "FAIL", std::isinf(d.psnr) ? "inf" : std::to_string(d.psnr).c_str(), d.failing,
                d.pixels, 100.0 * d.failFraction(), tolerance, d.maxChannelDiff,
                diffPath.empty() ? "" : ", diff ", diffPath.c_str());
    return pass ? 0 : 1;
}
