// Tests of common/texture: the BMP, TGA and DDS decoders (every variant they read, checked against
// stb_image where it reads the same bytes), the orientation convention, the DXT flip, hostile
// files, and the GL loaders (complete textures, restored state, no GL errors).
// The files are built here, in code, by small writers; nothing is read from the source tree.
#include <GL/glew.h>
#include <gtest/gtest.h>
#include <stb_dxt.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include "common/dds_format.hpp"
#include "common/framework/resources.hpp"
#include "common/texture.hpp"
#include "gl_fixture.hpp"

namespace fs = std::filesystem;
using ogl::DdsImage;
using Format = ogl::DdsImage::Format;
using Bytes = std::vector<uint8_t>;

namespace {

// ------------------------------------------------------------------------------------ helpers

uint32_t nextRandom(uint32_t& state) {  // xorshift32: the same bytes on every run
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
}

Bytes randomBytes(size_t n, uint32_t seed) {
    Bytes b(n);
    for (uint8_t& v : b) v = uint8_t(nextRandom(seed) >> 24);
    return b;
}

// An RGBA picture, top row first (as one looks at it).
struct Picture {
    int width = 0, height = 0;
    Bytes rgba;
    uint8_t* at(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// Random colours; `colors` > 0 draws from that many colours (long runs for RLE); alpha random or 255.
Picture makePicture(int width, int height, uint32_t seed, bool alpha, int colors = 0) {
    Picture p{width, height, Bytes(size_t(width) * size_t(height) * 4)};
    std::vector<std::array<uint8_t, 4>> palette;
    for (int i = 0; i < colors; ++i) {
        uint32_t v = nextRandom(seed);
        palette.push_back({uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(alpha ? v >> 24 : 255)});
    }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            uint32_t v = nextRandom(seed);
            uint8_t* d = p.at(x, y);
            if (colors > 0) {
                std::memcpy(d, palette[(v >> 8) % uint32_t(colors)].data(), 4);
                if ((v & 3) != 0 && x > 0) std::memcpy(d, p.at(x - 1, y), 4);  // runs
            } else {
                d[0] = uint8_t(v), d[1] = uint8_t(v >> 8), d[2] = uint8_t(v >> 16);
                d[3] = alpha ? uint8_t(v >> 24) : 255;
            }
        }
    return p;
}

// What a decoder must return for `p`: bottom row first, `channels` of each pixel.
ogl::Pixels glOrder(const Picture& p, int channels) {
    ogl::Pixels out;
    out.width = p.width, out.height = p.height, out.channels = channels;
    for (int y = p.height - 1; y >= 0; --y)
        for (int x = 0; x < p.width; ++x) out.data.insert(out.data.end(), p.at(x, y), p.at(x, y) + channels);
    return out;
}

Bytes flipRows(const Bytes& image, size_t rowBytes) {
    Bytes out;
    for (size_t r = image.size() / rowBytes; r-- > 0;)
        out.insert(out.end(), image.begin() + long(r * rowBytes), image.begin() + long((r + 1) * rowBytes));
    return out;
}

// The reference rule for widening an n-bit value to 8 bits: repeat its bit pattern.
uint8_t widen(uint32_t v, int bits) {
    if (bits >= 8) return uint8_t(v >> (bits - 8));
    int r = 0;
    for (int bit = 0; bit < 8; ++bit) r |= int((v >> (bits - 1 - bit % bits)) & 1) << (7 - bit);
    return uint8_t(r);
}

int maskBits(uint32_t mask) { return __builtin_popcount(mask); }
int maskShift(uint32_t mask) { return mask ? __builtin_ctz(mask) : 0; }

// Packs an RGBA pixel by channel masks (each channel's top bits) and returns what a decoder reads back.
uint32_t packByMasks(const uint8_t* rgba, const uint32_t masks[4], uint8_t decoded[4]) {
    uint32_t v = 0;
    for (int c = 0; c < 4; ++c) {
        const int n = maskBits(masks[c]);
        if (!n) {
            decoded[c] = c == 3 ? 255 : 0;
            continue;
        }
        const uint32_t q = n >= 8 ? uint32_t(rgba[c]) << (n - 8) : uint32_t(rgba[c]) >> (8 - n);
        v |= q << maskShift(masks[c]);
        decoded[c] = widen(q, n);
    }
    return v;
}

void putLE(Bytes& b, uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) b.push_back(uint8_t(v >> (8 * i)));
}
void setLE(Bytes& b, size_t at, uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) b[at + size_t(i)] = uint8_t(v >> (8 * i));
}

::testing::AssertionResult samePixels(const ogl::Pixels& a, const ogl::Pixels& b, int tolerance = 0,
                                      int channelsToCompare = 4) {
    if (a.width != b.width || a.height != b.height)
        return ::testing::AssertionFailure()
               << "size " << a.width << "x" << a.height << " vs " << b.width << "x" << b.height;
    if (channelsToCompare >= 4 && a.channels != b.channels)
        return ::testing::AssertionFailure() << "channels " << a.channels << " vs " << b.channels;
    const int n = std::min({a.channels, b.channels, channelsToCompare});
    for (size_t p = 0; p < size_t(a.width) * size_t(a.height); ++p)
        for (int c = 0; c < n; ++c) {
            const int x = a.data[p * size_t(a.channels) + size_t(c)], y = b.data[p * size_t(b.channels) + size_t(c)];
            if (std::abs(x - y) > tolerance)
                return ::testing::AssertionFailure() << "pixel " << p % size_t(a.width) << "," << p / size_t(a.width)
                                                     << " (GL row) channel " << c << ": " << x << " vs " << y;
        }
    return ::testing::AssertionSuccess();
}

// stb_image's reading of the same bytes, flipped to GL order like ours.
bool stbDecode(const Bytes& file, int channels, ogl::Pixels& out, std::string& why) {
    stbi_set_flip_vertically_on_load(1);
    int w = 0, h = 0, n = 0;
    uint8_t* p = stbi_load_from_memory(file.data(), int(file.size()), &w, &h, &n, channels);
    stbi_set_flip_vertically_on_load(0);
    if (!p) {
        why = stbi_failure_reason();
        return false;
    }
    out.width = w, out.height = h, out.channels = channels;
    out.data.assign(p, p + size_t(w) * size_t(h) * size_t(channels));
    stbi_image_free(p);
    return true;
}

// ------------------------------------------------------------------------------------ BMP writer

struct BmpSpec {
    uint32_t headerSize = 40;  // 12 (OS/2 core), 40, 52, 56, 108, 124
    int bpp = 24;
    uint32_t compression = 0;  // 0 BI_RGB, 3 BI_BITFIELDS, 6 BI_ALPHABITFIELDS
    bool topDown = false;
    uint32_t masks[4] = {0, 0, 0, 0};  // written for bit fields (after a 40-byte header, or inside V2+)
    std::vector<uint32_t> palette;     // 0x00RRGGBB
    uint32_t colorsUsed = 0;
    uint32_t gap = 0;  // extra bytes between the palette and the pixels
};

// `values` holds one stored value per pixel, top row first: a palette index or the packed pixel.
Bytes writeBMP(const BmpSpec& s, int width, int height, const std::vector<uint32_t>& values) {
    Bytes b = {'B', 'M'};
    putLE(b, 0, 4);  // file size, patched below
    putLE(b, 0, 4);
    putLE(b, 0, 4);  // bfOffBits, patched below
    putLE(b, s.headerSize, 4);
    const bool core = s.headerSize == 12;
    if (core) {
        putLE(b, uint32_t(width), 2);
        putLE(b, uint32_t(height), 2);
        putLE(b, 1, 2);
        putLE(b, uint32_t(s.bpp), 2);
    } else {
        putLE(b, uint32_t(width), 4);
        putLE(b, uint32_t(s.topDown ? -height : height), 4);
        putLE(b, 1, 2);
        putLE(b, uint32_t(s.bpp), 2);
        putLE(b, s.compression, 4);
        putLE(b, 0, 4);  // imageSize 0: "compute it"
        putLE(b, 2835, 4);
        putLE(b, 2835, 4);
        putLE(b, s.colorsUsed, 4);
        putLE(b, 0, 4);
        if (s.headerSize > 40) {
            for (int i = 0; i < 4; ++i) putLE(b, s.masks[i], 4);
            b.resize(14 + s.headerSize, 0);  // colour space etc.: zeros
        } else if (s.compression == 3 || s.compression == 6) {
            for (int i = 0; i < (s.compression == 6 ? 4 : 3); ++i) putLE(b, s.masks[i], 4);
        }
    }
    for (uint32_t c : s.palette) putLE(b, c, core ? 3 : 4);
    b.resize(b.size() + s.gap, 0xee);
    setLE(b, 10, uint32_t(b.size()), 4);
    const size_t stride = (size_t(width) * size_t(s.bpp) + 31) / 32 * 4;
    for (int fileRow = 0; fileRow < height; ++fileRow) {
        const int y = s.topDown ? fileRow : height - 1 - fileRow;
        Bytes row(stride, 0);
        for (int x = 0; x < width; ++x) {
            const uint32_t v = values[size_t(y) * size_t(width) + size_t(x)];
            if (s.bpp >= 16) {
                for (int i = 0; i < s.bpp / 8; ++i)
                    row[size_t(x) * size_t(s.bpp / 8) + size_t(i)] = uint8_t(v >> (8 * i));
            } else {
                const size_t bit = size_t(x) * size_t(s.bpp);
                row[bit / 8] |= uint8_t(v << (8 - s.bpp - bit % 8));
            }
        }
        b.insert(b.end(), row.begin(), row.end());
    }
    setLE(b, 2, uint32_t(b.size()), 4);
    return b;
}

// A BMP of `p` through masks (bpp 16/32) or as BGR (24); returns the file and what must decode.
Bytes bmpOf(const Picture& p, const BmpSpec& s, Picture& decoded) {
    decoded = p;
    std::vector<uint32_t> values;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            const uint8_t* c = p.at(x, y);
            if (s.bpp == 24) {
                values.push_back(uint32_t(c[0]) << 16 | uint32_t(c[1]) << 8 | c[2]);
                decoded.at(x, y)[3] = 255;
            } else {
                values.push_back(packByMasks(c, s.masks, decoded.at(x, y)));
            }
        }
    return writeBMP(s, p.width, p.height, values);
}

// A palette picture: random indices into `colors` random colours.
Bytes bmpPaletted(int width, int height, const BmpSpec& base, uint32_t seed, Picture& decoded) {
    BmpSpec s = base;
    const uint32_t colors = s.colorsUsed ? s.colorsUsed : 1u << s.bpp;
    s.palette.clear();
    for (uint32_t i = 0; i < colors; ++i) s.palette.push_back(nextRandom(seed) & 0xffffff);
    decoded = Picture{width, height, Bytes(size_t(width) * size_t(height) * 4)};
    std::vector<uint32_t> values;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const uint32_t index = nextRandom(seed) % colors, c = s.palette[index];
            values.push_back(index);
            uint8_t* d = decoded.at(x, y);
            d[0] = uint8_t(c >> 16), d[1] = uint8_t(c >> 8), d[2] = uint8_t(c), d[3] = 255;
        }
    return writeBMP(s, width, height, values);
}

// ------------------------------------------------------------------------------------ TGA writer

struct TgaSpec {
    uint8_t type = 2, bpp = 24, descriptor = 0;  // descriptor: alpha bits, bit 4 right-to-left, bit 5 top origin
    std::string id;
    uint8_t mapType = 0, mapBits = 0;
    uint16_t mapFirst = 0, mapLength = 0;
    Bytes map;  // stored colour-map entries
};

// `values`: each pixel's stored bytes, in file order. Types 9-11 are RLE-encoded, with packets
// that cross rows (as many writers do).
Bytes writeTGA(const TgaSpec& s, int width, int height, const std::vector<Bytes>& values) {
    Bytes b = {uint8_t(s.id.size()), s.mapType, s.type};
    putLE(b, s.mapFirst, 2);
    putLE(b, s.mapLength, 2);
    b.push_back(s.mapBits);
    putLE(b, 0, 2);
    putLE(b, 0, 2);
    putLE(b, uint32_t(width), 2);
    putLE(b, uint32_t(height), 2);
    b.push_back(s.bpp);
    b.push_back(s.descriptor);
    b.insert(b.end(), s.id.begin(), s.id.end());
    b.insert(b.end(), s.map.begin(), s.map.end());
    if (s.type < 9) {
        for (const Bytes& v : values) b.insert(b.end(), v.begin(), v.end());
        return b;
    }
    for (size_t i = 0; i < values.size();) {
        size_t run = 1;
        while (i + run < values.size() && run < 128 && values[i + run] == values[i]) ++run;
        if (run >= 2) {
            b.push_back(uint8_t(0x80 | (run - 1)));
            b.insert(b.end(), values[i].begin(), values[i].end());
            i += run;
            continue;
        }
        size_t raw = 1;
        while (i + raw < values.size() && raw < 128 &&
               !(i + raw + 1 < values.size() && values[i + raw] == values[i + raw + 1]))
            ++raw;
        b.push_back(uint8_t(raw - 1));
        for (size_t k = 0; k < raw; ++k) b.insert(b.end(), values[i + k].begin(), values[i + k].end());
        i += raw;
    }
    return b;
}

// The picture's pixels in the file order the descriptor's origin bits ask for.
std::vector<const uint8_t*> tgaFileOrder(const Picture& p, uint8_t descriptor) {
    std::vector<const uint8_t*> order;
    const bool top = descriptor & 0x20, rtl = descriptor & 0x10;
    for (int r = 0; r < p.height; ++r)
        for (int c = 0; c < p.width; ++c) order.push_back(p.at(rtl ? p.width - 1 - c : c, top ? r : p.height - 1 - r));
    return order;
}

// Stores a true-colour or grey picture (15/16/24/32 bits, grey 8/16); `decoded` is what must come back.
Bytes tgaOf(const Picture& p, const TgaSpec& s, Picture& decoded) {
    const bool grey = s.type == 3 || s.type == 11, alpha16 = (s.descriptor & 15) == 1;
    decoded = p;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            uint8_t* d = decoded.at(x, y);
            if (grey) d[1] = d[2] = d[0];
            if (!grey && (s.bpp == 15 || s.bpp == 16)) {
                for (int c = 0; c < 3; ++c) d[c] = widen(d[c] >> 3, 5);
                d[3] = s.bpp == 16 && alpha16 && d[3] < 128 ? 0 : 255;
            }
            if (s.bpp == 24 || (grey && s.bpp == 8)) d[3] = 255;
        }
    std::vector<Bytes> values;
    for (const uint8_t* c : tgaFileOrder(p, s.descriptor)) {
        Bytes v;
        if (grey) {
            v.push_back(c[0]);
            if (s.bpp == 16) v.push_back(c[3]);
        } else if (s.bpp == 15 || s.bpp == 16) {
            uint32_t packed = uint32_t(c[0] >> 3) << 10 | uint32_t(c[1] >> 3) << 5 | uint32_t(c[2] >> 3);
            if (s.bpp == 16 && c[3] >= 128) packed |= 0x8000;
            putLE(v, packed, 2);
        } else {
            v = {c[2], c[1], c[0]};
            if (s.bpp == 32) v.push_back(c[3]);
        }
        values.push_back(v);
    }
    return writeTGA(s, p.width, p.height, values);
}

// A colour-mapped TGA (type 1 or 9) with `entries` colours of `mapBits` bits, indices of s.bpp bits.
Bytes tgaMapped(int width, int height, TgaSpec s, int entries, uint32_t seed, Picture& decoded) {
    s.mapType = 1;
    s.mapLength = uint16_t(entries);
    s.map.clear();
    std::vector<std::array<uint8_t, 4>> colors;
    for (int i = 0; i < entries; ++i) {
        const uint32_t v = nextRandom(seed);
        std::array<uint8_t, 4> c = {uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
        if (s.mapBits == 24) c[3] = 255;
        if (s.mapBits == 15 || s.mapBits == 16) {
            putLE(s.map, uint32_t(c[0] >> 3) << 10 | uint32_t(c[1] >> 3) << 5 | uint32_t(c[2] >> 3), 2);
            for (int k = 0; k < 3; ++k) c[k] = widen(c[k] >> 3, 5);
            c[3] = 255;
        } else {
            s.map.insert(s.map.end(), {c[2], c[1], c[0]});
            if (s.mapBits == 32) s.map.push_back(c[3]);
        }
        colors.push_back(c);
    }
    decoded = Picture{width, height, Bytes(size_t(width) * size_t(height) * 4)};
    std::vector<uint32_t> indices;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const uint32_t i = (nextRandom(seed) >> 4) % uint32_t(entries);
            indices.push_back(i);
            std::memcpy(decoded.at(x, y), colors[i].data(), 4);
        }
    std::vector<Bytes> values;
    Picture indexPicture{width, height, Bytes(size_t(width) * size_t(height) * 4)};
    for (int k = 0; k < width * height; ++k)
        setLE(indexPicture.rgba, size_t(k) * 4, indices[size_t(k)] + s.mapFirst, 4);
    for (const uint8_t* c : tgaFileOrder(indexPicture, s.descriptor)) {
        Bytes v;
        putLE(v, uint32_t(c[0]) | uint32_t(c[1]) << 8, s.bpp / 8);
        values.push_back(v);
    }
    return writeTGA(s, width, height, values);
}

// ------------------------------------------------------------------------------------ DDS writer

struct DdsSpec {
    uint32_t width = 16, height = 16, mipMapCount = 0;
    uint32_t pfFlags = ogl::dds::kPfFourCC, fourCC = ogl::dds::kDXT1, bitCount = 0;
    uint32_t masks[4] = {0, 0, 0, 0};
    uint32_t dxgi = 0, dimension = ogl::dds::kDimensionTexture2D, miscFlag = 0, arraySize = 1;  // when fourCC is DX10
    uint32_t caps2 = 0, extraFlags = 0, depth = 0, linearSize = 0;
};

Bytes writeDDS(const DdsSpec& s, const std::vector<Bytes>& levels) {
    ogl::dds::Header h{};
    h.size = 124;
    h.flags = ogl::dds::kFlagCaps | ogl::dds::kFlagHeight | ogl::dds::kFlagWidth | ogl::dds::kFlagPixelFormat |
              (s.mipMapCount ? ogl::dds::kFlagMipMapCount : 0) | s.extraFlags;
    h.height = s.height;
    h.width = s.width;
    h.pitchOrLinearSize = s.linearSize;
    h.depth = s.depth;
    h.mipMapCount = s.mipMapCount;
    h.pixelFormat.size = 32;
    h.pixelFormat.flags = s.pfFlags;
    h.pixelFormat.fourCC = s.pfFlags & ogl::dds::kPfFourCC ? s.fourCC : 0;
    h.pixelFormat.rgbBitCount = s.bitCount;
    h.pixelFormat.rBitMask = s.masks[0], h.pixelFormat.gBitMask = s.masks[1];
    h.pixelFormat.bBitMask = s.masks[2], h.pixelFormat.aBitMask = s.masks[3];
    h.caps = ogl::dds::kCapsTexture | (s.mipMapCount > 1 ? ogl::dds::kCapsComplex | ogl::dds::kCapsMipMap : 0);
    h.caps2 = s.caps2;
    Bytes b;
    putLE(b, ogl::dds::kMagic, 4);
    const uint8_t* hp = reinterpret_cast<const uint8_t*>(&h);
    b.insert(b.end(), hp, hp + sizeof(h));
    if (h.pixelFormat.fourCC == ogl::dds::kDX10) {
        const ogl::dds::HeaderDX10 dx{s.dxgi, s.dimension, s.miscFlag, s.arraySize, 0};
        const uint8_t* dp = reinterpret_cast<const uint8_t*>(&dx);
        b.insert(b.end(), dp, dp + sizeof(dx));
    }
    for (const Bytes& l : levels) b.insert(b.end(), l.begin(), l.end());
    return b;
}

int levelSide(uint32_t side, int level) { return std::max(1, int(side >> level)); }
int blockBytesOf(Format f) { return f == Format::DXT1 ? 8 : 16; }
size_t dxtLevelBytes(Format f, int w, int h) {
    return size_t((w + 3) / 4) * size_t((h + 3) / 4) * size_t(blockBytesOf(f));
}

// Random blocks for every level (both DXT1 colour modes and both DXT5 alpha modes occur).
std::vector<Bytes> randomDxtChain(Format f, uint32_t w, uint32_t h, int levels, uint32_t seed) {
    std::vector<Bytes> out;
    for (int i = 0; i < levels; ++i)
        out.push_back(randomBytes(dxtLevelBytes(f, levelSide(w, i), levelSide(h, i)), seed + uint32_t(i)));
    return out;
}

uint32_t fourCCOf(Format f) {
    return f == Format::DXT1 ? ogl::dds::kDXT1 : f == Format::DXT3 ? ogl::dds::kDXT3 : ogl::dds::kDXT5;
}
const char* nameOf(Format f) {
    switch (f) {
    case Format::DXT1: return "DXT1";
    case Format::DXT3: return "DXT3";
    case Format::DXT5: return "DXT5";
    case Format::RGB8: return "RGB8";
    default: return "RGBA8";
    }
}

// Compresses a picture with stb_dxt (DXT3: stb's colour block with explicit 4-bit alpha).
Bytes compressPicture(Format f, const Picture& p) {
    Bytes out;
    for (int by = 0; by < (p.height + 3) / 4; ++by)
        for (int bx = 0; bx < (p.width + 3) / 4; ++bx) {
            uint8_t block[64];
            for (int y = 0; y < 4; ++y)
                for (int x = 0; x < 4; ++x)
                    std::memcpy(block + (y * 4 + x) * 4,
                                p.at(std::min(bx * 4 + x, p.width - 1), std::min(by * 4 + y, p.height - 1)), 4);
            uint8_t dest[16];
            if (f == Format::DXT3) {
                for (int i = 0; i < 8; ++i)
                    dest[i] = uint8_t((block[(2 * i) * 4 + 3] >> 4) | (block[(2 * i + 1) * 4 + 3] & 0xf0));
                stb_compress_dxt_block(dest + 8, block, 0, STB_DXT_NORMAL);
            } else {
                stb_compress_dxt_block(dest, block, f == Format::DXT5 ? 1 : 0, STB_DXT_NORMAL);
            }
            out.insert(out.end(), dest, dest + blockBytesOf(f));
        }
    return out;
}

// ------------------------------------------------------------------------------------ decoding

struct Decoded {
    bool ok = false;
    ogl::Pixels pixels;
    std::string error;
};
Decoded bmp(const Bytes& b) {
    Decoded d;
    d.ok = ogl::decodeBMP(b.data(), b.size(), d.pixels, d.error);
    return d;
}
Decoded tga(const Bytes& b) {
    Decoded d;
    d.ok = ogl::decodeTGA(b.data(), b.size(), d.pixels, d.error);
    return d;
}

}  // namespace

// ======================================================================================= BMP

namespace {

// Decodes with ours and (when stbChannels > 0) with stb_image, and checks both against `expected`.
void checkBmp(const Bytes& file, const Picture& expected, int channels, bool stbReadsIt) {
    Decoded d = bmp(file);
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_TRUE(samePixels(d.pixels, glOrder(expected, channels)));
    if (!stbReadsIt) return;
    ogl::Pixels oracle;
    std::string why;
    ASSERT_TRUE(stbDecode(file, channels, oracle, why)) << why;
    EXPECT_TRUE(samePixels(d.pixels, oracle)) << "differs from stb_image";
}

}  // namespace

TEST(BmpDecode, Reads24BitBottomUpWithRowPaddingLikeStb) {
    for (int width : {1, 2, 3, 5, 8}) {
        Picture p = makePicture(width, 3, 11u + uint32_t(width), false), want;
        Bytes file = bmpOf(p, BmpSpec{}, want);
        checkBmp(file, want, 3, true);
    }
}

TEST(BmpDecode, FlipsTopDownBmpLikeStb) {
    BmpSpec s;
    s.topDown = true;
    Picture p = makePicture(5, 4, 12, false), want;
    checkBmp(bmpOf(p, s, want), want, 3, true);
}

TEST(BmpDecode, Reads32BitBiRgbAlphaLikeStb) {
    BmpSpec s;
    s.bpp = 32;
    s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = 0xff000000;
    Picture p = makePicture(3, 4, 13, true), want;
    checkBmp(bmpOf(p, s, want), want, 4, true);
}

TEST(BmpDecode, Treats32BitBiRgbWithZeroAlphaEverywhereAsOpaqueLikeStb) {
    BmpSpec s;
    s.bpp = 32;
    s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = 0xff000000;
    Picture p = makePicture(3, 2, 14, true), want;
    for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 0;
    Bytes file = bmpOf(p, s, want);
    for (size_t i = 3; i < want.rgba.size(); i += 4) want.rgba[i] = 255;
    checkBmp(file, want, 4, true);
}

TEST(BmpDecode, ReadsBitfieldsAfterA40ByteHeaderAsRgbLikeStb) {
    BmpSpec s;
    s.bpp = 32;
    s.compression = 3;
    s.masks[0] = 0x0000ff00, s.masks[1] = 0x00ff0000, s.masks[2] = 0xff000000;  // unusual order
    Picture p = makePicture(4, 3, 15, false), want;
    checkBmp(bmpOf(p, s, want), want, 3, true);
}

TEST(BmpDecode, ReadsV4AndV5BitfieldsWithAlphaMaskLikeStb) {
    for (uint32_t header : {108u, 124u}) {
        BmpSpec s;
        s.headerSize = header;
        s.bpp = 32;
        s.compression = 3;
        if (header == 108)
            s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = 0xff000000;  // GIMP's
        else
            s.masks[0] = 0xff, s.masks[1] = 0xff00, s.masks[2] = 0xff0000, s.masks[3] = 0xff000000;  // RGBA order
        Picture p = makePicture(5, 3, 16 + header, true), want;
        SCOPED_TRACE(header);
        checkBmp(bmpOf(p, s, want), want, 4, true);
    }
}

TEST(BmpDecode, ReadsV5BiRgb32BitWithDefaultMasksLikeStb) {
    BmpSpec s;
    s.headerSize = 124;
    s.bpp = 32;
    s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = 0xff000000;
    Picture p = makePicture(2, 2, 17, true), want;
    checkBmp(bmpOf(p, s, want), want, 4, true);
}

TEST(BmpDecode, Reads16BitDefault555AndBitfields565And4444LikeStb) {
    {
        BmpSpec s;
        s.bpp = 16;
        s.masks[0] = 0x7c00, s.masks[1] = 0x03e0, s.masks[2] = 0x001f;  // BI_RGB: the 5-5-5 default
        Picture p = makePicture(5, 3, 18, false), want;
        checkBmp(bmpOf(p, s, want), want, 3, true);
    }
    {
        BmpSpec s;
        s.bpp = 16;
        s.compression = 3;
        s.masks[0] = 0xf800, s.masks[1] = 0x07e0, s.masks[2] = 0x001f;
        Picture p = makePicture(3, 3, 19, false), want;
        checkBmp(bmpOf(p, s, want), want, 3, true);
    }
    {
        BmpSpec s;
        s.headerSize = 108;
        s.bpp = 16;
        s.compression = 3;
        s.masks[0] = 0x0f00, s.masks[1] = 0x00f0, s.masks[2] = 0x000f, s.masks[3] = 0xf000;
        Picture p = makePicture(3, 2, 20, true), want;
        for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] |= 0x10;  // no all-zero alpha
        checkBmp(bmpOf(p, s, want), want, 4, true);
    }
}

TEST(BmpDecode, ReadsPalettes1And4And8BitLikeStb) {
    for (int bpp : {1, 4, 8}) {
        for (uint32_t used : {0u, 2u}) {
            BmpSpec s;
            s.bpp = bpp;
            s.colorsUsed = used;
            Picture want;
            Bytes file = bmpPaletted(13, 5, s, 21u + uint32_t(bpp), want);
            SCOPED_TRACE(std::to_string(bpp) + " bpp, colorsUsed " + std::to_string(used));
            checkBmp(file, want, 3, true);
        }
    }
}

TEST(BmpDecode, ReadsOs2CoreHeader24BitAndPaletteLikeStb) {
    BmpSpec s;
    s.headerSize = 12;
    Picture p = makePicture(3, 2, 22, false), want;
    checkBmp(bmpOf(p, s, want), want, 3, true);
    s.bpp = 8;
    Bytes file = bmpPaletted(6, 3, s, 23, want);
    checkBmp(file, want, 3, true);
}

// Variants stb_image does not read: checked against the picture they were made from.
TEST(BmpDecode, ReadsV2AndV3HeadersAlphaBitfieldsAndTenBitMasks) {
    for (uint32_t header : {52u, 56u}) {  // V2/V3: masks inside the header (stb looks for them after it)
        BmpSpec s;
        s.headerSize = header;
        s.bpp = 32;
        s.compression = 3;
        s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = header == 56 ? 0xff000000 : 0;
        Picture p = makePicture(3, 3, 24, true), want;
        checkBmp(bmpOf(p, s, want), want, header == 56 ? 4 : 3, false);
    }
    {
        BmpSpec s;  // BI_ALPHABITFIELDS: four masks after a 40-byte header
        s.bpp = 32;
        s.compression = 6;
        s.masks[0] = 0xff000000, s.masks[1] = 0xff0000, s.masks[2] = 0xff00, s.masks[3] = 0xff;
        Picture p = makePicture(3, 2, 26, true), want;
        checkBmp(bmpOf(p, s, want), want, 4, false);
    }
    {
        BmpSpec s;  // A2R10G10B10: wide channels keep their top 8 bits
        s.headerSize = 124;
        s.bpp = 32;
        s.compression = 3;
        s.masks[0] = 0x3ff00000, s.masks[1] = 0x000ffc00, s.masks[2] = 0x000003ff, s.masks[3] = 0xc0000000;
        Picture p = makePicture(4, 2, 27, true), want;
        Bytes file = bmpOf(p, s, want);
        checkBmp(file, want, 4, false);
    }
}

TEST(BmpDecode, HonoursPixelOffsetPastAGapAndTheTextsZeroOffsetFallback) {
    BmpSpec s;
    s.gap = 10;
    Picture p = makePicture(5, 3, 28, false), want;
    Bytes file = bmpOf(p, s, want);
    EXPECT_EQ(file[10], 54 + 10);
    checkBmp(file, want, 3, false);

    // dataPos 0 means 54 (the text's fix for malformed files): here, right after the header.
    Bytes zero = bmpOf(p, BmpSpec{}, want);
    setLE(zero, 10, 0, 4);
    checkBmp(zero, want, 3, false);
}

TEST(BmpDecode, ReadsStbImageWriteOutput) {
    for (int comp : {3, 4}) {
        Picture p = makePicture(7, 5, 29u + uint32_t(comp), comp == 4);
        Bytes src;
        for (size_t i = 0; i < p.rgba.size(); i += 4)
            src.insert(src.end(), p.rgba.begin() + long(i), p.rgba.begin() + long(i) + comp);
        Bytes file;
        stbi_write_bmp_to_func(
            [](void* ctx, void* data, int n) {
                auto* out = static_cast<Bytes*>(ctx);
                out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + n);
            },
            &file, p.width, p.height, comp, src.data());
        checkBmp(file, p, comp, true);
    }
}

// ======================================================================================= TGA

namespace {

// stb_image widens 5-bit TGA values by truncation (16 -> 131) where we repeat the bits (16 -> 132),
// as BMP and GL do: 15/16-bit files are compared with stb to within 1.
void checkTga(const Bytes& file, const Picture& expected, int channels, bool stbReadsIt, int stbTolerance = 0,
              int stbChannels = 4) {
    Decoded d = tga(file);
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_TRUE(samePixels(d.pixels, glOrder(expected, channels)));
    if (!stbReadsIt) return;
    ogl::Pixels oracle;
    std::string why;
    ASSERT_TRUE(stbDecode(file, channels, oracle, why)) << why;
    EXPECT_TRUE(samePixels(d.pixels, oracle, stbTolerance, stbChannels)) << "differs from stb_image";
}

}  // namespace

TEST(TgaDecode, ReadsTrueColour24And32BitBothOriginsUncompressedAndRleLikeStb) {
    for (uint8_t type : {2, 10})
        for (uint8_t bpp : {24, 32})
            for (uint8_t origin : {0x00, 0x20}) {
                TgaSpec s;
                s.type = type, s.bpp = bpp;
                s.descriptor = uint8_t(origin | (bpp == 32 ? 8 : 0));
                Picture p = makePicture(7, 5, 30u + type + bpp + origin, bpp == 32, type == 10 ? 3 : 0), want;
                SCOPED_TRACE("type " + std::to_string(type) + ", " + std::to_string(bpp) + " bpp, descriptor " +
                             std::to_string(s.descriptor));
                checkTga(tgaOf(p, s, want), want, bpp / 8, true);
            }
}

TEST(TgaDecode, Reads15And16BitWithAndWithoutAlphaBitLikeStb) {
    for (uint8_t type : {2, 10})
        for (uint8_t bpp : {15, 16}) {
            TgaSpec s;
            s.type = type, s.bpp = bpp;
            Picture p = makePicture(6, 4, 40u + type + bpp, false, type == 10 ? 4 : 0), want;
            SCOPED_TRACE("type " + std::to_string(type) + ", " + std::to_string(bpp) + " bpp");
            checkTga(tgaOf(p, s, want), want, 3, true, 1);
        }
    // Alpha bits = 1: bit 15 is alpha. stb ignores it, so only its RGB is compared.
    TgaSpec s;
    s.bpp = 16;
    s.descriptor = 0x21;
    Picture p = makePicture(5, 3, 44, true), want;
    checkTga(tgaOf(p, s, want), want, 4, true, 1, 3);
}

TEST(TgaDecode, ReadsGrey8AndGreyAlpha16UncompressedAndRleLikeStb) {
    for (uint8_t type : {3, 11})
        for (uint8_t bpp : {8, 16}) {
            TgaSpec s;
            s.type = type, s.bpp = bpp;
            s.descriptor = bpp == 16 ? 8 : 0;
            Picture p = makePicture(9, 4, 50u + type + bpp, bpp == 16, type == 11 ? 3 : 0), want;
            SCOPED_TRACE("type " + std::to_string(type) + ", " + std::to_string(bpp) + " bpp");
            checkTga(tgaOf(p, s, want), want, bpp == 16 ? 4 : 3, true);
        }
}

TEST(TgaDecode, ReadsColourMapped8And16BitIndicesWith15To32BitEntriesLikeStb) {
    for (uint8_t type : {1, 9})
        for (uint8_t indexBits : {8, 16})
            for (uint8_t mapBits : {15, 16, 24, 32}) {
                TgaSpec s;
                s.type = type, s.bpp = indexBits, s.mapBits = mapBits;
                s.descriptor = 0x20;
                Picture want;
                Bytes file = tgaMapped(7, 6, s, indexBits == 8 ? 200 : 300, 60u + type + indexBits + mapBits, want);
                SCOPED_TRACE("type " + std::to_string(type) + ", index " + std::to_string(indexBits) + ", entries " +
                             std::to_string(mapBits));
                checkTga(file, want, mapBits == 32 ? 4 : 3, true, mapBits <= 16 ? 1 : 0);
            }
}

TEST(TgaDecode, SkipsTheImageIdFieldLikeStb) {
    TgaSpec s;
    s.id = "made by texture_test";
    Picture p = makePicture(4, 4, 70, false), want;
    checkTga(tgaOf(p, s, want), want, 3, true);
}

// Not read by stb_image: right-to-left rows, a colour map that starts at an index, a colour map in a true-colour file.
TEST(TgaDecode, HonoursRightToLeftBitInAllFourCorners) {
    for (uint8_t descriptor : {0x00, 0x10, 0x20, 0x30}) {
        TgaSpec s;
        s.descriptor = descriptor;
        Picture p = makePicture(5, 3, 71, false), want;
        SCOPED_TRACE(descriptor);
        checkTga(tgaOf(p, s, want), want, 3, false);
    }
}

TEST(TgaDecode, MapsIndicesFromTheColourMapOrigin) {
    TgaSpec s;
    s.type = 1, s.bpp = 8, s.mapBits = 24, s.mapFirst = 10;
    Picture want;
    checkTga(tgaMapped(5, 4, s, 20, 72, want), want, 3, false);
}

TEST(TgaDecode, SkipsAnUnusedColourMapInATrueColourFile) {
    TgaSpec s;
    s.mapType = 1, s.mapBits = 24, s.mapLength = 3;
    s.map = Bytes(9, 0x55);
    Picture p = makePicture(4, 3, 73, false), want;
    checkTga(tgaOf(p, s, want), want, 3, false);
}

TEST(TgaDecode, ReadsStbImageWriteOutputWithAndWithoutRle) {
    for (int rle : {1, 0})
        for (int comp : {1, 2, 3, 4}) {
            stbi_write_tga_with_rle = rle;
            Picture p = makePicture(9, 6, 74u + uint32_t(comp), comp % 2 == 0, 3);
            Bytes src;
            for (int y = 0; y < p.height; ++y)
                for (int x = 0; x < p.width; ++x) {
                    uint8_t* c = p.at(x, y);
                    if (comp <= 2) c[1] = c[2] = c[0];
                    src.push_back(c[0]);
                    if (comp >= 3) src.insert(src.end(), {c[1], c[2]});
                    if (comp % 2 == 0) src.push_back(c[3]);
                }
            Bytes file;
            stbi_write_tga_to_func(
                [](void* ctx, void* data, int n) {
                    auto* out = static_cast<Bytes*>(ctx);
                    out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + n);
                },
                &file, p.width, p.height, comp, src.data());
            stbi_write_tga_with_rle = 1;
            SCOPED_TRACE("comp " + std::to_string(comp) + (rle ? ", RLE" : ""));
            checkTga(file, p, comp % 2 == 0 ? 4 : 3, true);
        }
}

// ======================================================================================= DDS

namespace {

struct DecodedDds {
    bool ok = false;
    DdsImage image;
    std::string error;
};
DecodedDds dds(const Bytes& b) {
    DecodedDds d;
    d.ok = ogl::decodeDDS(b.data(), b.size(), d.image, d.error);
    return d;
}

Bytes decompress(Format f, const Bytes& blocks, int w, int h) {
    Bytes rgba;
    EXPECT_TRUE(ogl::decompressDXT(f, blocks.data(), blocks.size(), w, h, rgba));
    return rgba;
}

// A DXT level as decodeDDS returns it must decode to the stored level upside down.
void expectFlippedLevel(Format f, const Bytes& stored, const DdsImage::Level& level) {
    EXPECT_EQ(decompress(f, level.bytes, level.width, level.height),
              flipRows(decompress(f, stored, level.width, level.height), size_t(level.width) * 4))
        << nameOf(f) << " level " << level.width << "x" << level.height;
}

// An uncompressed level, top row first, by masks; `decoded` gets what must come back.
Bytes ddsLevelByMasks(const Picture& p, const uint32_t masks[4], int bitCount, Picture& decoded) {
    decoded = p;
    Bytes b;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) putLE(b, packByMasks(p.at(x, y), masks, decoded.at(x, y)), bitCount / 8);
    return b;
}

DdsSpec dxtSpec(Format f, uint32_t w, uint32_t h, uint32_t mipMapCount) {
    DdsSpec s;
    s.width = w, s.height = h, s.mipMapCount = mipMapCount, s.fourCC = fourCCOf(f);
    return s;
}

}  // namespace

TEST(DdsDecode, ReadsDxt1Dxt3Dxt5ByFourCCWithAFullChainFlipped) {
    for (Format f : {Format::DXT1, Format::DXT3, Format::DXT5}) {
        std::vector<Bytes> chain = randomDxtChain(f, 16, 16, 5, 80);
        DecodedDds d = dds(writeDDS(dxtSpec(f, 16, 16, 5), chain));
        ASSERT_TRUE(d.ok) << d.error;
        EXPECT_EQ(d.image.format, f);
        EXPECT_EQ(d.image.width, 16);
        EXPECT_EQ(d.image.height, 16);
        ASSERT_EQ(d.image.levels.size(), 5u);
        for (int i = 0; i < 5; ++i) {
            EXPECT_EQ(d.image.levels[size_t(i)].width, 16 >> i);
            EXPECT_EQ(d.image.levels[size_t(i)].height, 16 >> i);
            expectFlippedLevel(f, chain[size_t(i)], d.image.levels[size_t(i)]);
        }
    }
}

TEST(DdsDecode, TreatsMipMapCountZeroAndOneAsOneLevel) {
    for (uint32_t count : {0u, 1u}) {
        DecodedDds d = dds(writeDDS(dxtSpec(Format::DXT5, 8, 8, count), randomDxtChain(Format::DXT5, 8, 8, 1, 81)));
        ASSERT_TRUE(d.ok) << d.error;
        EXPECT_EQ(d.image.levels.size(), 1u) << "mipMapCount " << count;
    }
}

TEST(DdsDecode, ReadsAPartialChain) {
    DecodedDds d = dds(writeDDS(dxtSpec(Format::DXT1, 256, 64, 3), randomDxtChain(Format::DXT1, 256, 64, 3, 82)));
    ASSERT_TRUE(d.ok) << d.error;
    ASSERT_EQ(d.image.levels.size(), 3u);
    EXPECT_EQ(d.image.levels[2].width, 64);
    EXPECT_EQ(d.image.levels[2].height, 16);
}

TEST(DdsDecode, KeepsBothSidesAtLeastOneInNonSquareAndOddChains) {
    struct Case {
        uint32_t w, h;
        int levels;
    };
    for (Case c : {Case{16, 4, 5}, Case{1, 64, 7}, Case{5, 3, 3}, Case{12, 10, 4}, Case{1, 1, 1}}) {
        std::vector<Bytes> chain = randomDxtChain(Format::DXT1, c.w, c.h, c.levels, 83);
        DecodedDds d = dds(writeDDS(dxtSpec(Format::DXT1, c.w, c.h, uint32_t(c.levels)), chain));
        ASSERT_TRUE(d.ok) << d.error;
        ASSERT_EQ(d.image.levels.size(), size_t(c.levels));
        for (int i = 0; i < c.levels; ++i) {
            EXPECT_EQ(d.image.levels[size_t(i)].width, levelSide(c.w, i)) << c.w << "x" << c.h << " level " << i;
            EXPECT_EQ(d.image.levels[size_t(i)].height, levelSide(c.h, i)) << c.w << "x" << c.h << " level " << i;
        }
        EXPECT_EQ(d.image.levels.back().width * d.image.levels.back().height, 1);
    }
}

TEST(DdsDecode, ComputesLevelSizesFromTheDimensionsNotLinearSize) {
    DdsSpec s = dxtSpec(Format::DXT3, 32, 32, 6);
    s.linearSize = 0xffffffffu;  // a lie the text's linearSize*2 would trust
    s.extraFlags = ogl::dds::kFlagLinearSize;
    std::vector<Bytes> chain = randomDxtChain(Format::DXT3, 32, 32, 6, 84);
    Bytes file = writeDDS(s, chain);
    file.resize(file.size() + 100, 0);  // trailing bytes are not part of any level
    DecodedDds d = dds(file);
    ASSERT_TRUE(d.ok) << d.error;
    ASSERT_EQ(d.image.levels.size(), 6u);
    for (size_t i = 0; i < 6; ++i) EXPECT_EQ(d.image.levels[i].bytes.size(), chain[i].size());
}

TEST(DdsDecode, ReadsDx10HeaderForBc1ToBc3IncludingSrgb) {
    struct Case {
        uint32_t dxgi;
        Format f;
    };
    for (Case c : {Case{71, Format::DXT1}, Case{72, Format::DXT1}, Case{74, Format::DXT3}, Case{75, Format::DXT3},
                   Case{77, Format::DXT5}, Case{78, Format::DXT5}}) {
        DdsSpec s = dxtSpec(c.f, 8, 4, 2);
        s.fourCC = ogl::dds::kDX10;
        s.dxgi = c.dxgi;
        std::vector<Bytes> chain = randomDxtChain(c.f, 8, 4, 2, 85);
        DecodedDds d = dds(writeDDS(s, chain));
        ASSERT_TRUE(d.ok) << d.error;
        EXPECT_EQ(d.image.format, c.f) << "DXGI " << c.dxgi;
        ASSERT_EQ(d.image.levels.size(), 2u);
        expectFlippedLevel(c.f, chain[0], d.image.levels[0]);
    }
}

TEST(DdsDecode, ReadsUncompressed16To32BitByMasksWithAndWithoutAlpha) {
    struct Case {
        const char* name;
        int bits;
        uint32_t flags;
        uint32_t masks[4];
        uint32_t dxgi;
    };
    const uint32_t rgb = ogl::dds::kPfRGB, rgba = ogl::dds::kPfRGB | ogl::dds::kPfAlphaPixels;
    const Case cases[] = {
        {"B8G8R8", 24, rgb, {0xff0000, 0xff00, 0xff, 0}, 0},
        {"R8G8B8", 24, rgb, {0xff, 0xff00, 0xff0000, 0}, 0},
        {"A8R8G8B8", 32, rgba, {0xff0000, 0xff00, 0xff, 0xff000000}, 0},
        {"A8B8G8R8", 32, rgba, {0xff, 0xff00, 0xff0000, 0xff000000}, 0},
        {"X8R8G8B8", 32, rgb, {0xff0000, 0xff00, 0xff, 0}, 0},
        {"R5G6B5", 16, rgb, {0xf800, 0x07e0, 0x001f, 0}, 0},
        {"A1R5G5B5", 16, rgba, {0x7c00, 0x03e0, 0x001f, 0x8000}, 0},
        {"A4R4G4B4", 16, rgba, {0x0f00, 0x00f0, 0x000f, 0xf000}, 0},
        {"DX10 R8G8B8A8", 32, 0, {0xff, 0xff00, 0xff0000, 0xff000000}, 28},
        {"DX10 B8G8R8A8", 32, 0, {0xff0000, 0xff00, 0xff, 0xff000000}, 87},
        {"DX10 B8G8R8X8", 32, 0, {0xff0000, 0xff00, 0xff, 0}, 88},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        DdsSpec s;
        s.width = 5, s.height = 3, s.mipMapCount = 2;
        if (c.dxgi)
            s.fourCC = ogl::dds::kDX10, s.dxgi = c.dxgi;
        else
            s.pfFlags = c.flags, s.bitCount = uint32_t(c.bits);
        std::copy(c.masks, c.masks + 4, s.masks);
        const bool alpha = c.masks[3] != 0;
        Picture p0 = makePicture(5, 3, 86, alpha), p1 = makePicture(2, 1, 87, alpha), want0, want1;
        Bytes file =
            writeDDS(s, {ddsLevelByMasks(p0, c.masks, c.bits, want0), ddsLevelByMasks(p1, c.masks, c.bits, want1)});
        DecodedDds d = dds(file);
        ASSERT_TRUE(d.ok) << d.error;
        EXPECT_EQ(d.image.format, alpha ? Format::RGBA8 : Format::RGB8);
        ASSERT_EQ(d.image.levels.size(), 2u);
        const int channels = alpha ? 4 : 3;
        EXPECT_EQ(d.image.levels[0].bytes, glOrder(want0, channels).data);
        EXPECT_EQ(d.image.levels[1].bytes, glOrder(want1, channels).data);
    }
}

// The orientation convention: the same picture stored every way decodes to the same bytes, bottom row first.
TEST(TextureOrientation, SamePictureAsBmpTgaAndDdsDecodesIdentically) {
    for (bool alpha : {false, true}) {
        SCOPED_TRACE(alpha ? "RGBA" : "RGB");
        const Picture p = makePicture(6, 5, 90, alpha);
        const int channels = alpha ? 4 : 3;
        const ogl::Pixels want = glOrder(p, channels);
        ASSERT_TRUE(std::equal(p.at(0, 4), p.at(0, 4) + channels, want.data.begin())) << "row 0 is the bottom row";
        std::vector<std::pair<std::string, Decoded>> decoded;
        Picture ignored;
        for (bool topDown : {false, true}) {
            BmpSpec s;
            s.topDown = topDown;
            if (alpha) {
                s.headerSize = 124, s.bpp = 32, s.compression = 3;
                s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = 0xff000000;
            }
            decoded.emplace_back(topDown ? "BMP top-down" : "BMP bottom-up", bmp(bmpOf(p, s, ignored)));
        }
        for (uint8_t origin : {0x00, 0x20, 0x10, 0x30}) {
            TgaSpec s;
            s.bpp = alpha ? 32 : 24;
            s.descriptor = uint8_t(origin | (alpha ? 8 : 0));
            decoded.emplace_back("TGA descriptor " + std::to_string(origin), tga(tgaOf(p, s, ignored)));
        }
        DdsSpec s;
        s.width = 6, s.height = 5, s.pfFlags = alpha ? ogl::dds::kPfRGB | ogl::dds::kPfAlphaPixels : ogl::dds::kPfRGB;
        s.bitCount = alpha ? 32 : 24;
        s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = alpha ? 0xff000000 : 0;
        DecodedDds d = dds(writeDDS(s, {ddsLevelByMasks(p, s.masks, int(s.bitCount), ignored)}));
        ASSERT_TRUE(d.ok) << d.error;
        ASSERT_EQ(d.image.levels.size(), 1u);
        EXPECT_EQ(d.image.levels[0].bytes, want.data) << "DDS";
        for (auto& [name, result] : decoded) {
            ASSERT_TRUE(result.ok) << name << ": " << result.error;
            EXPECT_TRUE(samePixels(result.pixels, want)) << name;
        }
    }
}

// ======================================================================================= DXT

TEST(DdsDxtFlip, FlippedBlocksDecodeToTheFlippedPictureForEveryHeightUpTo16) {
    for (Format f : {Format::DXT1, Format::DXT3, Format::DXT5})
        for (int w : {8, 5})
            for (int h : {1, 2, 3, 4, 8, 16}) {
                Bytes blocks = randomBytes(dxtLevelBytes(f, w, h), uint32_t(100 + w * 17 + h));
                DecodedDds d = dds(writeDDS(dxtSpec(f, uint32_t(w), uint32_t(h), 1), {blocks}));
                ASSERT_TRUE(d.ok) << d.error;
                EXPECT_EQ(d.image.format, f) << "flipped as blocks, not decompressed";
                SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
                expectFlippedLevel(f, blocks, d.image.levels[0]);
            }
}

TEST(DdsDecode, WithoutTheFlipKeepsTheFilesRowOrder) {
    // Lesson 5's --dds-flip off and shader: the rows as DirectX stores them, top row first, for
    // DXT blocks (even at heights a block flip cannot do exactly) and for uncompressed texels.
    for (Format f : {Format::DXT1, Format::DXT3, Format::DXT5})
        for (int h : {4, 8, 6}) {
            Bytes blocks = randomBytes(dxtLevelBytes(f, 8, h), uint32_t(300 + h));
            Bytes file = writeDDS(dxtSpec(f, 8, uint32_t(h), 1), {blocks});
            ogl::DdsImage image;
            std::string error;
            ASSERT_TRUE(ogl::decodeDDS(file.data(), file.size(), image, error, false)) << error;
            EXPECT_EQ(image.format, f) << "kept as blocks";
            ASSERT_EQ(image.levels.size(), 1u);
            EXPECT_EQ(image.levels[0].bytes, blocks) << nameOf(f) << " 8x" << h;
        }
    DdsSpec s;
    s.width = 5, s.height = 3, s.mipMapCount = 1;
    s.pfFlags = ogl::dds::kPfRGB | ogl::dds::kPfAlphaPixels, s.bitCount = 32;
    const uint32_t masks[4] = {0xff, 0xff00, 0xff0000, 0xff000000};
    std::copy(masks, masks + 4, s.masks);
    Picture p = makePicture(5, 3, 91, true), want;
    Bytes file = writeDDS(s, {ddsLevelByMasks(p, masks, 32, want)});
    ogl::DdsImage kept, flipped;
    std::string error;
    ASSERT_TRUE(ogl::decodeDDS(file.data(), file.size(), kept, error, false)) << error;
    ASSERT_TRUE(ogl::decodeDDS(file.data(), file.size(), flipped, error)) << error;
    EXPECT_EQ(kept.levels[0].bytes, want.rgba) << "top row first, as stored";
    EXPECT_EQ(flipped.levels[0].bytes, glOrder(want, 4).data) << "and by default bottom row first";
}

TEST(DdsDxtFlip, UnevenHeightsAbove4DecodeTheWholeChainOnTheCpu) {
    struct Case {
        Format f;
        uint32_t w, h;
        int levels;
    };
    for (Case c : {Case{Format::DXT5, 12, 10, 4}, Case{Format::DXT1, 8, 6, 2}, Case{Format::DXT3, 4, 6, 3},
                   Case{Format::DXT1, 16, 20, 2}}) {
        SCOPED_TRACE(std::string(nameOf(c.f)) + " " + std::to_string(c.w) + "x" + std::to_string(c.h));
        std::vector<Bytes> chain = randomDxtChain(c.f, c.w, c.h, c.levels, 110);
        DecodedDds d = dds(writeDDS(dxtSpec(c.f, c.w, c.h, uint32_t(c.levels)), chain));
        ASSERT_TRUE(d.ok) << d.error;
        EXPECT_EQ(d.image.format, Format::RGBA8);
        EXPECT_EQ(d.image.fileFormat, c.f) << "what the file holds, for loadDDS's summary";
        ASSERT_EQ(d.image.levels.size(), size_t(c.levels));
        for (int i = 0; i < c.levels; ++i) {
            const DdsImage::Level& l = d.image.levels[size_t(i)];
            EXPECT_EQ(l.bytes, flipRows(decompress(c.f, chain[size_t(i)], l.width, l.height), size_t(l.width) * 4))
                << "level " << i;
        }
    }
}

TEST(DdsDxtDecode, KnownBlocksDecodeToTheSpecColours) {
    // DXT1, c0 = red > c1 = blue: four colours; row 0 uses codes 0, 1, 2, 3.
    Bytes dxt1 = {0x00, 0xf8, 0x1f, 0x00, 0xe4, 0, 0, 0};
    Bytes rgba = decompress(Format::DXT1, dxt1, 4, 1);
    EXPECT_EQ(rgba, (Bytes{255, 0, 0, 255, 0, 0, 255, 255, 170, 0, 85, 255, 85, 0, 170, 255}));
    // c0 <= c1: three colours and transparent black.
    Bytes three = {0x1f, 0x00, 0x00, 0xf8, 0xe4, 0, 0, 0};
    rgba = decompress(Format::DXT1, three, 4, 1);
    EXPECT_EQ(rgba, (Bytes{0, 0, 255, 255, 255, 0, 0, 255, 127, 0, 127, 255, 0, 0, 0, 0}));
    // DXT3: explicit alpha 0, 5, 10, 15 (x17); its colour block is always four-colour, even with c0 <= c1.
    Bytes dxt3 = {0x50, 0xfa, 0, 0, 0, 0, 0, 0, 0x1f, 0x00, 0x00, 0xf8, 0xe4, 0, 0, 0};
    rgba = decompress(Format::DXT3, dxt3, 4, 1);
    EXPECT_EQ(rgba, (Bytes{0, 0, 255, 0, 255, 0, 0, 85, 85, 0, 170, 170, 170, 0, 85, 255}));
    // DXT5: pixel i uses alpha code i % 8, in both the 8-value (a0 > a1) and the 6-value mode.
    for (bool eight : {true, false}) {
        Bytes dxt5 = {
            uint8_t(eight ? 255 : 0), uint8_t(eight ? 0 : 255), 0, 0, 0, 0, 0, 0, 0x00, 0xf8, 0x00, 0xf8, 0, 0, 0, 0};
        uint64_t bits = 0;
        for (int i = 15; i >= 0; --i) bits = bits << 3 | uint64_t(i % 8);
        for (int i = 0; i < 6; ++i) dxt5[size_t(2 + i)] = uint8_t(bits >> (8 * i));
        rgba = decompress(Format::DXT5, dxt5, 4, 4);
        // [6-value mode, 8-value mode]; a 2D table because GCC 12's -fsanitize=undefined miscompiles (c ? array1 :
        // array2)[i].
        const int want[2][8] = {{0, 255, 51, 102, 153, 204, 0, 255}, {255, 0, 218, 182, 145, 109, 72, 36}};
        for (int i = 0; i < 16; ++i) EXPECT_EQ(rgba[size_t(i) * 4 + 3], want[eight][i % 8]) << "pixel " << i;
        EXPECT_EQ(rgba[0], 255);
    }
}

TEST(DdsDxtDecode, StbCompressedFlatBlocksRoundTripExactly) {
    Picture p{8, 8, Bytes(256)};
    const uint8_t colors[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 128}, {0, 0, 255, 0}, {255, 255, 255, 255}};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) std::memcpy(p.at(x, y), colors[(y / 4) * 2 + x / 4], 4);
    for (Format f : {Format::DXT1, Format::DXT3, Format::DXT5}) {
        Bytes rgba = decompress(f, compressPicture(f, p), 8, 8);
        for (size_t i = 0; i < rgba.size(); ++i) {
            const int want = (i % 4 == 3 && f == Format::DXT1)   ? 255
                             : (i % 4 == 3 && f == Format::DXT3) ? (p.rgba[i] >> 4) * 17
                                                                 : p.rgba[i];
            ASSERT_EQ(rgba[i], want) << nameOf(f) << " byte " << i;
        }
    }
}

TEST(DdsDxtDecode, RejectsBadArguments) {
    Bytes blocks(64, 0);
    Bytes rgba;
    EXPECT_FALSE(ogl::decompressDXT(Format::RGBA8, blocks.data(), blocks.size(), 4, 4, rgba));
    EXPECT_FALSE(ogl::decompressDXT(Format::DXT1, blocks.data(), blocks.size(), 0, 4, rgba));
    EXPECT_FALSE(ogl::decompressDXT(Format::DXT1, blocks.data(), blocks.size(), 4, -1, rgba));
    EXPECT_FALSE(ogl::decompressDXT(Format::DXT5, blocks.data(), 15, 4, 4, rgba));
    EXPECT_FALSE(ogl::decompressDXT(Format::DXT1, blocks.data(), blocks.size(), 16, 16, rgba)) << "needs 128 bytes";
    EXPECT_FALSE(ogl::decompressDXT(Format::DXT1, nullptr, 8, 4, 4, rgba));
    EXPECT_FALSE(ogl::decompressDXT(Format::DXT1, blocks.data(), blocks.size(), 1 << 20, 1, rgba));
    EXPECT_TRUE(ogl::decompressDXT(Format::DXT1, blocks.data(), blocks.size(), 5, 5, rgba));
    EXPECT_EQ(rgba.size(), 100u);
}

// ======================================================================================= hostile input

namespace {

struct Hostile {
    std::string name;
    Bytes file;
    std::string reason;  // a part of the message that must appear
};

Bytes with(Bytes b, size_t at, uint32_t v, int bytes) {
    if (b.size() < at + size_t(bytes)) b.resize(at + size_t(bytes), 0);
    setLE(b, at, v, bytes);
    return b;
}
Bytes cut(Bytes b, size_t n) {
    b.resize(std::min(b.size(), n));
    return b;
}

Bytes validBmp() {
    Picture want;
    return bmpOf(makePicture(7, 5, 200, false), BmpSpec{}, want);
}
Bytes validBmpPaletted() {
    BmpSpec s;
    s.bpp = 8;
    Picture want;
    return bmpPaletted(9, 4, s, 201, want);
}
Bytes validBmpV5() {
    BmpSpec s;
    s.headerSize = 124, s.bpp = 32, s.compression = 3;
    s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = 0xff000000;
    Picture want;
    return bmpOf(makePicture(6, 3, 202, true), s, want);
}
Bytes validTga(uint8_t type = 2) {
    TgaSpec s;
    s.type = type;
    Picture want;
    return tgaOf(makePicture(7, 5, 203, false, type >= 9 ? 3 : 0), s, want);
}
Bytes validTgaMapped() {
    TgaSpec s;
    s.type = 9, s.bpp = 8, s.mapBits = 24;
    Picture want;
    return tgaMapped(7, 5, s, 16, 204, want);
}
Bytes validDds() { return writeDDS(dxtSpec(Format::DXT1, 16, 16, 5), randomDxtChain(Format::DXT1, 16, 16, 5, 205)); }
Bytes validDdsDx10() {
    DdsSpec s = dxtSpec(Format::DXT5, 8, 8, 4);
    s.fourCC = ogl::dds::kDX10, s.dxgi = 77;
    return writeDDS(s, randomDxtChain(Format::DXT5, 8, 8, 4, 206));
}
Bytes validDdsRgb() {
    DdsSpec s;
    s.width = 5, s.height = 3, s.mipMapCount = 3, s.pfFlags = ogl::dds::kPfRGB, s.bitCount = 24;
    s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff;
    return writeDDS(s, {randomBytes(45, 207), randomBytes(6, 208), randomBytes(3, 209)});
}

std::vector<Hostile> hostileBmps() {
    const Bytes b = validBmp();
    std::vector<Hostile> h = {
        {"empty file", {}, "empty file"},
        {"wrong magic", with(b, 0, 'B' | 'A' << 8, 2), "not a BMP file"},
        {"a PNG signature", {0x89, 'P', 'N', 'G', 13, 10, 26, 10}, "not a BMP file"},
        {"only the file header", cut(b, 14), "truncated"},
        {"header cut short", cut(b, 30), "truncated: the BMP header needs 54 bytes, file has 30"},
        {"pixel offset past the end", with(b, 10, 100000, 4), "offset 100000 is past the end"},
        {"pixel offset inside the header", with(b, 10, 20, 4), "offset 20 is inside the header"},
        {"imageSize larger than the file", with(b, 34, 1u << 30, 4), "imageSize 1073741824"},
        {"65536x65536", with(with(b, 18, 65536, 4), 22, 65536, 4), "65536x65536 exceeds the 16384 limit"},
        {"width 0x7fffffff", with(b, 18, 0x7fffffff, 4), "exceeds the 16384 limit"},
        {"height INT_MIN", with(b, 22, 0x80000000u, 4), "exceeds the 16384 limit"},
        {"16384x16384 in a small file", with(with(b, 18, 16384, 4), 22, 16384, 4),
         "truncated: pixel data needs 805306368 bytes at offset 54, file has 174"},
        {"width 0", with(b, 18, 0, 4), "size 0x5 is invalid"},
        {"height 0", with(b, 22, 0, 4), "size 7x0 is invalid"},
        {"negative width", with(b, 18, uint32_t(-7), 4), "size -7x5 is invalid"},
        {"bpp 0", with(b, 28, 0, 2), "bit depth 0 is not supported"},
        {"bpp 7", with(b, 28, 7, 2), "bit depth 7 is not supported"},
        {"bpp 64", with(b, 28, 64, 2), "bit depth 64 is not supported"},
        {"planes 0", with(b, 26, 0, 2), "planes 0"},
        {"RLE8", with(with(b, 28, 8, 2), 30, 1, 4), "BMP compression 1 (RLE8) is not supported"},
        {"RLE4", with(with(b, 28, 4, 2), 30, 2, 4), "BMP compression 2 (RLE4) is not supported"},
        {"JPEG", with(b, 30, 4, 4), "BMP compression 4 (JPEG) is not supported"},
        {"PNG", with(b, 30, 5, 4), "BMP compression 5 (PNG) is not supported"},
        {"OS/2 2.x header", with(b, 14, 64, 4), "BMP OS/2 2.x header (64 bytes) is not supported"},
        {"header size 99", with(b, 14, 99, 4), "BMP header size 99 is not supported"},
        {"header size 0xffffffff", with(b, 14, 0xffffffffu, 4), "header size 4294967295"},
        {"bit fields on 24 bpp", with(b, 30, 3, 4), "bit masks need 16 or 32 bits per pixel, not 24"},
        {"palette of 1000 colours", with(validBmpPaletted(), 46, 1000, 4), "palette of 1000 colours is too large"},
        {"palette cut short", cut(validBmpPaletted(), 54 + 100), "truncated: the BMP palette needs 1078 bytes"},
        {"bit masks cut short", cut(with(with(b, 28, 32, 2), 30, 3, 4), 60), "truncated: the BMP bit masks"},
    };
    {
        BmpSpec s;  // 4 colours, one pixel uses index 10
        s.bpp = 8, s.colorsUsed = 4, s.palette = {0x102030, 0x405060, 0x708090, 0xa0b0c0};
        std::vector<uint32_t> values(12, 1);
        values[5] = 10;
        h.push_back({"palette index past the palette", writeBMP(s, 4, 3, values),
                     "palette index 10 is past the 4-colour palette"});
    }
    auto masked = [](uint32_t bpp, uint32_t r, uint32_t g, uint32_t bl) {
        BmpSpec s;
        s.bpp = int(bpp), s.compression = 3;
        s.masks[0] = r, s.masks[1] = g, s.masks[2] = bl;
        return writeBMP(s, 2, 2, std::vector<uint32_t>(4, 0x1234));
    };
    h.push_back(
        {"non-contiguous mask", masked(32, 0xff00ff, 0xff00, 0xff000000), "red mask 0x00ff00ff is not contiguous"});
    h.push_back({"mask wider than the pixel", masked(16, 0xff0000, 0xff00, 0xff),
                 "red mask 0x00ff0000 does not fit in 16 bits"});
    h.push_back({"all masks zero", masked(32, 0, 0, 0), "colour masks are all zero"});
    return h;
}

std::vector<Hostile> hostileTgas() {
    const Bytes b = validTga();  // 7x5, 24 bpp, 123 bytes
    Bytes rle2x2 = {0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 24, 0};
    std::vector<Hostile> h = {
        {"empty file", {}, "empty file"},
        {"header cut short", cut(b, 10), "truncated: the TGA header needs 18 bytes, file has 10"},
        {"a BMP is not a TGA", validBmp(), "TGA colour map type 77 is not supported"},
        {"image type 0", with(b, 2, 0, 1), "TGA image type 0 (no image data) is not supported"},
        {"Huffman", with(b, 2, 32, 1), "TGA image type 32 (Huffman, colour-mapped) is not supported"},
        {"width 0", with(b, 12, 0, 2), "TGA size 0x5 is invalid"},
        {"height 0", with(b, 14, 0, 2), "TGA size 7x0 is invalid"},
        {"65535x65535", with(with(b, 12, 65535, 2), 14, 65535, 2), "65535x65535 exceeds the 16384 limit"},
        {"16384x16384 in a small file", with(with(b, 12, 16384, 2), 14, 16384, 2),
         "truncated: pixel data needs 805306368 bytes"},
        {"bpp 0", with(b, 16, 0, 1), "TGA bit depth 0 is not supported"},
        {"bpp 7", with(b, 16, 7, 1), "TGA bit depth 7 is not supported"},
        {"bpp 64", with(b, 16, 64, 1), "TGA bit depth 64 is not supported"},
        {"grey of 24 bits", with(b, 2, 3, 1), "TGA bit depth 24 is not supported for grey images"},
        {"interleaved", with(b, 17, 0x40, 1), "interleaved rows"},
        {"image ID past the end", cut(with(b, 0, 255, 1), 30), "truncated: the TGA image ID needs 255 bytes"},
        {"pixels cut short", cut(b, 30), "truncated: pixel data needs 105 bytes at offset 18, file has 30"},
        {"colour-mapped without a map", with(b, 2, 1, 1), "needs a colour map"},
        {"colour-map index of 24 bits", with(with(b, 1, 1, 1), 2, 1, 1), "colour-map index size 24"},
        {"colour-map entries of 7 bits", with(validTgaMapped(), 7, 7, 1), "colour-map entry size 7"},
        {"empty colour map", with(validTgaMapped(), 5, 0, 2), "colour map is empty"},
        {"colour map past the end", with(validTgaMapped(), 5, 60000, 2),
         "truncated: the TGA colour map needs 180000 bytes"},
        {"RLE run past the image",
         [&] {
             Bytes r = rle2x2;
             r.insert(r.end(), {0xff, 1, 2, 3});
             return r;
         }(),
         "runs past the end of the image"},
        {"RLE raw packet past the image",
         [&] {
             Bytes r = rle2x2;
             r.push_back(0x7f);
             r.resize(r.size() + 384, 9);
             return r;
         }(),
         "TGA RLE packet of 128 pixels at pixel 0 runs past the end of the image (4 pixels)"},
        {"RLE ends early",
         [&] {
             Bytes r = rle2x2;
             r.insert(r.end(), {0x81, 1, 2, 3});
             return r;
         }(),
         "truncated: the TGA RLE data ends at pixel 2 of 4"},
        {"RLE raw packet cut short",
         [&] {
             Bytes r = rle2x2;
             r.insert(r.end(), {0x03, 1, 2, 3, 4});
             return r;
         }(),
         "truncated: the TGA RLE data ends at pixel 0 of 4"},
        {"RLE 16384x16384 in a small file", with(with(validTga(10), 12, 16384, 2), 14, 16384, 2),
         "RLE data for 268435456 pixels needs at least"},
    };
    {
        TgaSpec s;  // 4 entries, one index 9
        s.type = 1, s.bpp = 8, s.mapType = 1, s.mapBits = 24, s.mapLength = 4, s.map = Bytes(12, 7);
        std::vector<Bytes> values(6, Bytes{2});
        values[4] = Bytes{9};
        h.push_back({"colour-map index past the map", writeTGA(s, 3, 2, values),
                     "colour-map index 9 is outside the colour map (4 entries from 0)"});
        s.mapFirst = 5;
        values[4] = Bytes{6};
        h.push_back({"colour-map index below its origin", writeTGA(s, 3, 2, values),
                     "colour-map index 2 is outside the colour map (4 entries from 5)"});
    }
    return h;
}

std::vector<Hostile> hostileDdss() {
    const Bytes b = validDds();  // 16x16 DXT1, 5 levels: 128 + 128 + 32 + 8 + 8 + 8 = 312 bytes
    auto spec = [](std::function<void(DdsSpec&)> edit, size_t levelBytes = 128) {
        DdsSpec s = dxtSpec(Format::DXT1, 16, 16, 1);
        edit(s);
        return writeDDS(s, {randomBytes(levelBytes, 210)});
    };
    auto dx10 = [&](uint32_t dxgi, uint32_t dimension, uint32_t misc, uint32_t arraySize) {
        return spec([=](DdsSpec& s) {
            s.fourCC = ogl::dds::kDX10, s.dxgi = dxgi, s.dimension = dimension, s.miscFlag = misc,
            s.arraySize = arraySize;
        });
    };
    auto rgb = [&](uint32_t flags, uint32_t bits, uint32_t r, uint32_t g, uint32_t bl) {
        return spec(
            [=](DdsSpec& s) { s.pfFlags = flags, s.bitCount = bits, s.masks[0] = r, s.masks[1] = g, s.masks[2] = bl; },
            1024);
    };
    return {
        {"empty file", {}, "empty file"},
        {"wrong magic", with(b, 0, ogl::dds::fourCC('D', 'D', 'T', ' '), 4), "not a DDS file"},
        {"signature cut short", cut(b, 3), "truncated"},
        {"header cut short", cut(b, 60), "truncated: the DDS header needs 128 bytes, file has 60"},
        {"header size 100", with(b, 4, 100, 4), "DDS header size 100 is not 124"},
        {"pixel format size 0", with(b, 4 + 72, 0, 4), "DDS pixel format size 0 is not 32"},
        {"width 0", with(b, 16, 0, 4), "DDS size 0x16 is invalid"},
        {"height 0", with(b, 12, 0, 4), "DDS size 16x0 is invalid"},
        {"65536x65536", with(with(b, 12, 65536, 4), 16, 65536, 4), "65536x65536 exceeds the 16384 limit"},
        {"width 0x7fffffff", with(b, 16, 0x7fffffff, 4), "exceeds the 16384 limit"},
        {"16384x16384 in a small file", with(with(b, 12, 16384, 4), 16, 16384, 4),
         "truncated: DDS mip level 0 (16384x16384) needs 134217728 bytes"},
        {"mipMapCount 1000", with(b, 28, 1000, 4),
         "DDS mipMapCount 1000 is more than the 5 levels a 16x16 texture can have"},
        {"chain one byte short", cut(b, b.size() - 1),
         "truncated: DDS mip level 4 (1x1) needs 8 bytes at offset 304, file has 311"},
        {"chain cut in level 1", cut(b, 270),
         "truncated: DDS mip level 1 (8x8) needs 32 bytes at offset 256, file has 270"},
        {"level 0 cut short", cut(b, 130),
         "truncated: DDS mip level 0 (16x16) needs 128 bytes at offset 128, file has 130"},
        {"DX10 header cut short", cut(validDdsDx10(), 138),
         "truncated: the DDS DX10 header needs 148 bytes, file has 138"},
        {"FourCC ATI2", spec([](DdsSpec& s) { s.fourCC = ogl::dds::fourCC('A', 'T', 'I', '2'); }),
         "DDS FourCC 'ATI2' is not supported"},
        {"FourCC DXT2", spec([](DdsSpec& s) { s.fourCC = ogl::dds::fourCC('D', 'X', 'T', '2'); }),
         "DDS FourCC 'DXT2' is not supported"},
        {"FourCC 113", spec([](DdsSpec& s) { s.fourCC = 113; }), "DDS FourCC 113 is not supported"},
        {"DX10 BC7", dx10(98, 3, 0, 1), "DDS DX10 format 98 (BC7) is not supported"},
        {"DX10 BC5", dx10(83, 3, 0, 1), "DDS DX10 format 83 (BC5) is not supported"},
        {"DX10 format 0", dx10(0, 3, 0, 1), "DDS DX10 format 0 (unknown) is not supported"},
        {"DX10 cube map", dx10(71, 3, 4, 1), "DDS cube maps are not supported"},
        {"DX10 array", dx10(71, 3, 0, 6), "DDS texture arrays (6 slices) are not supported"},
        {"DX10 3D", dx10(71, 4, 0, 1), "DDS DX10 resource dimension 4 is not supported"},
        {"cube map", spec([](DdsSpec& s) { s.caps2 = 0xfe00; }), "DDS cube maps are not supported"},
        {"volume", spec([](DdsSpec& s) { s.caps2 = 0x200000, s.extraFlags = 0x800000, s.depth = 4; }),
         "DDS volume textures are not supported"},
        {"RGB bit count 0", rgb(ogl::dds::kPfRGB, 0, 0xff, 0xff00, 0xff0000), "DDS RGB bit count 0 is not supported"},
        {"RGB bit count 8", rgb(ogl::dds::kPfRGB, 8, 0xe0, 0x1c, 0x3), "DDS RGB bit count 8 is not supported"},
        {"RGB bit count 64", rgb(ogl::dds::kPfRGB, 64, 0xff, 0xff00, 0xff0000),
         "DDS RGB bit count 64 is not supported"},
        {"RGB masks all zero", rgb(ogl::dds::kPfRGB, 32, 0, 0, 0), "DDS colour masks are all zero"},
        {"RGB mask not contiguous", rgb(ogl::dds::kPfRGB, 32, 0xf0f, 0xff00, 0xff0000),
         "red mask 0x00000f0f is not contiguous"},
        {"RGB mask past 24 bits", rgb(ogl::dds::kPfRGB, 24, 0xff000000, 0xff00, 0xff), "does not fit in 24 bits"},
        {"luminance", rgb(0x20000, 8, 0xff, 0, 0), "DDS luminance formats are not supported"},
        {"no format flags", rgb(0, 32, 0xff, 0xff00, 0xff0000), "DDS pixel format flags 0x0 name no supported format"},
        {"uncompressed chain cut short", cut(validDdsRgb(), validDdsRgb().size() - 2),
         "truncated: DDS mip level 2 (1x1) needs 3 bytes"},
    };
}

template <typename Decode>
void expectAllRejected(const std::vector<Hostile>& cases, Decode decode) {
    for (const Hostile& c : cases) {
        std::string error;
        const bool ok = decode(c.file, error);
        EXPECT_FALSE(ok) << c.name;
        EXPECT_NE(error.find(c.reason), std::string::npos)
            << c.name << ": got \"" << error << "\", want \"" << c.reason << "\"";
        EXPECT_EQ(error.find('\n'), std::string::npos) << c.name << ": one line";
    }
}

bool decodeBmpBytes(const Bytes& b, std::string& e) {
    ogl::Pixels p;
    const bool ok = ogl::decodeBMP(b.data(), b.size(), p, e);
    EXPECT_TRUE(ok || p.data.empty());
    return ok;
}
bool decodeTgaBytes(const Bytes& b, std::string& e) {
    ogl::Pixels p;
    const bool ok = ogl::decodeTGA(b.data(), b.size(), p, e);
    EXPECT_TRUE(ok || p.data.empty());
    return ok;
}
bool decodeDdsBytes(const Bytes& b, std::string& e) {
    DdsImage d;
    const bool ok = ogl::decodeDDS(b.data(), b.size(), d, e);
    EXPECT_TRUE(ok || d.levels.empty());
    return ok;
}

// Every k/8 prefix (k = 0..7) of a valid file is refused with a reason.
template <typename Decode>
void expectTruncationsRejected(const Bytes& file, Decode decode) {
    std::string error;
    ASSERT_TRUE(decode(file, error)) << error;
    for (size_t k = 0; k < 8; ++k) {
        const Bytes prefix = cut(file, file.size() * k / 8);
        error.clear();
        EXPECT_FALSE(decode(prefix, error)) << k << "/8 (" << prefix.size() << " of " << file.size() << " bytes)";
        EXPECT_FALSE(error.empty()) << k << "/8";
    }
}

// Random byte changes (mostly in the headers) and cuts: whatever comes back must be consistent.
template <typename Decode>
void survivesCorruption(const Bytes& file, uint32_t seed, Decode decodeAndCheck) {
    for (int round = 0; round < 3000; ++round) {
        Bytes b = file;
        const int changes = 1 + int(nextRandom(seed) % 6);
        for (int i = 0; i < changes; ++i) {
            const size_t range = (nextRandom(seed) & 3) ? std::min<size_t>(b.size(), 160) : b.size();
            b[nextRandom(seed) % range] = uint8_t(nextRandom(seed));
        }
        if ((nextRandom(seed) & 7) == 0) b.resize(nextRandom(seed) % b.size());
        decodeAndCheck(b);
    }
}

void checkPixels(const Bytes& b, bool (*decode)(const uint8_t*, size_t, ogl::Pixels&, std::string&)) {
    ogl::Pixels p;
    std::string error;
    if (decode(b.data(), b.size(), p, error)) {
        ASSERT_TRUE(p.channels == 3 || p.channels == 4);
        ASSERT_TRUE(p.width >= 1 && p.width <= ogl::kMaxTextureSide && p.height >= 1 &&
                    p.height <= ogl::kMaxTextureSide);
        ASSERT_EQ(p.data.size(), size_t(p.width) * size_t(p.height) * size_t(p.channels));
    } else {
        ASSERT_FALSE(error.empty());
    }
}

}  // namespace

TEST(BmpDecode, RejectsHostileFilesWithAReason) { expectAllRejected(hostileBmps(), decodeBmpBytes); }
TEST(TgaDecode, RejectsHostileFilesWithAReason) { expectAllRejected(hostileTgas(), decodeTgaBytes); }
TEST(DdsDecode, RejectsHostileFilesWithAReason) { expectAllRejected(hostileDdss(), decodeDdsBytes); }

TEST(BmpDecode, RejectsEveryTruncationAtEighths) {
    for (const Bytes& f : {validBmp(), validBmpPaletted(), validBmpV5()}) expectTruncationsRejected(f, decodeBmpBytes);
}
TEST(TgaDecode, RejectsEveryTruncationAtEighths) {
    for (const Bytes& f : {validTga(), validTga(10), validTgaMapped()}) expectTruncationsRejected(f, decodeTgaBytes);
}
TEST(DdsDecode, RejectsEveryTruncationAtEighths) {
    for (const Bytes& f : {validDds(), validDdsDx10(), validDdsRgb()}) expectTruncationsRejected(f, decodeDdsBytes);
}

TEST(BmpDecode, SurvivesRandomCorruption) {
    uint32_t seed = 300;
    for (const Bytes& f : {validBmp(), validBmpPaletted(), validBmpV5()})
        survivesCorruption(f, ++seed, [](const Bytes& b) { checkPixels(b, ogl::decodeBMP); });
}
TEST(TgaDecode, SurvivesRandomCorruption) {
    uint32_t seed = 310;
    for (const Bytes& f : {validTga(), validTga(10), validTgaMapped()})
        survivesCorruption(f, ++seed, [](const Bytes& b) { checkPixels(b, ogl::decodeTGA); });
}
TEST(DdsDecode, SurvivesRandomCorruption) {
    uint32_t seed = 320;
    for (const Bytes& f : {validDds(), validDdsDx10(), validDdsRgb()})
        survivesCorruption(f, ++seed, [](const Bytes& b) {
            DdsImage d;
            std::string error;
            if (!ogl::decodeDDS(b.data(), b.size(), d, error)) {
                ASSERT_FALSE(error.empty());
                return;
            }
            ASSERT_FALSE(d.levels.empty());
            for (size_t i = 0; i < d.levels.size(); ++i) {
                const DdsImage::Level& l = d.levels[i];
                ASSERT_EQ(l.width, levelSide(uint32_t(d.width), int(i)));
                ASSERT_EQ(l.height, levelSide(uint32_t(d.height), int(i)));
                const size_t want = d.format == Format::RGB8    ? size_t(l.width * l.height * 3)
                                    : d.format == Format::RGBA8 ? size_t(l.width * l.height * 4)
                                                                : dxtLevelBytes(d.format, l.width, l.height);
                ASSERT_EQ(l.bytes.size(), want);
            }
        });
}

// ======================================================================================= GL loaders

namespace {

using Loader = GLuint (*)(const char*);

class TextureFiles : public GLTest {
protected:
    fs::path dir;
    void SetUp() override {
        GLTest::SetUp();
        dir = fs::temp_directory_path() / ("ogl_texture_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        ogl::setResourceDirs({dir.string()});
        for (int i = 0; i < 8 && glGetError() != GL_NO_ERROR; ++i) {  // not ours to report: an earlier test's
        }
    }
    void TearDown() override {
        fs::remove_all(dir);
        ogl::setResourceDirs({});
    }
    std::string write(const std::string& name, const Bytes& bytes) {
        std::ofstream(dir / name, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        return (dir / name).string();
    }
    // Runs a loader with stderr captured; no load may leave a GL error behind.
    GLuint load(Loader loader, const std::string& name, std::string& err) {
        ::testing::internal::CaptureStderr();
        GLuint id = loader(name.c_str());
        err = ::testing::internal::GetCapturedStderr();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << name;
        return id;
    }
    GLuint loadQuietly(Loader loader, const std::string& name, const Bytes& bytes) {
        write(name, bytes);
        std::string err;
        GLuint id = load(loader, name, err);
        EXPECT_NE(id, 0u) << err;
        EXPECT_EQ(err, "");
        return id;
    }
};
class BmpLoader : public TextureFiles {};
class TgaLoader : public TextureFiles {};
class DdsLoader : public TextureFiles {};
class TextureLoaders : public TextureFiles {};

GLint texParameter(GLuint texture, GLenum name) {
    glBindTexture(GL_TEXTURE_2D, texture);
    GLint v = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, name, &v);
    glBindTexture(GL_TEXTURE_2D, 0);
    return v;
}
GLint levelParameter(GLuint texture, int level, GLenum name) {
    glBindTexture(GL_TEXTURE_2D, texture);
    GLint v = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, level, name, &v);
    glBindTexture(GL_TEXTURE_2D, 0);
    return v;
}
// A level's texels as GL has them (decompressed by the driver for DXT), row 0 first.
Bytes texels(GLuint texture, int level, int channels) {
    const int w = levelParameter(texture, level, GL_TEXTURE_WIDTH),
              h = levelParameter(texture, level, GL_TEXTURE_HEIGHT);
    Bytes out(size_t(w) * size_t(h) * size_t(channels));
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, level, channels == 4 ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE, out.data());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, 0);
    return out;
}

void expectTrilinearAndComplete(GLuint texture, int width, int height) {
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_MIN_FILTER), GL_LINEAR_MIPMAP_LINEAR);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_MAG_FILTER), GL_LINEAR);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_WRAP_S), GL_REPEAT);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_WRAP_T), GL_REPEAT);
    for (int level = 0;; ++level) {  // glGenerateMipmap made every level down to 1x1
        EXPECT_EQ(levelParameter(texture, level, GL_TEXTURE_WIDTH), levelSide(uint32_t(width), level))
            << "level " << level;
        EXPECT_EQ(levelParameter(texture, level, GL_TEXTURE_HEIGHT), levelSide(uint32_t(height), level))
            << "level " << level;
        if ((width >> level) <= 1 && (height >> level) <= 1) break;
    }
}

void expectDdsParameters(GLuint texture, const DdsImage& image) {
    const int levels = int(image.levels.size());
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_BASE_LEVEL), 0);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_MAX_LEVEL), levels - 1);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_MIN_FILTER), levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_MAG_FILTER), GL_LINEAR);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_WRAP_S), GL_REPEAT);
    EXPECT_EQ(texParameter(texture, GL_TEXTURE_WRAP_T), GL_REPEAT);
    for (int i = 0; i < levels; ++i) {
        EXPECT_EQ(levelParameter(texture, i, GL_TEXTURE_WIDTH), image.levels[size_t(i)].width) << "level " << i;
        EXPECT_EQ(levelParameter(texture, i, GL_TEXTURE_HEIGHT), image.levels[size_t(i)].height) << "level " << i;
    }
}

::testing::AssertionResult closeBytes(const Bytes& a, const Bytes& b, int tolerance) {
    if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " vs " << b.size() << " bytes";
    for (size_t i = 0; i < a.size(); ++i)
        if (std::abs(int(a[i]) - int(b[i])) > tolerance)
            return ::testing::AssertionFailure() << "byte " << i << ": " << int(a[i]) << " vs " << int(b[i]);
    return ::testing::AssertionSuccess();
}

DdsImage decoded(const Bytes& file) {
    DecodedDds d = dds(file);
    EXPECT_TRUE(d.ok) << d.error;
    return d.image;
}

}  // namespace

TEST_F(BmpLoader, MakesACompleteTrilinearTextureOfTheDecodedTexels) {
    Picture want;
    Bytes file = bmpOf(makePicture(37, 19, 400, false), BmpSpec{}, want);
    GLuint t = loadQuietly(loadBMP_custom, "odd.bmp", file);
    expectTrilinearAndComplete(t, 37, 19);
    EXPECT_EQ(texels(t, 0, 3), glOrder(want, 3).data);
    glDeleteTextures(1, &t);
}

TEST_F(TgaLoader, MakesACompleteTrilinearTextureOfTheDecodedTexels) {
    TgaSpec s;
    s.type = 10, s.bpp = 32, s.descriptor = 0x28;
    Picture want;
    Bytes file = tgaOf(makePicture(20, 33, 401, true, 5), s, want);
    GLuint t = loadQuietly(loadTGA_glfw, "rle.tga", file);
    expectTrilinearAndComplete(t, 20, 33);
    EXPECT_EQ(texels(t, 0, 4), glOrder(want, 4).data);
    EXPECT_EQ(levelParameter(t, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8);
    glDeleteTextures(1, &t);
    // loadTGA is the same loader under a plain name.
    t = loadQuietly(loadTGA, "rle.tga", file);
    EXPECT_EQ(texels(t, 0, 4), glOrder(want, 4).data);
    glDeleteTextures(1, &t);
}

namespace {
// setDdsStorage for one test, put back to Auto however it ends.
struct DdsStorageFor {
    explicit DdsStorageFor(ogl::DdsStorage s) { ogl::setDdsStorage(s); }
    ~DdsStorageFor() { ogl::setDdsStorage(ogl::DdsStorage::Auto); }
};
}  // namespace

TEST_F(DdsLoader, OnASoftwareRasteriserAutoDecodesTheBlocksOnceAtLoad) {
    // llvmpipe (these tests' renderer) decodes S3TC on every fetch: Auto uploads RGBA8.
    ASSERT_NE(std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))).find("llvmpipe"), std::string::npos);
    Bytes file = writeDDS(dxtSpec(Format::DXT5, 16, 16, 2), randomDxtChain(Format::DXT5, 16, 16, 2, 406));
    DdsImage image = decoded(file);
    GLuint t = loadQuietly(loadDDS, "auto.DDS", file);
    expectDdsParameters(t, image);
    EXPECT_EQ(levelParameter(t, 0, GL_TEXTURE_COMPRESSED), GL_FALSE);
    EXPECT_EQ(levelParameter(t, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8);
    EXPECT_EQ(texels(t, 1, 4), decompress(Format::DXT5, image.levels[1].bytes, 8, 8));
    glDeleteTextures(1, &t);
}

TEST_F(DdsLoader, UploadsCompressedLevelsAsTheyAreWithMaxLevelAndMipmapFilter) {
    if (!GLEW_EXT_texture_compression_s3tc) GTEST_SKIP() << "this driver has no GL_EXT_texture_compression_s3tc";
    DdsStorageFor compressed(ogl::DdsStorage::Compressed);  // what a GPU gets
    const std::pair<Format, GLenum> formats[] = {{Format::DXT1, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT},
                                                 {Format::DXT3, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT},
                                                 {Format::DXT5, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT}};
    for (auto [f, glFormat] : formats) {
        SCOPED_TRACE(nameOf(f));
        Bytes file = writeDDS(dxtSpec(f, 32, 16, 6), randomDxtChain(f, 32, 16, 6, 402));
        DdsImage image = decoded(file);
        GLuint t = loadQuietly(loadDDS, "chain.DDS", file);
        expectDdsParameters(t, image);
        for (int i = 0; i < 6; ++i) {
            EXPECT_EQ(levelParameter(t, i, GL_TEXTURE_COMPRESSED), GL_TRUE);
            EXPECT_EQ(levelParameter(t, i, GL_TEXTURE_INTERNAL_FORMAT), GLint(glFormat));
            EXPECT_EQ(levelParameter(t, i, GL_TEXTURE_COMPRESSED_IMAGE_SIZE),
                      GLint(image.levels[size_t(i)].bytes.size()));
            const DdsImage::Level& l = image.levels[size_t(i)];
            // The driver's decoding of the flipped blocks agrees with ours (to rounding).
            EXPECT_TRUE(closeBytes(texels(t, i, 4), decompress(f, l.bytes, l.width, l.height), 1)) << "level " << i;
        }
        glDeleteTextures(1, &t);
    }
}

TEST_F(DdsLoader, OneLevelFileGetsMaxLevel0AndALinearMinFilter) {
    for (uint32_t count : {0u, 1u}) {
        Bytes file = writeDDS(dxtSpec(Format::DXT1, 8, 8, count), randomDxtChain(Format::DXT1, 8, 8, 1, 403));
        GLuint t = loadQuietly(loadDDS, "one.DDS", file);
        expectDdsParameters(t, decoded(file));
        EXPECT_EQ(texParameter(t, GL_TEXTURE_MAX_LEVEL), 0) << "mipMapCount " << count;
        glDeleteTextures(1, &t);
    }
}

TEST_F(DdsLoader, DecodesOnTheCpuWhenS3tcIsMissing) {
    // A driver without the extension: GLEW's flag cleared for this test, put back however it ends.
    struct S3tcOff {
        GLboolean had = __GLEW_EXT_texture_compression_s3tc;
        S3tcOff() { __GLEW_EXT_texture_compression_s3tc = GL_FALSE; }
        ~S3tcOff() { __GLEW_EXT_texture_compression_s3tc = had; }
    } off;
    for (Format f : {Format::DXT1, Format::DXT3, Format::DXT5}) {
        SCOPED_TRACE(nameOf(f));
        Bytes file = writeDDS(dxtSpec(f, 16, 8, 3), randomDxtChain(f, 16, 8, 3, 404));
        DdsImage image = decoded(file);
        GLuint t = loadQuietly(loadDDS, "nos3tc.DDS", file);
        expectDdsParameters(t, image);
        for (int i = 0; i < 3; ++i) {
            const DdsImage::Level& l = image.levels[size_t(i)];
            EXPECT_EQ(levelParameter(t, i, GL_TEXTURE_COMPRESSED), GL_FALSE);
            EXPECT_EQ(levelParameter(t, i, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8);
            EXPECT_EQ(texels(t, i, 4), decompress(f, l.bytes, l.width, l.height)) << "level " << i;
        }
        glDeleteTextures(1, &t);
    }
}

TEST_F(DdsLoader, UnevenHeightChainGoesUpDecodedAsRgba8) {
    std::vector<Bytes> chain = randomDxtChain(Format::DXT5, 12, 10, 4, 405);
    Bytes file = writeDDS(dxtSpec(Format::DXT5, 12, 10, 4), chain);
    DdsImage image = decoded(file);
    ASSERT_EQ(image.format, Format::RGBA8);
    GLuint t = loadQuietly(loadDDS, "uneven.DDS", file);
    expectDdsParameters(t, image);
    for (int i = 0; i < 4; ++i) {
        const DdsImage::Level& l = image.levels[size_t(i)];
        EXPECT_EQ(levelParameter(t, i, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8);
        EXPECT_EQ(texels(t, i, 4),
                  flipRows(decompress(Format::DXT5, chain[size_t(i)], l.width, l.height), size_t(l.width) * 4))
            << "level " << i;
    }
    glDeleteTextures(1, &t);
}

TEST_F(DdsLoader, UploadsUncompressedRgbAndRgbaLevels) {
    for (bool alpha : {false, true}) {
        DdsSpec s;
        s.width = 7, s.height = 3, s.mipMapCount = 3;
        s.pfFlags = ogl::dds::kPfRGB | (alpha ? ogl::dds::kPfAlphaPixels : 0), s.bitCount = alpha ? 32 : 24;
        s.masks[0] = 0xff0000, s.masks[1] = 0xff00, s.masks[2] = 0xff, s.masks[3] = alpha ? 0xff000000 : 0;
        std::vector<Bytes> levels;
        for (int i = 0; i < 3; ++i) {
            Picture ignored;
            levels.push_back(ddsLevelByMasks(makePicture(levelSide(7, i), levelSide(3, i), 406u + uint32_t(i), alpha),
                                             s.masks, int(s.bitCount), ignored));
        }
        Bytes file = writeDDS(s, levels);
        DdsImage image = decoded(file);
        GLuint t = loadQuietly(loadDDS, "plain.DDS", file);
        expectDdsParameters(t, image);
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(levelParameter(t, i, GL_TEXTURE_INTERNAL_FORMAT), alpha ? GL_RGBA8 : GL_RGB8);
            EXPECT_EQ(texels(t, i, alpha ? 4 : 3), image.levels[size_t(i)].bytes) << "level " << i;
        }
        glDeleteTextures(1, &t);
    }
}

namespace {

// Draws the whole screen with texture(tex, uv) and reads one pixel back: sampling through the GL
// pipeline, so an incomplete texture (black) or a flipped one shows.
class Sampler {
public:
    Sampler() {
        const char* vs =
            "#version 330 core\nvoid main() {\n"
            "  gl_Position = vec4(float(gl_VertexID & 1) * 4.0 - 1.0, float(gl_VertexID >> 1) * 4.0 - 1.0, 0.0, "
            "1.0);\n}\n";
        const char* fs =
            "#version 330 core\nuniform sampler2D tex;\nuniform vec2 uv;\nout vec4 color;\n"
            "void main() { color = texture(tex, uv); }\n";
        program_ = glCreateProgram();
        for (auto [type, source] : {std::pair<GLenum, const char*>{GL_VERTEX_SHADER, vs}, {GL_FRAGMENT_SHADER, fs}}) {
            GLuint s = glCreateShader(type);
            glShaderSource(s, 1, &source, nullptr);
            glCompileShader(s);
            glAttachShader(program_, s);
            glDeleteShader(s);
        }
        glLinkProgram(program_);
        GLint linked = 0;
        glGetProgramiv(program_, GL_LINK_STATUS, &linked);
        EXPECT_EQ(linked, GL_TRUE);
        glGenVertexArrays(1, &vao_);
    }
    ~Sampler() {
        glDeleteVertexArrays(1, &vao_);
        glDeleteProgram(program_);
    }
    std::array<int, 4> sample(ogl::Context* context, GLuint texture, float u, float v) {
        glBindFramebuffer(GL_FRAMEBUFFER, context->screenFramebuffer());
        glViewport(0, 0, 4, 4);
        glUseProgram(program_);
        glUniform1i(glGetUniformLocation(program_, "tex"), 0);
        glUniform2f(glGetUniformLocation(program_, "uv"), u, v);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glBindVertexArray(vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        uint8_t px[4] = {0, 0, 0, 0};
        glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glBindVertexArray(0);
        glBindTexture(GL_TEXTURE_2D, 0);
        glUseProgram(0);
        return {px[0], px[1], px[2], px[3]};
    }

private:
    GLuint program_ = 0, vao_ = 0;
};

// 8x8, top row first: blue | white over red | green. 565-exact colours, one per 4x4 block.
Picture quadrants() {
    Picture p{8, 8, Bytes(256)};
    const uint8_t colors[4][4] = {{0, 0, 255, 255}, {255, 255, 255, 255}, {255, 0, 0, 255}, {0, 255, 0, 255}};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) std::memcpy(p.at(x, y), colors[(y / 4) * 2 + x / 4], 4);
    return p;
}

}  // namespace

TEST_F(TextureLoaders, UvZeroZeroIsTheBottomLeftOfThePictureInEveryFormat) {
    const Picture p = quadrants();
    Picture ignored;
    std::vector<std::pair<std::string, GLuint>> textures;
    for (bool topDown : {false, true}) {
        BmpSpec s;
        s.topDown = topDown;
        textures.emplace_back(
            topDown ? "top-down.bmp" : "bottom-up.bmp",
            loadQuietly(loadBMP_custom, topDown ? "top-down.bmp" : "bottom-up.bmp", bmpOf(p, s, ignored)));
    }
    for (uint8_t descriptor : {0x00, 0x20}) {
        TgaSpec s;
        s.type = 10, s.descriptor = descriptor;
        const std::string name = descriptor ? "top-left.tga" : "bottom-left.tga";
        textures.emplace_back(name, loadQuietly(loadTGA_glfw, name, tgaOf(p, s, ignored)));
    }
    DdsSpec plain;
    plain.width = 8, plain.height = 8, plain.pfFlags = ogl::dds::kPfRGB, plain.bitCount = 24;
    plain.masks[0] = 0xff0000, plain.masks[1] = 0xff00, plain.masks[2] = 0xff;
    textures.emplace_back(
        "rgb.DDS", loadQuietly(loadDDS, "rgb.DDS", writeDDS(plain, {ddsLevelByMasks(p, plain.masks, 24, ignored)})));
    for (Format f : {Format::DXT1, Format::DXT3, Format::DXT5}) {
        // A full chain (the smaller levels are only there to make it complete).
        std::vector<Bytes> chain = {compressPicture(f, p)};
        for (int side : {4, 2, 1}) chain.push_back(compressPicture(f, makePicture(side, side, 410, true)));
        const std::string name = std::string(nameOf(f)) + ".DDS";
        textures.emplace_back(name, loadQuietly(loadDDS, name, writeDDS(dxtSpec(f, 8, 8, 4), chain)));
    }
    {
        // One level, and a partial chain: complete only through GL_TEXTURE_MAX_LEVEL and the filter.
        Bytes level0 = compressPicture(Format::DXT1, p),
              level1 = compressPicture(Format::DXT1, makePicture(4, 4, 411, false));
        textures.emplace_back(
            "one-level.DDS", loadQuietly(loadDDS, "one-level.DDS", writeDDS(dxtSpec(Format::DXT1, 8, 8, 0), {level0})));
        textures.emplace_back("partial.DDS", loadQuietly(loadDDS, "partial.DDS",
                                                         writeDDS(dxtSpec(Format::DXT1, 8, 8, 2), {level0, level1})));
    }
    {
        // 8x6: decoded on the CPU. Rows 0-2 blue|white, rows 3-5 red|green.
        Picture p6{8, 6, Bytes(p.rgba.begin(), p.rgba.begin() + 6 * 8 * 4)};
        for (int y = 3; y < 6; ++y)
            for (int x = 0; x < 8; ++x) std::memcpy(p6.at(x, y), p.at(x, y + 2), 4);
        textures.emplace_back(
            "uneven.DDS", loadQuietly(loadDDS, "uneven.DDS",
                                      writeDDS(dxtSpec(Format::DXT1, 8, 6, 1), {compressPicture(Format::DXT1, p6)})));
    }
    Sampler sampler;
    struct Probe {
        float u, v;
        std::array<int, 4> rgba;
    };
    const Probe probes[] = {{0.2f, 0.2f, {255, 0, 0, 255}},
                            {0.8f, 0.2f, {0, 255, 0, 255}},
                            {0.2f, 0.8f, {0, 0, 255, 255}},
                            {0.8f, 0.8f, {255, 255, 255, 255}}};
    for (auto& [name, texture] : textures) {
        ASSERT_NE(texture, 0u) << name;
        for (const Probe& probe : probes) {
            std::array<int, 4> got = sampler.sample(context, texture, probe.u, probe.v);
            for (int c = 0; c < 4; ++c)
                EXPECT_NEAR(got[size_t(c)], probe.rgba[size_t(c)], 2)
                    << name << " at uv " << probe.u << "," << probe.v << " channel " << c;
        }
        glDeleteTextures(1, &texture);
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

namespace {

// Every piece of state a loader touches, to compare before and after.
struct GLState {
    GLint store[8], unpackBuffer, activeTexture, binding, bindingOnUnit0;
    bool operator==(const GLState& o) const {
        return std::equal(store, store + 8, o.store) && unpackBuffer == o.unpackBuffer &&
               activeTexture == o.activeTexture && binding == o.binding && bindingOnUnit0 == o.bindingOnUnit0;
    }
};
constexpr GLenum kStoreNames[8] = {GL_UNPACK_ALIGNMENT,   GL_UNPACK_ROW_LENGTH,   GL_UNPACK_SKIP_ROWS,
                                   GL_UNPACK_SKIP_PIXELS, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
                                   GL_UNPACK_SWAP_BYTES,  GL_UNPACK_LSB_FIRST};
GLState currentState() {
    GLState s;
    for (int i = 0; i < 8; ++i) glGetIntegerv(kStoreNames[i], &s.store[i]);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &s.unpackBuffer);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.activeTexture);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s.binding);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s.bindingOnUnit0);
    glActiveTexture(GLenum(s.activeTexture));
    return s;
}
std::ostream& operator<<(std::ostream& out, const GLState& s) {
    for (GLint v : s.store) out << v << " ";
    return out << "unpack buffer " << s.unpackBuffer << ", active 0x" << std::hex << s.activeTexture << std::dec
               << ", binding " << s.binding << ", unit 0 " << s.bindingOnUnit0;
}

}  // namespace

TEST_F(TextureLoaders, LeavePixelStoreUnpackBufferAndBindingsAsFoundAfterSuccessAndFailure) {
    // Unusual state that would corrupt or fail an upload that relied on the defaults.
    GLuint mine[2], buffer;
    glGenTextures(2, mine);
    glBindTexture(GL_TEXTURE_2D, mine[0]);  // unit 0
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, mine[1]);
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, 16, nullptr, GL_STREAM_DRAW);
    const GLint odd[8] = {8, 3, 1, 2, 5, 1, GL_TRUE, GL_TRUE};
    for (int i = 0; i < 8; ++i) glPixelStorei(kStoreNames[i], odd[i]);
    const GLState before = currentState();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    Picture bmpWant, tgaWant;
    const Bytes goodBmp = bmpOf(makePicture(5, 3, 420, false), BmpSpec{}, bmpWant);
    TgaSpec ts;
    ts.bpp = 32, ts.descriptor = 0x28;
    const Bytes goodTga = tgaOf(makePicture(3, 5, 421, true), ts, tgaWant);
    const Bytes goodDxt = writeDDS(dxtSpec(Format::DXT5, 8, 8, 4), randomDxtChain(Format::DXT5, 8, 8, 4, 422));
    const Bytes unevenDxt = writeDDS(dxtSpec(Format::DXT1, 8, 6, 2), randomDxtChain(Format::DXT1, 8, 6, 2, 423));
    struct Case {
        std::string name;
        Loader loader;
        Bytes file;
        bool good;
    };
    const Case cases[] = {
        {"good.bmp", loadBMP_custom, goodBmp, true},
        {"good.tga", loadTGA_glfw, goodTga, true},
        {"good.DDS", loadDDS, goodDxt, true},
        {"uneven.DDS", loadDDS, unevenDxt, true},
        {"bad.bmp", loadBMP_custom, cut(goodBmp, 60), false},
        {"bad.tga", loadTGA_glfw, cut(goodTga, 20), false},
        {"bad.DDS", loadDDS, cut(goodDxt, 200), false},
        {"missing.DDS", loadDDS, {}, false},
    };
    for (const Case& c : cases) {
        if (c.name != "missing.DDS") write(c.name, c.file);
        std::string err;
        GLuint t = load(c.loader, c.name, err);
        EXPECT_EQ(t != 0, c.good) << c.name << ": " << err;
        const GLState after = currentState();
        EXPECT_TRUE(after == before) << c.name << "\n  before: " << before << "\n  after:  " << after;
        if (!t) continue;
        // The upload used tight rows from client memory despite the state above.
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        glActiveTexture(GL_TEXTURE0);
        if (c.name == "good.bmp") {
            EXPECT_EQ(texels(t, 0, 3), glOrder(bmpWant, 3).data);
        } else if (c.name == "good.tga") {
            EXPECT_EQ(texels(t, 0, 4), glOrder(tgaWant, 4).data);
        } else if (c.name == "uneven.DDS") {
            EXPECT_EQ(texels(t, 0, 4), decoded(unevenDxt).levels[0].bytes);
        }
        glDeleteTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, mine[0]);
        glActiveTexture(GL_TEXTURE3);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, buffer);
    }
    for (int i = 0; i < 8; ++i) glPixelStorei(kStoreNames[i], i == 0 ? 4 : 0);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glDeleteBuffers(1, &buffer);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(2, mine);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TextureLoaders, MissingFileGivesZeroAndNamesThePathsTried) {
    for (Loader loader : {loadBMP_custom, loadTGA_glfw, loadDDS}) {
        std::string err;
        EXPECT_EQ(load(loader, "missing.bmp", err), 0u);
        EXPECT_EQ(err, "missing.bmp: not found (tried " + (dir / "missing.bmp").string() + ")\n");
    }
    std::string err;
    EXPECT_EQ(load(loadDDS, "", err), 0u);
    EXPECT_EQ(err, "loadDDS: no image file name given\n");
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(loadBMP_custom(nullptr), 0u);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "loadBMP_custom: no image file name given\n");
}

TEST_F(TextureLoaders, HostileFilesGiveZeroAndOneLineNamingTheFileAndTheReason) {
    struct Set {
        const char* extension;
        Loader loader;
        std::vector<Hostile> cases;
    };
    const Set sets[] = {{".bmp", loadBMP_custom, hostileBmps()},
                        {".tga", loadTGA_glfw, hostileTgas()},
                        {".DDS", loadDDS, hostileDdss()}};
    int n = 0;
    for (const Set& set : sets)
        for (const Hostile& c : set.cases) {
            const std::string name = "hostile" + std::to_string(n++) + set.extension;
            const std::string path = write(name, c.file);
            std::string err;
            EXPECT_EQ(load(set.loader, name, err), 0u) << c.name;
            EXPECT_EQ(err.rfind(path + ": ", 0), 0u) << c.name << ": " << err;
            EXPECT_NE(err.find(c.reason), std::string::npos) << c.name << ": " << err;
            EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << c.name << ": " << err;
        }
}

TEST_F(TextureLoaders, FailedLoadsLeaveNoTextureBehind) {
    auto countTextures = [] {
        int n = 0;
        for (GLuint name = 1; name < 4096; ++name) n += glIsTexture(name) ? 1 : 0;
        return n;
    };
    const int before = countTextures();
    for (const Hostile& c : hostileDdss()) {
        write("bad.DDS", c.file);
        std::string err;
        EXPECT_EQ(load(loadDDS, "bad.DDS", err), 0u) << c.name;
    }
    for (const Hostile& c : hostileBmps()) {
        write("bad.bmp", c.file);
        std::string err;
        EXPECT_EQ(load(loadBMP_custom, "bad.bmp", err), 0u) << c.name;
    }
    EXPECT_EQ(countTextures(), before);
}
