// Going further, fill rate (--particle-mesh tight): the tight particle. particle.mesh's polygons,
// one for each of the texture's finest mip levels, each checked against the texels with alpha of
// its level and the finer ones (read back), so what they leave out is transparent: the picture is
// the quad's. The shader picks a particle's polygon by the coarsest level its size on screen reads;
// coarser than the last, or under 24 pixels tall, the quad. Each corner goes in the fan with the
// quad's corner of its quadrant, which the shader takes there (a fan with zero-area triangles).
// 0 corners: quads, and why on stderr.
#pragma once
#include <GL/glew.h>

#include <vector>

#include "common/framework/app.hpp"

struct TightParticle {
    GLsizei cornerCount = 0;
    GLint levels = 0, textureMaxLevel = 0;
    std::vector<GLfloat> corners;  // levels x cornerCount corners, x y about the quad's centre
    GLuint quadCorners = 0;        // the fan's attribute 0: each corner's quad corner

    static constexpr int kMaxLevels = 8;  // TightCorners[] in Particle.vertexshader holds 8 x 8

    static std::vector<ogl::Knob> knobs();  // --particle-mesh
    // The mesh for particle.DDS (`Texture`), read and checked once, when the fountain is made.
    void make(GLuint Texture);
    // This frame's corners: the tight polygon (a fan) with --particle-mesh tight, else the quad
    // (GL_TRIANGLE_STRIP of 4): fewer fragments for the same picture, which pays where they are the
    // cost (large particles). (The atlas's frames are not particle.DDS: the mesh was made for that,
    // so animated particles are quads.)
    bool drawn(ogl::App& app, bool animate) const;
    // After glUseProgram: the particle program's TightLevels (0 when `tight` is off: the quad) and,
    // when on, the corners.
    void setUniforms(GLuint programID, bool tight) const;
    // ParticlesCount instances of the fan (attribute 0 from quadCorners).
    void draw(GLsizei ParticlesCount) const { glDrawArraysInstanced(GL_TRIANGLE_FAN, 0, cornerCount, ParticlesCount); }
    void destroy();
};
