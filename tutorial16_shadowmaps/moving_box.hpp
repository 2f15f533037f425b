// Going further (the "only what the scene calls for" part): a box that flies over the room and
// casts a shadow (--moving on). With it the shadow map must be drawn every frame; without it the
// room is static and --shadow-update on-change draws the map once.
#pragma once
#include <GL/glew.h>

#include <glm/glm.hpp>

struct MovingBox {
    GLuint vertexbuffer = 0, uvbuffer = 0, normalbuffer = 0;
    static constexpr GLsizei vertexCount = 36;

    void make();     // the buffers, once (lesson 4's cube, 1 m wide, with a normal per face)
    void destroy();  // and none left
    bool made() const { return vertexbuffer != 0; }
    // Where the box is at time t: circling over the room, turning.
    static glm::mat4 modelMatrix(double t);
};
