// tutorial16_shadowmaps/shadowbias.hpp: lesson 16's slope-scaled bias on its hard cases (DESIGN §8): grazing
// light, where the text's tan(acos(0)) is infinite, and inputs outside [0, 1] or NaN.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tutorial16_shadowmaps/shadowbias.hpp"

using ogl::slopeScaledBias;

namespace {
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kBase = 0.005f, kMax = 0.01f;
}  // namespace

TEST(SlopeScaledBias, FiniteAndWithinZeroAndMaxOnTheHardCases) {
    for (float c : {0.0f, -0.0f, 1e-30f, std::numeric_limits<float>::denorm_min(), 0.5f, 1.0f, kNaN, -0.5f, 2.0f,
                    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}) {
        float b = slopeScaledBias(c);
        EXPECT_TRUE(std::isfinite(b)) << "cosTheta " << c;
        EXPECT_GE(b, 0.0f) << "cosTheta " << c;
        EXPECT_LE(b, kMax) << "cosTheta " << c;
    }
}

TEST(SlopeScaledBias, GrazingLightAndNaNGiveTheMaximum) {
    EXPECT_EQ(slopeScaledBias(0.0f), kMax);    // tan(acos(0)) is infinite: the clamp's value
    EXPECT_EQ(slopeScaledBias(1e-30f), kMax);  // 1 - c*c rounds to 1: a huge quotient, clamped
    EXPECT_EQ(slopeScaledBias(kNaN), kMax);    // a zero normal: the safe side
    EXPECT_EQ(slopeScaledBias(-0.5f), kMax);   // facing away reads as cosTheta 0, as the shader's clamp does
}

TEST(SlopeScaledBias, HeadOnLightGivesNoBiasAndAboveOneClampsToIt) {
    EXPECT_EQ(slopeScaledBias(1.0f), 0.0f);
    EXPECT_EQ(slopeScaledBias(2.0f), 0.0f);
}

TEST(SlopeScaledBias, MatchesTheTextsFormulaWhereItIsFinite) {
    for (float c = 0.05f; c <= 1.0f; c += 0.05f) {
        float text = std::clamp(kBase * std::tan(std::acos(c)), 0.0f, kMax);
        EXPECT_NEAR(slopeScaledBias(c), text, 1e-6f) << "cosTheta " << c;
    }
    // 45 degrees: tan = 1, the base itself; and the other parameters are honoured.
    EXPECT_NEAR(slopeScaledBias(std::sqrt(0.5f)), kBase, 1e-6f);
    EXPECT_NEAR(slopeScaledBias(std::sqrt(0.5f), 0.002f, 0.004f), 0.002f, 1e-6f);
    EXPECT_EQ(slopeScaledBias(0.1f, 0.002f, 0.004f), 0.004f);
}

TEST(SlopeScaledBias, NonIncreasingInCosTheta) {
    std::vector<float> cs = {-1.0f, -0.5f, 0.0f, 1e-30f, 1e-7f};
    for (int i = 1; i <= 100000; ++i) cs.push_back(float(i) / 100000.0f);
    cs.push_back(1.5f);
    for (size_t i = 1; i < cs.size(); ++i)
        ASSERT_LE(slopeScaledBias(cs[i]), slopeScaledBias(cs[i - 1])) << cs[i - 1] << " -> " << cs[i];
}
