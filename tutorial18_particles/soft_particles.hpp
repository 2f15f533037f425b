// Going further (--soft on): soft particles. (--collide depth reads the same depths.) Where a particle cuts into the yard's floor or a box,
// the text's particles end in a hard line; soft ones fade out as they come within --soft-distance
// of the geometry behind them, which needs that geometry's depth in a texture. It is drawn there
// by a depth pass of its own (pass particles.scene_depth: the yard again, 36 triangles, into a
// depth texture the size of the screen), not copied with glBlitFramebuffer: a blit of depth needs
// the source's depth format exactly, which a window does not tell (and multisamples, by default
// here), and drawing the yard twice costs less than the wait a blit would add on llvmpipe.
#pragma once
#include <GL/glew.h>

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/framework/app.hpp"

struct Yard;

struct SceneDepth {
    static std::vector<ogl::Knob> knobs();  // --soft, --soft-distance

    GLuint framebuffer = 0, depthTexture = 0;
    int width = 0, height = 0;

    // A depth texture of width x height behind the framebuffer, remade when the size changes;
    // "" or why it could not be.
    std::string ensure(int w, int h);
    // The depths read back to the CPU (--collide depth with --sim cpu), rows bottom first.
    const std::vector<float>& read();
    // In the yard, after its boxes, where --soft on or --collide depth reads it: pass
    // particles.scene_depth, the yard's depth again into the texture; false: it could not be (said why).
    bool render(ogl::App& app, Yard& yard, const glm::mat4& ViewProjectionMatrix);
    // --soft on, after glUseProgram: the particle program's fade by that depth.
    void setUniforms(ogl::App& app, GLuint programID) const;
    void destroy();

    std::vector<float> depths;
};
