// Going further (--animate on): animated particles. Each particle's frame of particle_atlas.DDS
// (4x4 frames of a puff that swells and fades) is picked by its age in Particle.vertexshader
// (ANIMATE), as lesson 11 picks a glyph; the ages are a fourth per-particle attribute (3), streamed
// like the positions, and uploaded only while it is on.
#pragma once
#include <GL/glew.h>

#include <vector>

#include "common/framework/args.hpp"
#include "particles.hpp"

struct ParticleAtlas {
    GLuint atlasTexture = 0, particles_age_buffer = 0;

    static std::vector<ogl::Knob> knobs();  // --animate
    // The ages' buffer and attribute 3 (one a particle; off until `use`).
    void make();
    // The texture to draw, the atlas (loaded when first asked for) or particle.DDS, with attribute 3
    // on or off; 0: the atlas could not be loaded.
    GLuint use(bool animate, GLuint particleTexture);
    // In the upload pass, with --animate on: the ages' buffer orphaned, then each container's ages
    // (fillBuffers(true)) where its positions go.
    void orphan(int MaxParticles);
    void upload(GLintptr first, const ogl::ParticleSystem& container);
    void destroy();
};
