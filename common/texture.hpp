// Texture loaders of lesson 5 (BMP, TGA, DDS), with the CPU decoders they are built on.
//
// Orientation convention: every loader produces a texture whose row 0 (t = 0) is the BOTTOM row
// of the picture, as OpenGL expects. The same picture saved as BMP, TGA or DDS therefore renders
// the same with the same UVs, UV (0,0) being the bottom-left corner of the picture.
//  - BMP: bottom-up rows go up as they are; a top-down BMP (negative height) is flipped.
//  - TGA: the origin bits of the descriptor are honoured (bit 5: top or bottom, bit 4: right-to-left).
//  - DDS: stored top row first (DirectX), so the loader flips it: uncompressed levels by rows, DXT
//    levels by reversing the block rows and the pixel rows inside each block. That is exact when a
//    level's height is a multiple of 4 or below 4; when any level is taller than 4 and not a multiple
//    of 4, the whole chain is decoded on the CPU, flipped and uploaded as RGBA8.
// The text instead flips V in the UVs for DDS ("反转UV坐标"); with these loaders no UV change is needed.
//
// Failures: the loaders return 0 after printing one line "path: reason" to stderr. They leave the
// GL pixel-store state, GL_PIXEL_UNPACK_BUFFER_BINDING, GL_ACTIVE_TEXTURE and the 2D texture
// binding as they found them.
#pragma once
#include <GL/glew.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/args.hpp"

namespace ogl {

// A decoded picture in GL row order: data's first row is the BOTTOM row of the picture (t = 0).
// Rows are tightly packed (width * channels bytes).
struct Pixels {
    int width = 0, height = 0;
    int channels = 0;  // 3 = RGB, 4 = RGBA
    std::vector<uint8_t> data;
};

// CPU-only parsers (no GL). They never read outside [data, data + size) and return false with a
// one-line reason in `error` (without a file name; the loaders add it). Each side is at most
// kMaxTextureSide.
constexpr int kMaxTextureSide = 16384;
bool decodeBMP(const uint8_t* data, size_t size, Pixels& out, std::string& error);
bool decodeTGA(const uint8_t* data, size_t size, Pixels& out, std::string& error);

struct DdsImage {
    enum class Format { DXT1, DXT3, DXT5, RGB8, RGBA8 };
    Format format = Format::RGBA8;
    Format fileFormat = Format::RGBA8;  // as stored: format becomes RGBA8 where the CPU had to decode
    int width = 0, height = 0;
    struct Level {
        int width, height;
        std::vector<uint8_t> bytes;  // DXT blocks, or tightly packed RGB8/RGBA8 rows
    };
    std::vector<Level> levels;  // already in GL row order (bottom first); level i is max(1, size >> i)
};
// Uncompressed DDS (16/24/32 bits with masks) comes out as RGB8 or RGBA8; DXT chains that cannot
// be flipped exactly (see above) come out decompressed as RGBA8. With flipRows false the levels
// keep the file's row order, top row first (lesson 5's --dds-flip off and shader).
bool decodeDDS(const uint8_t* data, size_t size, DdsImage& out, std::string& error, bool flipRows = true);

// CPU DXT decoder: `blocks` holds ((width+3)/4) * ((height+3)/4) blocks; `rgba` receives
// width * height * 4 bytes in the blocks' row order (top row first, as stored in a DDS file).
// False when the format is not DXT, a side is not in 1..kMaxTextureSide or size is too small.
bool decompressDXT(DdsImage::Format format, const uint8_t* blocks, size_t size, int width, int height,
                   std::vector<uint8_t>& rgba);

}  // namespace ogl

namespace ogl {
// The knob every lesson that samples a texture takes: --texture-filter nearest | linear |
// nearest-mipmap-linear (GL's default minification, which the text's loadDDS leaves on, so the
// original samples its DDS textures with it) | trilinear (the default: the text's advice in
// lesson 5) | anisotropic (trilinear plus the renderer's largest anisotropy).
Knob textureFilterKnob();
// Sets a texture's minification and magnification filters (and anisotropy) by that name. False
// with the reason in `error` for an unknown name, or anisotropic on a renderer without it.
bool setTextureFilter(GLuint texture, const std::string& filter, std::string& error);
class App;
// The same with the app's --texture-filter; false after app.fail(reason). A lesson calls it
// when the knob changed: `if (app.changed("texture-filter") && !ogl::setTextureFilter(app, T)) break;`
bool setTextureFilter(App& app, GLuint texture);
bool anisotropicFilteringSupported();

// How loadDDS stores DXT levels: as compressed blocks, or decoded once at load into RGBA8. Auto
// (the default) decodes on software rasterisers, which decode S3TC blocks again on every texel
// they fetch (llvmpipe: lesson 18's fountain 21 % faster decoded), and keeps the blocks for a GPU,
// which reads them faster than RGBA8. The texels are the same (to rounding, 1/255).
enum class DdsStorage { Auto, Compressed, Decoded };
void setDdsStorage(DdsStorage storage);
}  // namespace ogl

// The text's loaders. Files are found with ogl::findResource (next to the executable, --assets, ...).
// BMP and TGA get GL_REPEAT, trilinear filtering and glGenerateMipmap; DDS keeps the levels it has.
GLuint loadBMP_custom(const char* imagepath);
// The text's name: it used GLFW 2's glfwLoadTexture2D, which GLFW 3 removed; this is our own decoder.
GLuint loadTGA_glfw(const char* imagepath);
inline GLuint loadTGA(const char* imagepath) { return loadTGA_glfw(imagepath); }
GLuint loadDDS(const char* imagepath);

namespace ogl {
// What our loadDDS does beyond the text's, each of which lesson 5's exercises can turn off.
struct DdsLoadOptions {
    // DirectX stores the top row first, GL reads the bottom row first: the text leaves the flip to
    // its reader (its exercise); loadDDS flips the rows, so every format's UVs are the same.
    bool flipRows = true;
    // MAX_LEVEL = the file's last level, and a filter without mipmaps for a file of one level. The
    // text sets neither: a DDS exported without mipmaps is then incomplete and samples black.
    bool limitLevels = true;
    // When set: the file's size and its ratio to RGBA8 of the same levels, in one line.
    std::string* summary = nullptr;
};
GLuint loadDDS(const char* imagepath, const DdsLoadOptions& options);
}  // namespace ogl
