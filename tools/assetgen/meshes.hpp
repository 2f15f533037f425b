// Procedural meshes for the lessons' OBJ files.
#pragma once
#include <glm/vec2.hpp>

#include "writers.hpp"

namespace assetgen {

// cube.obj: the unit cube -1..1 with the tutorial's per-face UV layout (table in meshes.cpp).
Mesh makeCube();
// cube.mtl: the material cube.obj names.
std::string cubeMaterialFile();

// suzanne.obj: our own monkey-like head standing in for Blender's Suzanne: skull, brow, eye sockets with
// bulging eyes, a muzzle and two ears; about 2 units wide, facing +Z, Y up, smooth normals.
Mesh makeSuzanne();

// The head's UVs are a spherical projection around Y: u = 0.5 + longitude / 2pi (longitude 0 faces +Z,
// positive towards +X, the seam at the back), v = 0.5 + latitude / pi. uvmap.DDS paints its features
// in these angles, where the mesh puts them.
struct HeadLayout {
    glm::vec2 eye;        // (longitude, latitude) of the +X eye's centre; the other eye mirrors it
    float eyeRadius;      // angle of that eyeball's outline seen from the projection centre
    glm::vec2 iris;       // direction of the eyeball's front point
    glm::vec2 brow;       // centre of the brow ridge above the +X eye
    glm::vec2 muzzle;     // centre of the snout
    glm::vec2 ear;        // the +X ear's UV island (both faces): its centre and half extents
    glm::vec2 earExtent;
};
const HeadLayout& headLayout();
glm::vec2 headUV(glm::vec2 lonLat);
glm::vec2 headLonLat(glm::vec2 uv);

}  // namespace assetgen
