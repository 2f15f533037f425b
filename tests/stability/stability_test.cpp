// The numerically hard cases of DESIGN §8, table-driven. Every case asserts finite results
// within a stated tolerance; where the text's formula fails a case, a test says so by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tutorial18_particles/billboard.hpp"
#include "common/controls.hpp"
#include "tutorial18_particles/particles.hpp"
#include "tutorial16_shadowmaps/shadowbias.hpp"
#include "common/quaternion_utils.hpp"
#include "common/tangentspace.hpp"
#include "common/vboindexer.hpp"

namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::quat q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }

glm::vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> n(0.0f, 1.0f);
    glm::vec3 v;
    do {
        v = glm::vec3(n(rng), n(rng), n(rng));
    } while (glm::length(v) < 1e-3f);
    return glm::normalize(v);
}

// One family of start/dest pairs for RotationBetweenVectors.
struct PairFamily {
    const char* name;
    glm::vec3 (*dest)(glm::vec3 start, std::mt19937& rng);
};

const PairFamily kFamilies[] = {
    {"random", [](glm::vec3, std::mt19937& rng) { return randomUnit(rng); }},
    {"equal", [](glm::vec3 s, std::mt19937&) { return s; }},
    {"nearly equal (1e-4 off)", [](glm::vec3 s, std::mt19937& rng) { return glm::normalize(s + 1e-4f * randomUnit(rng)); }},
    {"opposite", [](glm::vec3 s, std::mt19937&) { return -s; }},
    {"nearly opposite (1e-3 off)",
     [](glm::vec3 s, std::mt19937& rng) { return glm::normalize(-s + 1e-3f * randomUnit(rng)); }},
    {"nearly opposite (1e-6 off)",
     [](glm::vec3 s, std::mt19937& rng) { return glm::normalize(-s + 1e-6f * randomUnit(rng)); }},
};

}  // namespace

// 10^6 unit pairs over the families above: the result is a unit quaternion turning start onto
// dest within 1e-4.
TEST(Stability, RotationBetweenVectorsOnAMillionPairs) {
    std::mt19937 rng(17);
    const int perFamily = 1000000 / int(std::size(kFamilies)) + 1;
    for (const PairFamily& family : kFamilies) {
        float worst = 0;
        for (int i = 0; i < perFamily; ++i) {
            glm::vec3 start = randomUnit(rng), dest = family.dest(start, rng);
            glm::quat q = RotationBetweenVectors(start, dest);
            ASSERT_TRUE(finite(q)) << family.name;
            ASSERT_NEAR(glm::length(q), 1.0f, 1e-5f) << family.name;
            worst = std::max(worst, glm::length(q * start - dest));
        }
        EXPECT_LT(worst, 1e-4f) << family.name;
    }
}

// The text's construction snaps every dest within cosθ < -1 + 0.001 onto -start: up to ~0.04 off.
TEST(Stability, TextRotationBetweenVectorsMissesNearlyOppositeVectors) {
    std::mt19937 rng(5);
    float worst = 0;
    for (int i = 0; i < 10000; ++i) {
        glm::vec3 start = randomUnit(rng), dest = glm::normalize(-start + 0.03f * randomUnit(rng));
        worst = std::max(worst, glm::length(ogl::baseline::RotationBetweenVectors(start, dest) * start - dest));
    }
    EXPECT_GT(worst, 1e-2f);
}

TEST(Stability, RotationBetweenVectorsOfZeroOrNaNIsTheIdentity) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec3 cases[][2] = {{{0, 0, 0}, {1, 0, 0}}, {{1, 0, 0}, {0, 0, 0}}, {{nan, 0, 0}, {0, 1, 0}}};
    for (const auto& c : cases) {
        glm::quat q = RotationBetweenVectors(c[0], c[1]);
        EXPECT_TRUE(finite(q));
        EXPECT_TRUE(ogl::sameRotation(q, glm::quat(1, 0, 0, 0)));
    }
}

// LookAt for random directions, ±up and zero: unit, finite, +Z onto the direction.
TEST(Stability, LookAtForRandomParallelAndZeroDirections) {
    std::mt19937 rng(3);
    std::vector<glm::vec3> directions = {{0, 1, 0}, {0, -1, 0}, {0, 1e-7f, 0}, {0, 0, 0}, {0, 0, -1}, {1e-20f, 1, 0}};
    for (int i = 0; i < 100000; ++i) directions.push_back(randomUnit(rng) * (0.01f + 10.0f * float(i % 7)));
    for (glm::vec3 d : directions) {
        glm::quat q = LookAt(d, glm::vec3(0, 1, 0));
        ASSERT_TRUE(finite(q)) << d.x << "," << d.y << "," << d.z;
        ASSERT_NEAR(glm::length(q), 1.0f, 1e-5f);
        if (glm::length(d) > 0) {
            EXPECT_LT(glm::length(q * glm::vec3(0, 0, 1) - glm::normalize(d)), 1e-4f);
        }
    }
}

TEST(Stability, TextLookAtIsNaNForADirectionParallelToUp) {
    EXPECT_FALSE(finite(ogl::baseline::LookAt(glm::vec3(0, 1, 0), glm::vec3(0, 1, 0))));
    EXPECT_FALSE(finite(ogl::baseline::LookAt(glm::vec3(0, 0, 0), glm::vec3(0, 1, 0))));
}

// RotateTowards never overshoots, turns exactly maxAngle per step, and arrives in
// ceil(angle / maxAngle) steps (one fewer within kArrivalSlack of an integer ratio).
TEST(Stability, RotateTowardsStepsExactlyAndArrivesOnTime) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> angle(0.0f, 3.14159f), step(0.01f, 1.0f);
    for (int i = 0; i < 2000; ++i) {
        glm::quat target = glm::angleAxis(angle(rng), randomUnit(rng));
        glm::quat q = glm::angleAxis(angle(rng), randomUnit(rng));
        if (i % 2) target = -target;  // the same rotation: must take the short path anyway
        float maxAngle = step(rng);
        float gap = ogl::angleBetween(q, target);
        int expected = int(std::ceil(gap / maxAngle));
        int steps = 0;
        while (!ogl::sameRotation(q, target, 1e-6f) && steps < 1000) {
            float before = ogl::angleBetween(q, target);
            glm::quat next = RotateTowards(q, target, maxAngle);
            ASSERT_TRUE(finite(next));
            float turned = ogl::angleBetween(q, next), after = ogl::angleBetween(next, target);
            ASSERT_LE(turned, maxAngle + 1e-4f) << "overshoot";
            ASSERT_LE(after, before) << "moved away";
            if (after > 0) {
                ASSERT_NEAR(turned, maxAngle, 1e-4f);
            }
            q = next;
            ++steps;
        }
        EXPECT_TRUE(steps == expected || steps == expected - 1) << "gap " << gap << " max " << maxAngle;
    }
}

TEST(Stability, TextRotateTowardsTurnsUpToTwiceMaxAngle) {
    glm::quat q1(1, 0, 0, 0), q2 = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
    glm::quat next = ogl::baseline::RotateTowards(q1, q2, glm::radians(30.0f));
    EXPECT_GT(ogl::angleBetween(q1, next), glm::radians(50.0f));  // asked for 30°
}

// The camera after 10^6 simulated seconds of turning (one-second frames, 37 px each): the yaw
// stays in [-π, π], keeps float precision (a 1 px turn still moves it by mouseSpeed), and
// stays within 0.12 rad of a double-precision reference (10^6 float additions near π, each
// rounded by at most half an ulp, 1.2e-7); the pitch never passes ±89.9°. (The text's unbounded
// yaw would be ~185,000 rad by then, where a float's ulp is 0.016 rad: a 1 px turn is lost.)
TEST(Stability, CameraYawAndPitchAfterAMillionSecondsOfTurning) {
    ogl::Controls c;
    ogl::InputState in;
    in.deltaTime = 1.0;
    c.update(in);
    double reference = c.horizontalAngle;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> pitch(-400.0, 400.0);
    for (int second = 0; second < 1000000; ++second) {
        in.cursorX -= 37.0;
        in.cursorY += pitch(rng);
        c.update(in);
        reference += 0.005 * 37.0;
        ASSERT_LE(std::fabs(c.horizontalAngle), float(M_PI) + 1e-6f);
        ASSERT_LE(std::fabs(c.verticalAngle), ogl::Controls::kMaxPitch);
    }
    EXPECT_NEAR(std::remainder(double(c.horizontalAngle) - reference, 2 * M_PI), 0.0, 0.12);
    float before = c.horizontalAngle;
    in.cursorX -= 1.0;
    c.update(in);
    EXPECT_NEAR(std::remainder(double(c.horizontalAngle) - before, 2 * M_PI), 0.005, 1e-6);
    glm::mat4 v = c.viewMatrix();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) ASSERT_TRUE(std::isfinite(v[i][j]));
}

// Tangent bases of degenerate triangles: finite, unit tangents orthogonal to the normal.
TEST(Stability, TangentBasisOfDegenerateTriangles) {
    struct Case {
        const char* name;
        glm::vec3 p[3];
        glm::vec2 uv[3];
        glm::vec3 n;
    };
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Case cases[] = {
        {"all UVs equal", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}}, {0, 0, 1}},
        {"collinear UVs", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0}, {0.5f, 0.5f}, {1, 1}}, {0, 0, 1}},
        {"zero area", {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}, {{0, 0}, {1, 0}, {0, 1}}, {0, 1, 0}},
        {"collinear points", {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {{0, 0}, {1, 0}, {0, 1}}, {1, 0, 0}},
        {"huge coordinates", {{0, 0, 0}, {3e37f, 0, 0}, {0, 3e37f, 0}}, {{0, 0}, {1, 0}, {0, 1}}, {0, 0, 1}},
        {"tiny coordinates", {{0, 0, 0}, {1e-30f, 0, 0}, {0, 1e-30f, 0}}, {{0, 0}, {1, 0}, {0, 1}}, {0, 0, 1}},
        {"tilted non-unit normal", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0}, {1, 0}, {0, 1}}, {3, 0, 4}},
        {"NaN UV", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{nan, 0}, {1, 0}, {0, 1}}, {0, 0, 1}},
    };
    for (const Case& c : cases) {
        std::vector<glm::vec3> v(c.p, c.p + 3), n(3, c.n), t, b;
        std::vector<glm::vec2> uv(c.uv, c.uv + 3);
        computeTangentBasis(v, uv, n, t, b);
        ASSERT_EQ(t.size(), 3u) << c.name;
        for (int i = 0; i < 3; ++i) {
            EXPECT_TRUE(finite(t[i]) && finite(b[i])) << c.name;
            EXPECT_NEAR(glm::length(t[i]), 1.0f, 1e-5f) << c.name;
            EXPECT_NEAR(glm::dot(t[i], glm::normalize(c.n)), 0.0f, 1e-5f) << c.name;
        }
    }
}

// The indexer's documented rule: -0.0 and +0.0 are one vertex, and so are NaNs.
TEST(Stability, IndexerMergesSignedZerosAndNaNs) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<glm::vec3> v = {{0.0f, 1, 2}, {-0.0f, 1, 2}, {nan, 1, 2}, {nan, 1, 2}, {-nan, 1, 2}, {3, 4, 5}};
    std::vector<glm::vec2> uv(v.size(), glm::vec2(0));
    std::vector<glm::vec3> n(v.size(), glm::vec3(0, 0, 1)), ov, on;
    std::vector<glm::vec2> ouv;
    std::vector<unsigned int> idx;
    indexVBO(v, uv, n, idx, ov, ouv, on);
    EXPECT_EQ(ov.size(), 3u);
    EXPECT_EQ(idx, (std::vector<unsigned int>{0, 0, 1, 1, 1, 2}));
}

// The slope-scaled shadow bias for every cosθ in [0, 1] (and past it): finite, within
// [0, maxBias], never increasing with cosθ, and the text's clamp(0.005·tan(acos(cosθ)), 0, 0.01)
// (in double) wherever that is finite. At cosθ = 0 it is maxBias: the text's float tan(acos(0))
// is about -2e7 there (acos rounds past π/2), which its clamp turns into no bias at all.
TEST(Stability, SlopeScaledBiasIsTheTextsFormulaFiniteAndClamped) {
    float previous = ogl::slopeScaledBias(0.0f);
    EXPECT_EQ(previous, 0.01f);
    double worst = 0;
    for (int i = 0; i <= 1000000; ++i) {
        float c = float(i) / 1000000.0f;
        float b = ogl::slopeScaledBias(c);
        ASSERT_TRUE(std::isfinite(b)) << c;
        ASSERT_GE(b, 0.0f);
        ASSERT_LE(b, 0.01f);
        ASSERT_LE(b, previous) << c;
        previous = b;
        if (i > 0) {  // the text's formula, where it is finite
            double text = std::clamp(0.005 * std::tan(std::acos(double(c))), 0.0, 0.01);
            worst = std::max(worst, std::fabs(b - text));
        }
    }
    EXPECT_LT(worst, 1e-8) << "the text's formula, where it is finite";
    EXPECT_NEAR(ogl::slopeScaledBias(0.5f), 0.005 * std::sqrt(3.0), 1e-8) << "60°: 0.005·tan(60°)";
    for (float c : {-1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min()})
        EXPECT_TRUE(std::isfinite(ogl::slopeScaledBias(c)) && ogl::slopeScaledBias(c) <= 0.01f) << c;
}

// Particles for time steps of 0, 1e-6, 1/60, 0.5, 1 and 10 s, repeated with a full container:
// every particle stays finite and the container consistent (live + free = max).
TEST(Stability, ParticlesStayFiniteForAnyTimeStep) {
    for (double dt : {0.0, 1e-6, 1.0 / 60.0, 0.5, 1.0, 10.0}) {
        ogl::ParticleSettings settings;
        settings.maxParticles = 2000;
        settings.rate = 50000;  // fills the container
        ogl::ParticleSystem system(settings);
        for (int frame = 0; frame < 200; ++frame) {
            system.simulate(dt, glm::vec3(0, 0, 5));
            system.sort(ogl::ParticleSort::Fast);
            system.fillBuffers();
        }
        std::string why;
        EXPECT_TRUE(system.consistent(&why)) << dt << ": " << why;
        EXPECT_EQ(system.ParticlesCount() + system.freeCount(), settings.maxParticles);
        for (int i = 0; i < system.ParticlesCount(); ++i) {
            const ogl::Particle& p = system.container()[size_t(i)];
            ASSERT_TRUE(finite(p.pos) && finite(p.speed)) << "dt " << dt;
        }
        const float* xyzs = system.g_particule_position_size_data();
        for (int i = 0; i < 4 * system.ParticlesCount(); ++i) ASSERT_TRUE(std::isfinite(xyzs[i])) << "dt " << dt;
        if (dt == 0.0) {
            EXPECT_EQ(system.ParticlesCount(), 0);  // nothing is due in no time
        }
    }
}

// Points behind the camera (w <= 0) give no screen position; in front, the right one. The text
// divides first and tests z < 0, which passes a point behind the camera (its z/w is > 1).
TEST(Stability, BillboardsBehindTheCameraAreRejectedBeforeTheDivide) {
    glm::mat4 vp = glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 0.1f, 100.0f) *
                   glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    struct Case {
        glm::vec3 p;
        bool visible;
    };
    const Case cases[] = {{{0, 0, 0}, true},    {{1, 1, 0}, true},      {{0, 0, 5}, false},
                          {{0, 0, 5.05f}, false}, {{0, 0, 10}, false},   {{3, -2, 50}, false},
                          {{0, 0, 4.95f}, true},  {{0, 0, 1e30f}, false}};
    // A case of the text's failure, so that the table holds one: behind the camera, yet z/w > 0.
    glm::vec4 behind = vp * glm::vec4(0, 0, 10, 1);
    ASSERT_TRUE(behind.w <= 0.0f && !(behind.z / behind.w < 0.0f));
    for (const Case& c : cases) {
        glm::vec2 ndc(0);
        bool ok = ogl::billboardScreenPosition(vp, c.p, ndc);
        EXPECT_EQ(ok, c.visible) << c.p.z;
        if (ok) {
            EXPECT_TRUE(std::isfinite(ndc.x) && std::isfinite(ndc.y));
        }
    }
}
