// Lesson 18's billboard helpers that are pure maths (no GL), so tests can reach them.
#pragma once
#include <glm/glm.hpp>

namespace ogl {

// Solution 1 (2D) and the check of solution 3: where the world point p lands on screen, as
// normalised device coordinates (x, y in [-1, 1] when on screen). False, leaving ndc alone, when p
// is not in front of the camera: clip w <= 0, tested BEFORE dividing. (The text divides by w first
// and then tests z < 0; dividing by a negative w flips the signs, so a point behind the camera gets
// z/w > 1 and passes, while a point just in front of it, nearer than about twice the near plane,
// gets z/w < 0 and is thrown away.) Also false when the result is not finite.
bool billboardScreenPosition(const glm::mat4& VP, const glm::vec3& p, glm::vec2& ndc);

// Solution 4, a billboard turning only about the world Y axis (trees, lamps): the horizontal unit
// vector to use as "right", perpendicular to the direction from the centre to the camera. When the
// camera is straight above or below the centre, that direction has no horizontal part; then the
// camera's own right vector, flattened, is used (and (1,0,0) if that is vertical too).
glm::vec3 verticalBillboardRight(const glm::vec3& center, const glm::vec3& cameraPosition,
                                 const glm::vec3& cameraRight);

}  // namespace ogl
