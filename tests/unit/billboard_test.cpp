// Lesson 18's billboard maths (tutorial18_particles/billboard): the screen position of solutions 1 and 3, with
// the w <= 0 test for points behind the camera, and the vertical billboard's right vector.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "tutorial18_particles/billboard.hpp"

namespace {

// The lesson's camera: 45° vertical field of view, 4:3, near 0.1, far 100, at (0,0,5) looking at -Z.
glm::mat4 viewProjection() {
    return glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 0.1f, 100.0f) *
           glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
}

// The text's test: divide by w, then call z < 0 "behind the camera".
bool textSaysBehind(const glm::mat4& VP, const glm::vec3& p) {
    glm::vec4 s = VP * glm::vec4(p, 1.0f);
    s /= s.w;
    return s.z < 0.0f;
}

}  // namespace

TEST(Billboard, PointsInFrontProjectToTheirScreenPosition) {
    const glm::mat4 VP = viewProjection();
    glm::vec2 ndc(9, 9);
    ASSERT_TRUE(ogl::billboardScreenPosition(VP, glm::vec3(0, 0, 0), ndc));
    EXPECT_NEAR(ndc.x, 0.0f, 1e-6f);
    EXPECT_NEAR(ndc.y, 0.0f, 1e-6f);
    // 5 m away the half-height of the view is 5·tan(22.5°), the half-width 4/3 of that.
    const float half = 5.0f * std::tan(glm::radians(22.5f));
    ASSERT_TRUE(ogl::billboardScreenPosition(VP, glm::vec3(1.0f, 0.5f, 0.0f), ndc));
    EXPECT_NEAR(ndc.x, 1.0f / (half * 4.0f / 3.0f), 1e-5f);
    EXPECT_NEAR(ndc.y, 0.5f / half, 1e-5f);
    // Off screen but in front still projects (the caller's quad is clipped).
    ASSERT_TRUE(ogl::billboardScreenPosition(VP, glm::vec3(50.0f, 0.0f, 0.0f), ndc));
    EXPECT_GT(ndc.x, 1.0f);
}

TEST(Billboard, PointsBehindTheCameraAreRejected) {
    const glm::mat4 VP = viewProjection();
    for (glm::vec3 p :
         {glm::vec3(0, 0, 6), glm::vec3(3, 2, 10), glm::vec3(0.5f, -0.5f, 5.01f), glm::vec3(0, 0, 1e6f)}) {
        glm::vec2 ndc(7, 7);
        EXPECT_FALSE(ogl::billboardScreenPosition(VP, p, ndc)) << p.x << "," << p.y << "," << p.z;
        EXPECT_EQ(ndc, glm::vec2(7, 7)) << "left alone";
    }
    glm::vec2 ndc;
    EXPECT_FALSE(ogl::billboardScreenPosition(VP, glm::vec3(1, 1, 5), ndc)) << "on the camera's plane: w = 0";
}

TEST(Billboard, TheTextsZBelowZeroTestMisclassifiesPointsBehindAndJustInFront) {
    const glm::mat4 VP = viewProjection();
    glm::vec2 ndc;
    // 1 m behind the camera: w < 0 flips z/w above 1, and the text draws it.
    const glm::vec3 behind(0, 0, 6);
    EXPECT_FALSE(ogl::billboardScreenPosition(VP, behind, ndc));
    EXPECT_FALSE(textSaysBehind(VP, behind)) << "the text's bug: a point behind the camera passes";
    // 0.15 m in front (near plane 0.1): z/w < 0, and the text hides a visible point.
    const glm::vec3 close(0, 0, 4.85f);
    EXPECT_TRUE(ogl::billboardScreenPosition(VP, close, ndc));
    EXPECT_TRUE(textSaysBehind(VP, close)) << "the text's bug: a point just in front is hidden";
    // Far enough in front both agree.
    EXPECT_FALSE(textSaysBehind(VP, glm::vec3(0, 0, 0)));
}

TEST(Billboard, VerticalBillboardsTurnAboutYOnlyAndFaceTheCamera) {
    const glm::vec3 center(0, 0.5f, 0);
    for (glm::vec3 camera : {glm::vec3(0, 0.5f, 5), glm::vec3(3, 4, 2), glm::vec3(-2, -6, -1), glm::vec3(1, 100, 0)}) {
        glm::vec3 right = ogl::verticalBillboardRight(center, camera, glm::vec3(1, 0, 0));
        EXPECT_EQ(right.y, 0.0f);
        EXPECT_NEAR(glm::length(right), 1.0f, 1e-6f);
        glm::vec3 toCamera = camera - center;
        EXPECT_NEAR(glm::dot(right, glm::vec3(toCamera.x, 0, toCamera.z)), 0.0f, 1e-5f);
        // Right points to the camera's right: the quad's front (right × up) faces the camera.
        EXPECT_GT(glm::dot(glm::cross(right, glm::vec3(0, 1, 0)), toCamera), 0.0f);
    }
    // Straight above: no horizontal direction to the camera; the camera's right, flattened.
    glm::vec3 right = ogl::verticalBillboardRight(center, glm::vec3(0, 10, 0), glm::vec3(0.6f, 0.8f, 0));
    EXPECT_NEAR(right.x, 1.0f, 1e-6f);
    EXPECT_EQ(right.y, 0.0f);
    right = ogl::verticalBillboardRight(center, center, glm::vec3(0, 1, 0));
    EXPECT_EQ(right, glm::vec3(1, 0, 0));
}
