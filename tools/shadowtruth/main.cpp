// shadowtruth: how often lesson 16's shadows disagree with ray-traced ones (truth.hpp).
//   shadowtruth --obj SCENE.obj --camera POSE --visibility VIS.png [--far F] [--light-dir X,Y,Z]
//               [--light-pos X,Y,Z] [--penumbra DEGREES] [--region X0,Z0,X1,Z1] [--mask OUT.png]
// VIS.png is lesson 16's picture with --show-visibility, taken with the same --camera.
#include <cstdio>
#include <vector>
#include <string>

#include "common/framework/args.hpp"
#include "common/framework/image.hpp"
#include "common/objloader.hpp"
#include "truth.hpp"

namespace {

const char* kUsage =
    "usage: shadowtruth --obj SCENE.obj --camera X,Y,Z,YAW,PITCH --visibility VIS.png [--far F]\n"
    "                   [--light-dir X,Y,Z | --light-pos X,Y,Z] [--penumbra DEGREES] [--region X0,Z0,X1,Z1]\n"
    "                   [--mask OUT.png]\n"
    "  --far F          the camera's far plane: 100 for lesson 16's room (default), 1000 for its field\n"
    "  --light-dir      towards the directional light (0.5,2,2, lesson 16's)\n"
    "  --light-pos      a point light there instead (lesson 16's --light point, --lamp-pos)\n"
    "  --penumbra D     leave out points a light D degrees in radius would shadow in part (0: none)\n"
    "  --region         count only points with x in [X0,X1] and z in [Z0,Z1]\n"
    "  --mask OUT.png   the truth: white lit, dark grey shadowed, grey penumbra, red where VIS disagrees\n";

int fail(const std::string& message) {
    std::fprintf(stderr, "shadowtruth: %s\n", message.c_str());
    return 1;
}

// n comma-separated numbers.
bool numbers(const std::string& text, int n, float* out) {
    std::vector<double> v;
    if (!ogl::parseNumberList(text, v, size_t(n))) return false;
    for (int i = 0; i < n; ++i) out[i] = float(v[size_t(i)]);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::string obj, pose, visibilityPath, maskPath;
    float farPlane = 100.0f;
    shadowtruth::Setup setup;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf("%s", kUsage);
            return 0;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "%s", kUsage);
            return 2;
        }
        std::string v = argv[++i];
        float xyz[4];
        if (a == "--obj") {
            obj = v;
        } else if (a == "--camera") {
            pose = v;
        } else if (a == "--visibility") {
            visibilityPath = v;
        } else if (a == "--mask") {
            maskPath = v;
        } else if (a == "--far" && numbers(v, 1, xyz) && xyz[0] > 0.2f) {
            farPlane = xyz[0];
        } else if (a == "--light-dir" && numbers(v, 3, xyz) && (xyz[0] != 0 || xyz[1] != 0 || xyz[2] != 0)) {
            setup.lightInvDir = {xyz[0], xyz[1], xyz[2]};
        } else if (a == "--light-pos" && numbers(v, 3, xyz)) {
            setup.pointLight = true, setup.lightPos = {xyz[0], xyz[1], xyz[2]};
        } else if (a == "--penumbra" && numbers(v, 1, xyz) && xyz[0] >= 0 && xyz[0] < 45) {
            setup.penumbraDegrees = xyz[0];
        } else if (a == "--region" && numbers(v, 4, xyz) && xyz[0] <= xyz[2] && xyz[1] <= xyz[3]) {
            setup.regionLo = {xyz[0], xyz[1]}, setup.regionHi = {xyz[2], xyz[3]};
        } else {
            std::fprintf(stderr, "shadowtruth: bad option %s %s\n%s", a.c_str(), v.c_str(), kUsage);
            return 2;
        }
    }
    if (obj.empty() || pose.empty() || visibilityPath.empty()) {
        std::fprintf(stderr, "%s", kUsage);
        return 2;
    }
    std::string error;
    ogl::Image visibility;
    if (!ogl::readPNG(visibilityPath, visibility, error)) return fail(error);
    setup.width = visibility.width, setup.height = visibility.height;
    if (!shadowtruth::cameraFor(pose, setup.width, setup.height, farPlane, setup.view, setup.projection))
        return fail("bad --camera '" + pose + "' (x,y,z,yaw,pitch)");
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> normals;
    if (!loadOBJ(obj.c_str(), setup.corners, uvs, normals)) return fail("cannot load " + obj);
    ogl::Image mask;
    shadowtruth::Result r = shadowtruth::compare(setup, visibility, maskPath.empty() ? nullptr : &mask);
    if (!maskPath.empty() && !ogl::writePNG(maskPath, mask, error)) return fail(error);
    std::printf("shadowtruth: mismatch %.6f (%zu of %zu lit-facing pixels; the truth shadows %zu; left out: %zu "
                "edge, %zu penumbra)\n",
                r.mismatch(), r.disagreeing, r.counted, r.truthShadowed, r.edges, r.penumbra);
    return 0;
}
