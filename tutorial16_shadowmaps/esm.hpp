// Going further: exponential shadow maps (--filter esm). The text: "the test is no longer binary:
// the farther a fragment is behind the lit surface, the darker"; and "a hack: where two objects
// overlap, the artefacts show". Here the map of depths d is turned into exp(c*d), blurred (the
// prefilter, which a depth map cannot take: averaging depths gives depths of nothing), and the
// shader's visibility is exp(-c*z) times that, clamped to 1. Where a receiver lies only a little
// behind its occluder (a pillar's foot on the floor) exp(c*(d - z)) is not yet small: light bleeds
// into the shadow, more the smaller c is (--esm-exponent).
#pragma once
#include <GL/glew.h>

#include <string>

#include "common/shader.hpp"

struct ExponentialShadowMap {
    GLuint textures = 0;     // R32F array, a layer per depth map; linear filtering
    GLuint across = 0;       // R32F, the first pass's result
    GLuint framebuffer = 0;
    int size = 0, layers = 0;

    std::string make(int layerCount, int mapSize);  // "" or why it failed
    void destroy();
    bool made() const { return framebuffer != 0; }
    // Fills layer `layer` from the depth map (one of the cascades' layers when `layered`), through
    // `filters` (ESMFilter.fragmentshader) and the full-screen quad in attribute 0 of `quad`. Units 3
    // and 4 are read with their textures' own parameters (no sampler objects, no compare mode).
    // lightNear/lightFar: the spot light's planes, whose depths are made linear; 0 for a box.
    bool filter(ogl::ShaderVariants& filters, GLuint quad, GLuint depthTexture, bool layered, int layer,
                float exponent, float lightNear = 0, float lightFar = 0);
};
