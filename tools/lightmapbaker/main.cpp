// lightmapbaker: bakes lesson 15's lightmap.DDS from room.obj's atlas UVs (DESIGN §5).
//   lightmapbaker --obj room.obj --out lightmap.DDS [--size N] [--samples N] [--seed S] [--threads N]
//                 [--dilate N] [--png preview.png]
// The same bytes for the same flags: every texel has its own random stream, whatever the thread count.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>

#include "bake.hpp"
#include "common/framework/args.hpp"
#include "common/framework/image.hpp"
#include "tools/assetgen/writers.hpp"

namespace {

const char* kUsage =
    "usage: lightmapbaker --obj FILE.obj --out FILE.DDS [--size N] [--samples N] [--seed S] [--threads N]\n"
    "                     [--dilate N] [--png PREVIEW.png]\n"
    "  --size N     texels a side, a power of two 16..4096 (1024)\n"
    "  --samples N  samples per texel, 2..4096: AO, sun and lamp rays each (32)\n"
    "  --seed S     random seed (1)\n"
    "  --threads N  worker threads, 1..64 (2); the result does not depend on it\n"
    "  --dilate N   texels the charts are grown into the empty space, 0..64 (8)\n"
    "  --png FILE   also write the dilated level 0 as PNG\n";

int fail(const std::string& message) {
    std::fprintf(stderr, "lightmapbaker: %s\n", message.c_str());
    return 1;
}

bool intFlag(const std::string& flag, const std::string& text, long long lo, long long hi, long long& out,
             std::string& error) {
    if (!ogl::parseInt(text, out) || out < lo || out > hi) {
        error = flag + " must be a whole number in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" +
                text + "'";
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    lightmap::Settings settings;
    std::string objPath, outPath, pngPath, error;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (a != "--obj" && a != "--out" && a != "--png" && a != "--size" && a != "--samples" && a != "--seed" &&
            a != "--threads" && a != "--dilate")
            return fail("unknown argument '" + a + "' (--help lists the flags)");
        if (i + 1 >= argc) return fail(a + " needs a value");
        const std::string v = argv[++i];
        long long n = 0;
        if (a == "--obj") objPath = v;
        else if (a == "--out") outPath = v;
        else if (a == "--png") pngPath = v;
        else if (a == "--size") {
            if (!intFlag(a, v, 16, 4096, n, error) || (n & (n - 1)))
                return fail(error.empty() ? "--size must be a power of two, got '" + v + "'" : error);
            settings.size = int(n);
        } else if (a == "--samples") {
            if (!intFlag(a, v, 2, 4096, n, error)) return fail(error);
            settings.samples = int(n);
        } else if (a == "--seed") {
            if (!intFlag(a, v, 0, 4294967295ll, n, error)) return fail(error);
            settings.seed = uint32_t(n);
        } else if (a == "--threads") {
            if (!intFlag(a, v, 1, 64, n, error)) return fail(error);
            settings.threads = int(n);
        } else if (a == "--dilate") {
            if (!intFlag(a, v, 0, 64, n, error)) return fail(error);
            settings.dilation = int(n);
        }
    }
    if (objPath.empty() || outPath.empty()) return fail("--obj and --out are required (--help lists the flags)");

    lightmap::Mesh mesh;
    if (!lightmap::loadMesh(objPath, mesh, error)) return fail(error);
    std::printf("lightmapbaker: %s: %zu triangles; baking %dx%d, %d samples, %d threads, seed %u\n", objPath.c_str(),
                mesh.triangleCount(), settings.size, settings.size, settings.samples, settings.threads, settings.seed);
    std::fflush(stdout);

    const auto start = std::chrono::steady_clock::now();
    std::atomic<int> printed{0};  // quarters reported so far
    lightmap::Lightmap map = lightmap::bake(mesh, settings, [&](int done, int total) {
        int quarter = done * 4 / total, seen = printed.load();
        while (quarter > seen && !printed.compare_exchange_weak(seen, quarter)) {
        }
        if (quarter > seen) {
            std::printf("lightmapbaker: %d%% (%d of %d rows)\n", quarter * 25, done, total);
            std::fflush(stdout);
        }
    });
    if (map.covered == 0) return fail(objPath + ": no triangle covers a texel (are its UVs in [0,1]?)");

    uint32_t mips = 0;
    const std::vector<uint8_t> dds = lightmap::encodeLightmapDDS(map, &mips);
    if (!assetgen::writeFileAtomic(outPath, dds.data(), dds.size(), error)) return fail(error);
    if (!pngPath.empty()) {
        ogl::Image preview = ogl::imageFromRGBA(map.size, map.size, lightmap::displayRGBA(map));
        if (!ogl::writePNG(pngPath, preview, error)) return fail(error);
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("lightmapbaker: %zu texels lit in %.2f s (%.2f s in all); noise %.2f/255 (RMS standard error of a "
                "texel's display value, from two independent half-sample bakes)\n",
                map.covered, map.seconds, total, map.noise);
    std::printf("lightmapbaker: wrote %s (DXT1, %dx%d, %u mips)\n", outPath.c_str(), map.size, map.size, mips);
    return 0;
}
