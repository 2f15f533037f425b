// The text's OBJ loader (lesson 7), rewritten to read what exporters actually write.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

// Loads `path` (found through the lesson's resource folders, ogl::findResource) as un-indexed
// triangles: 3 corners per triangle, one position, uv and normal per corner, like the text.
// Returns false after printing one line to stderr: the paths tried when the file is missing,
// else `file:line: what is wrong`. On success the three vectors are replaced; on failure they
// are left as they were.
bool loadOBJ(const char* path, std::vector<glm::vec3>& out_vertices, std::vector<glm::vec2>& out_uvs,
             std::vector<glm::vec3>& out_normals);

namespace ogl {

// The parser behind loadOBJ, on text in memory (no file I/O). `name` starts each error message
// (`name:line: reason`, in `error`). What it reads:
// - `v x y z [w]`, `vt u [v [w]]` (v defaults to 0), `vn x y z`; numbers past those are checked
//   and ignored (w, vertex colours). Numbers are read as std::from_chars reads them (short
//   decimals through an exact shortcut that gives the same floats), so the locale never
//   matters; a leading '+' is allowed. NaN, infinity and numbers too large for a float are
//   errors; numbers too small for a float read as zero (or a denormal).
// - `f` with 3 or more corners in any of the forms v, v/vt, v//vn, v/vt/vn (forms may be mixed,
//   even in one face). Polygons are fanned from their first corner as the text would:
//   (0,1,2), (0,2,3), ... (tinyobjloader splits quads along the shorter diagonal instead).
// - Indices are 1-based; negative ones count back from the last element defined so far
//   (-1 is the latest). Positive ones may refer to elements defined later in the file, as
//   tinyobjloader allows; they are checked once the whole file is read.
// - Corners without a uv get (0,0). Corners without a normal get the smooth normal of their
//   position: the area-weighted average of the face normals of every triangle that uses that
//   position (a degenerate triangle adds nothing), or (0,0,1) when no triangle gives it a
//   direction. Normals given in the file are used as they are.
// - `#` starts a comment anywhere on a line. Blank lines, CRLF, tabs and repeated spaces are
//   fine. Every other statement (mtllib, usemtl, o, g, s, l, p, unknown keywords) is ignored.
// - Errors: a NUL byte anywhere, a malformed or non-finite number, too few numbers, a corner
//   that is not one of the four forms, index 0, an index before the first or past the last
//   element, a face with fewer than 3 corners, and a file without any face (the lessons need
//   at least one triangle).
// Time and memory are linear in the input; no recursion, so a 10 MB line is fine.
bool parseOBJ(std::string_view text, const std::string& name, std::vector<glm::vec3>& out_vertices,
              std::vector<glm::vec2>& out_uvs, std::vector<glm::vec3>& out_normals, std::string& error);

}  // namespace ogl
