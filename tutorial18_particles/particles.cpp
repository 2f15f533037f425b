#include "particles.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

namespace ogl {

namespace {

// Uniform helpers on the raw 32-bit draws, so every platform gets the same particles.
float random01(std::mt19937& rng) { return float(rng() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)
float randomSigned(std::mt19937& rng) { return random01(rng) * 2.0f - 1.0f; }           // [-1, 1)
unsigned char randomByte(std::mt19937& rng) { return static_cast<unsigned char>(rng() >> 24); }

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

float squaredDistance(const glm::vec3& a, const glm::vec3& b) {
    glm::vec3 d = a - b;
    return glm::dot(d, d);  // glm::length2, without GLM's experimental extensions
}

}  // namespace

Particle newParticle(std::mt19937& rng) {
    Particle p;
    p.life = kParticleLife;  // This particle will live 5 seconds.
    p.pos = kParticleEmitter;
    const float spread = 1.5f;
    const glm::vec3 maindir(0.0f, 10.0f, 0.0f);
    // One statement per draw: the order of a constructor's arguments is unspecified.
    glm::vec3 randomdir;
    randomdir.x = randomSigned(rng);
    randomdir.y = randomSigned(rng);
    randomdir.z = randomSigned(rng);
    p.speed = maindir + randomdir * spread;
    p.r = randomByte(rng);
    p.g = randomByte(rng);
    p.b = randomByte(rng);
    p.a = static_cast<unsigned char>(randomByte(rng) / 3);
    p.size = random01(rng) * 0.5f + 0.1f;
    return p;
}

bool parseParticleSort(const std::string& name, ParticleSort& out) {
    if (name == "std") out = ParticleSort::Std;
    else if (name == "fast") out = ParticleSort::Fast;
    else if (name == "none") out = ParticleSort::None;
    else return false;
    return true;
}

static double cross(glm::vec2 a, glm::vec2 b, glm::vec2 p) { return double(b.x - a.x) * (p.y - a.y) - double(b.y - a.y) * (p.x - a.x); }

bool parseParticleMesh(const std::string& text, const std::string& name, ParticleMesh& mesh, std::string& error) {
    mesh.levels.clear();
    std::istringstream lines(text);
    int lineNo = 0;
    auto fail = [&](int at, const std::string& why) { return error = name + ":" + std::to_string(at) + ": " + why, false; };
    // A finished level: 3 to 8 corners, as many as level 0's, convex and counter-clockwise.
    auto check = [&](int at) {
        const std::vector<glm::vec2>& c = mesh.levels.back();
        const size_t n = c.size(), level = mesh.levels.size() - 1;
        if (n < 3 || n > 8) return fail(at, "level " + std::to_string(level) + " has " + std::to_string(n) + " corners, expected 3 to 8");
        if (n != mesh.levels[0].size())
            return fail(at, "level " + std::to_string(level) + " has " + std::to_string(n) + " corners, level 0 " +
                                std::to_string(mesh.levels[0].size()));
        for (size_t i = 0; i < n; ++i)
            if (cross(c[i], c[(i + 1) % n], c[(i + 2) % n]) <= 0)
                return fail(at, "level " + std::to_string(level) + " is not convex and counter-clockwise at corner " +
                                    std::to_string((i + 1) % n));
        return true;
    };
    for (std::string line; std::getline(lines, line);) {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string word, rest;
        if (line.compare(0, 6, "level ") == 0) {
            long level = -1;
            words >> word >> level;
            if (!words || (words >> rest) || level != long(mesh.levels.size()))
                return fail(lineNo, "expected \"level " + std::to_string(mesh.levels.size()) + "\"");
            if (!mesh.levels.empty() && !check(lineNo - 1)) return false;
            mesh.levels.emplace_back();
            continue;
        }
        double u = 0, v = 0;
        if (mesh.levels.empty()) return fail(lineNo, "expected \"level 0\" before the corners");
        if (!(words >> u >> v) || (words >> rest) || !std::isfinite(u) || !std::isfinite(v) || u < 0 || u > 1 ||
            v < 0 || v > 1)
            return fail(lineNo, "expected \"u v\" with each in [0,1]");
        mesh.levels.back().emplace_back(float(u), float(v));
    }
    if (mesh.levels.empty()) return error = name + ": no \"level 0\"", false;
    return check(lineNo);
}

bool polygonCoversTexels(const std::vector<glm::vec2>& polygon, const std::vector<uint8_t>& rgba, int width,
                         int height, std::string& error) {
    const size_t n = polygon.size();
    auto inside = [&](glm::vec2 p) {
        for (size_t i = 0; i < n; ++i)
            if (cross(polygon[i], polygon[(i + 1) % n], p) < -1e-9) return false;
        return true;
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + 3] == 0) continue;
            // The texel's square grown by half a texel: where bilinear filtering still reads it.
            float u0 = (float(x) - 0.5f) / float(width), u1 = (float(x) + 1.5f) / float(width);
            float v0 = (float(y) - 0.5f) / float(height), v1 = (float(y) + 1.5f) / float(height);
            u0 = std::max(u0, 0.0f), v0 = std::max(v0, 0.0f), u1 = std::min(u1, 1.0f), v1 = std::min(v1, 1.0f);
            for (glm::vec2 c : {glm::vec2(u0, v0), glm::vec2(u1, v0), glm::vec2(u1, v1), glm::vec2(u0, v1)})
                if (!inside(c)) {
                    error = "texel " + std::to_string(x) + "," + std::to_string(y) + " (alpha " +
                            std::to_string(rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + 3]) +
                            ") lies outside the polygon";
                    return false;
                }
        }
    return true;
}

// Rates beyond this would overflow the int count of one frame's spawns; nobody wants them.
static double saneRate(double rate) { return rate > 0 && rate <= 1e9 ? rate : 0.0; }

ParticleSystem::ParticleSystem(const ParticleSettings& settings)
    : ParticlesContainer_(size_t(std::max(settings.maxParticles, 0))),
      positionSize_(4 * ParticlesContainer_.size()),
      color_(4 * ParticlesContainer_.size()),
      spawner_(settings),
      gravity_(settings.gravity) {
    order_.reserve(ParticlesContainer_.size());
}

ParticleSpawner::ParticleSpawner(const ParticleSettings& settings)
    : rate_(saneRate(settings.rate)), sources_(settings.sources), rng_(settings.seed) {}

void ParticleSpawner::setRate(double rate) { rate_ = saneRate(rate); }

Particle ParticleSpawner::next() {
    Particle p = newParticle(rng_);
    if (!sources_.empty()) {  // the next system's turn: its place, its tint
        const ParticleSource& source = sources_[nextSource_];
        nextSource_ = (nextSource_ + 1) % sources_.size();
        p.pos = source.emitter;
        auto tinted = [](unsigned char c, float t) {
            return static_cast<unsigned char>(std::clamp(float(c) * t, 0.0f, 255.0f));
        };
        p.r = tinted(p.r, source.tint.r), p.g = tinted(p.g, source.tint.g), p.b = tinted(p.b, source.tint.b);
    }
    return p;
}

void ParticleSystem::resize(int maxParticles) {
    size_t size = size_t(std::max(maxParticles, 0));
    count_ = std::min(count_, int(size));
    ParticlesContainer_.resize(size);
    for (size_t i = size_t(count_); i < size; ++i) ParticlesContainer_[i] = Particle();  // the free slots
    positionSize_.resize(4 * size);
    color_.resize(4 * size);
    order_.clear();
    order_.reserve(size);
    orderValid_ = false;
}

int ParticleSpawner::due(double dt) {
    // A step that is not > 0 (0, negative, NaN) spawns nothing; past a second the cap below
    // applies anyway, and infinity stays out of the sum.
    carry_ += rate_ * (dt > 0 ? std::min(dt, 1.0) : 0.0);
    // The billionth is for rates that divide a frame evenly in decimal but not in binary: 30/s at
    // 1/60 s adds up to 0.99999999... on the second frame, which should spawn.
    double due = std::floor(carry_ + 1e-9);
    // The text's cap: at most 16 ms worth (rounded up to whole particles, so that low rates still
    // spawn); the excess of a long frame is dropped, not caught up, or the next frame would be
    // longer still.
    const double cap = std::ceil(rate_ * kParticleSpawnStep - 1e-9);
    if (due > cap) {
        due = cap;
        carry_ = 0.0;
    } else {
        carry_ -= due;
    }
    return int(due);
}

int ParticleSystem::emit(double dt) {
    int n = spawner_.due(dt);
    spawn(n);
    return n;
}

void ParticleSystem::spawn(int n) {
    const int max = MaxParticles();
    for (int i = 0; i < n; ++i) {
        if (count_ == max) {  // full: drop the rest, they would overwrite living particles
            stats_.dropped += uint64_t(n - i);
            break;
        }
        ++stats_.slotsInspected;  // the first free slot is always the one after the live ones
        ParticlesContainer_[size_t(count_++)] = spawner_.next();
        ++stats_.spawned;
    }
    orderValid_ = false;
}

void ParticleSystem::step(double dt, const glm::vec3& CameraPosition) {
    const float delta = dt > 0 ? float(std::min(dt, kParticleMaxStep)) : 0.0f;
    // The text's gravity, 0.5 included (see particles.hpp); the same expression as the baseline,
    // so both round alike.
    const glm::vec3 deltaSpeed = glm::vec3(0.0f, gravity_, 0.0f) * delta * 0.5f;
    lastCamera_ = CameraPosition;
    Particle* container = ParticlesContainer_.data();
    int kept = 0;
    for (int i = 0; i < count_; ++i) {
        Particle& p = container[i];  // shortcut
        p.life -= delta;
        if (p.life > 0.0f) {
            // Simulate simple physics : gravity only, no collisions
            p.speed += deltaSpeed;
            p.pos += p.speed * delta;
            p.cameradistance = squaredDistance(p.pos, CameraPosition);
            if (kept != i) container[kept] = p;  // stable compaction: spawn order is kept
            ++kept;
        }
    }
    stats_.simulated += uint64_t(count_);
    stats_.died += uint64_t(count_ - kept);
    for (int i = kept; i < count_; ++i) {  // the slots just freed hold stale copies: mark them dead
        container[i].life = -1.0f;
        container[i].cameradistance = -1.0f;
    }
    count_ = kept;
    orderValid_ = false;
}

// --collide depth, the CPU's port of ParticleSimulation.vertexshader's test (nearest texel, as the
// depth texture is sampled there).
namespace {
struct DepthView {
    const ParticleSystem::SceneDepths& scene;
    glm::mat4 inverse;

    float depthAt(glm::vec2 uv) const {
        int x = std::clamp(int(std::floor(uv.x * float(scene.width))), 0, scene.width - 1);
        int y = std::clamp(int(std::floor(uv.y * float(scene.height))), 0, scene.height - 1);
        return scene.depth[size_t(y) * size_t(scene.width) + size_t(x)];
    }
    glm::vec3 surfaceAt(glm::vec2 uv) const {
        glm::vec4 p = inverse * glm::vec4(glm::vec3(uv, depthAt(uv)) * 2.0f - 1.0f, 1.0f);
        return glm::vec3(p) / p.w;
    }
    // Where p is on screen (xy) and its window depth (z); false off screen or behind the camera.
    bool toWindow(glm::vec3 p, glm::vec3& window) const {
        glm::vec4 clip = scene.viewProjection * glm::vec4(p, 1.0f);
        if (!(clip.w > 0.0f)) return false;
        window = glm::vec3(clip) / clip.w * 0.5f + 0.5f;
        return window.x >= 0 && window.y >= 0 && window.x <= 1 && window.y <= 1;
    }
    bool behind(glm::vec3 window) const {
        float surface = depthAt(glm::vec2(window));
        return surface < 1.0f && window.z > surface;
    }
};
}  // namespace

int ParticleSystem::collideWithDepths(double dt, const SceneDepths& scene, float restitution) {
    const float delta = dt > 0 ? float(std::min(dt, kParticleMaxStep)) : 0.0f;
    if (delta == 0.0f || !scene.depth || scene.width < 3 || scene.height < 3) return 0;
    const DepthView view{scene, glm::inverse(scene.viewProjection)};
    const glm::vec2 texel(1.0f / float(scene.width), 1.0f / float(scene.height));
    int bounces = 0;
    for (int i = 0; i < count_; ++i) {
        Particle& p = ParticlesContainer_[size_t(i)];
        const glm::vec3 from = p.pos - p.speed * delta;
        glm::vec3 before, after;
        if (!view.toWindow(from, before) || !view.toWindow(p.pos, after)) continue;
        if (view.behind(before) || !view.behind(after)) continue;  // no crossing this step
        const glm::vec2 uv(after);
        glm::vec3 n = glm::cross(view.surfaceAt(uv + glm::vec2(texel.x, 0)) - view.surfaceAt(uv - glm::vec2(texel.x, 0)),
                                 view.surfaceAt(uv + glm::vec2(0, texel.y)) - view.surfaceAt(uv - glm::vec2(0, texel.y)));
        const float length = glm::length(n);
        if (!(length > 0.0f) || !std::isfinite(length)) continue;  // no surface to take a normal from
        n /= length;
        if (glm::dot(n, p.speed) > 0.0f) n = -n;  // against the particle's way in
        p.speed -= (1.0f + restitution) * glm::dot(p.speed, n) * n;
        p.pos = from;
        p.cameradistance = squaredDistance(p.pos, lastCamera_);
        ++bounces;
    }
    stats_.bounces += uint64_t(bounces);
    orderValid_ = false;
    return bounces;
}

// Whether p is strictly inside the box (a point on a face is outside: where collide() puts it).
static bool inside(const glm::vec3& p, const ParticleCollider& b) {
    return p.x > b.min.x && p.x < b.max.x && p.y > b.min.y && p.y < b.max.y && p.z > b.min.z && p.z < b.max.z;
}

// Whether the segment from -> to passes through the inside of box b (slab test, t in [0, 1]).
static bool pathCrosses(glm::vec3 from, glm::vec3 to, const ParticleCollider& b) {
    float enter = 0.0f, leave = 1.0f;
    for (int k = 0; k < 3; ++k) {
        const float move = to[k] - from[k];
        if (move == 0.0f) {
            if (from[k] <= b.min[k] || from[k] >= b.max[k]) return false;
            continue;
        }
        float t0 = (b.min[k] - from[k]) / move, t1 = (b.max[k] - from[k]) / move;
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0), leave = std::min(leave, t1);
        if (enter >= leave) return false;
    }
    return true;
}

int ParticleSystem::countInside(const std::vector<ParticleCollider>& colliders) const {
    int n = 0;
    for (int i = 0; i < count_; ++i)
        for (const ParticleCollider& b : colliders)
            if (inside(ParticlesContainer_[size_t(i)].pos, b)) {
                ++n;
                break;
            }
    return n;
}

int ParticleSystem::collide(double dt, const std::vector<ParticleCollider>& colliders, float restitution) {
    const float delta = dt > 0 ? float(std::min(dt, kParticleMaxStep)) : 0.0f;
    if (delta == 0.0f) return 0;
    int bounces = 0;
    for (int i = 0; i < count_; ++i) {
        Particle& p = ParticlesContainer_[size_t(i)];
        for (const ParticleCollider& b : colliders) {
            // Where the step started (step() moved it by speed × delta). It hit the box if it
            // ends inside, or if its path went through (a long step through a thin slab).
            const glm::vec3 from = p.pos - p.speed * delta;
            if (!inside(p.pos, b) && !pathCrosses(from, p.pos, b)) continue;
            // The face its path crossed last: the axis whose slab it entered latest (slab test).
            int axis = -1;
            float face = 0.0f, latest = -1.0f;
            for (int k = 0; k < 3; ++k) {
                const float move = p.pos[k] - from[k];
                const bool below = from[k] <= b.min[k], above = from[k] >= b.max[k];
                if (!(below || above) || move == 0.0f) continue;
                const float f = below ? b.min[k] : b.max[k];
                const float t = (f - from[k]) / move;
                if (t > latest) latest = t, axis = k, face = f;
            }
            if (axis < 0) {  // it started inside (the collider moved under it): out the nearest face
                float best = INFINITY;
                for (int k = 0; k < 3; ++k)
                    for (float f : {b.min[k], b.max[k]})
                        if (std::abs(p.pos[k] - f) < best) best = std::abs(p.pos[k] - f), axis = k, face = f;
                latest = 1.0f;
            }
            const float t = std::clamp(latest, 0.0f, 1.0f);
            p.pos = from + (p.pos - from) * t;
            p.pos[axis] = face;  // on the face exactly: not inside, whatever the rounding
            p.speed[axis] = -restitution * p.speed[axis];
            p.cameradistance = squaredDistance(p.pos, lastCamera_);
            ++bounces;
        }
    }
    stats_.bounces += uint64_t(bounces);
    orderValid_ = false;
    return bounces;
}

void ParticleSystem::sort(ParticleSort mode) {
    const size_t n = size_t(count_);
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0u);
    orderValid_ = true;
    if (mode == ParticleSort::None || n < 2) return;
    const Particle* container = ParticlesContainer_.data();
    if (mode == ParticleSort::Std) {
        std::sort(order_.begin(), order_.end(),
                  [container](uint32_t a, uint32_t b) { return container[a] < container[b]; });
        return;
    }
    // LSD radix sort, 3 passes of 11 bits. A live particle's distance is >= 0 and finite, and the
    // bits of such floats order like the floats; ~bits turns ascending into far-to-near.
    keys_.resize(n), keysScratch_.resize(n), scratch_.resize(n);
    constexpr int kBits = 11, kBuckets = 1 << kBits, kPasses = 3;
    uint32_t histogram[kPasses][kBuckets] = {};
    for (size_t i = 0; i < n; ++i) {
        uint32_t bits;
        std::memcpy(&bits, &container[i].cameradistance, sizeof bits);
        uint32_t key = ~bits;
        keys_[i] = key;
        for (int pass = 0; pass < kPasses; ++pass) ++histogram[pass][(key >> (kBits * pass)) & (kBuckets - 1)];
    }
    for (int pass = 0; pass < kPasses; ++pass) {
        uint32_t* h = histogram[pass];
        const int shift = kBits * pass;
        if (h[(keys_[0] >> shift) & (kBuckets - 1)] == n) continue;  // every key has this digit
        uint32_t sum = 0;
        for (int b = 0; b < kBuckets; ++b) {  // counts to starting offsets
            uint32_t c = h[b];
            h[b] = sum;
            sum += c;
        }
        for (size_t i = 0; i < n; ++i) {
            uint32_t at = h[(keys_[i] >> shift) & (kBuckets - 1)]++;
            keysScratch_[at] = keys_[i];
            scratch_[at] = order_[i];
        }
        keys_.swap(keysScratch_);
        order_.swap(scratch_);
    }
}

void ParticleSystem::fillBuffers(bool ages) {
    const bool ordered = orderValid_ && order_.size() == size_t(count_);
    float* xyzs = positionSize_.data();
    unsigned char* rgba = color_.data();
    if (ages) age_.resize(size_t(count_));
    for (int i = 0; i < count_; ++i) {
        const Particle& p = ParticlesContainer_[ordered ? order_[size_t(i)] : size_t(i)];
        // Fill the GPU buffer
        xyzs[4 * i + 0] = p.pos.x;
        xyzs[4 * i + 1] = p.pos.y;
        xyzs[4 * i + 2] = p.pos.z;
        xyzs[4 * i + 3] = p.size;
        rgba[4 * i + 0] = p.r;
        rgba[4 * i + 1] = p.g;
        rgba[4 * i + 2] = p.b;
        rgba[4 * i + 3] = p.a;
        if (ages) age_[size_t(i)] = std::clamp(1.0f - p.life / kParticleLife, 0.0f, 1.0f);
    }
}

bool ParticleSystem::consistent(std::string* why) const {
    auto fail = [why](const std::string& what) {
        if (why) *why = what;
        return false;
    };
    const int max = MaxParticles();
    if (count_ < 0 || count_ > max) return fail("live count " + std::to_string(count_) + " outside [0, max]");
    if (stats_.spawned - stats_.died != uint64_t(count_)) return fail("spawned - died != live count");
    for (int i = 0; i < max; ++i) {
        const Particle& p = ParticlesContainer_[size_t(i)];
        bool alive = p.life > 0.0f;
        if (i < count_ && !(alive && std::isfinite(p.life) && finite(p.pos) && finite(p.speed) &&
                            std::isfinite(p.cameradistance)))
            return fail("live slot " + std::to_string(i) + " is dead or not finite");
        if (i >= count_ && alive) return fail("free slot " + std::to_string(i) + " is alive");
    }
    if (orderValid_) {
        if (order_.size() != size_t(count_)) return fail("draw order has the wrong length");
        std::vector<char> seen(size_t(count_), 0);
        for (uint32_t k : order_) {
            if (k >= uint32_t(count_) || seen[k]) return fail("draw order is not a permutation");
            seen[k] = 1;
        }
    }
    return true;
}

namespace baseline {

ParticleSystem::ParticleSystem(const ParticleSettings& settings)
    : ParticlesContainer(size_t(std::max(settings.maxParticles, 1))),
      MaxParticles(int(ParticlesContainer.size())),
      g_particule_position_size_data(4 * ParticlesContainer.size()),
      g_particule_color_data(4 * ParticlesContainer.size()),
      rate(saneRate(settings.rate)),
      gravity(settings.gravity),
      rng(settings.seed) {}

void ParticleSystem::spawn(double delta) {
    // Generate 10 new particule each millisecond, but limit this to 16 ms (60 fps). Compared
    // before the int conversion only so that a huge delta is not undefined behaviour.
    const int cap = (int)(0.016f * rate);
    const double wanted = delta * rate;
    int newparticles = wanted > cap ? cap : wanted > 0 ? (int)wanted : 0;
    for (int i = 0; i < newparticles; i++) {
        int particleIndex = FindUnusedParticle();
        ParticlesContainer[size_t(particleIndex)] = newParticle(rng);
    }
}

int ParticleSystem::FindUnusedParticle() {
    for (int i = LastUsedParticle; i < MaxParticles; i++) {
        ++slotsInspected;
        if (ParticlesContainer[size_t(i)].life < 0) {
            LastUsedParticle = i;
            return i;
        }
    }
    for (int i = 0; i < LastUsedParticle; i++) {
        ++slotsInspected;
        if (ParticlesContainer[size_t(i)].life < 0) {
            LastUsedParticle = i;
            return i;
        }
    }
    return 0;  // All particles are taken, override the first one
}

void ParticleSystem::simulate(double delta, const glm::vec3& CameraPosition) {
    ParticlesCount = 0;
    for (int i = 0; i < MaxParticles; i++) {
        Particle& p = ParticlesContainer[size_t(i)];  // shortcut
        if (p.life > 0.0f) {
            // Decrease life
            p.life -= delta;
            if (p.life > 0.0f) {
                // Simulate simple physics : gravity only, no collisions
                p.speed += glm::vec3(0.0f, gravity, 0.0f) * (float)delta * 0.5f;
                p.pos += p.speed * (float)delta;
                p.cameradistance = squaredDistance(p.pos, CameraPosition);
                // Fill the GPU buffer
                g_particule_position_size_data[size_t(4 * ParticlesCount + 0)] = p.pos.x;
                g_particule_position_size_data[size_t(4 * ParticlesCount + 1)] = p.pos.y;
                g_particule_position_size_data[size_t(4 * ParticlesCount + 2)] = p.pos.z;
                g_particule_position_size_data[size_t(4 * ParticlesCount + 3)] = p.size;
                g_particule_color_data[size_t(4 * ParticlesCount + 0)] = p.r;
                g_particule_color_data[size_t(4 * ParticlesCount + 1)] = p.g;
                g_particule_color_data[size_t(4 * ParticlesCount + 2)] = p.b;
                g_particule_color_data[size_t(4 * ParticlesCount + 3)] = p.a;
            } else {
                // Particles that just died will be put at the end of the buffer in SortParticles();
                p.cameradistance = -1.0f;
            }
            ParticlesCount++;  // the text's place: it counts the particle that just died too
        }
    }
}

void ParticleSystem::SortParticles() { std::sort(ParticlesContainer.begin(), ParticlesContainer.end()); }

int ParticleSystem::aliveCount() const {
    return int(std::count_if(ParticlesContainer.begin(), ParticlesContainer.end(),
                             [](const Particle& p) { return p.life > 0.0f; }));
}

}  // namespace baseline
}  // namespace ogl
