// Lesson 17's quaternion helpers. The text's three functions keep their names and signatures;
// here they are correct on the inputs where the text's versions fail (lessons.md L17), and
// never return NaN. ogl:: holds the cookbook answers, ogl::baseline the text's versions as
// printed, kept to measure them against (tests/unit/quaternion_utils_test.cpp).
//
// Conventions: angles in radians; quaternions are glm::quat(w, x, y, z), unit length; a
// "rotation angle" is the angle the rotation turns by, twice the quaternion's half-angle.
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

// The shortest rotation that turns normalize(start) onto normalize(dest), accurate to a few
// float ulps for every pair, opposite and nearly opposite ones included. Opposite vectors turn
// by π about an axis perpendicular to start (picked from start alone, so it is repeatable).
// A zero-length or non-finite input gives the identity.
glm::quat RotationBetweenVectors(glm::vec3 start, glm::vec3 dest);

// The orientation that turns the object's front (+Z) onto normalize(direction) and its up (+Y)
// as close to desiredUp as possible: onto desiredUp's part perpendicular to direction.
// Zero or non-finite direction: the identity. desiredUp zero or parallel to direction (either
// sign): the up is undefined, so the result is the shortest turn from +Z onto direction alone.
glm::quat LookAt(glm::vec3 direction, glm::vec3 desiredUp);

// q1 turned toward q2 by exactly maxAngle of rotation along the shortest path (q and -q are the
// same rotation). Returns q2 when it is within maxAngle (+ kArrivalSlack, the float rounding of
// the steps before), q1 when maxAngle <= 0. So a gap of `angle` is closed in exactly
// ceil(angle / maxAngle) calls, or one fewer where angle / maxAngle lies just above an integer
// (by less than kArrivalSlack / maxAngle). A step below ~1e-7 rad is finer than a float
// quaternion resolves and may leave q1 as it is.
glm::quat RotateTowards(glm::quat q1, glm::quat q2, float maxAngle);

namespace ogl {

constexpr float kArrivalSlack = 1e-5f;  // radians

// The rotation angle from a to b, in [0, π]: |dot| makes q and -q the same rotation.
float angleBetween(glm::quat a, glm::quat b);
// Whether a and b turn by the same rotation, within toleranceRadians of rotation angle.
// The text's test, abs(dot(a, b) - 1) < 0.001, calls q and -q different.
bool sameRotation(glm::quat a, glm::quat b, float toleranceRadians = 1e-3f);
// p rotated by q about origin (the text's origin + q * (p - origin)).
glm::vec3 rotatePoint(glm::quat q, glm::vec3 p, glm::vec3 origin = glm::vec3(0.0f));
// Spherical interpolation from a (t = 0) to b (t = 1) along the shortest path; glm::mix on
// quaternions may take the long one.
glm::quat interpolate(glm::quat a, glm::quat b, float t);
// first, then second: like matrices, the rotation applied first stands on the right.
glm::quat accumulate(glm::quat first, glm::quat second);

// The text's functions step by step, for comparison only: they divide by zero, turn the
// wrong amount and return NaN on the inputs above.
namespace baseline {
// The text, except angleAxis(π) for its angleAxis(180.0f): the text wrote degrees for GLM
// <= 0.9.5; GLM 0.9.9 reads 180 as radians, which is no half turn at all.
glm::quat RotationBetweenVectors(glm::vec3 start, glm::vec3 dest);
// The text: no guard for a zero direction or an up parallel to it (NaN).
glm::quat LookAt(glm::vec3 direction, glm::vec3 desiredUp);
// The text: compares maxAngle with the half-angle, and slerps with maxAngle in the weights.
glm::quat RotateTowards(glm::quat q1, glm::quat q2, float maxAngle);
}  // namespace baseline

}  // namespace ogl
