// Lesson 17's helpers on their hard cases (DESIGN §8), and the text's versions (ogl::baseline)
// shown failing where lessons.md says they do.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/gtc/constants.hpp>

#include "common/quaternion_utils.hpp"

namespace {

const float kPi = glm::pi<float>();
const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

// Distance between two vectors, in double so the check adds no rounding of its own.
double dist(glm::vec3 a, glm::vec3 b) { return glm::length(glm::dvec3(a) - glm::dvec3(b)); }
bool finite(glm::quat q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }

glm::vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> n;
    glm::vec3 v;
    do v = glm::vec3(n(rng), n(rng), n(rng));
    while (glm::length(v) < 1e-3f);
    return glm::normalize(v);
}

glm::quat randomRotation(std::mt19937& rng) {
    std::normal_distribution<float> n;
    glm::quat q;
    do q = glm::quat(n(rng), n(rng), n(rng), n(rng));
    while (glm::length(q) < 1e-3f);
    return glm::normalize(q);
}

void expectMaps(glm::quat q, glm::vec3 from, glm::vec3 to, double tolerance = 1e-5) {
    EXPECT_LT(dist(q * glm::normalize(from), glm::normalize(to)), tolerance)
        << "from " << from.x << "," << from.y << "," << from.z << " to " << to.x << "," << to.y << "," << to.z;
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
}

}  // namespace

// ---- RotationBetweenVectors ------------------------------------------------------------

TEST(RotationBetweenVectors, HandCasesIncludingEqualAndOpposite) {
    glm::quat xy = RotationBetweenVectors(X, Y);
    expectMaps(xy, X, Y);
    EXPECT_TRUE(ogl::sameRotation(xy, glm::angleAxis(kPi / 2, Z), 1e-6f));  // the shortest: 90° about Z

    glm::quat xx = RotationBetweenVectors(X, X);
    EXPECT_TRUE(ogl::sameRotation(xx, glm::quat(1, 0, 0, 0), 0.0f));

    for (glm::vec3 v : {X, Z, -Y, glm::normalize(glm::vec3(1, 2, 3))}) {
        glm::quat q = RotationBetweenVectors(v, -v);
        expectMaps(q, v, -v, 1e-6);
        EXPECT_NEAR(q.w, 0.0f, 1e-7f);  // a half turn (π rad) ...
        EXPECT_NEAR(glm::dot(glm::axis(q), v), 0.0f, 1e-6f);  // ... about an axis perpendicular to v
    }
}

TEST(RotationBetweenVectors, NearlyOppositeAndNearlyEqualAreExact) {
    // cosθ = -1 + 1e-7 rounds to -1 + 1.2e-7 in float, the nearest representable value.
    glm::vec3 b = glm::normalize(glm::vec3(-1.0f, 4.5e-4f, 0.0f));
    ASSERT_GT(glm::dot(X, b), -1.0f);
    ASSERT_LT(glm::dot(X, b), -1.0f + 2e-7f);
    expectMaps(RotationBetweenVectors(X, b), X, b, 1e-6);
    for (float eps : {1e-2f, 1e-4f, 1e-6f, 1e-7f, 1e-20f}) {
        for (glm::vec3 v : {X, Z, glm::normalize(glm::vec3(-3, 1, 2))}) {
            glm::vec3 off = glm::normalize(glm::cross(v, glm::vec3(0.3f, 0.5f, 0.7f)));
            expectMaps(RotationBetweenVectors(v, -v + eps * off), v, -v + eps * off, 1e-6);
            expectMaps(RotationBetweenVectors(v, v + eps * off), v, v + eps * off, 1e-6);
        }
    }
}

TEST(RotationBetweenVectors, MapsStartOntoDestForHundredThousandRandomPairs) {
    std::mt19937 rng(1717);
    std::uniform_int_distribution<int> scale(0, 8);
    double worst = 0;
    for (int i = 0; i < 100000; ++i) {
        glm::vec3 a = randomUnit(rng), b = randomUnit(rng);
        // A third of the pairs nearly opposite and a third nearly equal, 1e-1 .. 1e-8 apart.
        float eps = std::pow(10.0f, -1.0f - float(scale(rng)) * 7.0f / 8.0f);
        if (i % 3 == 1) b = glm::normalize(-a + eps * b);
        if (i % 3 == 2) b = glm::normalize(a + eps * b);
        glm::quat q = RotationBetweenVectors(a, b);
        ASSERT_TRUE(finite(q)) << i;
        double e = dist(q * a, b);
        worst = std::max(worst, e);
        ASSERT_LT(e, 1e-4) << "pair " << i;
        ASSERT_NEAR(glm::length(q), 1.0f, 1e-5f) << "pair " << i;
    }
    EXPECT_LT(worst, 1e-5);  // in fact a few float ulps
}

TEST(RotationBetweenVectors, IsTheShortestArc) {
    std::mt19937 rng(5);
    for (int i = 0; i < 1000; ++i) {
        glm::vec3 a = randomUnit(rng), b = randomUnit(rng);
        glm::quat q = RotationBetweenVectors(a, b);
        float angle = std::acos(glm::clamp(glm::dot(a, b), -1.0f, 1.0f));
        EXPECT_NEAR(ogl::angleBetween(glm::quat(1, 0, 0, 0), q), angle, 1e-3f);
    }
}

TEST(RotationBetweenVectors, IgnoresLengthOfInputs) {
    glm::vec3 a(0.3f, -0.2f, 0.9f), b(-0.5f, 0.1f, -0.4f);
    glm::quat unit = RotationBetweenVectors(glm::normalize(a), glm::normalize(b));
    for (float s : {1e-30f, 1e-3f, 7.0f, 1e30f}) {
        EXPECT_TRUE(ogl::sameRotation(RotationBetweenVectors(s * a, b), unit, 1e-5f)) << s;
        EXPECT_TRUE(ogl::sameRotation(RotationBetweenVectors(a, s * b), unit, 1e-5f)) << s;
    }
    // Denormal and opposite: still a half turn.
    expectMaps(RotationBetweenVectors(glm::vec3(1e-40f, 0, 0), glm::vec3(-3, 0, 0)), X, -X, 1e-6);
}

TEST(RotationBetweenVectors, ZeroOrNonFiniteInputGivesIdentity) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    for (glm::vec3 bad : {glm::vec3(0), glm::vec3(inf, 0, 0), glm::vec3(0, nan, 1)}) {
        glm::quat a = RotationBetweenVectors(bad, Y), b = RotationBetweenVectors(X, bad);
        EXPECT_EQ(a, glm::quat(1, 0, 0, 0));
        EXPECT_EQ(b, glm::quat(1, 0, 0, 0));
    }
}

TEST(TextRotationBetweenVectors, TurnsExactlyOppositeVectorsByAHalfTurn) {
    // The text's angleAxis(180.0f, axis) meant degrees (GLM <= 0.9.5); GLM 0.9.9 would turn 180 rad
    // (233°). The baseline writes π, so that what it is measured for is the text's other faults.
    for (glm::vec3 v : {X, -Y, glm::normalize(glm::vec3(1, 2, 3))})
        EXPECT_LT(dist(ogl::baseline::RotationBetweenVectors(v, -v) * v, -v), 1e-6);
}

TEST(TextRotationBetweenVectors, SnapsNearlyOppositeDestinationsToMinusStart) {
    // Below cosθ = -1 + 0.001 the text turns start onto -start, missing dest by up to
    // |start + dest| = sqrt(2·0.001) ≈ 0.045.
    glm::vec3 b = glm::normalize(glm::vec3(-1.0f, 0.04f, 0.0f));  // cosθ = -0.9992
    ASSERT_LT(glm::dot(X, b), -1.0f + 0.001f);
    EXPECT_GT(dist(ogl::baseline::RotationBetweenVectors(X, b) * X, b), 0.035);
    EXPECT_LT(dist(RotationBetweenVectors(X, b) * X, b), 1e-6);
}

TEST(TextRotationBetweenVectors, IsNaNForAZeroVector) {
    EXPECT_FALSE(finite(ogl::baseline::RotationBetweenVectors(glm::vec3(0), X)));
}

// ---- LookAt ----------------------------------------------------------------------------

TEST(LookAt, TurnsFrontOntoDirectionAndUpTowardDesiredUp) {
    std::mt19937 rng(42);
    for (int i = 0; i < 20000; ++i) {
        glm::vec3 d = randomUnit(rng) * (0.01f + float(i % 10));
        glm::vec3 up = i % 2 ? Y : randomUnit(rng);
        glm::quat q = LookAt(d, up);
        ASSERT_TRUE(finite(q));
        ASSERT_LT(dist(q * Z, glm::normalize(d)), 1e-4) << i;
        ASSERT_NEAR(glm::length(q), 1.0f, 1e-5f);
        glm::dvec3 f = glm::normalize(glm::dvec3(d)), u(glm::normalize(up));
        glm::dvec3 perp = u - glm::dot(u, f) * f;
        if (glm::length(perp) < 1e-3) continue;  // nearly parallel: checked below
        ASSERT_LT(dist(q * Y, glm::vec3(glm::normalize(perp))), 1e-4) << i;
    }
}

TEST(LookAt, HorizontalDirectionsKeepTheModelUpright) {
    for (float yaw = -3.0f; yaw <= 3.0f; yaw += 0.25f) {
        glm::quat q = LookAt(glm::vec3(std::sin(yaw), 0, std::cos(yaw)), Y);
        EXPECT_LT(dist(q * Y, Y), 1e-6);
        EXPECT_TRUE(ogl::sameRotation(q, glm::angleAxis(yaw, Y), 1e-5f)) << yaw;  // a pure yaw
    }
    // The lesson's case: +Z turned to -X is a yaw of -90°.
    EXPECT_TRUE(ogl::sameRotation(LookAt(glm::vec3(-3, 0, 0), Y), glm::angleAxis(-kPi / 2, Y), 1e-6f));
}

TEST(LookAt, DirectionParallelToUpKeepsTheShortestTurn) {
    for (glm::vec3 d : {Y, -Y, 5.0f * Y, glm::normalize(glm::vec3(1, 1e-8f, 0)), glm::vec3(0.6f, 0.8f, 0)}) {
        for (glm::vec3 up : {glm::normalize(d), -2.0f * d, glm::vec3(0)}) {
            glm::quat q = LookAt(d, up);
            ASSERT_TRUE(finite(q));
            expectMaps(q, Z, d, 1e-6);
            // The documented rule: no up to turn to, so the shortest turn from +Z alone.
            EXPECT_TRUE(ogl::sameRotation(q, RotationBetweenVectors(Z, d), 1e-6f));
        }
    }
}

TEST(LookAt, ZeroDirectionGivesIdentity) {
    EXPECT_EQ(LookAt(glm::vec3(0), Y), glm::quat(1, 0, 0, 0));
    EXPECT_EQ(LookAt(glm::vec3(0, std::numeric_limits<float>::quiet_NaN(), 0), Y), glm::quat(1, 0, 0, 0));
}

TEST(LookAt, DirectionsBehindInTheYZPlaneFaceForward) {
    // Where the text's second RotationBetweenVectors meets opposite ups (see below).
    for (float y : {-0.9f, -0.3f, 0.3f, 0.9f}) {
        glm::vec3 d(0, y, -1);
        glm::quat q = LookAt(d, Y);
        expectMaps(q, Z, d);
        EXPECT_GT((q * Y).y, 0.0f);  // upright
    }
}

TEST(TextLookAt, IsNaNWhenDirectionIsParallelToUp) {
    EXPECT_FALSE(finite(ogl::baseline::LookAt(Y, Y)));
    EXPECT_FALSE(finite(ogl::baseline::LookAt(-Y, Y)));
    EXPECT_FALSE(finite(ogl::baseline::LookAt(glm::vec3(0), Y)));
}

TEST(TextLookAt, FacesBackwardForDirectionsBehindInTheYZPlane) {
    // rot1 turns the up onto exactly -desiredUp; the second RotationBetweenVectors then takes
    // its fallback axis Z × newUp, perpendicular to the direction, and flips the front away.
    glm::vec3 d = glm::normalize(glm::vec3(0, 0.3f, -1));
    glm::quat q = ogl::baseline::LookAt(d, Y);
    EXPECT_LT(glm::dot(q * Z, d), -0.9f);
}

// ---- RotateTowards ---------------------------------------------------------------------

TEST(RotateTowards, EachStepTurnsExactlyMaxAngleAlongTheArcAndArrivesInCeilSteps) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> stepDist(0.01f, 1.0f);
    int checked = 0;
    double worstStep = 0;
    for (int i = 0; i < 2000; ++i) {
        glm::quat q1 = randomRotation(rng), q2 = randomRotation(rng);
        float maxAngle = stepDist(rng);
        float total = ogl::angleBetween(q1, q2);
        float ratio = total / maxAngle;
        if (std::abs(ratio - std::round(ratio)) < 1e-3f) continue;  // on a step boundary: see below
        ++checked;
        int expected = int(std::ceil(ratio));
        glm::quat q = q1;
        int steps = 0;
        while (!(q == q2) && steps <= expected) {
            glm::quat next = RotateTowards(q, q2, maxAngle);
            ASSERT_TRUE(finite(next));
            ++steps;
            float turned = ogl::angleBetween(q, next);
            if (next == q2) {
                EXPECT_LE(turned, maxAngle + ogl::kArrivalSlack);  // the last step: what is left
            } else {
                worstStep = std::max(worstStep, double(std::abs(turned - maxAngle)));
                ASSERT_NEAR(turned, maxAngle, 1e-4f) << "case " << i << " step " << steps;
                // Never overshoots: still on the arc from q1 to q2, exactly steps·maxAngle along.
                ASSERT_NEAR(ogl::angleBetween(q1, next), float(steps) * maxAngle, 1e-4f);
                ASSERT_NEAR(ogl::angleBetween(next, q2), total - float(steps) * maxAngle, 1e-4f);
            }
            q = next;
        }
        EXPECT_EQ(steps, expected) << "case " << i << ": " << total << " rad in steps of " << maxAngle;
    }
    EXPECT_GT(checked, 1900);
    EXPECT_LT(worstStep, 1e-5);
}

TEST(RotateTowards, NinetyDegreesInThirtyDegreeStepsTakesThree) {
    // angle / maxAngle an exact integer: kArrivalSlack absorbs the rounding of the steps.
    glm::quat q(1, 0, 0, 0), target = glm::angleAxis(kPi / 2, Y);
    for (int step = 1; step <= 3; ++step) {
        q = RotateTowards(q, target, kPi / 6);
        EXPECT_NEAR(ogl::angleBetween(glm::quat(1, 0, 0, 0), q), step * kPi / 6, 1e-5f);
    }
    EXPECT_EQ(q, target);
}

TEST(RotateTowards, TakesTheShortPathWhenTargetSignIsFlipped) {
    glm::quat q1 = glm::angleAxis(0.3f, X), q2 = glm::angleAxis(1.5f, glm::normalize(glm::vec3(1, 1, 0)));
    glm::quat a = q1, b = q1;
    for (int i = 0; i < 20; ++i) {
        a = RotateTowards(a, q2, 0.1f);
        b = RotateTowards(b, -q2, 0.1f);
        EXPECT_TRUE(ogl::sameRotation(a, b, 1e-5f)) << i;
    }
    EXPECT_TRUE(ogl::sameRotation(b, q2, 0.0f));
    EXPECT_LT(ogl::angleBetween(glm::quat(1, 0, 0, 0), RotateTowards(glm::quat(1, 0, 0, 0), -q2, 0.2f)), 0.2f + 1e-5f);
}

TEST(RotateTowards, EqualOrNearlyEqualInputsReturnTheTargetWithoutDividingByZero) {
    glm::quat q = glm::angleAxis(1.0f, Z);
    EXPECT_EQ(RotateTowards(q, q, 0.1f), q);
    EXPECT_EQ(RotateTowards(q, -q, 0.1f), -q);
    glm::quat nearly = glm::angleAxis(1.0f + 1e-6f, Z);
    EXPECT_EQ(RotateTowards(q, nearly, 1e-3f), nearly);
    // A step far smaller than a float quaternion resolves (~1e-7 rad): finite, unit, no further.
    glm::quat tiny = RotateTowards(q, glm::angleAxis(2.5f, Z), 1e-9f);
    ASSERT_TRUE(finite(tiny));
    EXPECT_NEAR(glm::length(tiny), 1.0f, 1e-6f);
    EXPECT_LE(ogl::angleBetween(q, tiny), 1e-6f);
}

TEST(RotateTowards, ZeroOrNegativeMaxAngleReturnsQ1) {
    glm::quat q1 = glm::angleAxis(0.5f, Y), q2 = glm::angleAxis(2.0f, X);
    EXPECT_EQ(RotateTowards(q1, q2, 0.0f), q1);
    EXPECT_EQ(RotateTowards(q1, q2, -1.0f), q1);
    EXPECT_EQ(RotateTowards(q1, q2, std::numeric_limits<float>::quiet_NaN()), q1);
}

TEST(RotateTowards, TurnsEvenBelowOneMilliradianPerCall) {
    // 1 rad/s at 2000 frames per second: 0.5 mrad a frame.
    glm::quat q1(1, 0, 0, 0), q2 = glm::angleAxis(1.0f, Y);
    EXPECT_NEAR(ogl::angleBetween(q1, RotateTowards(q1, q2, 5e-4f)), 5e-4f, 1e-6f);
}

TEST(TextRotateTowards, TurnsUpToTwiceMaxAngle) {
    // It compares maxAngle with acos(dot), the half-angle: a 59° gap is "within" 30°.
    glm::quat q1(1, 0, 0, 0), q2 = glm::angleAxis(glm::radians(59.0f), Y);
    float maxAngle = glm::radians(30.0f);
    EXPECT_NEAR(glm::degrees(ogl::angleBetween(q1, ogl::baseline::RotateTowards(q1, q2, maxAngle))), 59.0f, 1e-3f);
    // Past the gap of 2·maxAngle it still turns about twice: 60.4° of a 90° gap.
    glm::quat q3 = glm::angleAxis(glm::radians(90.0f), Y);
    EXPECT_NEAR(glm::degrees(ogl::angleBetween(q1, ogl::baseline::RotateTowards(q1, q3, maxAngle))), 60.4f, 0.05f);
    EXPECT_NEAR(glm::degrees(ogl::angleBetween(q1, RotateTowards(q1, q3, maxAngle))), 30.0f, 1e-4f);
}

TEST(TextRotateTowards, UndershootsItsOwnHalfAngleStepOnAHalfTurn) {
    // maxAngle put into the slerp weights: for a 180° gap (half-angle 90°) and maxAngle 30°
    // the half-angle moves 26.9°, not 30° (a rotation of 53.8°: too far by its other reading).
    glm::quat q1(1, 0, 0, 0), q2 = glm::angleAxis(kPi, Y);
    float turned = ogl::angleBetween(q1, ogl::baseline::RotateTowards(q1, q2, glm::radians(30.0f)));
    EXPECT_NEAR(glm::degrees(turned / 2), 26.9f, 0.05f);
}

TEST(TextRotateTowards, ClosesNinetyDegreesInTwoThirtyDegreeSteps) {
    glm::quat q(1, 0, 0, 0), target = glm::angleAxis(kPi / 2, Y);
    int steps = 0;
    while (!(q == target) && steps < 10) q = ogl::baseline::RotateTowards(q, target, kPi / 6), ++steps;
    EXPECT_EQ(steps, 2);  // ceil(90 / 30) = 3
}

TEST(TextRotateTowards, FreezesBelowOneMilliradianPerCall) {
    glm::quat q1(1, 0, 0, 0), q2 = glm::angleAxis(1.0f, Y);
    EXPECT_EQ(ogl::baseline::RotateTowards(q1, q2, 5e-4f), q1);
}

// ---- The cookbook ----------------------------------------------------------------------

TEST(SameRotation, CountsQAndMinusQAsOneRotationAndHoldsToItsTolerance) {
    // The text's abs(dot(a, b) - 1) < 0.001 calls q and -q (dot -1) different.
    glm::quat q = glm::angleAxis(2.0f, glm::normalize(glm::vec3(1, 2, 3)));
    EXPECT_TRUE(ogl::sameRotation(q, -q));
    EXPECT_FALSE(ogl::sameRotation(q, glm::angleAxis(2.01f, glm::normalize(glm::vec3(1, 2, 3)))));
    EXPECT_TRUE(ogl::sameRotation(q, glm::angleAxis(2.01f, glm::normalize(glm::vec3(1, 2, 3))), 0.011f));
}

TEST(AngleBetween, IsTheRotationAngleEvenForSmallAngles) {
    for (float a : {1e-4f, 0.1f, 1.0f, 3.0f}) {
        glm::quat q = glm::angleAxis(a, Z);
        EXPECT_NEAR(ogl::angleBetween(glm::quat(1, 0, 0, 0), q), a, 1e-6f + a * 1e-5f);
        EXPECT_NEAR(ogl::angleBetween(glm::quat(1, 0, 0, 0), -q), a, 1e-6f + a * 1e-5f);
    }
    // 350° is a 10° rotation the other way.
    EXPECT_NEAR(ogl::angleBetween(glm::quat(1, 0, 0, 0), glm::angleAxis(glm::radians(350.0f), Z)),
                glm::radians(10.0f), 1e-5f);
}

TEST(RotatePoint, AboutTheOriginAndAboutAnotherCentre) {
    glm::quat q = glm::angleAxis(kPi / 2, Z);
    EXPECT_LT(dist(ogl::rotatePoint(q, glm::vec3(2, 0, 0)), glm::vec3(0, 2, 0)), 1e-6);
    EXPECT_LT(dist(ogl::rotatePoint(q, glm::vec3(2, 0, 0), glm::vec3(1, 0, 0)), glm::vec3(1, 1, 0)), 1e-6);
    EXPECT_LT(dist(ogl::rotatePoint(q, glm::vec3(1, 0, 0), glm::vec3(1, 0, 0)), glm::vec3(1, 0, 0)), 1e-6);
}

TEST(Interpolate, TakesTheShortPathAtConstantSpeed) {
    // A 90° turn stored as its negative: glm::mix would go the long way, 135° at the half.
    glm::quat a(1, 0, 0, 0), b = -glm::angleAxis(kPi / 2, Y);
    EXPECT_NEAR(ogl::angleBetween(a, ogl::interpolate(a, b, 0.5f)), kPi / 4, 1e-5f);
    EXPECT_NEAR(ogl::angleBetween(b, ogl::interpolate(a, b, 0.5f)), kPi / 4, 1e-5f) << "halfway along it";
    EXPECT_TRUE(ogl::sameRotation(ogl::interpolate(a, b, 0.0f), a, 1e-6f));
    EXPECT_TRUE(ogl::sameRotation(ogl::interpolate(a, b, 1.0f), b, 1e-6f));
    EXPECT_TRUE(ogl::sameRotation(ogl::interpolate(b, b, 0.3f), b, 0.0f));
    // Constant speed: a quarter of the way is a quarter of the angle.
    glm::quat c = glm::angleAxis(2.0f, X);
    EXPECT_NEAR(ogl::angleBetween(a, ogl::interpolate(a, c, 0.25f)), 0.5f, 1e-5f);
}

TEST(Accumulate, AppliesFirstThenSecond) {
    glm::quat first = glm::angleAxis(kPi / 2, X), second = glm::angleAxis(kPi / 2, Y);
    glm::quat both = ogl::accumulate(first, second);
    glm::vec3 p(0, 1, 0);
    EXPECT_LT(dist(both * p, second * (first * p)), 1e-6);
    EXPECT_LT(dist(both * p, glm::vec3(1, 0, 0)), 1e-6);  // Y -> Z about X, then Z -> X about Y
    EXPECT_GT(dist((first * second) * p, both * p), 0.5);  // the other order differs
}
