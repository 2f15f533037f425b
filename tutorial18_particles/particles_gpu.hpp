// Lesson 18's going further, simulation on the GPU (--sim gpu): positions and speeds advanced by
// transform feedback between two buffers, ping-pong (GL 3.3 core), while spawning and lifetimes
// stay on the CPU, as the text says. Every particle lives kParticleLife, so the container is a
// ring: new particles go after the newest, the oldest die first, and the live ones are one or two
// runs of slots. The CPU spawns exactly what ParticleSystem spawns (the same ParticleSpawner) and
// keeps each frame's batch with its remaining life, aged by the same float steps as the shader
// ages each particle, so both agree on who is alive; the GPU never reads anything back.
#pragma once
#include <GL/glew.h>

#include <deque>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "particles.hpp"

namespace ogl {

class GpuParticleSystem {
public:
    // The state's layout in each buffer: per slot, x y z size, then speed x y z and life.
    static constexpr GLsizei kStride = 8 * sizeof(GLfloat);

    // Buffers for settings.maxParticles slots and the program from `shaderFile` (its outputs
    // outPositionSize and outSpeedLife captured; its collision variants are built when a step
    // first asks for them); "" or why it failed.
    std::string make(const ParticleSettings& settings, const char* shaderFile);
    void destroy();
    bool made() const { return program_ != 0; }

    // --collide depth: what the particles bounce off, the surfaces the camera sees.
    struct DepthCollision {
        GLuint depthTexture = 0;  // window depths, the screen's size
        glm::mat4 viewProjection{1.0f};
        float restitution = 0.5f;
    };
    // --collide planes: solid boxes (at most 8), as ParticleSystem::collide takes them.
    struct PlaneCollision {
        const std::vector<ParticleCollider>* boxes = nullptr;
        float restitution = 0.5f;
    };
    // One frame: the CPU spawns what dt is due into the ring's next slots (uploaded where they
    // go), then the GPU steps every slot by dt, clamped as ParticleSystem clamps it (and, given
    // a collision, bounces them off the depths, texture unit 1 being used for them, or off the
    // boxes). "" or why it cannot (too many boxes, or the variant does not build).
    std::string simulate(double dt, const DepthCollision* depth = nullptr, const PlaneCollision* planes = nullptr);
    void setRate(double rate) { spawner_.setRate(rate); }
    void setGravity(float gravity) { gravity_ = gravity; }

    int MaxParticles() const { return max_; }
    int ParticlesCount() const { return count_; }
    // The live slots: `runs` (1 or 2) ranges [first, first + count) of the ring, oldest first.
    struct Run {
        int first = 0, count = 0;
    };
    std::vector<Run> liveRuns() const;
    // The buffer the last step wrote (x y z size at offset 0, kStride apart: attribute 1 of the
    // particle shader) and the colours (4 bytes a slot, written at spawn).
    GLuint stateBuffer() const { return state_[current_]; }
    GLuint colorBuffer() const { return color_; }
    // The live particles' x y z size, oldest first (read back: for tests).
    std::vector<glm::vec4> readPositions() const;
    uint64_t spawned() const { return spawned_; }

private:
    // The step's program for these collisions (depth wins), built on first use; 0 if it cannot be.
    GLuint program(bool depth, bool planes);

    std::string shaderFile_;
    ParticleSpawner spawner_{ParticleSettings()};
    float gravity_ = -9.81f;
    int max_ = 0, head_ = 0, count_ = 0;  // the next slot to spawn into; live slots end at head_
    struct Batch {
        int count;
        float life;  // what the shader's life of each of them is now
    };
    std::deque<Batch> batches_;  // oldest first
    GLuint program_ = 0, collideProgram_ = 0, planesProgram_ = 0, state_[2] = {0, 0}, color_ = 0, vertexArrays_[2] = {0, 0};
    int current_ = 0;
    uint64_t spawned_ = 0;
};

}  // namespace ogl
