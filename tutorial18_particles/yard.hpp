// Going further (--scene yard): a floor slab and two boxes around the fountain, drawn with the
// cube's shader, each face's colour lit once on the CPU by a fixed sun; and particle physics
// (--collide): the same boxes are what the particles bounce off, as planes (--collide planes) or as
// the depths the camera sees of them (--collide depth, soft_particles.hpp's SceneDepth).
#pragma once
#include <GL/glew.h>

#include <vector>

#include <glm/glm.hpp>

#include "colored_mesh.hpp"
#include "particle_systems.hpp"
#include "particles.hpp"

struct SceneDepth;

extern const std::vector<ogl::ParticleCollider> kYardBoxes;

struct Yard {
    ColoredMesh boxes;  // its own vertex array: its attributes 0 and 1 are not the particles' ones

    static std::vector<ogl::Knob> knobs();  // --scene, --collide, --restitution
    // Pass yard: the boxes, made when first asked for; false: they could not be (said why).
    bool draw(ogl::App& app, const glm::mat4& ViewProjectionMatrix);
    // Opaque, before the particles: its depth hides the particles behind it.
    void drawBoxes(const glm::mat4& ViewProjectionMatrix) const { boxes.draw(ViewProjectionMatrix); }
    // After the CPU's simulation, in the yard, pass particles.collide: each container's particles
    // off the boxes' faces (--collide planes) or off the depths the camera sees (--collide depth).
    void collide(ogl::App& app, ParticleContainers& ParticlesContainers, double delta,
                 const glm::mat4& ViewProjectionMatrix, SceneDepth& sceneDepth);
    // The overlay's (and --stats's) count of particles inside a box, in the yard with --collide.
    void showInside(ogl::App& app, const ParticleContainers& ParticlesContainers);
    void destroy();

private:
    bool make();
};
