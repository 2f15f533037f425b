// Lesson 18's particle container (tutorial18_particles/particles): the paths against a closed form, the life and
// death bookkeeping, huge time steps, a full container, the sorts, and the text's own algorithm
// (ogl::baseline) with its bugs named.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tutorial18_particles/particles.hpp"

namespace {

const glm::vec3 kCamera(0.0f, 0.0f, 5.0f);  // the controls' start position
constexpr double kDt = 1.0 / 64.0;          // exact in binary: 5 s of life is exactly 320 steps
constexpr int kStepsOfLife = 320;

ogl::ParticleSettings settings(int max, double rate, uint32_t seed = 7) {
    ogl::ParticleSettings s;
    s.maxParticles = max;
    s.rate = rate;
    s.seed = seed;
    return s;
}

// The particles the system's generator makes, in spawn order.
std::vector<ogl::Particle> replaySpawns(uint32_t seed, size_t count) {
    std::mt19937 rng(seed);
    std::vector<ogl::Particle> out;
    for (size_t i = 0; i < count; ++i) out.push_back(ogl::newParticle(rng));
    return out;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

float distance2(const float* xyzs, const glm::vec3& camera) {
    glm::vec3 d = glm::vec3(xyzs[0], xyzs[1], xyzs[2]) - camera;
    return glm::dot(d, d);
}

using Position = std::array<float, 3>;
std::vector<Position> sortedPositions(const std::vector<ogl::Particle>& particles, size_t count) {
    std::vector<Position> out;
    for (size_t i = 0; i < particles.size(); ++i)
        if (i < count && particles[i].life > 0.0f)
            out.push_back({particles[i].pos.x, particles[i].pos.y, particles[i].pos.z});
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

TEST(Particles, StartEmptyWithEverySlotDead) {
    ogl::ParticleSystem system(settings(1000, 10000));
    EXPECT_EQ(system.ParticlesCount(), 0);
    EXPECT_EQ(system.freeCount(), 1000);
    for (const ogl::Particle& p : system.container()) {
        EXPECT_EQ(p.life, -1.0f);
        EXPECT_EQ(p.cameradistance, -1.0f);
    }
    std::string why;
    EXPECT_TRUE(system.consistent(&why)) << why;
}

// The semi-implicit Euler step (speed first, then position with the new speed) taken m times with
// step h from p0, v0 under the effective acceleration a sums exactly to
//   p_m = p0 + m·h·v0 + a·h²·m(m+1)/2   (= p0 + v0·t + ½·a·t² + ½·a·h·t, with t = m·h),
// the last term being the integrator's drift from the true parabola. The float run differs from it
// only by rounding: each step rounds the speed and the position once per component; all of them
// stay below 32 here (|pos| < 28, |speed| < 17), so one rounding is at most 2^-20 and after m <= 320
// steps the speed is off by at most m·2^-20 and the position by at most
// Σ_j (j·2^-20·h + 2·2^-20) <= 2^-20·(m²·h/2 + 2m) ≈ 1.4e-3. Hence 2e-3 m.
TEST(Particles, LivePositionsMatchTheClosedFormOfTheDiscreteBallisticSum) {
    constexpr uint32_t seed = 11;
    constexpr int kFrames = 400;  // past the first deaths at frame 320
    constexpr double kRate = 10000;  // 156.25 per frame at 1/64 s: 156, 156, 156, 157, ...
    ogl::ParticleSystem system(settings(60000, kRate, seed));
    std::vector<int> spawnFrame;  // the frame each particle (in spawn order) was born in
    for (int frame = 0; frame < kFrames; ++frame) {
        int due = int(std::floor((frame + 1) * kRate * kDt) - std::floor(frame * kRate * kDt));
        spawnFrame.insert(spawnFrame.end(), size_t(due), frame);
        system.simulate(kDt, kCamera);
        // Alive: born within the last 319 frames (m = frame + 1 - born steps taken, alive while m < 320).
        int alive = int(std::count_if(spawnFrame.begin(), spawnFrame.end(),
                                      [&](int born) { return frame + 1 - born < kStepsOfLife; }));
        ASSERT_EQ(system.ParticlesCount(), std::min<int>(int(spawnFrame.size()), alive)) << "frame " << frame;
    }
    EXPECT_EQ(system.stats().spawned, spawnFrame.size());
    EXPECT_EQ(system.stats().dropped, 0u);

    system.sort(ogl::ParticleSort::None);
    system.fillBuffers();
    const int live = system.ParticlesCount();
    const size_t firstAlive = spawnFrame.size() - size_t(live);  // oldest survivor, in spawn order
    std::vector<ogl::Particle> born = replaySpawns(seed, spawnFrame.size());
    const double a = double(-9.81f) * 0.5;  // the text's gravity, with its 0.5
    double worst = 0;
    for (int i = 0; i < live; ++i) {
        const size_t j = firstAlive + size_t(i);
        const int m = kFrames - spawnFrame[j];
        const ogl::Particle& p0 = born[j];
        double h = kDt, t = m * h;
        double predicted[3];
        for (int c = 0; c < 3; ++c) predicted[c] = double(p0.pos[c]) + t * double(p0.speed[c]);
        predicted[1] += a * h * h * m * (m + 1) / 2.0;
        const float* xyzs = system.g_particule_position_size_data() + 4 * i;
        for (int c = 0; c < 3; ++c) {
            ASSERT_NEAR(xyzs[c], predicted[c], 2e-3) << "particle " << j << " axis " << c << " after " << m << " steps";
            worst = std::max(worst, std::fabs(xyzs[c] - predicted[c]));
        }
        EXPECT_EQ(xyzs[3], p0.size);
        const ogl::Particle& q = system.container()[size_t(i)];  // None: storage is spawn order
        EXPECT_EQ(q.life, float(5.0 - t)) << "exact: multiples of 1/64";
        EXPECT_EQ(q.r, p0.r);
        EXPECT_EQ(system.g_particule_color_data()[4 * i + 3], p0.a);
    }
    RecordProperty("worst_position_error_m", std::to_string(worst));
}

TEST(Particles, BeforeAnyDeathEverySpawnedParticleIsAlive) {
    ogl::ParticleSystem system(settings(60000, 10000));
    for (int frame = 0; frame < 100; ++frame) system.simulate(kDt, kCamera);
    EXPECT_EQ(uint64_t(system.ParticlesCount()), system.stats().spawned);
    EXPECT_EQ(system.stats().died, 0u);
}

TEST(Particles, StayFiniteAndConsistentForHugeAndDegenerateSteps) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double dt : {0.0, 1e-6, 1.0 / 60.0, 0.5, 1.0, 10.0, 1e30, inf, nan, -1.0}) {
        SCOPED_TRACE("dt " + std::to_string(dt));
        ogl::ParticleSystem system(settings(3000, 10000));
        for (int frame = 0; frame < 80; ++frame) {
            system.simulate(dt, kCamera);
            system.sort(frame % 2 ? ogl::ParticleSort::Fast : ogl::ParticleSort::Std);
            system.fillBuffers();
            std::string why;
            ASSERT_TRUE(system.consistent(&why)) << why << " at frame " << frame;
            ASSERT_EQ(system.ParticlesCount() + system.freeCount(), 3000);
            for (int i = 0; i < system.ParticlesCount(); ++i) {
                const ogl::Particle& p = system.container()[size_t(i)];
                ASSERT_TRUE(finite(p.pos) && finite(p.speed)) << "particle " << i << " frame " << frame;
                ASSERT_LE(p.life, ogl::kParticleLife);
                const float* xyzs = system.g_particule_position_size_data() + 4 * i;
                ASSERT_TRUE(std::isfinite(xyzs[0]) && std::isfinite(xyzs[1]) && std::isfinite(xyzs[2]));
            }
        }
        // 16 ms worth of spawns at most per frame, and none for a step that is not > 0.
        uint64_t attempts = dt > 0 ? uint64_t(std::floor(10000 * std::min(dt, 0.016) * 80 + 1e-6)) : 0;
        EXPECT_EQ(system.stats().spawned + system.stats().dropped, attempts);
    }
}

TEST(Particles, AStepLongerThanTheMaximumIsSimulatedAsTheMaximum) {
    ogl::ParticleSystem capped(settings(10, 0)), exact(settings(10, 0));
    capped.spawn(5);
    exact.spawn(5);
    capped.step(10.0, kCamera);
    exact.step(ogl::kParticleMaxStep, kCamera);
    ASSERT_EQ(capped.ParticlesCount(), 5);
    EXPECT_EQ(std::memcmp(capped.container().data(), exact.container().data(), 5 * sizeof(ogl::Particle)), 0);
    EXPECT_FLOAT_EQ(capped.container()[0].life, ogl::kParticleLife - float(ogl::kParticleMaxStep));
}

TEST(Particles, AZeroStepChangesNothing) {
    ogl::ParticleSystem system(settings(5000, 10000));
    for (int frame = 0; frame < 30; ++frame) system.simulate(1.0 / 60.0, kCamera);
    std::vector<ogl::Particle> before = system.container();
    const int count = system.ParticlesCount();
    const ogl::ParticleStats stats = system.stats();
    system.simulate(0.0, kCamera);
    EXPECT_EQ(system.ParticlesCount(), count);
    EXPECT_EQ(system.stats().spawned, stats.spawned);
    EXPECT_EQ(std::memcmp(before.data(), system.container().data(), before.size() * sizeof(ogl::Particle)), 0);
}

TEST(Particles, AParticleDiesInTheFrameItsLifeReachesZeroAndIsNotDrawn) {
    ogl::ParticleSystem system(settings(10, 0));
    system.spawn(1);
    for (int step = 1; step < kStepsOfLife; ++step) system.step(kDt, kCamera);
    ASSERT_EQ(system.ParticlesCount(), 1);
    EXPECT_EQ(system.container()[0].life, float(kDt));
    system.step(kDt, kCamera);  // life becomes exactly 0
    EXPECT_EQ(system.ParticlesCount(), 0) << "a life of 0 is dead";
    EXPECT_EQ(system.freeCount(), 10);
    EXPECT_EQ(system.container()[0].life, -1.0f) << "its slot is marked free";
    system.spawn(1);
    EXPECT_EQ(system.ParticlesCount(), 1) << "and the slot is used again";
}

TEST(Particles, SimulationCostFollowsTheLiveCountNotTheContainerSize) {
    ogl::ParticleSystem system(settings(100000, 0));
    system.spawn(10);
    system.step(kDt, kCamera);
    system.step(kDt, kCamera);
    EXPECT_EQ(system.stats().simulated, 20u);
}

TEST(Particles, SpawningLooksAtOneSlotPerParticleAndDropsWhenFull) {
    ogl::ParticleSystem system(settings(100, 0));
    system.spawn(100);
    EXPECT_EQ(system.stats().slotsInspected, 100u) << "one slot per spawn, no scan";
    EXPECT_EQ(system.freeCount(), 0);
    std::vector<ogl::Particle> before = system.container();
    system.spawn(100000);  // into the full container
    EXPECT_EQ(system.stats().slotsInspected, 100u) << "a full container is known in O(1)";
    EXPECT_EQ(system.stats().dropped, 100000u);
    EXPECT_EQ(system.ParticlesCount(), 100);
    EXPECT_EQ(std::memcmp(before.data(), system.container().data(), before.size() * sizeof(ogl::Particle)), 0)
        << "the living are not overwritten";
    std::string why;
    EXPECT_TRUE(system.consistent(&why)) << why;
}

TEST(Particles, AFullContainerKeepsTheOldestAndDropsTheNew) {
    ogl::ParticleSystem system(settings(1000, 10000, 5));
    for (int frame = 0; frame < 60; ++frame) system.simulate(kDt, kCamera);
    EXPECT_EQ(system.ParticlesCount(), 1000);
    EXPECT_EQ(system.stats().spawned, 1000u);
    EXPECT_EQ(system.stats().spawned + system.stats().dropped, uint64_t(std::floor(60 * 156.25)));
    std::vector<ogl::Particle> born = replaySpawns(5, 1000);
    for (size_t i = 0; i < 1000; ++i) ASSERT_EQ(system.container()[i].size, born[i].size) << "the first 1000 spawned";
}

TEST(Particles, TheFractionIsCarriedSoThirtyPerSecondSpawnsEveryOtherFrameAt60Hz) {
    ogl::ParticleSystem system(settings(1000, 30));
    for (int frame = 0; frame < 600; ++frame) {
        uint64_t before = system.stats().spawned;
        system.emit(1.0 / 60.0);
        ASSERT_EQ(system.stats().spawned - before, frame % 2 == 1 ? 1u : 0u) << "frame " << frame;
    }
    EXPECT_EQ(system.stats().spawned, 300u) << "30 per second over 10 s";
    // The text truncates each frame's count to an int: 0.5 a frame is never a particle.
    ogl::baseline::ParticleSystem text(settings(1000, 30));
    for (int frame = 0; frame < 600; ++frame) text.spawn(1.0 / 60.0);
    EXPECT_EQ(text.aliveCount(), 0);
}

TEST(Particles, SpawnsAtMostSixteenMillisecondsWorthPerFrame) {
    for (double dt : {1.0 / 60.0, 0.1, 1.0}) {
        ogl::ParticleSystem system(settings(100000, 10000));
        for (int frame = 0; frame < 10; ++frame) EXPECT_EQ(system.emit(dt), 160) << "dt " << dt;
    }
}

TEST(Particles, NewParticlesAreUpstreamsAndRepeatWithTheSeed) {
    std::vector<ogl::Particle> a = replaySpawns(3, 2000), b = replaySpawns(3, 2000), c = replaySpawns(4, 2000);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(ogl::Particle)), 0);
    EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(ogl::Particle)), 0);
    for (const ogl::Particle& p : a) {
        EXPECT_EQ(p.life, 5.0f);
        EXPECT_EQ(p.pos, glm::vec3(0, 0, -20));
        EXPECT_TRUE(p.speed.x >= -1.5f && p.speed.x < 1.5f);
        EXPECT_TRUE(p.speed.y >= 8.5f && p.speed.y < 11.5f);
        EXPECT_TRUE(p.speed.z >= -1.5f && p.speed.z < 1.5f);
        EXPECT_LE(p.a, 85);  // rand()%256 / 3
        EXPECT_TRUE(p.size >= 0.1f && p.size < 0.6f);
    }
}

TEST(Particles, StdAndFastSortGiveTheSameFarToNearOrderInTheSameFrame) {
    ogl::ParticleSystem system(settings(60000, 10000));
    for (int frame = 0; frame < 200; ++frame) system.simulate(1.0 / 60.0, glm::vec3(3, 4, 5));
    const int n = system.ParticlesCount();
    ASSERT_GT(n, 10000);
    auto distances = [&](ogl::ParticleSort mode) {
        system.sort(mode);
        std::vector<float> d;
        for (uint32_t k : system.drawOrder()) d.push_back(system.container()[k].cameradistance);
        std::string why;
        EXPECT_TRUE(system.consistent(&why)) << why;
        return d;
    };
    std::vector<float> byStd = distances(ogl::ParticleSort::Std), byFast = distances(ogl::ParticleSort::Fast);
    ASSERT_EQ(byStd.size(), size_t(n));
    EXPECT_TRUE(std::is_sorted(byStd.begin(), byStd.end(), std::greater<float>()));
    EXPECT_EQ(byStd, byFast) << "ties may come in any order, the distances may not";
    // The buffers are filled after the sort: what is drawn is this frame's order, far to near.
    system.fillBuffers();
    const float* xyzs = system.g_particule_position_size_data();
    for (int i = 1; i < n; ++i)
        ASSERT_GE(distance2(xyzs + 4 * (i - 1), glm::vec3(3, 4, 5)), distance2(xyzs + 4 * i, glm::vec3(3, 4, 5))) << i;
}

TEST(Particles, FastSortKeepsTiesInSpawnOrder) {
    ogl::ParticleSystem system(settings(100, 0));
    system.spawn(50);
    system.step(0.0, glm::vec3(0, 0, -20));  // every particle at the emitter: distance 0 for all
    system.sort(ogl::ParticleSort::Fast);
    for (uint32_t i = 0; i < 50; ++i) ASSERT_EQ(system.drawOrder()[i], i);
}

TEST(Particles, NoSortDrawsInSpawnOrder) {
    ogl::ParticleSystem system(settings(60000, 10000, 9));
    for (int frame = 0; frame < 360; ++frame) system.simulate(kDt, kCamera);
    system.sort(ogl::ParticleSort::None);
    system.fillBuffers();
    const int n = system.ParticlesCount();
    for (int i = 0; i < n; ++i) ASSERT_EQ(system.drawOrder()[size_t(i)], uint32_t(i));
    // Spawn order: the oldest (highest) survivors first, so the remaining lives never increase.
    for (int i = 1; i < n; ++i) ASSERT_LE(system.container()[size_t(i - 1)].life, system.container()[size_t(i)].life);
}

// ---- the text's algorithm --------------------------------------------------------------------------

TEST(ParticlesBaseline, AgreesWithTheParticleSystemOnLiveCountAndPositions) {
    constexpr uint32_t seed = 21;
    // 10 a frame at 1/64 s for both (the text truncates, we carry: the same when it is a whole number).
    ogl::baseline::ParticleSystem text(settings(8000, 640, seed));
    ogl::ParticleSystem ours(settings(8000, 640, seed));
    for (int frame = 0; frame < 400; ++frame) {
        text.frame(kDt, kCamera);
        ours.simulate(kDt, kCamera);
        ours.sort(ogl::ParticleSort::Std);
        ASSERT_EQ(text.aliveCount(), ours.ParticlesCount()) << "frame " << frame;
        if (frame % 50 == 49 || frame == 320) {
            ASSERT_EQ(sortedPositions(text.ParticlesContainer, text.ParticlesContainer.size()),
                      sortedPositions(ours.container(), size_t(ours.ParticlesCount())))
                << "frame " << frame;
        }
    }
}

TEST(ParticlesBaseline, OverwritesParticleZeroWhenFull) {
    ogl::baseline::ParticleSystem text(settings(100, 10000, 3));
    text.spawn(0.016);  // 160 new particles into 100 slots
    std::vector<ogl::Particle> born = replaySpawns(3, 161);
    // The bug: FindUnusedParticle finds nothing and returns 0, so particles 100..159 all went to
    // slot 0, each after scanning all 100 slots; the 160th is what is left there.
    EXPECT_EQ(std::memcmp(&text.ParticlesContainer[0], &born[159], sizeof(ogl::Particle)), 0);
    for (size_t i = 1; i < 100; ++i) ASSERT_EQ(text.ParticlesContainer[i].size, born[i].size);
    uint64_t before = text.slotsInspected;
    text.spawn(1.0 / 10000);  // one more
    EXPECT_EQ(text.slotsInspected - before, 100u) << "a full scan per spawn";
    EXPECT_EQ(std::memcmp(&text.ParticlesContainer[0], &born[160], sizeof(ogl::Particle)), 0) << "slot 0 again";
}

TEST(ParticlesBaseline, CountsAndDrawsAParticleInTheFrameItDies) {
    ogl::baseline::ParticleSystem text(settings(10, 0));
    text.ParticlesContainer[3] = ogl::newParticle(text.rng);
    text.ParticlesContainer[3].life = float(kDt);
    text.simulate(kDt, kCamera);
    EXPECT_EQ(text.aliveCount(), 0);
    EXPECT_EQ(text.ParticlesCount, 1) << "the text's ParticlesCount++ sits outside the alive branch";
}

TEST(ParticlesBaseline, NeverFreesAParticleWhoseLifeEndsAtExactlyZero) {
    ogl::baseline::ParticleSystem text(settings(1, 0));
    text.ParticlesContainer[0] = ogl::newParticle(text.rng);
    for (int step = 0; step < kStepsOfLife; ++step) text.simulate(kDt, kCamera);
    EXPECT_EQ(text.ParticlesContainer[0].life, 0.0f);
    EXPECT_EQ(text.aliveCount(), 0) << "not alive (life > 0)...";
    EXPECT_EQ(text.FindUnusedParticle(), 0);
    EXPECT_EQ(text.slotsInspected, 1u) << "...and not free (life < 0): the scan found nothing and fell back to 0";
}

TEST(ParticlesBaseline, DrawsLastFramesOrder) {
    ogl::baseline::ParticleSystem text(settings(20000, 10000));
    for (int frame = 0; frame < 120; ++frame) text.frame(1.0 / 60.0, kCamera);
    std::vector<float> drawn;
    for (int i = 0; i < text.ParticlesCount; ++i)
        drawn.push_back(distance2(&text.g_particule_position_size_data[size_t(4 * i)], kCamera));
    EXPECT_FALSE(std::is_sorted(drawn.begin(), drawn.end(), std::greater<float>()))
        << "the text fills the buffers before SortParticles(): the order drawn is one frame old";
}

// Collisions (lesson 18's --collide planes): the yard's floor slab and a box in the fountain's way.
namespace {
const std::vector<ogl::ParticleCollider> kYard = {
    {{-12.0f, -3.5f, -32.0f}, {12.0f, -3.0f, -8.0f}},  // floor slab, top at y = -3
    {{-1.0f, -3.0f, -22.0f}, {1.0f, 3.0f, -21.0f}},    // a wall the rising particles meet
};

bool insideAny(const glm::vec3& p) {
    for (const ogl::ParticleCollider& b : kYard)
        if (p.x > b.min.x && p.x < b.max.x && p.y > b.min.y && p.y < b.max.y && p.z > b.min.z && p.z < b.max.z)
            return true;
    return false;
}
}  // namespace

TEST(ParticleCollisions, NoParticleEverEndsAStepInsideASolidOrBelowTheFloor) {
    ogl::ParticleSystem system(settings(20000, 10000.0));
    for (int frame = 0; frame < 2 * kStepsOfLife; ++frame) {
        system.simulate(kDt, kCamera);
        system.collide(kDt, kYard, 0.5f);
        ASSERT_TRUE(system.consistent());
        for (int i = 0; i < system.ParticlesCount(); ++i) {
            const glm::vec3 p = system.container()[size_t(i)].pos;
            ASSERT_FALSE(insideAny(p)) << "frame " << frame << " particle " << i;
            if (std::abs(p.x) < 12.0f && p.z > -32.0f && p.z < -8.0f) {
                ASSERT_GE(p.y, -3.0f);
            }
        }
    }
    EXPECT_GT(system.stats().bounces, 10000u) << "the floor and the wall were hit";
}

TEST(ParticleCollisions, ABounceReversesTheSpeedAcrossTheFaceTimesTheRestitutionAndKeepsTheRest) {
    for (float e : {0.0f, 0.5f, 1.0f}) {
        ogl::ParticleSystem system(settings(64, 0.0));
        system.spawn(64);
        int bounced = 0;
        for (int frame = 0; frame < kStepsOfLife - 1; ++frame) {
            system.step(kDt, kCamera);
            std::vector<glm::vec3> moved;  // the speeds the step moved them with
            for (int i = 0; i < 64; ++i) moved.push_back(system.container()[size_t(i)].speed);
            const int n = system.collide(kDt, kYard, e);
            int seen = 0;
            for (int i = 0; i < 64; ++i) {
                const ogl::Particle& p = system.container()[size_t(i)];
                const glm::vec3 v = moved[size_t(i)];
                if (p.speed == v) continue;  // no bounce
                ++seen;
                // The face's axis is the one whose speed changed: across it -e times the speed (its
                // kinetic energy times e²), along it the speed is kept.
                const int axis = p.speed.x != v.x ? 0 : p.speed.y != v.y ? 1 : 2;
                EXPECT_EQ(p.speed[axis], -e * v[axis]);
                EXPECT_NEAR(p.speed[axis] * p.speed[axis], e * e * v[axis] * v[axis], 1e-4f);
                for (int k = 0; k < 3; ++k) {
                    if (k != axis) {
                        EXPECT_EQ(p.speed[k], v[k]);
                    }
                }
                if (axis == 1) {
                    EXPECT_TRUE(p.pos.y == -3.0f || p.pos.y == 3.0f) << "on the top it fell on";
                }
            }
            EXPECT_EQ(seen, n) << "collide() counts what it bounced";
            bounced += seen;
        }
        EXPECT_GT(bounced, 32) << "restitution " << e << ": most of the 64 fell on the floor";
    }
}

TEST(ParticleCollisions, NothingMovesWithAZeroStepOrWithoutColliders) {
    ogl::ParticleSystem system(settings(100, 0.0));
    system.spawn(100);
    system.step(kDt, kCamera);
    std::vector<ogl::Particle> before(system.container().begin(), system.container().end());
    EXPECT_EQ(system.collide(0.0, kYard, 0.5f), 0);
    EXPECT_EQ(system.collide(kDt, {}, 0.5f), 0);
    for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(system.container()[i].pos, before[i].pos);
}

// --systems N --container shared: one container, its sources taken in turn: new particle k comes
// from source k mod N, at its emitter, its random colour times the source's tint.
TEST(ParticleSources, NewParticlesComeFromEachSourceInTurnTintedByIt) {
    ogl::ParticleSettings settings;
    settings.maxParticles = 100;
    settings.seed = 7;
    settings.sources = {{glm::vec3(1, 2, 3), glm::vec3(1.0f, 0.5f, 0.0f)}, {glm::vec3(-4, 0, -9), glm::vec3(1.0f)}};
    ogl::ParticleSystem tinted(settings);
    settings.sources.clear();
    ogl::ParticleSystem plain(settings);  // the same random draws, untinted at the text's emitter
    tinted.spawn(6);
    plain.spawn(6);
    for (int k = 0; k < 6; ++k) {
        const ogl::Particle& t = tinted.container()[size_t(k)];
        const ogl::Particle& p = plain.container()[size_t(k)];
        EXPECT_EQ(p.pos, ogl::kParticleEmitter);
        EXPECT_EQ(t.pos, k % 2 == 0 ? glm::vec3(1, 2, 3) : glm::vec3(-4, 0, -9)) << k;
        EXPECT_EQ(t.speed, p.speed) << k;
        EXPECT_EQ(t.r, p.r) << k;
        EXPECT_EQ(t.g, k % 2 == 0 ? (unsigned char)(float(p.g) * 0.5f) : p.g) << k;
        EXPECT_EQ(t.b, k % 2 == 0 ? 0 : p.b) << k;
        EXPECT_EQ(t.a, p.a) << k;
    }
}

// A long step (up to kParticleMaxStep, 0.1 s: a frame's hitch) can take a fast particle through
// a thin slab and out of it; collide() still catches it: its path crossed the box.
TEST(ParticleCollisions, AStepThroughAThinSlabIsCaught) {
    ogl::ParticleSettings settings;
    settings.maxParticles = 1;
    settings.rate = 0;
    settings.gravity = -400;  // about 10 m/s up, 20 m/s more down in the step: 1 m down
    ogl::ParticleSystem system(settings);
    system.spawn(1);
    const glm::vec3 start = system.container()[0].pos;
    const ogl::ParticleCollider slab{start + glm::vec3(-5, -0.7f, -5), start + glm::vec3(5, -0.5f, 5)};
    system.step(0.1, glm::vec3(0));
    ASSERT_LT(system.container()[0].pos.y, slab.min.y) << "the step alone goes through the 0.2 m slab";
    const float speed = system.container()[0].speed.y;
    EXPECT_EQ(system.collide(0.1, {slab}, 0.5f), 1);
    EXPECT_FLOAT_EQ(system.container()[0].pos.y, slab.max.y) << "back on the top face";
    EXPECT_FLOAT_EQ(system.container()[0].speed.y, -0.5f * speed) << "bounced";
}

// particle.mesh's reader: levels 0, 1, ... in order, as many corners on each, each polygon convex
// and counter-clockwise, every number in [0,1]; anything else is one line naming file and line.
TEST(ParticleMesh, ReadsLevelsInOrderAndRejectsWhatAFanCannotDraw) {
    const std::string square = "0.2 0.2\n0.8 0.2\n0.8 0.8\n0.2 0.8\n";
    const std::string wider = "0.1 0.1\n0.9 0.1\n0.9 0.9\n0.1 0.9\n";
    ogl::ParticleMesh mesh;
    std::string error;
    ASSERT_TRUE(ogl::parseParticleMesh("# two levels\nlevel 0\n" + square + "level 1\n" + wider, "m", mesh, error)) << error;
    ASSERT_EQ(mesh.levels.size(), 2u);
    EXPECT_EQ(mesh.levels[1][2], glm::vec2(0.9f, 0.9f));
    const struct {
        std::string text, error;
    } bad[] = {
        {"# nothing\n", "m: no \"level 0\""},
        {square, "m:1: expected \"level 0\" before the corners"},
        {"level 1\n" + square, "m:1: expected \"level 0\""},
        {"level 0\n" + square + "level 2\n" + wider, "m:6: expected \"level 1\""},
        {"level 0\n" + square + "level 1\n0.1 0.1\n0.9 0.1\n0.9 0.9\n", "m:9: level 1 has 3 corners, level 0 4"},
        {"level 0\n0.2 0.2\n0.8 0.2\n", "m:3: level 0 has 2 corners, expected 3 to 8"},
        {"level 0\n0.2 0.2\n0.2 0.8\n0.8 0.8\n0.8 0.2\n", "m:5: level 0 is not convex and counter-clockwise at corner 1"},
        {"level 0\n0.2 0.2\n0.8 0.2\n1.5 0.8\n", "m:4: expected \"u v\" with each in [0,1]"},
        {"level 0 x\n" + square, "m:1: expected \"level 0\""},
    };
    for (const auto& b : bad) {
        EXPECT_FALSE(ogl::parseParticleMesh(b.text, "m", mesh, error)) << b.text;
        EXPECT_EQ(error, b.error) << b.text;
    }
}

// A texel with alpha is read by bilinear filtering half a texel beyond its square: a polygon that
// holds only the square itself does not hold it; one with that margin does.
TEST(ParticleMesh, APolygonHoldsATexelOnlyWithTheHalfTexelBilinearFilteringReaches) {
    std::vector<uint8_t> rgba(4 * 4 * 4, 0);
    rgba[(size_t(1) * 4 + 1) * 4 + 3] = 1;  // texel (1,1): u, v in [0.25, 0.5]
    auto square = [](float lo, float hi) {
        return std::vector<glm::vec2>{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
    };
    std::string error;
    EXPECT_FALSE(ogl::polygonCoversTexels(square(0.25f, 0.5f), rgba, 4, 4, error));
    EXPECT_EQ(error, "texel 1,1 (alpha 1) lies outside the polygon");
    EXPECT_FALSE(ogl::polygonCoversTexels(square(0.13f, 0.62f), rgba, 4, 4, error));
    EXPECT_TRUE(ogl::polygonCoversTexels(square(0.125f, 0.625f), rgba, 4, 4, error)) << error;
    rgba[(size_t(1) * 4 + 1) * 4 + 3] = 0;
    EXPECT_TRUE(ogl::polygonCoversTexels(square(0.4f, 0.45f), rgba, 4, 4, error)) << "nothing with alpha";
}
