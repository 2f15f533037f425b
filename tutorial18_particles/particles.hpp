// Lesson 18's particle container: spawning, simulation, far-to-near sorting and the two arrays the
// GPU draws from, with the text's names where it has them (Particle, ParticlesCount,
// g_particule_position_size_data, g_particule_color_data, SortParticles, FindUnusedParticle).
//
// ogl::ParticleSystem fixes what the text gets wrong (lessons.md L18):
//  - Live particles are kept packed at the front of the container, in spawn order (a stable
//    compaction inside the simulation loop), so the loop costs the live count, not MaxParticles.
//    The slots past the live ones are the free stack: spawning takes the first of them, one slot
//    looked at per particle, never a scan.
//  - Full container: new particles are DROPPED (counted in stats().dropped). The survivors keep
//    their paths; the text's FindUnusedParticle instead overwrites particle 0 forever.
//  - A particle whose life reaches <= 0 dies in that frame and is not drawn (the text counts it and
//    draws a stale slot; its "life < 0" free test also never frees a life of exactly 0).
//  - Spawns: rate × dt per frame, the fraction carried to the next frame so that low rates still
//    spawn (the text truncates each frame's count to an int: 30/s at 60 Hz never spawns), and at
//    most rate × kParticleSpawnStep (160 at 10,000/s, the text's cap; rounded up to a whole
//    particle) so that one long frame does not flood the next.
//  - Huge steps: a frame longer than kParticleMaxStep is simulated as kParticleMaxStep (the
//    fountain runs slow through a hitch instead of jumping, as the text's spawn cap does for
//    spawning); a step that is not > 0 (0, negative, NaN) moves nothing.
//  - Gravity: the text's `speed += g * dt * 0.5f` is kept, 0.5 included. In a velocity update that
//    factor simply halves gravity (it is not the ½ of ½at²); it gives the fountain the text's shape
//    (up about 10 m and back down within the 5 s life), so --gravity is g and the particles fall
//    with g/2.
//  - Sorting happens after the simulation and before the buffers are filled, in the same frame
//    (the text sorts after filling them: one frame late).
#pragma once
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace ogl {

// CPU representation of a particle: the text's fields, plus the cameradistance it uses but forgets
// to declare. Every particle starts dead (life and cameradistance -1): the text's zero-initialised
// array has life 0, which its "life < 0" test never takes for free.
struct Particle {
    glm::vec3 pos = glm::vec3(0.0f), speed = glm::vec3(0.0f);
    unsigned char r = 0, g = 0, b = 0, a = 0;  // Color
    float size = 0.0f, angle = 0.0f, weight = 0.0f;
    float life = -1.0f;            // Remaining life of the particle. if <= 0 : dead and unused.
    float cameradistance = -1.0f;  // *Squared* distance to the camera. if dead : -1.0f

    // Sort in reverse order : far particles drawn first. (const: std::sort needs it; the text's is not)
    bool operator<(const Particle& that) const { return cameradistance > that.cameradistance; }
};

constexpr float kParticleLife = 5.0f;          // seconds
constexpr double kParticleSpawnStep = 0.016;   // at most 16 ms worth of new particles a frame
constexpr double kParticleMaxStep = 0.1;       // longest simulated step, seconds
const glm::vec3 kParticleEmitter(0.0f, 0.0f, -20.0f);

// Upstream's emitter: life 5 s at (0,0,-20), speed (0,10,0) + a random direction in [-1,1)³ × 1.5,
// colour random, alpha random/3, size in [0.1, 0.6). Draws from rng in a fixed order with our own
// uniform helpers (std::uniform_*_distribution differs between standard libraries).
Particle newParticle(std::mt19937& rng);

// Lesson 18's going further, several particle systems: a fountain of its own, somewhere else, its
// particles' random colours times its tint.
struct ParticleSource {
    glm::vec3 emitter = kParticleEmitter;
    glm::vec3 tint = glm::vec3(1.0f);
};

struct ParticleSettings {
    // Where new particles come from, in turn (one container for several systems: --container
    // shared); empty: the text's one emitter, untinted.
    std::vector<ParticleSource> sources;
    int maxParticles = 100000;
    double rate = 10000.0;   // new particles per second
    float gravity = -9.81f;  // along y, m/s² (particles fall with half of it, see above)
    uint32_t seed = 1;
};

enum class ParticleSort {
    Std,   // the text's std::sort (of the live particles' indices) by cameradistance, descending
    Fast,  // LSD radix sort on the distance's float bits (monotonic for floats >= 0), stable
    None,  // spawn order, oldest first
};
// "std" / "fast" / "none"; false for anything else.
bool parseParticleSort(const std::string& name, ParticleSort& out);

// A tighter particle than the quad (lesson 18's going further: fill rate is the particles' cost):
// convex polygons in the texture's UV square (v up), counter-clockwise, drawn as a triangle fan,
// one for each mip level from 0 that a polygon can serve (coarser levels blur alpha out to the
// quad's corners). tools/assetgen writes particle.mesh for the generated particle.DDS: a
// "level N" line, then one "u v" line a corner, for N = 0, 1, ... in order.
struct ParticleMesh {
    std::vector<std::vector<glm::vec2>> levels;  // levels[N]: the polygon for reads of levels <= N
};
// Reads particle.mesh text: at least one level, each with the same number of corners (3 to 8), each
// corner in [0,1]², each polygon convex and counter-clockwise. False with "name:line: reason" in
// `error`.
bool parseParticleMesh(const std::string& text, const std::string& name, ParticleMesh& mesh, std::string& error);
// Whether every texel of an RGBA8 picture (rows bottom first, as GL reads them) with alpha > 0 lies
// inside the polygon, grown by the half texel around it that bilinear filtering reaches; if not, `error`
// names one.
bool polygonCoversTexels(const std::vector<glm::vec2>& polygon, const std::vector<uint8_t>& rgba, int width,
                         int height, std::string& error);

// Lesson 18's going further, particle physics: a solid box the particles bounce off (the yard's
// floor slab and boxes, each face a plane on the CPU). Bounds min < max on every axis.
struct ParticleCollider {
    glm::vec3 min, max;
};

// Counters for tests and benchmarks; totals since construction.
struct ParticleStats {
    uint64_t spawned = 0;         // particles created
    uint64_t dropped = 0;         // spawns refused because the container was full
    uint64_t died = 0;
    uint64_t slotsInspected = 0;  // container slots looked at to place new particles
    uint64_t simulated = 0;       // particle steps (the simulation's cost)
    uint64_t bounces = 0;         // collisions resolved by collide()
};

// How ParticleSystem spawns: how many a frame's dt is due (the fraction carried, at most 16 ms
// worth), and each new particle (the random draws in order, the sources in turn). Its own class so
// that a container elsewhere (the GPU's: particles_gpu.hpp) spawns exactly the same particles.
class ParticleSpawner {
public:
    explicit ParticleSpawner(const ParticleSettings& settings);
    // rate × dt plus the carried fraction, at most ceil(rate × kParticleSpawnStep).
    int due(double dt);
    Particle next();
    void setRate(double rate);
    double rate() const { return rate_; }

private:
    double rate_, carry_ = 0.0;
    std::vector<ParticleSource> sources_;
    size_t nextSource_ = 0;
    std::mt19937 rng_;
};

class ParticleSystem {
public:
    explicit ParticleSystem(const ParticleSettings& settings);

    // One frame of the text: spawn what this frame's dt is due, then step every live particle.
    void simulate(double dt, const glm::vec3& CameraPosition) {
        emit(dt);
        step(dt, CameraPosition);
    }
    // Spawns rate × dt particles plus the carried fraction, at most ceil(rate × kParticleSpawnStep);
    // returns how many were due (some may have been dropped when full).
    int emit(double dt);
    // Spawns n particles now.
    void spawn(int n);
    // Ages every live particle by the clamped dt, kills those whose life reaches <= 0, applies
    // gravity, moves the rest and stores their squared distance to the camera.
    void step(double dt, const glm::vec3& CameraPosition);
    // After step(), with the same dt: each live particle that moved into a collider this step is
    // put back where its path entered it, on the face it crossed, and bounces: its speed across
    // that face is reversed and multiplied by `restitution` (its kinetic energy across the face by
    // restitution²), its speed along the face kept (no friction). The step's rest is not moved
    // again. Colliders are solid: a particle never ends a step inside one (nor spawns there: the
    // emitter must be outside them). Returns the bounces.
    int collide(double dt, const std::vector<ParticleCollider>& colliders, float restitution);
    // How many live particles are strictly inside one of the boxes (0 after collide()).
    int countInside(const std::vector<ParticleCollider>& colliders) const;
    // --collide depth on the CPU, after step() with the same dt: the surfaces the camera sees, as
    // window depths (0..1, rows bottom first, 1 where nothing is) under viewProjection. A particle
    // whose step took it from in front of that surface to behind it stays where it was, its speed
    // across the surface reversed and times `restitution`, the surface's normal taken from the
    // depths around; one that was behind already moves on (passing behind a box). The same test
    // as --sim gpu's (ParticleSimulation.vertexshader). Returns the bounces.
    struct SceneDepths {
        const float* depth = nullptr;
        int width = 0, height = 0;
        glm::mat4 viewProjection{1.0f};
    };
    int collideWithDepths(double dt, const SceneDepths& scene, float restitution);
    // Orders this frame's live particles far to near (None: spawn order).
    void sort(ParticleSort mode);
    // Fills g_particule_position_size_data (x, y, z, size) and g_particule_color_data (r, g, b, a)
    // for the live particles in the order of the last sort() (spawn order if not sorted since
    // the last step); with `ages` (lesson 18's --animate on) g_particule_age_data too, each
    // particle's age in [0, 1) (1 - life / kParticleLife); without, a fountain that does not
    // animate pays nothing for it.
    void fillBuffers(bool ages = false);

    // Changes while it runs (--set, the overlay): rate and gravity apply from the next frame;
    // a new size keeps the live particles, the oldest first, as many as fit.
    void setRate(double rate) { spawner_.setRate(rate); }
    void setGravity(float gravity) { gravity_ = gravity; }
    void resize(int maxParticles);

    int ParticlesCount() const { return count_; }
    int MaxParticles() const { return int(ParticlesContainer_.size()); }
    int freeCount() const { return MaxParticles() - count_; }
    double rate() const { return spawner_.rate(); }
    const ParticleStats& stats() const { return stats_; }
    // The container: slots [0, ParticlesCount()) are the live particles in storage order.
    const std::vector<Particle>& container() const { return ParticlesContainer_; }
    // The draw order of the last sort(): indices into container(), ParticlesCount() of them.
    const std::vector<uint32_t>& drawOrder() const { return order_; }
    const float* g_particule_age_data() const { return age_.data(); }
    const float* g_particule_position_size_data() const { return positionSize_.data(); }
    const unsigned char* g_particule_color_data() const { return color_.data(); }

    // Checks the invariants (for tests; O(MaxParticles)): the first ParticlesCount() slots alive
    // with finite state, the rest dead, the draw order a permutation of the live slots.
    bool consistent(std::string* why = nullptr) const;

private:
    std::vector<Particle> ParticlesContainer_;
    int count_ = 0;
    std::vector<uint32_t> order_, scratch_;
    std::vector<uint32_t> keys_, keysScratch_;
    bool orderValid_ = false;
    std::vector<float> positionSize_;
    std::vector<unsigned char> color_;
    std::vector<float> age_;
    ParticleSpawner spawner_;
    float gravity_;
    glm::vec3 lastCamera_ = glm::vec3(0.0f);  // step()'s, for the distances collide() changes
    ParticleStats stats_;
};

// The text's algorithm as it is written (lessons.md L18), for benchmarks and for tests to compare
// with. Kept as the text has them: the loop over all MaxParticles, FindUnusedParticle's linear scan
// from LastUsedParticle with "return 0" (overwrite particle 0) when full, the int-truncated spawn
// count, ParticlesCount++ for a particle that just died (a stale slot is drawn), the buffers filled
// before SortParticles() sorts the whole container (so the order shown is one frame old), and the
// "life < 0" free test (a life of exactly 0 is neither alive nor free). Changed only so that it
// works at all: every particle starts dead (Particle's defaults), and a seeded std::mt19937 with
// newParticle() replaces rand().
namespace baseline {

class ParticleSystem {
public:
    explicit ParticleSystem(const ParticleSettings& settings);

    // Spawn, simulate and fill, then SortParticles(): one frame as upstream does it.
    void frame(double delta, const glm::vec3& CameraPosition) {
        spawn(delta);
        simulate(delta, CameraPosition);
        SortParticles();
    }
    void spawn(double delta);  // newparticles = (int)(delta*rate), at most (int)(0.016f*rate)
    int FindUnusedParticle();
    void simulate(double delta, const glm::vec3& CameraPosition);  // also fills the GPU arrays
    void SortParticles();

    int aliveCount() const;  // particles with life > 0 (ParticlesCount also counts those just died)

    std::vector<Particle> ParticlesContainer;
    int MaxParticles;
    int LastUsedParticle = 0;
    int ParticlesCount = 0;
    std::vector<float> g_particule_position_size_data;
    std::vector<unsigned char> g_particule_color_data;
    uint64_t slotsInspected = 0;  // by FindUnusedParticle, total
    double rate;
    float gravity;
    std::mt19937 rng;
};

}  // namespace baseline
}  // namespace ogl
