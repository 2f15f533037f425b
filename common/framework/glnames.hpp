// The highest GL object name handed out of each kind, so that the leak check at exit scans every
// name the lesson could hold (names grow without bound on Mesa: a lesson that rebuilds a texture
// every resize passes 4096 within minutes).
#pragma once
#include <GL/glew.h>

namespace ogl {

enum class GLNameKind { Buffer, Texture, VertexArray, Framebuffer, Renderbuffer, Program, Sampler, Query, Count };

// Starts counting: call once a context is current and GLEW has loaded its functions.
void trackGLNames();
// The highest name of that kind handed out since trackGLNames() (0: none). Programs and shaders
// share one count: GL gives them names from one space.
GLuint highestGLName(GLNameKind kind);

}  // namespace ogl
