#include "particle_systems.hpp"

#include <algorithm>
#include <cstdint>

std::vector<ogl::Knob> particleSystemsKnobs() {
    return {ogl::Knob::integer("systems", 1, "particles: that many fountains, tinted, side by side and one "
                                             "behind the other (2..4)",
                               1, 4),
            ogl::Knob::choice("container", "shared",
                              "particles with --systems: one container for all, sorted together; or separate, "
                              "one each, sorted alone and drawn one system after another (where their clouds "
                              "overlap, a far particle drawn later covers a near one)",
                              {"shared", "separate"})};
}

std::vector<ogl::ParticleSource> systemSources(ogl::App& app) {
    static const glm::vec3 tints[4] = {{1.0f, 0.55f, 0.45f}, {0.45f, 0.65f, 1.0f}, {0.55f, 1.0f, 0.5f},
                                       {1.0f, 0.9f, 0.4f}};
    const int systems = int(app.knobNumber("systems"));
    std::vector<ogl::ParticleSource> sources;
    for (int i = 0; i < systems && systems > 1; ++i)
        sources.push_back({ogl::kParticleEmitter + glm::vec3(2.0f * (float(i) - float(systems - 1) / 2), 0.0f,
                                                             -2.5f * float(i)),
                           tints[i]});
    return sources;
}

ogl::ParticleSettings containerSettings(ogl::App& app, int containers, int i) {
    ogl::ParticleSettings settings;
    settings.maxParticles = std::max(1, int(app.knobNumber("max-particles")) / containers);
    settings.rate = app.knobNumber("rate") / containers;
    settings.gravity = float(app.knobNumber("gravity"));
    settings.seed = app.seed() + uint32_t(i);
    std::vector<ogl::ParticleSource> sources = systemSources(app);
    if (containers > 1) settings.sources = {sources[size_t(i)]};
    else settings.sources = sources;
    return settings;
}

void makeContainers(ogl::App& app, ParticleContainers& ParticlesContainers) {
    const int systems = int(app.knobNumber("systems"));
    const int containers = systems > 1 && app.knob("container") == "separate" ? systems : 1;
    ParticlesContainers.clear();
    for (int i = 0; i < containers; ++i)
        ParticlesContainers.push_back(std::make_unique<ogl::ParticleSystem>(containerSettings(app, containers, i)));
}

int updateContainers(ogl::App& app, ParticleContainers& ParticlesContainers) {
    // (A new --variant or --sim has made them already: Particles::make, GpuSimulation::update.)
    if (app.knob("sim") == "cpu" && app.changed({"systems", "container"}) && !app.changed({"variant", "sim"}))
        makeContainers(app, ParticlesContainers);
    const int containers = int(ParticlesContainers.size());
    int MaxParticles = 0;
    for (auto& container : ParticlesContainers) {
        if (app.changed("max-particles")) container->resize(std::max(1, int(app.knobNumber("max-particles")) / containers));
        container->setRate(app.knobNumber("rate") / containers);
        container->setGravity(float(app.knobNumber("gravity")));
        MaxParticles += container->MaxParticles();
    }
    return MaxParticles;
}

void pointInstanceAttributes(GLintptr first, GLuint positionBuffer, GLuint colorBuffer, GLuint ageBuffer) {
    glBindBuffer(GL_ARRAY_BUFFER, positionBuffer);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, (void*)(first * 4 * GLintptr(sizeof(GLfloat))));
    glBindBuffer(GL_ARRAY_BUFFER, colorBuffer);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, (void*)(first * 4 * GLintptr(sizeof(GLubyte))));
    glBindBuffer(GL_ARRAY_BUFFER, ageBuffer);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, (void*)(first * GLintptr(sizeof(GLfloat))));
}
