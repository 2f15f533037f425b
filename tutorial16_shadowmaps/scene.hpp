// The scene lesson 16 draws twice a frame: its model in the lesson's four buffers (the text's
// loading steps, lessons 7 and 9), and its bounds, which the going further's boxes of light need.
#pragma once
#include <GL/glew.h>

#include "cascades.hpp"

struct Scene {
    GLuint vertexbuffer = 0, uvbuffer = 0, normalbuffer = 0, elementbuffer = 0;
    GLsizei indexCount = 0;
    GLenum indexType = GL_UNSIGNED_INT;
    Bounds bounds;
};

// Loads the OBJ at `path` into the scene's buffers (made the first time, refilled after); false
// when the file does not load.
bool loadScene(const char* path, Scene& scene);
// Deletes its buffers.
void deleteScene(Scene& scene);
