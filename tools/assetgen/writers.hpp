// File formats the lessons read: OBJ (+MTL text), 24-bit BMP, RLE TGA and DXT-compressed DDS.
// Each encoder returns the file's bytes; writeFileAtomic puts them on disk.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "raster.hpp"

namespace assetgen {

// A triangle mesh as an OBJ file holds it: shared attribute lists and per-corner indices (0-based here,
// 1-based in the file).
struct Mesh {
    struct Corner {
        uint32_t v = 0, vt = 0, vn = 0;
    };
    std::string object;    // the `o` name
    std::string mtllib;    // empty: no mtllib/usemtl lines
    std::string material;  // the `usemtl` name
    bool smooth = false;   // `s 1` or `s off`
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec3> normals;
    std::vector<std::array<Corner, 3>> triangles;
};

// Blender-like layout: header comment, mtllib, o, v, vt, vn, usemtl, s, f v/vt/vn.
// Numbers are "%.6f" through std::to_chars, so the locale never changes a byte.
std::string encodeOBJ(const Mesh& mesh);

// 24-bit BMP with a BITMAPINFOHEADER, rows bottom-up and padded to 4 bytes. Alpha is dropped.
std::vector<uint8_t> encodeBMP(const Canvas& image);
// RLE-compressed TGA (image type 10), 24-bit, bottom-left origin, through stb_image_write.
std::vector<uint8_t> encodeTGA(const Canvas& image);

// None: uncompressed 32-bit RGBA (the format lesson 5's exercise compares the DXT ones with).
enum class DxtFormat { DXT1, DXT3, DXT5, None };
const char* dxtName(DxtFormat f);
// Every mip level down to 1x1, each a 2x2 box filter of the one above (a side of 1 stays 1).
std::vector<Canvas> mipChain(const Canvas& image);
// A DDS file: magic, header (common/dds_format.hpp), then every level of mipChain(image) (the first
// `maxLevels` only, if > 0), each stored top row first as DirectX does. DXT1 ignores alpha; DXT3
// keeps 4 bits of it; DXT5 interpolates it; None keeps every texel's 8 bits of R, G, B and A.
std::vector<uint8_t> encodeDDS(const Canvas& image, DxtFormat format, uint32_t* mipCount = nullptr, int maxLevels = 0);

// Writes to a temporary file beside `path` and renames it into place, so a reader (or an interrupted
// build) never sees half a file.
bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error);

}  // namespace assetgen
