#include "quaternion_utils.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace {

const glm::quat kIdentity(1.0f, 0.0f, 0.0f, 0.0f);  // modern GLM leaves quat() uninitialised

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// v / |v|, scaled by its largest component first so that tiny and huge vectors neither
// underflow nor overflow. False for a zero or non-finite v.
bool safeNormalize(glm::vec3 v, glm::vec3& out) {
    if (!finite(v)) return false;
    float m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (m == 0.0f) return false;
    v /= m;
    out = v / glm::length(v);
    return true;
}

// A unit vector perpendicular to the unit vector a: crossed with the coordinate axis least
// aligned with a, which is never close to parallel (|cross| >= sqrt(2/3)).
glm::vec3 anyPerpendicular(glm::vec3 a) {
    glm::vec3 d = glm::abs(a);
    glm::vec3 axis = d.x <= d.y && d.x <= d.z ? glm::vec3(1, 0, 0) : d.y <= d.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    return glm::normalize(glm::cross(a, axis));
}

// The angle between two unit quaternions as 4-vectors (half the rotation angle between them).
// atan2 of the chord lengths stays accurate near 0, where acos(dot) loses half the digits.
float halfAngle(glm::quat a, glm::quat b) { return 2.0f * std::atan2(glm::length(a - b), glm::length(a + b)); }

// From unit q, `angle` along the great circle of the 4-sphere toward unit p (p != ±q):
// q·cos + e·sin, with e the unit tangent at q pointing at p.
bool turnToward(glm::quat q, glm::quat p, float angle, glm::quat& out) {
    glm::quat e = p - glm::dot(q, p) * q;
    float len = glm::length(e);
    if (!(len > 0.0f)) return false;  // p == q: no direction to turn in
    e = e * (1.0f / len);
    out = glm::normalize(std::cos(angle) * q + std::sin(angle) * e);
    return true;
}

}  // namespace

glm::quat RotationBetweenVectors(glm::vec3 start, glm::vec3 dest) {
    glm::vec3 a, b;
    // Fix: zero-length input gives the identity (the text's normalize returns NaN).
    if (!safeNormalize(start, a) || !safeNormalize(dest, b)) return kIdentity;
    glm::vec3 c = glm::cross(a, b);
    // Fix: the angle from atan2(sin, cos) is accurate near 0 and π alike; the text's
    // sqrt(2(1+cos)) keeps about one digit at cos = -1 + 1e-7 (1 + cos cancels).
    float angle = std::atan2(glm::length(c), glm::dot(a, b));
    // Fix: the axis keeps only its part perpendicular to a. cross(a, b) is tiny for nearly
    // opposite vectors and its rounding error would tilt it toward a; rotating a about an
    // axis exactly perpendicular to it by `angle` then lands on b to a few ulps.
    glm::vec3 axis;
    if (!safeNormalize(c - glm::dot(c, a) * a, axis))
        axis = anyPerpendicular(a);  // Fix: equal or exactly opposite: any axis ⊥ a, and π in radians
    float s = std::sin(0.5f * angle);
    return glm::quat(std::cos(0.5f * angle), axis.x * s, axis.y * s, axis.z * s);
}

glm::quat LookAt(glm::vec3 direction, glm::vec3 desiredUp) {
    glm::vec3 forward;
    if (!safeNormalize(direction, forward)) return kIdentity;  // Fix: no direction, no turn
    // Turn the object's front (+Z) onto the direction.
    glm::quat rot1 = RotationBetweenVectors(glm::vec3(0, 0, 1), forward);

    // desiredUp made perpendicular to the direction (the text's two cross products), in
    // double: when up is nearly parallel to the direction this part is small and float
    // cancellation would leave it pointing anywhere.
    glm::vec3 upUnit;
    if (!safeNormalize(desiredUp, upUnit)) return rot1;  // Fix: zero up: keep rot1's up
    glm::dvec3 f(forward), u(upUnit);
    glm::dvec3 upPerp = u - glm::dot(u, f) * f;
    // Fix: up parallel to the direction (within 1e-6 rad, either sign) leaves no up to turn
    // to; the text's crosses give 0 there and RotationBetweenVectors(newUp, 0) is NaN.
    if (glm::length(upPerp) < 1e-6) return rot1;

    // Because of rot1, the object's up is somewhere around the direction: turn it about the
    // direction onto upPerp. Fix: the text's RotationBetweenVectors(newUp, desiredUp) picks a
    // fallback axis off the direction when newUp is opposite desiredUp, tilting the front.
    glm::dvec3 newUp(rot1 * glm::vec3(0, 1, 0));
    double angle = std::atan2(glm::dot(f, glm::cross(newUp, upPerp)), glm::dot(newUp, upPerp));
    glm::quat rot2 = glm::angleAxis(float(angle), forward);
    return glm::normalize(rot2 * rot1);  // remember, in reverse order
}

glm::quat RotateTowards(glm::quat q1, glm::quat q2, float maxAngle) {
    // Fix: only maxAngle <= 0 (or NaN) stops it; the text's `< 0.001` froze it at 1 rad/s above 1000 fps.
    if (!(maxAngle > 0.0f)) return q1;
    glm::quat from = glm::normalize(q1), to = glm::normalize(q2);
    if (glm::dot(from, to) < 0.0f) to = -to;  // the same rotation, along the short path
    // Fix: the text compares maxAngle with acos(dot), the half-angle; a rotation turns by twice it.
    float angle = 2.0f * halfAngle(from, to);
    if (angle <= maxAngle + ogl::kArrivalSlack) return q2;  // we arrived
    // Fix: move exactly maxAngle/2 of half-angle along the arc; the text puts the clamped
    // angle into the slerp weights and moves less than that.
    glm::quat res;
    if (!turnToward(from, to, 0.5f * maxAngle, res)) return q2;
    return res;
}

namespace ogl {

float angleBetween(glm::quat a, glm::quat b) {
    a = glm::normalize(a);
    b = glm::normalize(b);
    if (glm::dot(a, b) < 0.0f) b = -b;  // |dot|: q and -q are one rotation
    return 2.0f * halfAngle(a, b);
}

bool sameRotation(glm::quat a, glm::quat b, float toleranceRadians) { return angleBetween(a, b) <= toleranceRadians; }

glm::vec3 rotatePoint(glm::quat q, glm::vec3 p, glm::vec3 origin) { return origin + q * (p - origin); }

glm::quat interpolate(glm::quat a, glm::quat b, float t) {
    a = glm::normalize(a);
    b = glm::normalize(b);
    if (glm::dot(a, b) < 0.0f) b = -b;  // short path
    glm::quat res;
    if (!turnToward(a, b, t * halfAngle(a, b), res)) return a;  // a == b
    return res;
}

// The quaternion product applies its right operand first, as matrices do: q2*q1*p = q2*(q1*p).
glm::quat accumulate(glm::quat first, glm::quat second) { return second * first; }

namespace baseline {

glm::quat RotationBetweenVectors(glm::vec3 start, glm::vec3 dest) {
    start = glm::normalize(start);
    dest = glm::normalize(dest);
    float cosTheta = glm::dot(start, dest);
    glm::vec3 rotationAxis;
    if (cosTheta < -1.0f + 0.001f) {
        // Opposite: an axis perpendicular to start, Z × start, else X × start.
        rotationAxis = glm::cross(glm::vec3(0, 0, 1), start);
        if (glm::dot(rotationAxis, rotationAxis) < 0.01f) rotationAxis = glm::cross(glm::vec3(1, 0, 0), start);
        rotationAxis = glm::normalize(rotationAxis);
        return glm::angleAxis(glm::pi<float>(), rotationAxis);  // the text: angleAxis(180.0f, …)
    }
    // Melax: w = cos(θ/2) = s/2, xyz = sin(θ/2)·axis = cross/s.
    rotationAxis = glm::cross(start, dest);
    float s = std::sqrt((1.0f + cosTheta) * 2.0f);
    float invs = 1.0f / s;
    return glm::quat(s * 0.5f, rotationAxis.x * invs, rotationAxis.y * invs, rotationAxis.z * invs);
}

glm::quat LookAt(glm::vec3 direction, glm::vec3 desiredUp) {
    glm::quat rot1 = RotationBetweenVectors(glm::vec3(0, 0, 1), direction);
    glm::vec3 right = glm::cross(direction, desiredUp);
    desiredUp = glm::cross(right, direction);
    glm::vec3 newUp = rot1 * glm::vec3(0, 1, 0);
    glm::quat rot2 = RotationBetweenVectors(newUp, desiredUp);
    return rot2 * rot1;
}

glm::quat RotateTowards(glm::quat q1, glm::quat q2, float maxAngle) {
    if (maxAngle < 0.001f) return q1;
    float cosTheta = glm::dot(q1, q2);
    if (cosTheta > 0.9999f) return q2;
    if (cosTheta < 0.0f) {
        q1 = q1 * -1.0f;
        cosTheta *= -1.0f;
    }
    float angle = std::acos(cosTheta);
    if (angle < maxAngle) return q2;
    float fT = maxAngle / angle;
    angle = maxAngle;
    glm::quat res = (std::sin((1.0f - fT) * angle) * q1 + std::sin(fT * angle) * q2) / std::sin(angle);
    return glm::normalize(res);
}

}  // namespace baseline

}  // namespace ogl
