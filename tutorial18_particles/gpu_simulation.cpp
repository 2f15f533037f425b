#include "gpu_simulation.hpp"

#include <string>

#include "tight_particle.hpp"
#include "yard.hpp"

std::vector<ogl::Knob> GpuSimulation::knobs() {
    return {ogl::Knob::choice("sim", "cpu",
                              "particles: cpu (the text's), or gpu: transform feedback steps them between two "
                              "buffers, spawning stays on the CPU; drawn unsorted with additive blending "
                              "(so --sort is not used there; --systems share the one container)",
                              {"cpu", "gpu"})};
}

bool GpuSimulation::update(ogl::App& app, ParticleContainers& ParticlesContainers) {
    const bool gpuSim = app.knob("sim") == "gpu";
    if (gpuSim && app.changed({"sim", "systems", "max-particles", "variant"})) {
        ParticlesContainers.clear();
        std::string error = gpuContainer.make(containerSettings(app, 1, 0), "ParticleSimulation.vertexshader");
        if (!error.empty()) app.fail(error);
        return error.empty();
    } else if (!gpuSim && app.changed("sim") && !app.changed("variant")) {
        gpuContainer.destroy();
        makeContainers(app, ParticlesContainers);
    }
    return true;
}

int GpuSimulation::simulate(ogl::App& app, double delta, const glm::mat4& ViewProjectionMatrix, GLuint depthTexture) {
    gpuContainer.setRate(app.knobNumber("rate"));
    gpuContainer.setGravity(float(app.knobNumber("gravity")));
    if (gpuContainer.ParticlesCount() == 0 && app.knobNumber("rate") == 0) return 0;
    auto pass = app.pass("particles.sim_gpu");
    ogl::GpuParticleSystem::DepthCollision collision;
    collision.depthTexture = depthTexture;
    collision.viewProjection = ViewProjectionMatrix;
    collision.restitution = float(app.knobNumber("restitution"));
    ogl::GpuParticleSystem::PlaneCollision planes{&kYardBoxes, collision.restitution};
    const bool inYard = app.knob("scene") == "yard";
    const bool planeCollide = inYard && app.knob("collide") == "planes", depthCollide = inYard && app.knob("collide") == "depth";
    std::string error = gpuContainer.simulate(delta, depthCollide ? &collision : nullptr, planeCollide ? &planes : nullptr);
    if (!error.empty()) {
        app.fail(error);
        return -1;
    }
    return gpuContainer.ParticlesCount();
}

void GpuSimulation::draw(GLuint programID, const TightParticle* tight) {
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    // --animate: the age from each slot's remaining life, which the state holds after x y z size
    // and the speed: age = 1 - life / kParticleLife.
    glUniform2f(glGetUniformLocation(programID, "AgeFromAttribute"), -1.0f / ogl::kParticleLife, 1.0f);
    for (ogl::GpuParticleSystem::Run run : gpuContainer.liveRuns()) {
        glBindBuffer(GL_ARRAY_BUFFER, gpuContainer.stateBuffer());
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, ogl::GpuParticleSystem::kStride,
                              (void*)(GLintptr(run.first) * ogl::GpuParticleSystem::kStride));
        glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, ogl::GpuParticleSystem::kStride,
                              (void*)(GLintptr(run.first) * ogl::GpuParticleSystem::kStride + 7 * GLintptr(sizeof(GLfloat))));
        glBindBuffer(GL_ARRAY_BUFFER, gpuContainer.colorBuffer());
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, (void*)(GLintptr(run.first) * 4));
        if (tight) tight->draw(run.count);
        else glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, run.count);
    }
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}
