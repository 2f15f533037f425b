// Lesson 16's slope-scaled shadow bias, `clamp(0.005*tan(acos(cosTheta)), 0, 0.01)`, computed so
// that it never divides by zero: tan(acos(c)) = sqrt(1 - c²) / c is infinite at c = 0 (light
// grazing the surface), where the text relies on the clamp to tame an infinity. Here the clamp is
// decided before dividing. tutorial16_shadowmaps/ShadowMapping.fragmentshader mirrors this line
// for line; keep the two the same.
#pragma once
#include <algorithm>
#include <cmath>

namespace ogl {

// cosTheta = dot(n, l); it is clamped to [0, 1] first (below 0 reads as 0, above 1 as 1).
// Returns a finite value in [0, maxBias] for every input (base, maxBias >= 0): maxBias for a NaN
// (a zero-length normal), at cosTheta <= 0 and wherever base * tan(theta) reaches it; 0 at
// cosTheta = 1. Non-increasing in cosTheta.
inline float slopeScaledBias(float cosTheta, float base = 0.005f, float maxBias = 0.01f) {
    if (std::isnan(cosTheta)) return maxBias;
    const float c = std::clamp(cosTheta, 0.0f, 1.0f);
    const float s = std::sqrt(std::max(0.0f, 1.0f - c * c));  // sin(theta)
    // base * s / c >= maxBias, tested without the division: also true at c = 0.
    if (base * s >= maxBias * c) return maxBias;
    return std::min(base * s / c, maxBias);  // c > 0 here; min: rounding may reach maxBias by an ulp
}

}  // namespace ogl
