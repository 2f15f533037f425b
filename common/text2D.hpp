// Lesson 11's 2D text: strings drawn from a 16x16 font atlas on the text's virtual 800x600 screen
// ((0,0) bottom left), mapped onto the whole framebuffer by the vertex shader.
//
// Differences from the text, each for a reason:
// - printText2D only adds quads to a batch; all text of a frame is uploaded once (streamed) and
//   drawn once at the end of the frame, by the current ogl::App's end-of-frame hook, inside a pass
//   named "text" that is opened only when something was printed.
// - Characters are unsigned bytes (Latin-1 with the generated Holstein.DDS): the text's signed
//   `char` makes bytes >= 128 negative, and their `%` and `/` give cells outside the atlas.
// - The depth test is off while the text is drawn (the text leaves it on, so the 3D scene can hide
//   text drawn at z = 0), and every piece of GL state the overlay touches is put back.
// - Failures (missing texture or shaders) print why and leave the text off: printText2D then does
//   nothing. The shaders are TextVertexShader.vertexshader/.fragmentshader (upstream's names), found
//   like any lesson file (beside the executable, then in the lesson's folder).
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

// Loads the atlas (.DDS/.dds with loadDDS, .tga with loadTGA_glfw, .bmp with loadBMP_custom) and the
// shaders, and registers the end-of-frame drawing on ogl::App::current(). Needs a current context.
void initText2D(const char* texturePath);
// Queues `text` (NUL-terminated; nullptr or "" queue nothing) with its lower-left corner at (x, y)
// and square cells of `size` virtual pixels. Nothing is queued when size <= 0 or before a
// successful initText2D.
void printText2D(const char* text, int x, int y, int size);
// Deletes the GL objects and removes the end-of-frame hook. Safe to call twice.
void cleanupText2D();

namespace ogl {

// The text's geometry for one string, appended to the vectors: per byte two triangles (up_left,
// down_left, up_right, then down_right, up_right, down_left) and their UVs, byte c's cell being
// column c % 16 and row c / 16 from the top of the atlas. Nothing for nullptr, "" or size <= 0.
void buildText2D(const char* text, int x, int y, int size, std::vector<glm::vec2>& vertices,
                 std::vector<glm::vec2>& uvs);

// Draws the queued text now and empties the queue (the App's end-of-frame hook calls this; a
// program without an App may call it itself). With nothing queued it issues no GL call at all.
void flushText2D();

// True between a successful initText2D and cleanupText2D.
bool text2DReady();

// A UTF-8 string (a command line's) as Latin-1 bytes for the atlas: code points up to U+00FF
// become their byte, others '?'; bytes that are not valid UTF-8 are kept as they are.
std::string latin1FromUtf8(const std::string& utf8);

}  // namespace ogl
