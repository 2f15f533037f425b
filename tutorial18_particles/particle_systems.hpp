// Going further, several particle systems (--systems N): N fountains side by side and one behind
// the other, so that their clouds overlap, each tinted (the systems differ by colour: they share
// the one particle texture); sharing one container (its sources taken in turn, sorted together) or,
// with --container separate, one each with 1/N of the size and the rate (each sorted alone and drawn
// one after another, where their clouds overlap, a far particle drawn later covers a near one: the
// text's warning).
#pragma once
#include <GL/glew.h>

#include <memory>
#include <vector>

#include "common/framework/app.hpp"
#include "particles.hpp"

// The text's one ParticlesContainer, or with --container separate one a system.
using ParticleContainers = std::vector<std::unique_ptr<ogl::ParticleSystem>>;

std::vector<ogl::Knob> particleSystemsKnobs();  // --systems, --container
// Each system's emitter and tint; none for one system (the text's emitter, untinted).
std::vector<ogl::ParticleSource> systemSources(ogl::App& app);
// The settings of container i of `containers` (1: every system in it): 1/containers of the size
// and the rate, a seed of its own.
ogl::ParticleSettings containerSettings(ogl::App& app, int containers, int i);
// The containers the knobs ask for, in place of those there were.
void makeContainers(ogl::App& app, ParticleContainers& ParticlesContainers);
// Each frame: the containers remade when --systems or --container change (with --sim cpu), then
// the cheap knobs, 1/N each (a new --max-particles keeps the particles alive). Returns
// MaxParticles, all the containers' together.
int updateContainers(ogl::App& app, ParticleContainers& ParticlesContainers);
// Attributes 1, 2 and 3 (position and size, colour, age) from particle `first` of their buffers
// on: each container's own instances with --container separate; from 0 after --sim gpu's draw.
void pointInstanceAttributes(GLintptr first, GLuint positionBuffer, GLuint colorBuffer, GLuint ageBuffer);
