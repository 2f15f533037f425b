// The cube of lessons 4-6: 6 faces × 2 triangles × 3 vertices, -1..1 on each axis, every
// triangle counter-clockwise seen from outside. The text's array (lesson 4) is cut short and
// partly wrong; this is the complete one (lessons.md Appendix A). One copy for the lessons.
#pragma once
#include <GL/glew.h>

namespace ogl::cube {

// Our vertices. Three consecutive floats give a 3D vertex; three consecutive vertices give a
// triangle. A cube has 6 faces with 2 triangles each, so this makes 6*2=12 triangles, and
// 12*3 vertices.
inline const GLfloat g_vertex_buffer_data[] = {
    -1.0f,-1.0f,-1.0f, -1.0f,-1.0f, 1.0f, -1.0f, 1.0f, 1.0f,  // -X
     1.0f, 1.0f,-1.0f, -1.0f,-1.0f,-1.0f, -1.0f, 1.0f,-1.0f,  // -Z
     1.0f,-1.0f, 1.0f, -1.0f,-1.0f,-1.0f,  1.0f,-1.0f,-1.0f,  // -Y
     1.0f, 1.0f,-1.0f,  1.0f,-1.0f,-1.0f, -1.0f,-1.0f,-1.0f,  // -Z
    -1.0f,-1.0f,-1.0f, -1.0f, 1.0f, 1.0f, -1.0f, 1.0f,-1.0f,  // -X
     1.0f,-1.0f, 1.0f, -1.0f,-1.0f, 1.0f, -1.0f,-1.0f,-1.0f,  // -Y
    -1.0f, 1.0f, 1.0f, -1.0f,-1.0f, 1.0f,  1.0f,-1.0f, 1.0f,  // +Z
     1.0f, 1.0f, 1.0f,  1.0f,-1.0f,-1.0f,  1.0f, 1.0f,-1.0f,  // +X
     1.0f,-1.0f,-1.0f,  1.0f, 1.0f, 1.0f,  1.0f,-1.0f, 1.0f,  // +X
     1.0f, 1.0f, 1.0f,  1.0f, 1.0f,-1.0f, -1.0f, 1.0f,-1.0f,  // +Y
     1.0f, 1.0f, 1.0f, -1.0f, 1.0f,-1.0f, -1.0f, 1.0f, 1.0f,  // +Y
     1.0f, 1.0f, 1.0f, -1.0f, 1.0f, 1.0f,  1.0f,-1.0f, 1.0f,  // +Z
};

// Lesson 5: two UV coordinates for each vertex. The text's UVs were made in Blender for its
// own template; ours put the whole uvtemplate on every face, upright seen from outside (the
// same layout as assetgen's cube.obj): +X u along -Z, -X u along +Z, ±Z u along ±X, all
// with v up; the top has u along +X and v along -Z, the bottom u along +X and v along +Z.
inline const GLfloat g_uv_buffer_data[] = {
    0.0f, 0.0f,  1.0f, 0.0f,  1.0f, 1.0f,  // -X
    0.0f, 1.0f,  1.0f, 0.0f,  1.0f, 1.0f,  // -Z
    1.0f, 1.0f,  0.0f, 0.0f,  1.0f, 0.0f,  // -Y
    0.0f, 1.0f,  0.0f, 0.0f,  1.0f, 0.0f,  // -Z
    0.0f, 0.0f,  1.0f, 1.0f,  0.0f, 1.0f,  // -X
    1.0f, 1.0f,  0.0f, 1.0f,  0.0f, 0.0f,  // -Y
    0.0f, 1.0f,  0.0f, 0.0f,  1.0f, 0.0f,  // +Z
    0.0f, 1.0f,  1.0f, 0.0f,  1.0f, 1.0f,  // +X
    1.0f, 0.0f,  0.0f, 1.0f,  0.0f, 0.0f,  // +X
    1.0f, 0.0f,  1.0f, 1.0f,  0.0f, 1.0f,  // +Y
    1.0f, 0.0f,  0.0f, 1.0f,  0.0f, 0.0f,  // +Y
    1.0f, 1.0f,  0.0f, 1.0f,  1.0f, 0.0f,  // +Z
};

}  // namespace ogl::cube
