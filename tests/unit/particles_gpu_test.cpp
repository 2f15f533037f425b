// --sim gpu (tutorial18_particles/particles_gpu.hpp) against the CPU's ParticleSystem: the same seed spawns the
// same particles in both, in the same frames, and the shader steps them as the CPU does, so after
// hundreds of frames (past the 5 s life, the ring wrapped round) the same particles are alive, in
// the same order, at the same places within float rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "tutorial18_particles/particles.hpp"
#include "tutorial18_particles/particles_gpu.hpp"
#include "common/framework/resources.hpp"
#include "gl_fixture.hpp"

namespace {
class GpuParticles : public GLTest {};
}  // namespace

TEST_F(GpuParticles, SameLivePositionsAsTheCpuWithinRounding) {
    ogl::setResourceDirs({std::string(OGL_SOURCE_DIR) + "/tutorial18_particles"});
    ogl::ParticleSettings settings;
    settings.maxParticles = 16000;
    settings.rate = 3000;  // 15,000 alive at once: the ring of 16,000 wraps after 5.3 s
    settings.seed = 11;
    ogl::ParticleSystem cpu(settings);
    ogl::GpuParticleSystem gpu;
    ASSERT_EQ(gpu.make(settings, "ParticleSimulation.vertexshader"), "");
    const double dt = 1.0 / 60.0;
    const int frames = 420;  // 7 s
    for (int f = 0; f < frames; ++f) {
        cpu.simulate(dt, glm::vec3(0.0f));
        gpu.simulate(dt);
    }
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    GLint current = -1;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    EXPECT_EQ(current, 0) << "a step leaves the caller's program current, as it found it";
    EXPECT_GT(gpu.spawned(), uint64_t(settings.maxParticles)) << "the ring wrapped";
    ASSERT_EQ(gpu.ParticlesCount(), cpu.ParticlesCount());
    std::vector<glm::vec4> positions = gpu.readPositions();
    ASSERT_EQ(positions.size(), size_t(cpu.ParticlesCount()));
    // The tolerance: each step rounds the speed's and the position's sums once each (one ulp,
    // 2^-23 relative; the GPU may fuse a multiply and an add, rounding once where the CPU rounds
    // twice). Over a life of N = 300 steps the position gathers N ulps of itself (|p| < 30 m) and,
    // through the speed (|v| < 20 m/s), dt * N^2 / 2 ulps of the speed:
    // 300 * 30 * 1.19e-7 + (1/60) * 45000 * 20 * 1.19e-7 = 1.1e-3 + 1.8e-3 m. So 3e-3 m.
    const double tolerance = 3e-3;
    double worst = 0;
    for (size_t i = 0; i < positions.size(); ++i) {
        const ogl::Particle& p = cpu.container()[i];
        worst = std::max(worst, double(glm::length(glm::vec3(positions[i]) - p.pos)));
        ASSERT_EQ(positions[i].w, p.size) << i;
    }
    EXPECT_LT(worst, tolerance) << "the largest distance between a GPU and a CPU particle";
    gpu.destroy();
    ogl::setResourceDirs({});
}
