// GL error checking for every frame: KHR_debug output where the context has it (llvmpipe and
// NVIDIA do), else glGetError after each frame. Every API error is printed with its frame.
#pragma once
#include <GL/glew.h>

namespace ogl {

// Installs the debug-output callback when the context offers KHR_debug; true if installed.
bool installGLDebugOutput(bool verbose);
bool glDebugOutputInstalled();

// The frame that errors are attributed to; -1 while setting up, before the first frame.
void setGLErrorFrame(int frame);

// Drains glGetError and counts what the callback did not already see. Call once a frame.
void checkGLErrors();

// Every GL error seen since the last reset (each App resets it when it starts).
int glErrorCount();
void resetGLErrorCount();

const char* glErrorName(GLenum error);
// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT" etc., for the completeness checks of lessons 14 and 16.
const char* glFramebufferStatusName(GLenum status);

}  // namespace ogl
