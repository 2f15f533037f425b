// Lesson 16's fitted light boxes (tutorial16_shadowmaps/cascades.cpp): the splits, and a box that
// holds its slice of the view, keeps its size as the camera turns and moves by whole texels.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "tutorial16_shadowmaps/cascades.hpp"

namespace {

const glm::vec3 kLight(0.5f, 2, 2);
const Bounds kField{{-500, -4, -500}, {500, 158, 500}};
const float kFov = glm::radians(45.0f), kAspect = 4.0f / 3.0f;

glm::mat4 camera(glm::vec3 position, float yawDegrees, float pitchDegrees) {
    float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    glm::vec3 dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    return glm::lookAt(position, position + dir, glm::vec3(0, 1, 0));
}

}  // namespace

TEST(Cascades, PracticalSplitsRunFromUniformToLogarithmic) {
    std::vector<float> uniform = practicalSplits(4, 0.1f, 100.0f, 0.0f);
    std::vector<float> logarithmic = practicalSplits(4, 0.1f, 100.0f, 1.0f);
    std::vector<float> practical = practicalSplits(4, 0.1f, 100.0f, 0.75f);
    ASSERT_EQ(practical.size(), 4u);
    EXPECT_NEAR(uniform[0], 0.1f + 99.9f / 4, 1e-4f);
    EXPECT_NEAR(logarithmic[1], 0.1f * std::pow(1000.0f, 0.5f), 1e-3f);  // sqrt(near * far)
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_LE(logarithmic[i], practical[i] + 1e-4f);
        EXPECT_LE(practical[i], uniform[i] + 1e-4f);
        if (i) {
            EXPECT_LT(practical[i - 1], practical[i]);
        }
    }
    EXPECT_EQ(practical[3], 100.0f);
}

TEST(Cascades, AFittedBoxHoldsItsSliceAndTheScenesDepth) {
    glm::mat4 view = camera({20, 15, 20}, 200, -20);
    LightBox b = fitLightBox(view, kFov, kAspect, 5.0f, 40.0f, kField, kLight, 1024);
    glm::mat4 toWorld = glm::inverse(view);
    for (float d : {5.0f, 40.0f})
        for (float sx : {-1.0f, 1.0f})
            for (float sy : {-1.0f, 1.0f}) {
                float h = d * std::tan(kFov / 2);
                glm::vec4 p = toWorld * glm::vec4(sx * h * kAspect, sy * h, -d, 1);
                glm::vec4 c = b.viewProjection * p;
                EXPECT_LE(std::abs(c.x), 1.0f);
                EXPECT_LE(std::abs(c.y), 1.0f);
            }
    for (int c = 0; c < 8; ++c) {  // every caster toward the light is in the box's depth
        glm::vec3 corner(c & 1 ? kField.hi.x : kField.lo.x, c & 2 ? kField.hi.y : kField.lo.y,
                         c & 4 ? kField.hi.z : kField.lo.z);
        float z = (b.viewProjection * glm::vec4(corner, 1)).z;
        EXPECT_GT(z, -1.0f);
        EXPECT_LT(z, 1.0f);
    }
    EXPECT_EQ(b.splitFar, 40.0f);
}

TEST(Cascades, TurningKeepsTheBoxsSizeAndMovingShiftsItByWholeTexels) {
    const int size = 1024;
    LightBox a = fitLightBox(camera({20, 15, 20}, 200, -20), kFov, kAspect, 5.0f, 40.0f, kField, kLight, size);
    LightBox turned = fitLightBox(camera({20, 15, 20}, 137, 3), kFov, kAspect, 5.0f, 40.0f, kField, kLight, size);
    LightBox moved = fitLightBox(camera({20.37f, 15.1f, 19.2f}, 200, -20), kFov, kAspect, 5.0f, 40.0f, kField,
                                 kLight, size);
    // The scale of an ortho box is its projection's first two diagonal terms (times the rotation).
    glm::vec4 e = a.viewProjection * glm::vec4(1, 0, 0, 0), et = turned.viewProjection * glm::vec4(1, 0, 0, 0);
    EXPECT_FLOAT_EQ(glm::length(glm::vec2(e)), glm::length(glm::vec2(et))) << "same texel size";
    // A world point lands on the same place within a texel in both maps: the grid did not crawl.
    for (glm::vec3 p : {glm::vec3(0, -2, 0), glm::vec3(7.3f, -2, -11.1f), glm::vec3(-3, 1.5f, 4)}) {
        glm::vec2 ta = (glm::vec2(a.viewProjection * glm::vec4(p, 1)) * 0.5f + 0.5f) * float(size);
        glm::vec2 tm = (glm::vec2(moved.viewProjection * glm::vec4(p, 1)) * 0.5f + 0.5f) * float(size);
        glm::vec2 shift = tm - ta;
        EXPECT_GT(glm::length(shift), 0.5f) << "the camera moved far enough to move the box";
        EXPECT_NEAR(shift.x, std::round(shift.x), 2e-2f);
        EXPECT_NEAR(shift.y, std::round(shift.y), 2e-2f);
    }
}

TEST(Cascades, TheFixedBoxAroundTheFieldHoldsAllOfIt) {
    LightBox b = boxAround(kField, kLight);
    for (int c = 0; c < 8; ++c) {
        glm::vec3 corner(c & 1 ? kField.hi.x : kField.lo.x, c & 2 ? kField.hi.y : kField.lo.y,
                         c & 4 ? kField.hi.z : kField.lo.z);
        glm::vec4 p = b.viewProjection * glm::vec4(corner, 1);
        for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(p[k]), 1.0f + 1e-5f);
    }
    EXPECT_GT(b.depthRange, 900.0f);  // a kilometre of depth: why the bias is scaled by 30 m / range
}

TEST(Cascades, TheTextsTightBoxHoldsTheReceiversAndIsNoLargerThanTheSpheres) {
    glm::mat4 view = camera({-2, 8, 8}, 180, -30);  // looking down at a patch of the field
    LightBox tight = fitTightLightBox(view, kFov, kAspect, 0.1f, 40.0f, kField, kLight);
    LightBox sphere = fitLightBox(view, kFov, kAspect, 0.1f, 40.0f, kField, kLight, 1024);
    glm::mat4 toWorld = glm::inverse(view);
    for (float d : {0.1f, 40.0f})
        for (float sx : {-1.0f, 1.0f})
            for (float sy : {-1.0f, 1.0f}) {
                float h = d * std::tan(kFov / 2);
                glm::vec4 c = tight.viewProjection * (toWorld * glm::vec4(sx * h * kAspect, sy * h, -d, 1));
                EXPECT_LE(std::abs(c.x), 1.0f + 1e-5f);
                EXPECT_LE(std::abs(c.y), 1.0f + 1e-5f);
            }
    // A box's cross-section, from its clip-space corners taken back to world space.
    auto area = [](const LightBox& b) {
        glm::mat4 inv = glm::inverse(b.viewProjection);
        glm::vec3 o(inv * glm::vec4(-1, -1, 0, 1)), x(inv * glm::vec4(1, -1, 0, 1)), y(inv * glm::vec4(-1, 1, 0, 1));
        return glm::length(x - o) * glm::length(y - o);
    };
    EXPECT_LT(area(tight), area(sphere));
}
