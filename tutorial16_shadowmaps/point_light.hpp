// Going further: a point light's shadows (--light point). The text: "mostly the same, but with a
// depth cube map: six textures, one on each face of a cube, looked up by a direction instead of
// UVs". Each face is drawn in a pass of its own, a 90-degree frustum from the lamp: each pass's
// frustum clips away what lies outside its face, where a geometry shader (layered rendering)
// would send every triangle to all six faces, and llvmpipe runs that stage on its CPU as well.
// Faces hold distance from the lamp over kFar, not depth, so one comparison in the shader works
// whichever face the direction lands on.
#pragma once
#include <GL/glew.h>

#include <string>

#include <glm/glm.hpp>

struct PointShadowMap {
    static constexpr float kNear = 0.05f, kFar = 60.0f;  // metres: the room's far corner is 25 m off
    GLuint framebuffer = 0, cube = 0;
    int size = 0;

    std::string make(int faceSize);  // "" or why it failed
    void destroy();
    bool made() const { return framebuffer != 0; }
    // Points the framebuffer at face i (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), viewport on all of it.
    void bindFace(int i) const;
    // Face i's projection * view from `lamp`, with the cube map's own axes (its faces' s and t
    // run along -z, -y for +x and so on: the up vectors below make the pictures land that way).
    static glm::mat4 faceViewProjection(glm::vec3 lamp, int i);
};
