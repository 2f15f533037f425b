// Lesson 16 from first principles. The room's boxes (tools/assetgen/room_thickwalls.hpp), the
// light and the camera say which floor points a pillar shadows and which are open; rendered,
// the shadowed point must be darker than an open one nearby under every filter and both lights,
// by the darkness the shader promises, and alike without shadows. The simple variant's acne
// shows as dark speckles on open floor; the bias (or culling front faces) removes them.
// These run on egl only: render.tutorial16_shadowmaps*.egl_vs_osmesa holds osmesa to the same
// pictures for every filter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>

#include "common/controls.hpp"
#include "tutorial16_shadowmaps/shadowbias.hpp"
#include "lesson_runner.hpp"
#include "tools/assetgen/room_thickwalls.hpp"

namespace {

const int W = 512, H = 384;
const char* kLesson = "tutorial16_shadowmaps";
// Above the room's open side (+x), looking across it: the shadows fall sideways in the picture.
const std::string kCamera = "11,7,3,-110,-32";
// tutorial16's light: the directional light's direction towards it, the spot light's position.
const glm::vec3 kLightInvDir(0.5f, 2, 2), kLightPos(5, 20, 20);
const float kFloorY = assetgen::kRoomFloorY;

// Whether the segment o + t*d, t in (0, tMax], passes through box b (slab test).
bool hits(glm::vec3 o, glm::vec3 d, float tMax, const assetgen::RoomBox& b) {
    float t0 = 1e-4f, t1 = tMax;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0f) {
            if (o[k] < b.min[k] || o[k] > b.max[k]) return false;
            continue;
        }
        float a = (b.min[k] - o[k]) / d[k], c = (b.max[k] - o[k]) / d[k];
        t0 = std::max(t0, std::min(a, c));
        t1 = std::min(t1, std::max(a, c));
        if (t0 > t1) return false;
    }
    return true;
}

bool blocked(glm::vec3 from, glm::vec3 d, float tMax) {
    for (const assetgen::RoomBox& b : assetgen::kRoomBoxes)
        if (hits(from, d, tMax, b)) return true;
    return false;
}

bool inShadow(glm::vec3 p, bool spot) {
    glm::vec3 o = p + glm::vec3(0, 1e-3f, 0);  // just above the floor's top, out of its slab
    return spot ? blocked(o, kLightPos - o, 1.0f) : blocked(o, kLightInvDir, std::numeric_limits<float>::infinity());
}

// The camera the lesson gets from --camera, on a 512x384 framebuffer.
struct Camera {
    glm::vec3 position;
    glm::mat4 vp;
    Camera() {
        ogl::Controls c;
        c.setPose(kCamera);
        ogl::InputState in;
        in.width = W, in.height = H;
        c.update(in);
        position = c.position;
        vp = c.projectionMatrix() * c.viewMatrix();
    }
    glm::vec2 toPixel(glm::vec3 p) const {  // window pixel, y down
        glm::vec4 clip = vp * glm::vec4(p, 1.0f);
        glm::vec3 ndc = glm::vec3(clip) / clip.w;
        return {(ndc.x + 1.0f) * 0.5f * W, (1.0f - ndc.y) * 0.5f * H};
    }
    bool sees(glm::vec3 p) const {
        glm::vec2 px = toPixel(p);
        glm::vec3 o = p + glm::vec3(0, 1e-3f, 0);
        return px.x > 4 && px.x < W - 4 && px.y > 4 && px.y < H - 4 && !blocked(o, position - o, 1.0f);
    }
};

// Every point of the floor within `margin` (in x and z) of p is shadowed (or every one lit), and
// the camera sees p.
bool uniformly(glm::vec3 p, bool spot, bool shadowed, float margin, const Camera& cam) {
    for (float dx : {-margin, 0.0f, margin})
        for (float dz : {-margin, 0.0f, margin})
            if (inShadow(p + glm::vec3(dx, 0, dz), spot) != shadowed) return false;
    return cam.sees(p);
}

// Deep in the first pillar's shadow: its centre, carried along the light's rays to the floor.
glm::vec3 pillarShadowPoint(bool spot) {
    const assetgen::RoomBox& pillar = assetgen::kRoomBoxes[3];
    glm::vec3 c((pillar.min[0] + pillar.max[0]) / 2, (pillar.min[1] + pillar.max[1]) / 2,
                (pillar.min[2] + pillar.max[2]) / 2);
    glm::vec3 d = spot ? c - kLightPos : -kLightInvDir;  // away from the light
    return c + d * ((kFloorY - c.y) / d.y);
}

// The open floor point nearest to p (on a 0.1 grid), lit with a margin.
glm::vec3 nearestLitPoint(glm::vec3 p, bool spot, const Camera& cam) {
    glm::vec3 best(0);
    float bestDistance = 1e9f;
    for (float x = -7.0f; x <= 7.0f; x += 0.1f)
        for (float z = -7.0f; z <= 7.0f; z += 0.1f) {
            glm::vec3 q(x, kFloorY, z);
            float d = glm::length(q - p);
            if (d < bestDistance && uniformly(q, spot, false, 0.3f, cam)) best = q, bestDistance = d;
        }
    return best;
}

double luma(const uint8_t* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; }

// Mean luma of the 3x3 pixels around a pixel position.
double lumaAround(const ogl::Image& img, glm::vec2 px) {
    double sum = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) sum += luma(img.at(int(px.x) + dx, int(px.y) + dy));
    return sum / 9;
}

// cosTheta of the floor (normal +y) for each light at p.
float floorCosTheta(glm::vec3 p, bool spot) { return glm::normalize(spot ? kLightPos - p : kLightInvDir).y; }

LessonRun render(const std::string& flags) {
    return renderLesson(kLesson, "egl", "--camera " + kCamera + " " + flags);
}

const char* lightFlag(bool spot) { return spot ? "--light spot" : "--light directional"; }

class ShadowFilter : public ::testing::TestWithParam<std::tuple<bool, std::string>> {};

}  // namespace

TEST_P(ShadowFilter, PillarsShadowIsDarkerThanOpenFloorByTheShadersDarkness) {
    const bool spot = std::get<0>(GetParam());
    const std::string filter = std::get<1>(GetParam());
    Camera cam;
    glm::vec3 dark = pillarShadowPoint(spot);
    ASSERT_TRUE(uniformly(dark, spot, true, 0.15f, cam)) << "the geometry puts the point in shadow, in view";
    glm::vec3 open = nearestLitPoint(dark, spot, cam);
    ASSERT_LT(glm::length(open - dark), 2.0f);
    LessonRun run = render(std::string(lightFlag(spot)) + " --filter " + filter);
    LessonRun off = render(std::string(lightFlag(spot)) + " --shadows off");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    ASSERT_EQ(off.exitCode, 0) << off.output;
    glm::vec2 darkPx = cam.toPixel(dark), openPx = cam.toPixel(open);
    double shadowed = lumaAround(run.image, darkPx), lit = lumaAround(run.image, openPx);
    EXPECT_LT(shadowed, 0.6 * lit) << "shadow at " << darkPx.x << "," << darkPx.y << ", lit at " << openPx.x << ","
                                   << openPx.y;
    // Full shadow keeps the ambient 0.1 and 0.2 of the light, whatever the filter (the text's 4 x 0.2,
    // shared out over every filter's samples); no specular reaches the camera from here.
    float c = floorCosTheta(dark, spot);
    double expected = (0.1 + 0.2 * c) / (0.1 + c);
    EXPECT_NEAR(shadowed / lumaAround(off.image, darkPx), expected, 0.03);
    EXPECT_NEAR(lit / lumaAround(off.image, openPx), 1.0, 0.02) << "open floor is fully lit";
}

INSTANTIATE_TEST_SUITE_P(Tutorial16, ShadowFilter,
                         ::testing::Combine(::testing::Values(false, true),
                                            ::testing::Values("hard", "pcf", "poisson4", "poisson16", "stratified", "esm")),
                         [](const auto& info) {
                             return std::string(std::get<0>(info.param) ? "Spot" : "Directional") + "_" +
                                    std::get<1>(info.param);
                         });

TEST(Tutorial16Shadows, WithoutShadowsTheShadowedAndOpenPointsLookAlike) {
    Camera cam;
    for (bool spot : {false, true}) {
        glm::vec3 dark = pillarShadowPoint(spot), open = nearestLitPoint(dark, spot, cam);
        LessonRun off = render(std::string(lightFlag(spot)) + " --shadows off");
        ASSERT_EQ(off.exitCode, 0) << off.output;
        double a = lumaAround(off.image, cam.toPixel(dark)), b = lumaAround(off.image, cam.toPixel(open));
        EXPECT_NEAR(a / b, 1.0, 0.05) << (spot ? "spot" : "directional");
    }
}

namespace {

// Where --show-visibility --filter hard (one comparison: white lit, 0.2 grey in shadow) has a shadow
// edge: the scene's pixels, lit or shadowed, with a 4-neighbour of the other kind (the clear colour
// is neither); and every pixel within `radius` of one (a square around it).
std::vector<bool> nearShadowEdges(const ogl::Image& visibility, int radius) {
    auto kind = [&](int x, int y) {  // 0 clear colour, 1 lit, 2 shadowed
        const uint8_t* p = visibility.at(x, y);
        return p[0] == 0 && p[1] == 0 && p[2] == 102 ? 0 : luma(p) > 153 ? 1 : 2;
    };
    std::vector<bool> near(size_t(W) * H, false);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const int k = kind(x, y);
            bool edge = false;
            for (glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(0, 1)}) {
                if (x + d.x >= W || y + d.y >= H) continue;
                const int o = kind(x + d.x, y + d.y);
                edge = edge || (k != 0 && o != 0 && o != k);
            }
            if (!edge) continue;  // the pair (x, y), its neighbour: both within 1 of the other
            for (int v = std::max(0, y - radius); v <= std::min(H - 1, y + 1 + radius); ++v)
                for (int u = std::max(0, x - radius); u <= std::min(W - 1, x + 1 + radius); ++u)
                    near[size_t(v) * W + size_t(u)] = true;
        }
    return near;
}

// The pixels where a and b differ by more than 2/255 in a channel: how many, and how many of
// them are not `near`.
void differences(const ogl::Image& a, const ogl::Image& b, const std::vector<bool>& near, size_t& differ,
                 size_t& away) {
    differ = away = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const uint8_t *p = a.at(x, y), *q = b.at(x, y);
            bool d = false;
            for (int k = 0; k < 3; ++k) d = d || std::abs(int(p[k]) - int(q[k])) > 2;
            differ += d, away += d && !near[size_t(y) * W + size_t(x)];
        }
}

}  // namespace

// Where 4 samples agree the other 12 would too, so --early-bail changes a pixel only on a shadow
// edge: within 3 px of one in the hard shadows at the same pose (measured: within 1 px, for
// each filter). Those edges' surroundings are a small part of the picture (4.0 %), and the flag
// does change some pixels there: stratified takes 16 samples on edges instead of 4, poisson16
// 16 where the first 4 disagree, and 4 where they agree but the 12 others would not quite.
TEST(Tutorial16Shadows, EarlyBailingChangesSomePixelsAndOnlyOnShadowEdges) {
    LessonRun hard = render("--filter hard --show-visibility");
    ASSERT_EQ(hard.exitCode, 0) << hard.output;
    const std::vector<bool> near = nearShadowEdges(hard.image, 3);
    const size_t nearCount = size_t(std::count(near.begin(), near.end(), true));
    EXPECT_GT(nearCount, size_t(W) * H / 100) << "the picture has shadow edges";  // 7847 px
    EXPECT_LT(nearCount, size_t(W) * H / 20) << "and they are a small part of it";
    // Pixels that differ by more than 2/255, measured: poisson16 90, stratified 846.
    for (auto [filter, atLeast] : {std::pair<const char*, size_t>{"poisson16", 40}, {"stratified", 400}}) {
        LessonRun all = render(std::string("--filter ") + filter);
        LessonRun bail = render(std::string("--filter ") + filter + " --early-bail");
        ASSERT_EQ(all.exitCode, 0) << all.output;
        ASSERT_EQ(bail.exitCode, 0) << bail.output;
        size_t differ = 0, away = 0;
        differences(all.image, bail.image, near, differ, away);
            EXPECT_GT(differ, atLeast) << filter << ": the flag changes the edges";
        EXPECT_EQ(away, 0u) << filter << ": of " << differ << " changed pixels, these are off the shadow edges";
    }
}

namespace {

// The room's surface the camera sees through pixel (x, y) (its centre): the point and the outward
// normal of the nearest box face; false where the ray meets no box.
bool surfaceAt(const Camera& cam, int x, int y, glm::vec3& point, glm::vec3& normal) {
    glm::vec4 far = glm::inverse(cam.vp) * glm::vec4((x + 0.5f) / W * 2 - 1, 1 - (y + 0.5f) / H * 2, 1, 1);
    const glm::vec3 o = cam.position, d = glm::normalize(glm::vec3(far) / far.w - o);
    float best = std::numeric_limits<float>::infinity();
    for (const assetgen::RoomBox& b : assetgen::kRoomBoxes) {
        float t0 = 0, t1 = best;
        int axis = -1;  // the axis of the face the ray enters by
        for (int k = 0; k < 3 && t0 <= t1; ++k) {
            if (d[k] == 0) {
                if (o[k] < b.min[k] || o[k] > b.max[k]) t0 = t1 + 1;
                continue;
            }
            float a = (b.min[k] - o[k]) / d[k], c = (b.max[k] - o[k]) / d[k];
            if (std::min(a, c) > t0) t0 = std::min(a, c), axis = k;
            t1 = std::min(t1, std::max(a, c));
        }
        if (t0 > t1 || axis < 0) continue;
        best = t0, point = o + t0 * d, normal = glm::vec3(0), normal[axis] = d[axis] > 0 ? -1.0f : 1.0f;
    }
    return std::isfinite(best);
}

// Whether the directional light reaches every point of the face within `margin` of p (along it).
bool litAround(glm::vec3 p, glm::vec3 n, float margin) {
    const glm::vec3 u = n.x != 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), v = glm::cross(n, u);
    for (float a : {-margin, 0.0f, margin})
        for (float b : {-margin, 0.0f, margin})
            if (blocked(p + a * u + b * v + 1e-3f * n, kLightInvDir, std::numeric_limits<float>::infinity()))
                return false;
    return true;
}

}  // namespace

// --bias fixed against --bias slope, with --cull back: the map holds the lit faces themselves, so
// the bias alone keeps them out of their own shadow. The floor (cosθ 0.70) gets 0.005 from one and
// 0.00515 from the other: both clean. The +x faces, which the light grazes (cosθ 0.17), err by
// 5.6 times a texel's depth step: fixed's 0.005 leaves them speckled, slope's 0.01 cures them.
// Read on surfaces the light reaches (by the room's geometry, 5 cm from any shadow) through
// --show-visibility: a speck is visibility below 250/255.
TEST(Tutorial16Shadows, SlopeScaledBiasCuresTheAcneTheFixedOneLeavesWhereTheLightGrazes) {
    const glm::vec3 l = glm::normalize(kLightInvDir);
    ASSERT_NEAR(ogl::slopeScaledBias(l.y), 0.00515f, 1e-4f) << "the floor's";
    ASSERT_EQ(ogl::slopeScaledBias(l.x), 0.01f) << "the +x faces': the largest";
    Camera cam;
    struct Specks {
        size_t floor = 0, floorSpecks = 0, grazed = 0, grazedSpecks = 0;
    };
    auto specks = [&](const char* bias) {
        LessonRun run = render(std::string("--show-visibility --cull back --bias ") + bias);
        EXPECT_EQ(run.exitCode, 0) << run.output;
        Specks s;
        if (run.exitCode != 0) return s;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                glm::vec3 p(0), n(0);
                if (!surfaceAt(cam, x, y, p, n) || !litAround(p, n, 0.05f)) continue;
                const bool speck = run.image.at(x, y)[0] < 250;
                if (n == glm::vec3(0, 1, 0)) s.floor++, s.floorSpecks += speck;
                if (n == glm::vec3(1, 0, 0)) s.grazed++, s.grazedSpecks += speck;
            }
        return s;
    };
    const Specks fixed = specks("fixed"), slope = specks("slope");
    // Measured: 98603 px of lit floor, 6 specks with either; 32928 px of lit +x faces, 25929
    // specks with fixed, 0 with slope.
    ASSERT_GT(fixed.floor, 50000u);
    ASSERT_GT(fixed.grazed, 20000u);
    EXPECT_LT(fixed.floorSpecks, fixed.floor / 200) << "fixed: the floor clean";
    EXPECT_LT(slope.floorSpecks, slope.floor / 200) << "slope: the floor clean";
    EXPECT_GT(fixed.grazedSpecks, fixed.grazed / 3) << "fixed: acne where the light grazes";
    EXPECT_LT(slope.grazedSpecks, slope.grazed / 200) << "slope: none there";
}

namespace {

// The pixels of an open floor square of side 1.5 (lit with a margin by the directional light),
// the one nearest the middle of the picture.
std::vector<glm::ivec2> openFloorPatch(const Camera& cam) {
    glm::vec3 best(0);
    float bestDistance = 1e9f;
    const glm::vec2 middle(W / 2.0f, H / 2.0f);
    for (float x = -6.0f; x <= 6.0f; x += 0.25f)
        for (float z = -6.0f; z <= 6.0f; z += 0.25f) {
            glm::vec3 c(x, kFloorY, z);
            bool open = true;
            for (float dx = -1.0f; dx <= 1.0f && open; dx += 0.25f)  // the square and 0.25 around it
                for (float dz = -1.0f; dz <= 1.0f && open; dz += 0.25f)
                    open = uniformly(c + glm::vec3(dx, 0, dz), false, false, 0.0f, cam);
            float d = glm::length(cam.toPixel(c) - middle);
            if (open && d < bestDistance) best = c, bestDistance = d;
        }
    std::vector<glm::ivec2> pixels;
    std::map<std::pair<int, int>, bool> seen;
    for (float dx = -0.75f; dx <= 0.75f; dx += 0.01f)
        for (float dz = -0.75f; dz <= 0.75f; dz += 0.01f) {
            glm::vec2 px = cam.toPixel(best + glm::vec3(dx, 0, dz));
            std::pair<int, int> key(int(px.x), int(px.y));
            if (!seen[key]) pixels.push_back({key.first, key.second}), seen[key] = true;
        }
    return pixels;
}

// The fraction of the patch's pixels clearly darker than the same pixel without shadows.
double darkFraction(const std::string& flags, const std::vector<glm::ivec2>& patch, const ogl::Image& unshadowed) {
    LessonRun run = render(flags);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    if (run.exitCode != 0) return -1;
    size_t dark = 0;
    for (glm::ivec2 p : patch) dark += luma(run.image.at(p.x, p.y)) < 0.8 * luma(unshadowed.at(p.x, p.y));
    return double(dark) / double(patch.size());
}

}  // namespace

TEST(Tutorial16Shadows, SimpleVariantShowsAcneWhichTheBiasAndCullingRemove) {
    Camera cam;
    std::vector<glm::ivec2> patch = openFloorPatch(cam);
    ASSERT_GT(patch.size(), 500u);
    LessonRun off = render("--shadows off");
    ASSERT_EQ(off.exitCode, 0) << off.output;
    // The simple variant's shading is the full one's with visibility 1 when nothing is shadowed.
    EXPECT_GT(darkFraction("--variant simple", patch, off.image), 0.2) << "the first try: acne";
    EXPECT_GT(darkFraction("--bias none --cull back", patch, off.image), 0.2) << "no bias, lit faces in the map";
    EXPECT_LT(darkFraction("--bias slope --cull back", patch, off.image), 0.005) << "the slope-scaled bias cures it";
    EXPECT_LT(darkFraction("--bias fixed --cull back", patch, off.image), 0.005) << "so does 0.005 on the floor";
    EXPECT_LT(darkFraction("--bias none --cull front", patch, off.image), 0.005) << "and the map of back faces";
}

namespace {
// The names of the passes in each "stats: frame N: a 1/2 ms, b 3/4 ms" line.
std::vector<std::vector<std::string>> passesPerFrame(const std::string& output) {
    std::vector<std::vector<std::string>> frames;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("stats: frame ", 0) != 0) continue;
        std::vector<std::string> names;
        std::istringstream entries(line.substr(line.find(": ", 7) + 2));
        for (std::string entry; std::getline(entries, entry, ',');) {
            std::istringstream words(entry);
            std::string name;
            words >> name;
            names.push_back(name);
        }
        frames.push_back(names);
    }
    return frames;
}
}  // namespace

TEST(Tutorial16Shadows, StatsShowTheShadowPassOnlyWhenThereAreShadows) {
    const std::string base =
        lessonPath(kLesson) + " --backend egl --size 128x96 --frames 3 --stats --shadow-update every-frame";
    using Names = std::vector<std::string>;
    LessonRun on = runCommand(base);
    LessonRun off = runCommand(base + " --shadows off");
    LessonRun debug = runCommand(base + " --show-shadowmap");
    for (const LessonRun* r : {&on, &off, &debug}) ASSERT_EQ(r->exitCode, 0) << r->output;
    auto frames = passesPerFrame(on.output);
    ASSERT_EQ(frames.size(), 3u) << on.output;
    for (const Names& f : frames) EXPECT_EQ(f, (Names{"shadow", "scene"}));
    frames = passesPerFrame(off.output);
    ASSERT_EQ(frames.size(), 3u) << off.output;
    for (const Names& f : frames) EXPECT_EQ(f, (Names{"scene"})) << "no depth pass at all";
    frames = passesPerFrame(debug.output);
    ASSERT_EQ(frames.size(), 3u) << debug.output;
    for (const Names& f : frames) EXPECT_EQ(f, (Names{"shadow", "scene", "debug"}));
}

TEST(Tutorial16Shadows, MalformedKnobsFailClearlyAndAMapThatIsOffIsNotShown) {
    // Knobs change while the lesson runs, so --show-shadowmap with the shadows off is no error:
    // there is no map, so nothing is shown and no debug pass runs.
    LessonRun noMap = runCommand(lessonPath(kLesson) + " --backend egl --shadows off --show-shadowmap --stats --frames 3");
    EXPECT_EQ(noMap.exitCode, 0) << noMap.output;
    for (const auto& f : passesPerFrame(noMap.output)) EXPECT_EQ(f, (std::vector<std::string>{"scene"})) << noMap.output;
    LessonRun fraction = runCommand(lessonPath(kLesson) + " --backend egl --shadow-size 1000.5");
    EXPECT_EQ(fraction.exitCode, 2);
    EXPECT_NE(fraction.output.find("whole number"), std::string::npos) << fraction.output;
    LessonRun tooBig = runCommand(lessonPath(kLesson) + " --backend egl --shadow-size 8192");
    EXPECT_EQ(tooBig.exitCode, 2) << tooBig.output;
    EXPECT_NE(tooBig.output.find("from 256 to 4096, got '8192'"), std::string::npos) << tooBig.output;
}

namespace {
// How many measured frames ran `pass`, from the --benchmark JSON line ("passes":{"shadow":{...,
// "frames":N}...}); 0 where the pass never ran.
int framesOfPass(const std::string& output, const std::string& pass) {
    if (output.find("\"" + pass + "\":{") == std::string::npos) return 0;
    return int(benchmarkPassNumber(output, pass, "frames"));
}
}  // namespace

// --shadow-update on-change (the default) draws the map only when what it holds changes: the
// room is static, so once; a knob that changes the map (the light, here at frame 6) once more;
// a moving caster every frame. The pictures are every-frame's, bit for bit: the map it keeps
// is the one every-frame would draw again. Each change alone (a later one would draw the map
// again and hide a missed earlier one), one test each so that they run side by side.
class Tutorial16OnChange : public ::testing::TestWithParam<const char*> {};

TEST_P(Tutorial16OnChange, GivesEveryFramesPictureBitForBit) {
    const std::string flags = " --camera " + kCamera + " --frames 12" + GetParam();
    LessonRun every = renderLesson(kLesson, "egl", flags + " --shadow-update every-frame");
    LessonRun onChange = renderLesson(kLesson, "egl", flags);
    ASSERT_EQ(every.exitCode, 0) << every.output;
    ASSERT_EQ(onChange.exitCode, 0) << onChange.output;
    ogl::ImageDiff d = ogl::compareImages(every.image, onChange.image, 0);
    EXPECT_TRUE(d.sameSize);
    EXPECT_EQ(d.failing, 0u) << GetParam() << ": PSNR " << d.psnr;
}

INSTANTIATE_TEST_SUITE_P(
    Changes, Tutorial16OnChange,
    ::testing::Values(" --set light=spot@6", " --set cull=back@4", " --set shadow-size=512@8",
                      " --set variant=simple@5", " --set shadows=off@3 --set shadows=on@7", " --moving on",
                      // fitted boxes follow the camera: drawn again when it moves
                      " --cascades 3 --set camera=0,0,5,180,0@6", " --light-frustum fit --set camera=2,3,6,170,-10@4",
                      " --set scene=field@5",
                      // the exponential map is filtered again with its exponent; the cube map
                      // drawn again for the lamp; each light's cascades for the camera
                      " --filter esm --set esm-exponent=30@6", " --light point --set lamp-pos=1,0,-3@6",
                      " --lights 2 --cascades 2 --set camera=1,1,5,180,0@5"));

TEST(Tutorial16Shadows, OnChangeDrawsTheMapOnlyWhenItChanges) {
    const std::string bench = lessonPath(kLesson) + " --backend egl --size 128x96 --benchmark --frames 330 --warmup 0";
    LessonRun still = runCommand(bench);
    LessonRun relit = runCommand(bench + " --set light=spot@100");
    LessonRun moving = runCommand(bench + " --moving on");
    LessonRun every = runCommand(bench + " --shadow-update every-frame");
    LessonRun cascadesStill = runCommand(bench + " --cascades 4");
    LessonRun cascadesMoved = runCommand(bench + " --cascades 4 --set camera=1,1,5,180,0@100");
    for (const LessonRun* r : {&still, &relit, &moving, &every, &cascadesStill, &cascadesMoved})
        ASSERT_EQ(r->exitCode, 0) << r->output;
    EXPECT_EQ(framesOfPass(cascadesStill.output, "shadow"), 1) << "a camera that stands still: " << cascadesStill.output;
    EXPECT_EQ(framesOfPass(cascadesMoved.output, "shadow"), 2) << cascadesMoved.output;
    EXPECT_EQ(framesOfPass(still.output, "shadow"), 1) << still.output;
    EXPECT_EQ(framesOfPass(relit.output, "shadow"), 2) << relit.output;
    EXPECT_EQ(framesOfPass(moving.output, "shadow"), 330) << moving.output;
    EXPECT_EQ(framesOfPass(every.output, "shadow"), 330) << every.output;
    EXPECT_EQ(framesOfPass(still.output, "scene"), 330) << still.output;
}

// The flying box casts: with it the floor under it (seen from above) is darker than without it,
// somewhere, and the picture moves from frame to frame.
TEST(Tutorial16Shadows, TheMovingBoxCastsAShadowThatMoves) {
    LessonRun still = renderLesson(kLesson, "egl", "--camera 0,14,0.01,180,-89 --frames 20");
    LessonRun box20 = renderLesson(kLesson, "egl", "--camera 0,14,0.01,180,-89 --frames 20 --moving on");
    LessonRun box40 = renderLesson(kLesson, "egl", "--camera 0,14,0.01,180,-89 --frames 40 --moving on");
    for (const LessonRun* r : {&still, &box20, &box40}) ASSERT_EQ(r->exitCode, 0) << r->output;
    auto darker = [&](const ogl::Image& with) {  // pixels much darker than without the box
        int n = 0;
        for (int y = 0; y < with.height; ++y)
            for (int x = 0; x < with.width; ++x) n += luma(with.at(x, y)) < 0.6 * luma(still.image.at(x, y));
        return n;
    };
    EXPECT_GT(darker(box20.image), 200) << "the box and its shadow darken the floor";
    EXPECT_GT(ogl::compareImages(box20.image, box40.image, 8).failing, 200u) << "and they move";
}

// --filter esm from first principles: its test is no longer binary. Behind a pillar's foot the
// floor lies only a little deeper than the pillar's back face, exp(c*(d - z)) is not yet small
// and light bleeds in; farther along the shadow it is dark. Hard shadows are equally dark at both
// points; a smaller exponent bleeds more. Read through --show-visibility (visibility as grey).
TEST(Tutorial16Shadows, ExponentialShadowsBleedLightNearTheOccludersFootOnly) {
    Camera cam;
    const assetgen::RoomBox& pillar = assetgen::kRoomBoxes[3];
    glm::vec3 foot((pillar.min[0] + pillar.max[0]) / 2, kFloorY, (pillar.min[2] + pillar.max[2]) / 2);
    glm::vec3 along = glm::normalize(glm::vec3(-kLightInvDir.x, 0, -kLightInvDir.z));  // away from the light
    glm::vec3 near = foot + along * 0.7f, far = foot + along * 2.6f;
    ASSERT_TRUE(uniformly(near, false, true, 0.1f, cam)) << "in shadow, in view";
    ASSERT_TRUE(uniformly(far, false, true, 0.1f, cam)) << "in shadow, in view";
    auto visibility = [&](const std::string& flags, glm::vec3 p) {
        LessonRun run = render("--show-visibility " + flags);
        EXPECT_EQ(run.exitCode, 0) << run.output;
        return run.image.width ? lumaAround(run.image, cam.toPixel(p)) / 255.0 : -1.0;
    };
    EXPECT_NEAR(visibility("--filter hard", near), 0.2, 0.01);
    EXPECT_NEAR(visibility("--filter hard", far), 0.2, 0.01);
    double esmNear = visibility("--filter esm", near), esmFar = visibility("--filter esm", far);
    double bleedNear = visibility("--filter esm --esm-exponent 20", near);
    EXPECT_GT(esmNear, esmFar + 0.05) << "light bleeds in near the foot";
    EXPECT_LT(esmFar, 0.3) << "and not far from it";
    EXPECT_GT(bleedNear, esmNear + 0.05) << "more with a smaller exponent";
}

namespace {
// A cage for the point light: six walls 5 m from the lamp at the origin and a 0.6 m cube 2 m out
// along each axis, 0.64 m off it (so that its shadow is off the face's centre, where a face drawn
// turned or mirrored would put it elsewhere), as an OBJ of closed boxes (counter-clockwise from
// outside).
std::string cageObj() {
    std::vector<std::pair<glm::vec3, glm::vec3>> boxes;
    for (int k = 0; k < 3; ++k)
        for (float s : {1.0f, -1.0f}) {
            glm::vec3 lo(-5.5f), hi(5.5f), c(0.0f);
            (s > 0 ? lo : hi)[k] = 5.0f * s;  // the wall: from 5 to 5.5 m out along the axis
            boxes.push_back({glm::min(lo, hi), glm::max(lo, hi)});
            c[k] = 2.0f * s, c[(k + 1) % 3] = 0.64f;
            boxes.push_back({c - glm::vec3(0.3f), c + glm::vec3(0.3f)});
        }
    std::ostringstream obj;
    obj << "o Cage\nvt 0.5 0.5\nvn 1 0 0\nvn -1 0 0\nvn 0 1 0\nvn 0 -1 0\nvn 0 0 1\nvn 0 0 -1\n";
    int base = 1;
    for (auto [lo, hi] : boxes) {
        for (int c = 0; c < 8; ++c)
            obj << "v " << (c & 1 ? hi : lo).x << " " << (c & 2 ? hi : lo).y << " " << (c & 4 ? hi : lo).z << "\n";
        // The faces as corner bits, counter-clockwise seen from outside, with their normal.
        const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
        for (int f = 0; f < 6; ++f) {
            auto corner = [&](int i) { return std::to_string(base + faces[f][i]) + "/1/" + std::to_string(f + 1); };
            obj << "f " << corner(0) << " " << corner(1) << " " << corner(2) << "\n";
            obj << "f " << corner(0) << " " << corner(2) << " " << corner(3) << "\n";
        }
        base += 8;
    }
    return obj.str();
}
}  // namespace

// --light point from first principles: a lamp in a closed cage with a cube on each of its six
// sides. Each cube's shadow falls on the wall behind it, along its axis, which the lamp's cube map
// sees through one face each; the wall points where the face turned or mirrored would put it are
// lit. Seen from inside the cage, off the lamp, through --show-visibility (white lit, 0.2 in full
// shadow).
TEST(Tutorial16Shadows, ThePointLightShadowsACasterOnEachOfItsSixSides) {
    const std::string dir = tempPath("cage");
    ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
    {
        std::ofstream out(dir + "/room_thickwalls.obj");
        out << cageObj();
    }
    for (int k = 0; k < 3; ++k)
        for (float s : {1.0f, -1.0f}) {
            glm::vec3 a(0.0f), p1(0.0f), p2(0.0f);
            a[k] = s, p1[(k + 1) % 3] = 1, p2[(k + 2) % 3] = 1;
            const glm::vec3 shadowed = 5.0f * a + 1.6f * p1;  // the cube's centre, carried out to the wall
            const glm::vec3 eye = 0.5f * a + 3.0f * p2, look = glm::normalize(5.0f * a - eye);
            const float yaw = glm::degrees(std::atan2(look.x, look.z)), pitch = glm::degrees(std::asin(look.y));
            std::ostringstream pose;
            pose << eye.x << "," << eye.y << "," << eye.z << "," << yaw << "," << pitch;
            LessonRun run = renderLesson(kLesson, "egl", "--assets " + dir + " --light point --lamp-pos 0,0,0 "
                                                         "--show-visibility --camera " + pose.str());
            ASSERT_EQ(run.exitCode, 0) << run.output;
            ogl::Controls c;
            ASSERT_TRUE(c.setPose(pose.str()));
            ogl::InputState in;
            in.width = W, in.height = H;
            c.update(in);
            auto pixel = [&](glm::vec3 p) {
                glm::vec4 clip = c.projectionMatrix() * c.viewMatrix() * glm::vec4(p, 1.0f);
                return glm::vec2((clip.x / clip.w + 1) * 0.5f * W, (1 - clip.y / clip.w) * 0.5f * H);
            };
            const std::string side = std::string(s > 0 ? "+" : "-") + "xyz"[k];
            auto inView = [](glm::vec2 px) { return px.x > 2 && px.x < W - 2 && px.y > 2 && px.y < H - 2; };
            glm::vec2 ps = pixel(shadowed);
            ASSERT_TRUE(inView(ps)) << side << " " << pose.str();
            EXPECT_LT(lumaAround(run.image, ps) / 255, 0.25) << side << ": the cube's shadow on the wall";
            for (glm::vec3 lit : {5.0f * a - 1.6f * p1, 5.0f * a + 1.6f * p2, 5.0f * a - 1.6f * p2}) {
                glm::vec2 pl = pixel(lit);
                ASSERT_TRUE(inView(pl)) << side << " " << pose.str();
                EXPECT_GT(lumaAround(run.image, pl) / 255, 0.95) << side << ": lit where a turned face would shadow";
            }
        }
}

// --lights N: each light has its own map. Deep in the first pillar's shadow along each light's
// direction the floor is darker than without shadows (that light's share is gone), while a point
// open to every light is as bright; and light 0's shadows (--show-visibility) are those of one light.
TEST(Tutorial16Shadows, SeveralLightsEachCastTheirOwnShadow) {
    Camera cam;
    const int n = 4;
    LessonRun lit = render("--lights 4");
    LessonRun off = render("--lights 4 --shadows off");
    ASSERT_EQ(lit.exitCode, 0) << lit.output;
    ASSERT_EQ(off.exitCode, 0) << off.output;
    const assetgen::RoomBox& pillar = assetgen::kRoomBoxes[3];
    glm::vec3 c((pillar.min[0] + pillar.max[0]) / 2, (pillar.min[1] + pillar.max[1]) / 2,
                (pillar.min[2] + pillar.max[2]) / 2);
    std::vector<glm::vec3> dirs;
    for (int i = 0; i < n; ++i) {  // the lesson's: (0.5,2,2) turned about y by 90 degrees each
        float a = glm::radians(90.0f * float(i));
        dirs.push_back({kLightInvDir.x * std::cos(a) + kLightInvDir.z * std::sin(a), kLightInvDir.y,
                        -kLightInvDir.x * std::sin(a) + kLightInvDir.z * std::cos(a)});
    }
    auto shadowedBy = [&](glm::vec3 p, glm::vec3 dir) {
        for (float dx : {-0.1f, 0.0f, 0.1f})
            for (float dz : {-0.1f, 0.0f, 0.1f})
                if (!blocked(p + glm::vec3(dx, 1e-3f, dz), dir, std::numeric_limits<float>::infinity())) return false;
        return true;
    };
    for (int i = 0; i < n; ++i) {
        glm::vec3 p = c - dirs[size_t(i)] * ((kFloorY - c.y) / -dirs[size_t(i)].y);
        ASSERT_TRUE(shadowedBy(p, dirs[size_t(i)]) && cam.sees(p)) << "light " << i;
        glm::vec2 px = cam.toPixel(p);
        EXPECT_LT(lumaAround(lit.image, px) / lumaAround(off.image, px), 0.93) << "light " << i << "'s shadow";
    }
    auto litByAll = [&](glm::vec3 p) {  // with a margin: no light's shadow within 0.3
        for (const glm::vec3& d : dirs)
            for (float dx : {-0.3f, 0.0f, 0.3f})
                for (float dz : {-0.3f, 0.0f, 0.3f})
                    if (blocked(p + glm::vec3(dx, 1e-3f, dz), d, std::numeric_limits<float>::infinity())) return false;
        return true;
    };
    glm::vec3 open(0.0f);
    bool found = false;
    for (float x = -6.0f; x <= 6.0f && !found; x += 0.25f)
        for (float z = -6.0f; z <= 6.0f && !found; z += 0.25f)
            if (litByAll({x, kFloorY, z}) && cam.sees({x, kFloorY, z})) open = {x, kFloorY, z}, found = true;
    ASSERT_TRUE(found) << "a floor point no light's shadow reaches";
    EXPECT_NEAR(lumaAround(lit.image, cam.toPixel(open)) / lumaAround(off.image, cam.toPixel(open)), 1.0, 0.02);

    LessonRun one = render("--show-visibility");
    LessonRun four = render("--show-visibility --lights 4");
    ASSERT_EQ(one.exitCode, 0) << one.output;
    ASSERT_EQ(four.exitCode, 0) << four.output;
    // The same box for light 0; its map is a layer of 24 bits instead of the text's 16-bit texture.
    EXPECT_LT(ogl::compareImages(one.image, four.image, 8).failFraction(), 0.003);
}
