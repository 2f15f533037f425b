// Lesson 16's going-further shadows against the truth: tools/shadowtruth ray-traces, for every
// pixel, whether the point it shows sees the light, and counts the lit-facing pixels where the
// lesson's shadow test (--show-visibility) says otherwise. On the field (1 km across) the fixed
// box of light has texels over a metre wide; a bigger map and cascades must bring the count down,
// and cascades must keep a near and a far pole's shadows where one fixed box loses them.
#include <gtest/gtest.h>

#include <string>

#include "common/objloader.hpp"
#include "lesson_runner.hpp"
#include "tools/assetgen/room_thickwalls.hpp"
#include "tools/shadowtruth/truth.hpp"

namespace {

const char* kLesson = "tutorial16_shadowmaps";
const int W = 512, H = 384;

// The truth's verdict on the lesson's picture with `flags`, from `camera`, on the field.
shadowtruth::Result mismatch(const std::string& camera, const std::string& flags, glm::vec2 lo = glm::vec2(1),
                             glm::vec2 hi = glm::vec2(-1)) {
    LessonRun run = renderLesson(kLesson, "egl", "--scene field --show-visibility --camera " + camera + " " + flags);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    shadowtruth::Setup setup;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> normals;
    const std::string obj = std::string(OGL_BUILD_DIR) + "/tutorial16_shadowmaps/shadow_field.obj";
    EXPECT_TRUE(loadOBJ(obj.c_str(), setup.corners, uvs, normals));
    setup.width = W, setup.height = H;
    EXPECT_TRUE(shadowtruth::cameraFor(camera, W, H, 1000.0f, setup.view, setup.projection));
    setup.regionLo = lo, setup.regionHi = hi;
    if (run.image.width != W) return {};
    return shadowtruth::compare(setup, run.image);
}

// Where pole i's shadow falls on the ground: from its foot, 1.03 times its height along the
// light's direction (-0.25, -1 per metre of height), with a margin.
void poleShadow(int i, glm::vec2& lo, glm::vec2& hi) {
    const assetgen::RoomBox& pole = assetgen::kFieldBoxes[size_t(1 + i)];
    const float height = pole.max[1] - pole.min[1];
    lo = {pole.min[0] - 0.25f * height - 0.3f, pole.min[2] - height - 0.3f};
    hi = {pole.max[0] + 0.3f, pole.max[2] + 0.3f};
}

}  // namespace

TEST(Tutorial16Truth, HardShadowsDisagreeLessAsTheMapGrowsAndAsCascadesAreAdded) {
    const std::string camera = "20,15,20,200,-20";  // across the field: poles and boxes 20-150 m away
    shadowtruth::Result fixed = mismatch(camera, "--filter hard");
    shadowtruth::Result big = mismatch(camera, "--filter hard --shadow-size 4096");
    shadowtruth::Result two = mismatch(camera, "--filter hard --cascades 2");
    shadowtruth::Result four = mismatch(camera, "--filter hard --cascades 4");
    ASSERT_GT(fixed.truthShadowed, 300u) << "the view holds shadows to get right";
    EXPECT_EQ(fixed.counted, four.counted) << "the same pixels compared";
    EXPECT_LT(big.mismatch(), 0.5 * fixed.mismatch()) << "16 times the texels";
    EXPECT_LT(two.mismatch(), 0.5 * fixed.mismatch());
    EXPECT_LT(four.mismatch(), two.mismatch());
    EXPECT_LT(four.disagreeing, fixed.truthShadowed / 10) << "4 cascades get 9 in 10 shadowed pixels right";
}

TEST(Tutorial16Truth, CascadesShadowANearAndAFarPoleWhichTheFixedBoxLoses) {
    struct View {
        int pole;
        const char* camera;  // about 10 m from the near pole, 125 m from the far one
    };
    for (View v : {View{1, "-2,8,8,180,-30"}, View{4, "15,40,5,180,-20"}}) {
        glm::vec2 lo, hi;
        poleShadow(v.pole, lo, hi);
        shadowtruth::Result cascades = mismatch(v.camera, "--filter hard --cascades 4", lo, hi);
        shadowtruth::Result fixed = mismatch(v.camera, "--filter hard", lo, hi);
        ASSERT_GT(cascades.truthShadowed, 40u) << "pole " << v.pole << "'s shadow is in view";
        const double withCascades = double(cascades.disagreeing) / double(cascades.truthShadowed);
        const double withFixed = double(fixed.disagreeing) / double(fixed.truthShadowed);
        EXPECT_LT(withCascades, 0.1) << "pole " << v.pole;
        // The near pole (0.4 m) is thinner than a texel of the fixed box and is lost; the far one
        // (2.4 m) is two texels wide, and blocky.
        EXPECT_GT(withFixed, 0.15) << "pole " << v.pole;
        EXPECT_GT(withFixed, 4 * withCascades) << "pole " << v.pole;
    }
}
