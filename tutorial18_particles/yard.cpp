#include "yard.hpp"

#include <algorithm>
#include <string>

#include "common/framework/cube.hpp"
#include "soft_particles.hpp"

const std::vector<ogl::ParticleCollider> kYardBoxes = {
    {{-12.0f, -3.5f, -32.0f}, {12.0f, -3.0f, -8.0f}},  // the floor, its top 3 m below the emitter
    {{2.0f, -3.0f, -19.0f}, {4.0f, -1.0f, -17.0f}},     // a box in front of the fountain, right
    {{-5.0f, -3.0f, -24.0f}, {-3.0f, 0.0f, -22.0f}},    // a taller one behind it, left
};

std::vector<ogl::Knob> Yard::knobs() {
    return {ogl::Knob::choice("scene", "fountain",
                              "particles: the text's fountain alone, or in a yard (a floor and two boxes)",
                              {"fountain", "yard"}),
            ogl::Knob::choice("collide", "none",
                              "particles in the yard: none; planes (they bounce off the floor's and the "
                              "boxes' faces); depth (off the depths the camera sees, read back to the CPU "
                              "with --sim cpu)",
                              {"none", "planes", "depth"}),
            ogl::Knob::number("restitution", 0.5, "particles: the speed across a face kept at a bounce", 0, 1)};
}

bool Yard::make() {
    std::vector<glm::vec3> positions, colors;
    const glm::vec3 sun = glm::normalize(glm::vec3(0.3f, 1.0f, 0.5f));
    for (size_t b = 0; b < kYardBoxes.size(); ++b) {
        const ogl::ParticleCollider& box = kYardBoxes[b];
        const glm::vec3 base = b == 0 ? glm::vec3(0.35f, 0.45f, 0.3f) : glm::vec3(0.6f, 0.45f, 0.3f);
        // The cube's 36 corners (counter-clockwise from outside) scaled onto the box.
        for (int t = 0; t < 12; ++t) {
            glm::vec3 tri[3];
            for (int c = 0; c < 3; ++c) {
                const GLfloat* v = &ogl::cube::g_vertex_buffer_data[9 * t + 3 * c];
                tri[c] = box.min + (glm::vec3(v[0], v[1], v[2]) + 1.0f) * 0.5f * (box.max - box.min);
            }
            glm::vec3 n = glm::normalize(glm::cross(tri[1] - tri[0], tri[2] - tri[0]));
            glm::vec3 color = base * (0.45f + 0.55f * std::max(glm::dot(n, sun), 0.0f));
            for (const glm::vec3& v : tri) positions.push_back(v), colors.push_back(color);
        }
    }
    return boxes.make(&positions[0].x, &colors[0].x, GLsizei(positions.size()));
}

bool Yard::draw(ogl::App& app, const glm::mat4& ViewProjectionMatrix) {
    if (!boxes.programID && !make()) {
        app.fail("cannot build the yard's shader program");
        return false;
    }
    auto pass = app.pass("yard");
    drawBoxes(ViewProjectionMatrix);
    return true;
}

void Yard::collide(ogl::App& app, ParticleContainers& ParticlesContainers, double delta,
                   const glm::mat4& ViewProjectionMatrix, SceneDepth& sceneDepth) {
    if (app.knob("scene") != "yard") return;  // the fountain's scene runs no collision pass at all
    if (app.knob("collide") == "planes") {
        auto pass = app.pass("particles.collide");
        for (auto& container : ParticlesContainers)
            container->collide(delta, kYardBoxes, float(app.knobNumber("restitution")));
    } else if (app.knob("collide") == "depth") {  // the depths read back, each particle tested against them
        auto pass = app.pass("particles.collide");
        ogl::ParticleSystem::SceneDepths scene{sceneDepth.read().data(), sceneDepth.width, sceneDepth.height,
                                               ViewProjectionMatrix};
        for (auto& container : ParticlesContainers)
            container->collideWithDepths(delta, scene, float(app.knobNumber("restitution")));
    }
}

void Yard::showInside(ogl::App& app, const ParticleContainers& ParticlesContainers) {
    if (app.knob("scene") != "yard" || app.knob("collide") == "none") return;
    int inside = 0;
    for (auto& container : ParticlesContainers) inside += container->countInside(kYardBoxes);
    app.showValue("inside a box", std::to_string(inside));
}

void Yard::destroy() { boxes.destroy(); }
