#include "particle_atlas.hpp"

#include "common/texture.hpp"
#include "make_buffer.hpp"

std::vector<ogl::Knob> ParticleAtlas::knobs() {
    return {ogl::Knob::choice("animate", "off",
                              "particles: on picks each particle's frame of particle_atlas.DDS (4x4 frames of "
                              "a puff that swells and fades) by its age",
                              {"off", "on"})};
}

void ParticleAtlas::make() {
    particles_age_buffer = makeBuffer(0, NULL, GL_STREAM_DRAW);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, (void*)0);  // enabled with --animate on
    glVertexAttribDivisor(3, 1);
}

GLuint ParticleAtlas::use(bool animate, GLuint particleTexture) {
    if (animate && !atlasTexture && !(atlasTexture = loadDDS("particle_atlas.DDS"))) return 0;
    if (animate) glEnableVertexAttribArray(3);
    else glDisableVertexAttribArray(3);
    return animate ? atlasTexture : particleTexture;
}

void ParticleAtlas::orphan(int MaxParticles) {
    glBindBuffer(GL_ARRAY_BUFFER, particles_age_buffer);
    glBufferData(GL_ARRAY_BUFFER, MaxParticles * sizeof(GLfloat), NULL, GL_STREAM_DRAW);
}

void ParticleAtlas::upload(GLintptr first, const ogl::ParticleSystem& container) {
    glBindBuffer(GL_ARRAY_BUFFER, particles_age_buffer);
    glBufferSubData(GL_ARRAY_BUFFER, first * GLintptr(sizeof(GLfloat)), container.ParticlesCount() * sizeof(GLfloat),
                    container.g_particule_age_data());
}

void ParticleAtlas::destroy() {
    glDeleteBuffers(1, &particles_age_buffer);
    glDeleteTextures(1, &atlasTexture);
    *this = ParticleAtlas();
}
