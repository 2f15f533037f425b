#include "billboard.hpp"

#include <cmath>

namespace ogl {

bool billboardScreenPosition(const glm::mat4& VP, const glm::vec3& p, glm::vec2& ndc) {
    glm::vec4 BillboardPos_screenspace = VP * glm::vec4(p, 1.0f);
    // Behind the camera (or on its plane): don't display it. Tested before the division.
    if (!(BillboardPos_screenspace.w > 0.0f)) return false;
    glm::vec2 xy = glm::vec2(BillboardPos_screenspace) / BillboardPos_screenspace.w;
    if (!std::isfinite(xy.x) || !std::isfinite(xy.y)) return false;
    ndc = xy;
    return true;
}

glm::vec3 verticalBillboardRight(const glm::vec3& center, const glm::vec3& cameraPosition,
                                 const glm::vec3& cameraRight) {
    glm::vec3 toCamera = cameraPosition - center;
    glm::vec3 right = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(toCamera.x, 0.0f, toCamera.z));
    float length = glm::length(right);
    if (length > 1e-6f * (glm::length(toCamera) + 1e-30f)) return right / length;
    glm::vec3 flat(cameraRight.x, 0.0f, cameraRight.z);
    length = glm::length(flat);
    return length > 1e-6f ? flat / length : glm::vec3(1.0f, 0.0f, 0.0f);
}

}  // namespace ogl
