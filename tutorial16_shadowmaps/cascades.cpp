#include "cascades.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "common/framework/gldebug.hpp"

namespace {

// The light's view: looking along -lightInvDir from the origin. Only its rotation matters to
// an orthographic box; the box's own bounds say where it is.
glm::mat4 lightView(glm::vec3 lightInvDir) {
    return glm::lookAt(glm::vec3(0.0f), -lightInvDir, glm::vec3(0, 1, 0));
}

// The scene's corners in light space: their z says how far toward the light the casters reach.
void lightSpaceBounds(const Bounds& scene, const glm::mat4& view, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(INFINITY), hi = glm::vec3(-INFINITY);
    for (int c = 0; c < 8; ++c) {
        glm::vec3 corner(c & 1 ? scene.hi.x : scene.lo.x, c & 2 ? scene.hi.y : scene.lo.y,
                         c & 4 ? scene.hi.z : scene.lo.z);
        glm::vec3 p = glm::vec3(view * glm::vec4(corner, 1.0f));
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
}

// An ortho box from light-space bounds in x and y and the depths [zLo, zHi] (the light looks
// toward -z, so the near plane is at -zHi).
LightBox box(const glm::mat4& view, float x0, float x1, float y0, float y1, float zLo, float zHi) {
    // A margin of 1 m in depth, so that the casters' and receivers' own faces are not clipped.
    LightBox b;
    b.viewProjection = glm::ortho(x0, x1, y0, y1, -zHi - 1.0f, -zLo + 1.0f) * view;
    b.depthRange = zHi - zLo + 2.0f;
    return b;
}

}  // namespace

LightBox boxAround(const Bounds& scene, glm::vec3 lightInvDir) {
    glm::mat4 view = lightView(lightInvDir);
    glm::vec3 lo, hi;
    lightSpaceBounds(scene, view, lo, hi);
    return box(view, lo.x, hi.x, lo.y, hi.y, lo.z, hi.z);
}

std::vector<float> practicalSplits(int n, float near, float far, float lambda) {
    std::vector<float> splits;
    for (int i = 1; i <= n; ++i) {
        float f = float(i) / float(n);
        float logarithmic = near * std::pow(far / near, f), uniform = near + (far - near) * f;
        splits.push_back(lambda * logarithmic + (1.0f - lambda) * uniform);
    }
    splits.back() = far;  // exactly, whatever pow rounds to
    return splits;
}

// The 8 corners of the view's slice [sliceNear, sliceFar], in world space.
static void sliceCorners(const glm::mat4& cameraView, float fovYRadians, float aspect, float sliceNear,
                         float sliceFar, glm::vec3 corners[8]) {
    glm::mat4 toWorld = glm::inverse(cameraView);
    const float t = std::tan(fovYRadians / 2);
    for (int c = 0; c < 8; ++c) {
        float d = c & 4 ? sliceFar : sliceNear;
        glm::vec3 view((c & 1 ? 1.0f : -1.0f) * d * t * aspect, (c & 2 ? 1.0f : -1.0f) * d * t, -d);
        corners[c] = glm::vec3(toWorld * glm::vec4(view, 1.0f));
    }
}

LightBox fitTightLightBox(const glm::mat4& cameraView, float fovYRadians, float aspect, float sliceNear,
                          float sliceFar, const Bounds& scene, glm::vec3 lightInvDir) {
    glm::vec3 corners[8];
    sliceCorners(cameraView, fovYRadians, aspect, sliceNear, sliceFar, corners);
    glm::mat4 view = lightView(lightInvDir);
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& c : corners) {
        glm::vec3 p = glm::vec3(view * glm::vec4(c, 1.0f));
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    // The receivers are both in the slice and in the scene: the light-space bounds of that
    // intersection lie inside both bounds (the text's bounding-box shortcut for the convex hulls).
    glm::vec3 sceneLo, sceneHi;
    lightSpaceBounds(scene, view, sceneLo, sceneHi);
    lo = glm::max(lo, sceneLo), hi = glm::min(hi, sceneHi);
    if (lo.x >= hi.x || lo.y >= hi.y) lo = sceneLo, hi = sceneHi;  // the view misses the scene
    LightBox b = box(view, lo.x, hi.x, lo.y, hi.y, sceneLo.z, sceneHi.z);
    b.splitFar = sliceFar;
    return b;
}

LightBox fitLightBox(const glm::mat4& cameraView, float fovYRadians, float aspect, float sliceNear, float sliceFar,
                     const Bounds& scene, glm::vec3 lightInvDir, int mapSize) {
    glm::vec3 corners[8], centre(0.0f);
    sliceCorners(cameraView, fovYRadians, aspect, sliceNear, sliceFar, corners);
    for (const glm::vec3& c : corners) centre += c / 8.0f;
    // The centroid lies on the view axis and the corners sit symmetrically around it, so the
    // radius does not change as the camera turns; rounded up to the centimetre against the float
    // noise of the rotation.
    float radius = 0.0f;
    for (const glm::vec3& c : corners) radius = std::max(radius, glm::length(c - centre));
    radius = std::ceil(radius * 100.0f) / 100.0f;

    glm::mat4 view = lightView(lightInvDir);
    glm::vec3 c = glm::vec3(view * glm::vec4(centre, 1.0f));
    const float texel = 2.0f * radius / float(mapSize);
    c.x = std::floor(c.x / texel) * texel, c.y = std::floor(c.y / texel) * texel;
    glm::vec3 lo, hi;
    lightSpaceBounds(scene, view, lo, hi);
    LightBox b = box(view, c.x - radius, c.x + radius, c.y - radius, c.y + radius, lo.z, hi.z);
    b.splitFar = sliceFar;
    return b;
}

std::string CascadedShadowMap::make(int cascades, int lightCount, int mapSize) {
    destroy();
    count = cascades, lights = lightCount, size = mapSize;
    boxes.assign(size_t(layers()), LightBox());
    // 24 bits: a fitted box spans the scene's whole depth toward the light, a kilometre on the
    // field, where 16 bits would step by 1.5 cm.
    glGenTextures(1, &depthTextures);
    glBindTexture(GL_TEXTURE_2D_ARRAY, depthTextures);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT24, mapSize, mapSize, layers(), 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, depthTextures, 0, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return std::string("the cascades' framebuffer is incomplete: ") + ogl::glFramebufferStatusName(status);
    return "";
}

void CascadedShadowMap::destroy() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &depthTextures);
    framebuffer = depthTextures = 0;
    count = lights = size = 0;
    boxes.clear();
}

void CascadedShadowMap::bindLayer(int i) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, depthTextures, 0, i);
    glViewport(0, 0, size, size);
}

void CascadedShadowMap::fit(const glm::mat4& cameraView, float fovYRadians, float aspect, float zFar,
                            const Bounds& scene, const std::vector<glm::vec3>& lightInvDirs) {
    // Shadows are needed only as far as the scene reaches in the view, not to the far plane.
    const float zNear = 0.1f;
    float farthest = zNear + 1.0f;
    for (int c = 0; c < 8; ++c) {
        glm::vec3 corner(c & 1 ? scene.hi.x : scene.lo.x, c & 2 ? scene.hi.y : scene.lo.y,
                         c & 4 ? scene.hi.z : scene.lo.z);
        farthest = std::max(farthest, -(cameraView * glm::vec4(corner, 1.0f)).z);
    }
    farthest = std::min(farthest, zFar);
    // lambda 0.75: mostly logarithmic, the usual choice for a ground seen to the horizon.
    std::vector<float> splits = practicalSplits(count, zNear, farthest, 0.75f);
    for (int light = 0; light < lights; ++light) {
        const glm::vec3 dir = lightInvDirs[size_t(light)];
        float sliceNear = zNear;
        for (int i = 0; i < count; ++i) {
            boxes[size_t(light * count + i)] =
                count == 1 ? fitTightLightBox(cameraView, fovYRadians, aspect, sliceNear, splits[0], scene, dir)
                           : fitLightBox(cameraView, fovYRadians, aspect, sliceNear, splits[size_t(i)], scene, dir,
                                         size);
            sliceNear = splits[size_t(i)];
        }
    }
}
