// The CPU half of common/texture: BMP, TGA and DDS parsers and the DXT decoder. No GL here, so
// these can be fuzzed. Every field is read byte by byte (little-endian) and every offset and size
// is checked in 64-bit arithmetic before anything is read or allocated.
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <utility>

#include "dds_format.hpp"
#include "texture.hpp"

namespace ogl {
namespace {

using u64 = unsigned long long;  // matches %llu

[[gnu::format(printf, 2, 3)]] bool fail(std::string& error, const char* format, ...) {
    char text[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof(text), format, args);
    va_end(args);
    error = text;
    return false;
}

uint32_t read16(const uint8_t* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8; }
uint32_t read32(const uint8_t* p) { return read16(p) | read16(p + 2) << 16; }
// A pixel of 1 to 4 bytes, little-endian.
uint32_t readLE(const uint8_t* p, int bytes) {
    uint32_t v = 0;
    for (int i = bytes - 1; i >= 0; --i) v = v << 8 | p[i];
    return v;
}

// Widens an n-bit channel value to 8 bits by repeating its bits (31 -> 255, 16 -> 132), the usual
// rule, and stb_image's; wider channels keep their top 8 bits.
uint8_t expandBits(uint32_t v, int bits) {
    if (bits >= 8) return uint8_t(v >> (bits - 8));
    uint32_t r = 0;
    int filled = 0;
    while (filled < 8) {
        r = r << bits | v;
        filled += bits;
    }
    return uint8_t(r >> (filled - 8));
}

// One colour channel given by a bit mask (BMP BI_BITFIELDS, DDS DDPF_RGB).
struct Channel {
    uint32_t mask = 0;
    int shift = 0, bits = 0;
    uint8_t get(uint32_t pixel) const { return bits ? expandBits((pixel & mask) >> shift, bits) : 0; }
};

bool makeChannel(const char* format, const char* name, uint32_t mask, int bitsPerPixel, Channel& c,
                 std::string& error) {
    c = Channel{};
    c.mask = mask;
    if (!mask) return true;
    if (bitsPerPixel < 32 && (mask >> bitsPerPixel) != 0)
        return fail(error, "%s %s mask 0x%08x does not fit in %d bits per pixel", format, name, mask, bitsPerPixel);
    while (!((mask >> c.shift) & 1)) ++c.shift;
    uint32_t m = mask >> c.shift;
    if (m & (m + 1)) return fail(error, "%s %s mask 0x%08x is not contiguous", format, name, mask);
    while (m) {
        ++c.bits;
        m >>= 1;
    }
    return true;
}

// Masks for R, G, B, A; the colour masks must not all be empty.
bool makeChannels(const char* format, const uint32_t masks[4], int bitsPerPixel, Channel out[4], std::string& error) {
    static const char* names[4] = {"red", "green", "blue", "alpha"};
    for (int i = 0; i < 4; ++i)
        if (!makeChannel(format, names[i], masks[i], bitsPerPixel, out[i], error)) return false;
    if (!masks[0] && !masks[1] && !masks[2]) return fail(error, "%s colour masks are all zero", format);
    return true;
}

bool sizeOk(const char* format, u64 width, u64 height, std::string& error) {
    if (width > u64(kMaxTextureSide) || height > u64(kMaxTextureSide))
        return fail(error, "%s size %llux%llu exceeds the %d limit", format, width, height, kMaxTextureSide);
    return true;
}

// ---------------------------------------------------------------------------------------- BMP

const char* bmpCompressionName(uint32_t c) {
    switch (c) {
    case 1: return "RLE8";
    case 2: return "RLE4";
    case 4: return "JPEG";
    case 5: return "PNG";
    case 11: return "CMYK";
    case 12: return "CMYK RLE8";
    case 13: return "CMYK RLE4";
    default: return "unknown";
    }
}

}  // namespace

// The text's loader reads a fixed 54-byte header and ignores dataPos, the bit depth and the
// compression; this one honours bfOffBits, the header size and the format fields, and checks them.
static bool decodeBMPInto(const uint8_t* data, size_t size, Pixels& out, std::string& error) {
    out = Pixels{};
    if (size == 0) return fail(error, "empty file");
    if (size < 2 || data[0] != 'B' || data[1] != 'M') return fail(error, "not a BMP file (no 'BM' signature)");
    if (size < 18) return fail(error, "truncated: the BMP file header needs 18 bytes, file has %zu", size);
    const uint32_t offBits = read32(data + 10);
    const uint32_t headerSize = read32(data + 14);
    const bool core = headerSize == 12;  // OS/2 1.x BITMAPCOREHEADER: 16-bit sizes, 3-byte palette entries
    if (headerSize == 16 || headerSize == 64)
        return fail(error, "BMP OS/2 2.x header (%u bytes) is not supported", headerSize);
    if (!core && headerSize != 40 && headerSize != 52 && headerSize != 56 && headerSize != 108 && headerSize != 124)
        return fail(error, "BMP header size %u is not supported", headerSize);
    const u64 headerEnd = 14 + u64(headerSize);
    if (headerEnd > size)
        return fail(error, "truncated: the BMP header needs %llu bytes, file has %zu", headerEnd, size);

    long long width, height;
    uint32_t planes, bpp, compression = 0, imageSize = 0, colorsUsed = 0;
    if (core) {
        width = read16(data + 18);
        height = read16(data + 20);
        planes = read16(data + 22);
        bpp = read16(data + 24);
    } else {
        width = int32_t(read32(data + 18));
        height = int32_t(read32(data + 22));
        planes = read16(data + 26);
        bpp = read16(data + 28);
        compression = read32(data + 30);
        imageSize = read32(data + 34);
        colorsUsed = read32(data + 46);
    }
    if (planes != 1) return fail(error, "BMP planes %u (must be 1)", planes);
    if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32)
        return fail(error, "BMP bit depth %u is not supported", bpp);
    const bool bitfields = compression == 3 || compression == 6;  // BI_BITFIELDS, BI_ALPHABITFIELDS
    if (compression != 0 && !bitfields)
        return fail(error, "BMP compression %u (%s) is not supported", compression, bmpCompressionName(compression));
    if (bitfields && bpp != 16 && bpp != 32)
        return fail(error, "BMP bit masks need 16 or 32 bits per pixel, not %u", bpp);
    if (width <= 0 || height == 0) return fail(error, "BMP size %lldx%lld is invalid", width, height);
    const bool topDown = height < 0;
    const long long rows = topDown ? -height : height;
    if (!sizeOk("BMP", u64(width), u64(rows), error)) return false;

    // Bit masks: in the header (V2 and later), after a 40-byte header (BI_BITFIELDS), or the defaults.
    uint64_t tableEnd = headerEnd;
    uint32_t masks[4] = {0, 0, 0, 0};
    bool reservedAlpha = false;  // BI_RGB 32 bpp: the 4th byte is alpha unless it is 0 everywhere
    if (bitfields) {
        if (headerSize == 40) {
            const int count = compression == 6 ? 4 : 3;
            if (headerEnd + 4 * count > size)
                return fail(error, "truncated: the BMP bit masks need %llu bytes, file has %zu", headerEnd + 4 * count,
                            size);
            for (int i = 0; i < count; ++i) masks[i] = read32(data + headerEnd + 4 * i);
            tableEnd += 4 * count;
        } else {
            for (int i = 0; i < 3; ++i) masks[i] = read32(data + 54 + 4 * i);
            if (headerSize >= 56) masks[3] = read32(data + 66);
        }
    } else if (bpp == 16) {
        masks[0] = 0x7c00, masks[1] = 0x03e0, masks[2] = 0x001f;
    } else if (bpp == 32) {
        masks[0] = 0x00ff0000, masks[1] = 0x0000ff00, masks[2] = 0x000000ff, masks[3] = 0xff000000;
        reservedAlpha = true;
    }
    Channel channels[4];
    if ((bpp == 16 || bpp == 32) && !makeChannels("BMP", masks, int(bpp), channels, error)) return false;

    // Palette, right after the header and masks.
    std::vector<uint8_t> palette;  // RGB triples
    uint32_t paletteColors = 0;
    if (bpp <= 8) {
        const uint32_t maxColors = 1u << bpp;
        if (colorsUsed > maxColors)
            return fail(error, "BMP palette of %u colours is too large for %u bits per pixel", colorsUsed, bpp);
        paletteColors = colorsUsed ? colorsUsed : maxColors;
        const int entry = core ? 3 : 4;
        const u64 paletteEnd = tableEnd + u64(paletteColors) * entry;
        if (paletteEnd > size)
            return fail(error, "truncated: the BMP palette needs %llu bytes, file has %zu", paletteEnd, size);
        palette.resize(size_t(paletteColors) * 3);
        for (uint32_t i = 0; i < paletteColors; ++i) {
            const uint8_t* p = data + tableEnd + u64(i) * entry;
            palette[i * 3 + 0] = p[2];
            palette[i * 3 + 1] = p[1];
            palette[i * 3 + 2] = p[0];
        }
        tableEnd = paletteEnd;
    }

    // The text's fallback: an offset of 0 means the pixels follow the header.
    const u64 offset = offBits ? offBits : tableEnd;
    if (offset < tableEnd)
        return fail(error, "BMP pixel data offset %llu is inside the header (header and palette end at %llu)", offset,
                    u64(tableEnd));
    if (offset > size)
        return fail(error, "BMP pixel data offset %llu is past the end of the file (%zu bytes)", offset, size);
    const u64 stride = (u64(width) * bpp + 31) / 32 * 4;  // rows are padded to 4 bytes
    const u64 needed = stride * u64(rows);
    if (needed > size - offset)
        return fail(error, "truncated: pixel data needs %llu bytes at offset %llu, file has %zu", needed, offset, size);
    if (imageSize > size - offset)
        return fail(error, "BMP imageSize %u at offset %llu runs past the end of the file (%zu bytes)", imageSize,
                    offset, size);

    const bool hasAlpha = (bpp == 16 || bpp == 32) && masks[3] != 0;
    out.width = int(width);
    out.height = int(rows);
    out.channels = hasAlpha ? 4 : 3;
    out.data.resize(size_t(width) * size_t(rows) * size_t(out.channels));
    uint32_t alphaSeen = 0;
    for (long long j = 0; j < rows; ++j) {
        const uint8_t* src = data + offset + u64(j) * stride;
        const long long glRow = topDown ? rows - 1 - j : j;  // BMP rows are bottom-up unless the height is negative
        uint8_t* dst = out.data.data() + size_t(glRow) * size_t(width) * size_t(out.channels);
        for (long long x = 0; x < width; ++x, dst += out.channels) {
            if (bpp == 24) {
                dst[0] = src[x * 3 + 2], dst[1] = src[x * 3 + 1], dst[2] = src[x * 3 + 0];
            } else if (bpp == 16 || bpp == 32) {
                const uint32_t v = readLE(src + x * (bpp / 8), int(bpp / 8));
                for (int c = 0; c < out.channels; ++c) dst[c] = channels[c].get(v);
                if (hasAlpha) alphaSeen |= dst[3];
            } else {
                const u64 bit = u64(x) * bpp;
                const uint32_t index = (src[bit / 8] >> (8 - bpp - bit % 8)) & ((1u << bpp) - 1);
                if (index >= paletteColors)
                    return fail(error, "BMP palette index %u is past the %u-colour palette", index, paletteColors);
                std::memcpy(dst, &palette[index * 3], 3);
            }
        }
    }
    if (reservedAlpha && alphaSeen == 0)  // as stb_image and most viewers do
        for (size_t i = 3; i < out.data.size(); i += 4) out.data[i] = 255;
    return true;
}

// ---------------------------------------------------------------------------------------- TGA

namespace {

const char* tgaTypeName(uint32_t type) {
    switch (type) {
    case 0: return "no image data";
    case 32: return "Huffman, colour-mapped";
    case 33: return "Huffman, 4-pass";
    default: return "unknown";
    }
}

// Converts one stored TGA value (true-colour, grey or colour-map entry) to RGBA.
void tgaColor(const uint8_t* p, int bits, bool grey, bool alpha16, uint8_t rgba[4]) {
    if (grey) {
        rgba[0] = rgba[1] = rgba[2] = p[0];
        rgba[3] = bits == 16 ? p[1] : 255;
    } else if (bits == 15 || bits == 16) {  // A1 R5 G5 B5
        const uint32_t v = read16(p);
        rgba[0] = expandBits((v >> 10) & 31, 5);
        rgba[1] = expandBits((v >> 5) & 31, 5);
        rgba[2] = expandBits(v & 31, 5);
        rgba[3] = !alpha16 || (v & 0x8000) ? 255 : 0;
    } else {  // BGR(A)
        rgba[0] = p[2], rgba[1] = p[1], rgba[2] = p[0];
        rgba[3] = bits == 32 ? p[3] : 255;
    }
}

}  // namespace

static bool decodeTGAInto(const uint8_t* data, size_t size, Pixels& out, std::string& error) {
    out = Pixels{};
    if (size == 0) return fail(error, "empty file");
    if (size < 18) return fail(error, "truncated: the TGA header needs 18 bytes, file has %zu", size);
    const uint32_t idLength = data[0], mapType = data[1], type = data[2];
    const uint32_t mapFirst = read16(data + 3), mapLength = read16(data + 5), mapBits = data[7];
    const uint32_t width = read16(data + 12), height = read16(data + 14), bpp = data[16], descriptor = data[17];
    // TGA has no signature: these checks are what tells a TGA from other bytes.
    if (mapType > 1) return fail(error, "TGA colour map type %u is not supported", mapType);
    if (type != 1 && type != 2 && type != 3 && type != 9 && type != 10 && type != 11)
        return fail(error, "TGA image type %u (%s) is not supported", type, tgaTypeName(type));
    const bool rle = type >= 9;
    const bool mapped = type == 1 || type == 9, grey = type == 3 || type == 11;
    if (mapped) {
        if (mapType != 1) return fail(error, "TGA image type %u needs a colour map, the file has none", type);
        if (bpp != 8 && bpp != 16) return fail(error, "TGA colour-map index size %u is not supported", bpp);
    } else if (grey) {
        if (bpp != 8 && bpp != 16) return fail(error, "TGA bit depth %u is not supported for grey images", bpp);
    } else if (bpp != 15 && bpp != 16 && bpp != 24 && bpp != 32) {
        return fail(error, "TGA bit depth %u is not supported for true-colour images", bpp);
    }
    if (mapType == 1 && (mapped || mapLength > 0) && mapBits != 15 && mapBits != 16 && mapBits != 24 && mapBits != 32)
        return fail(error, "TGA colour-map entry size %u is not supported", mapBits);
    if (mapped && mapLength == 0) return fail(error, "TGA colour map is empty");
    if (width == 0 || height == 0) return fail(error, "TGA size %ux%u is invalid", width, height);
    if (!sizeOk("TGA", width, height, error)) return false;
    if (descriptor & 0xc0) return fail(error, "TGA interleaved rows (descriptor 0x%02x) are not supported", descriptor);
    const bool alpha16 = (descriptor & 15) == 1;  // 16-bit values: bit 15 is alpha only when the file says so
    const bool topOrigin = descriptor & 0x20, rightToLeft = descriptor & 0x10;

    // The image ID field is skipped; the colour map (present even for types that do not use it) too.
    u64 pos = 18 + u64(idLength);
    if (pos > size)
        return fail(error, "truncated: the TGA image ID needs %u bytes at offset 18, file has %zu", idLength, size);
    const u64 mapBytes = mapType == 1 ? u64(mapLength) * ((mapBits + 7) / 8) : 0;
    if (pos + mapBytes > size)
        return fail(error, "truncated: the TGA colour map needs %llu bytes at offset %llu, file has %zu", mapBytes, pos,
                    size);
    std::vector<uint8_t> map;  // RGBA entries
    if (mapped) {
        map.resize(size_t(mapLength) * 4);
        const uint32_t entryBytes = (mapBits + 7) / 8;
        for (uint32_t i = 0; i < mapLength; ++i)
            tgaColor(data + pos + u64(i) * entryBytes, int(mapBits), false, alpha16, &map[i * 4]);
    }
    pos += mapBytes;

    const int valueBits = mapped ? int(mapBits) : int(bpp);
    const bool alpha = valueBits == 32 || (grey && bpp == 16) || (valueBits == 16 && !grey && alpha16);
    const int pixelBytes = int(bpp + 7) / 8;
    const u64 count = u64(width) * height;
    if (!rle && count * pixelBytes > size - pos)
        return fail(error, "truncated: pixel data needs %llu bytes at offset %llu, file has %zu", count * pixelBytes,
                    pos, size);
    // Each RLE packet covers at most 128 pixels: refuse files too short to hold the packets before allocating.
    const u64 minimumRle = (count + 127) / 128 * (1 + u64(pixelBytes));
    if (rle && minimumRle > size - pos)
        return fail(error, "truncated: RLE data for %llu pixels needs at least %llu bytes at offset %llu, file has %zu",
                    count, minimumRle, pos, size);

    out.width = int(width);
    out.height = int(height);
    out.channels = alpha ? 4 : 3;
    out.data.resize(size_t(count) * size_t(out.channels));
    // Stores the i-th pixel of the file at its place: rows go up from the bottom unless topOrigin.
    auto put = [&](u64 i, const uint8_t* value) -> bool {
        uint8_t rgba[4];
        if (mapped) {
            const uint32_t index = pixelBytes == 1 ? value[0] : read16(value);
            if (index < mapFirst || index - mapFirst >= mapLength)
                return fail(error, "TGA colour-map index %u is outside the colour map (%u entries from %u)", index,
                            mapLength, mapFirst);
            std::memcpy(rgba, &map[size_t(index - mapFirst) * 4], 4);
        } else {
            tgaColor(value, int(bpp), grey, alpha16, rgba);
        }
        const u64 fileRow = i / width, column = i % width;
        const u64 x = rightToLeft ? width - 1 - column : column;
        const u64 glRow = topOrigin ? height - 1 - fileRow : fileRow;
        std::memcpy(&out.data[size_t((glRow * width + x) * out.channels)], rgba, size_t(out.channels));
        return true;
    };

    if (!rle) {
        for (u64 i = 0; i < count; ++i)
            if (!put(i, data + pos + i * pixelBytes)) return false;
        return true;
    }
    // Packets may cross rows (many writers do) but not the end of the image or of the file.
    for (u64 i = 0; i < count;) {
        if (pos >= size) return fail(error, "truncated: the TGA RLE data ends at pixel %llu of %llu", i, count);
        const uint8_t header = data[pos++];
        const u64 n = (header & 0x7f) + 1u;
        const bool run = header & 0x80;
        if (i + n > count)
            return fail(error,
                        "TGA RLE packet of %llu pixels at pixel %llu runs past the end of the image (%llu pixels)", n,
                        i, count);
        const u64 packetBytes = run ? u64(pixelBytes) : n * pixelBytes;
        if (packetBytes > size - pos)
            return fail(error, "truncated: the TGA RLE data ends at pixel %llu of %llu", i, count);
        for (u64 k = 0; k < n; ++k)
            if (!put(i + k, data + pos + (run ? 0 : k * pixelBytes))) return false;
        pos += packetBytes;
        i += n;
    }
    return true;
}

// ---------------------------------------------------------------------------------------- DXT

namespace {

int blockBytes(DdsImage::Format f) { return f == DdsImage::Format::DXT1 ? 8 : 16; }
bool isDxt(DdsImage::Format f) {
    return f == DdsImage::Format::DXT1 || f == DdsImage::Format::DXT3 || f == DdsImage::Format::DXT5;
}

// Decodes one 4x4 block to 16 RGBA pixels, row by row.
void decodeBlock(DdsImage::Format f, const uint8_t* b, uint8_t out[64]) {
    const uint8_t* color = f == DdsImage::Format::DXT1 ? b : b + 8;
    const uint32_t c0 = read16(color), c1 = read16(color + 2);
    uint8_t palette[4][4];
    auto rgb565 = [](uint32_t c, uint8_t* p) {
        p[0] = expandBits(c >> 11, 5), p[1] = expandBits((c >> 5) & 63, 6), p[2] = expandBits(c & 31, 5), p[3] = 255;
    };
    rgb565(c0, palette[0]);
    rgb565(c1, palette[1]);
    // DXT3/5 always use the four-colour mode; DXT1 switches to three colours + transparent when c0 <= c1.
    const bool fourColors = f != DdsImage::Format::DXT1 || c0 > c1;
    for (int k = 0; k < 3; ++k) {
        const int a = palette[0][k], z = palette[1][k];
        if (fourColors) {
            palette[2][k] = uint8_t((2 * a + z) / 3);
            palette[3][k] = uint8_t((a + 2 * z) / 3);
        } else {
            palette[2][k] = uint8_t((a + z) / 2);
            palette[3][k] = 0;
        }
    }
    palette[2][3] = 255;
    palette[3][3] = fourColors ? 255 : 0;
    const uint32_t indices = read32(color + 4);
    for (int i = 0; i < 16; ++i) std::memcpy(out + i * 4, palette[(indices >> (2 * i)) & 3], 4);

    if (f == DdsImage::Format::DXT3) {  // 4-bit explicit alpha, 16 bits per row
        for (int i = 0; i < 16; ++i) out[i * 4 + 3] = uint8_t(((b[i / 2] >> (4 * (i % 2))) & 15) * 17);
    } else if (f == DdsImage::Format::DXT5) {  // two endpoints and 3-bit indices
        const int a0 = b[0], a1 = b[1];
        uint8_t alphas[8] = {uint8_t(a0), uint8_t(a1)};
        for (int k = 1; k < 7; ++k) {
            if (a0 > a1)
                alphas[k + 1] = uint8_t(((7 - k) * a0 + k * a1) / 7);
            else if (k < 5)
                alphas[k + 1] = uint8_t(((5 - k) * a0 + k * a1) / 5);
        }
        if (a0 <= a1) alphas[6] = 0, alphas[7] = 255;
        const uint64_t bits = uint64_t(read32(b + 2)) | uint64_t(read16(b + 6)) << 32;
        for (int i = 0; i < 16; ++i) out[i * 4 + 3] = alphas[(bits >> (3 * i)) & 7];
    }
}

// Reverses the first `rows` pixel rows of one block (all 4 for a full block).
void flipBlock(DdsImage::Format f, uint8_t* b, int rows) {
    uint8_t* color = f == DdsImage::Format::DXT1 ? b : b + 8;
    for (int r = 0; r < rows / 2; ++r)
        std::swap(color[4 + r], color[4 + rows - 1 - r]);  // 2-bit indices, a byte per row
    if (f == DdsImage::Format::DXT3) {                     // explicit alpha, 2 bytes per row
        for (int r = 0; r < rows / 2; ++r) {
            std::swap(b[2 * r], b[2 * (rows - 1 - r)]);
            std::swap(b[2 * r + 1], b[2 * (rows - 1 - r) + 1]);
        }
    } else if (f == DdsImage::Format::DXT5) {  // 3-bit alpha indices, 12 bits per row
        uint64_t bits = 0;
        for (int i = 5; i >= 0; --i) bits = bits << 8 | b[2 + i];
        uint64_t flipped = bits;
        for (int r = 0; r < rows; ++r) {
            const uint64_t row = (bits >> (12 * (rows - 1 - r))) & 0xfff;
            flipped = (flipped & ~(uint64_t(0xfff) << (12 * r))) | row << (12 * r);
        }
        for (int i = 0; i < 6; ++i) b[2 + i] = uint8_t(flipped >> (8 * i));
    }
}

// Flips a DXT level in place; exact only for heights below 4 or multiples of 4 (the caller checks).
void flipDxtLevel(DdsImage::Format f, std::vector<uint8_t>& bytes, int width, int height) {
    const size_t bb = size_t(blockBytes(f)), across = size_t(width + 3) / 4, down = size_t(height + 3) / 4;
    const size_t rowBytes = across * bb;
    for (size_t r = 0; r < down / 2; ++r)
        std::swap_ranges(bytes.begin() + long(r * rowBytes), bytes.begin() + long((r + 1) * rowBytes),
                         bytes.begin() + long((down - 1 - r) * rowBytes));
    const int rows = height < 4 ? height : 4;
    for (size_t i = 0; i < across * down; ++i) flipBlock(f, bytes.data() + i * bb, rows);
}

void flipRows(std::vector<uint8_t>& pixels, size_t rowBytes, size_t rows) {
    for (size_t r = 0; r < rows / 2; ++r)
        std::swap_ranges(pixels.begin() + long(r * rowBytes), pixels.begin() + long((r + 1) * rowBytes),
                         pixels.begin() + long((rows - 1 - r) * rowBytes));
}

}  // namespace

bool decompressDXT(DdsImage::Format format, const uint8_t* blocks, size_t size, int width, int height,
                   std::vector<uint8_t>& rgba) {
    if (!isDxt(format) || width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide || !blocks)
        return false;
    const u64 bb = u64(blockBytes(format));
    if (dds::compressedLevelSize(uint32_t(width), uint32_t(height), uint32_t(bb)) > size) return false;
    rgba.assign(size_t(width) * size_t(height) * 4, 0);
    const int across = (width + 3) / 4;
    uint8_t block[64];
    for (int by = 0; by < (height + 3) / 4; ++by)
        for (int bx = 0; bx < across; ++bx) {
            decodeBlock(format, blocks + (u64(by) * across + bx) * bb, block);
            for (int y = 0; y < 4 && by * 4 + y < height; ++y)
                for (int x = 0; x < 4 && bx * 4 + x < width; ++x)
                    std::memcpy(&rgba[(size_t(by * 4 + y) * size_t(width) + size_t(bx * 4 + x)) * 4],
                                block + (y * 4 + x) * 4, 4);
        }
    return true;
}

// ---------------------------------------------------------------------------------------- DDS

namespace {

const char* dxgiName(uint32_t f) {
    switch (f) {
    case 2: return "R32G32B32A32 float";
    case 10: return "R16G16B16A16 float";
    case 11: return "R16G16B16A16";
    case 24: return "R10G10B10A2";
    case 26: return "R11G11B10 float";
    case 41: return "R32 float";
    case 49: return "R8G8";
    case 56: return "R16";
    case 61: return "R8";
    case 65: return "A8";
    case 79:
    case 80: return "BC4";
    case 81: return "BC4 signed";
    case 82:
    case 83: return "BC5";
    case 84: return "BC5 signed";
    case 85: return "B5G6R5";
    case 86: return "B5G5R5A1";
    case 94:
    case 95: return "BC6H";
    case 96: return "BC6H signed";
    case 97:
    case 98: return "BC7";
    case 99: return "BC7 sRGB";
    default: return "unknown";
    }
}

// The DX10 formats we read: BC1-3 (sRGB ones as plain: the lessons do no colour management) and 8-bit RGBA orders.
bool dxgiFormat(uint32_t f, DdsImage::Format& format, bool& compressed, uint32_t masks[4]) {
    compressed = true;
    switch (f) {
    case 70:
    case dds::kDxgiBC1:
    case dds::kDxgiBC1sRGB: format = DdsImage::Format::DXT1; return true;
    case 73:
    case dds::kDxgiBC2:
    case dds::kDxgiBC2sRGB: format = DdsImage::Format::DXT3; return true;
    case 76:
    case dds::kDxgiBC3:
    case dds::kDxgiBC3sRGB: format = DdsImage::Format::DXT5; return true;
    default: break;
    }
    compressed = false;
    switch (f) {
    case 28:
    case 29:  // R8G8B8A8
        masks[0] = 0x000000ff, masks[1] = 0x0000ff00, masks[2] = 0x00ff0000, masks[3] = 0xff000000;
        return true;
    case 87:
    case 91:  // B8G8R8A8
        masks[0] = 0x00ff0000, masks[1] = 0x0000ff00, masks[2] = 0x000000ff, masks[3] = 0xff000000;
        return true;
    case 88:
    case 93:  // B8G8R8X8
        masks[0] = 0x00ff0000, masks[1] = 0x0000ff00, masks[2] = 0x000000ff, masks[3] = 0;
        return true;
    default: return false;
    }
}

std::string fourCCText(uint32_t code) {
    char c[4] = {char(code), char(code >> 8), char(code >> 16), char(code >> 24)};
    for (char ch : c)
        if (ch < 32 || ch > 126) return std::to_string(code);  // D3DFMT numbers (36, 113, ...) stand in FourCC too
    return "'" + std::string(c, 4) + "'";
}

}  // namespace

static bool decodeDDSInto(const uint8_t* data, size_t size, DdsImage& out, std::string& error, bool flip) {
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the DDS header is copied as it is: little-endian only");
    out = DdsImage{};
    if (size == 0) return fail(error, "empty file");
    if (size < 4) return fail(error, "truncated: the DDS signature needs 4 bytes, file has %zu", size);
    if (read32(data) != dds::kMagic) return fail(error, "not a DDS file (no 'DDS ' signature)");
    if (size < 4 + sizeof(dds::Header))
        return fail(error, "truncated: the DDS header needs %zu bytes, file has %zu", 4 + sizeof(dds::Header), size);
    dds::Header h;
    std::memcpy(&h, data + 4, sizeof(h));
    if (h.size != sizeof(dds::Header)) return fail(error, "DDS header size %u is not 124", h.size);
    if (h.pixelFormat.size != sizeof(dds::PixelFormat))
        return fail(error, "DDS pixel format size %u is not 32", h.pixelFormat.size);
    if (h.width == 0 || h.height == 0) return fail(error, "DDS size %ux%u is invalid", h.width, h.height);
    if (!sizeOk("DDS", h.width, h.height, error)) return false;
    if (h.caps2 & 0x200) return fail(error, "DDS cube maps are not supported");
    if ((h.caps2 & 0x200000) || ((h.flags & 0x800000) && h.depth > 1))
        return fail(error, "DDS volume textures are not supported");

    u64 pos = 4 + sizeof(dds::Header);
    bool compressed = false;
    uint32_t masks[4] = {0, 0, 0, 0};
    int bitsPerPixel = 0;
    const dds::PixelFormat& pf = h.pixelFormat;
    if (pf.flags & dds::kPfFourCC) {
        compressed = true;
        if (pf.fourCC == dds::kDXT1)
            out.format = DdsImage::Format::DXT1;
        else if (pf.fourCC == dds::kDXT3)
            out.format = DdsImage::Format::DXT3;
        else if (pf.fourCC == dds::kDXT5)
            out.format = DdsImage::Format::DXT5;
        else if (pf.fourCC == dds::kDX10) {
            if (size < pos + sizeof(dds::HeaderDX10))
                return fail(error, "truncated: the DDS DX10 header needs %llu bytes, file has %zu",
                            pos + sizeof(dds::HeaderDX10), size);
            dds::HeaderDX10 dx;
            std::memcpy(&dx, data + pos, sizeof(dx));
            pos += sizeof(dx);
            if (dx.miscFlag & 0x4) return fail(error, "DDS cube maps are not supported");
            if (dx.resourceDimension != dds::kDimensionTexture2D)
                return fail(error, "DDS DX10 resource dimension %u is not supported (only 2D textures, 3, are)",
                            dx.resourceDimension);
            if (dx.arraySize > 1) return fail(error, "DDS texture arrays (%u slices) are not supported", dx.arraySize);
            if (!dxgiFormat(dx.dxgiFormat, out.format, compressed, masks))
                return fail(error, "DDS DX10 format %u (%s) is not supported", dx.dxgiFormat, dxgiName(dx.dxgiFormat));
            if (!compressed) bitsPerPixel = 32;
        } else {
            return fail(error, "DDS FourCC %s is not supported", fourCCText(pf.fourCC).c_str());
        }
    } else if (pf.flags & dds::kPfRGB) {
        bitsPerPixel = int(pf.rgbBitCount);
        if (bitsPerPixel != 16 && bitsPerPixel != 24 && bitsPerPixel != 32)
            return fail(error, "DDS RGB bit count %u is not supported", pf.rgbBitCount);
        masks[0] = pf.rBitMask, masks[1] = pf.gBitMask, masks[2] = pf.bBitMask;
        masks[3] = (pf.flags & dds::kPfAlphaPixels) ? pf.aBitMask : 0;
    } else if (pf.flags & 0x20000) {
        return fail(error, "DDS luminance formats are not supported");
    } else if (pf.flags & 0x2) {
        return fail(error, "DDS alpha-only formats are not supported");
    } else if (pf.flags & 0x200) {
        return fail(error, "DDS YUV formats are not supported");
    } else {
        return fail(error, "DDS pixel format flags 0x%x name no supported format", pf.flags);
    }
    Channel channels[4];
    if (!compressed) {
        if (!makeChannels("DDS", masks, bitsPerPixel, channels, error)) return false;
        out.format = masks[3] ? DdsImage::Format::RGBA8 : DdsImage::Format::RGB8;
    }

    // mipMapCount 0 or 1 is one level (the text's loop uploads nothing for 0).
    int maxLevels = 1;
    while ((std::max(h.width, h.height) >> maxLevels) > 0) ++maxLevels;
    const uint32_t levelCount = h.mipMapCount ? h.mipMapCount : 1;
    if (levelCount > uint32_t(maxLevels))
        return fail(error, "DDS mipMapCount %u is more than the %d levels a %ux%u texture can have", h.mipMapCount,
                    maxLevels, h.width, h.height);
    out.width = int(h.width);
    out.height = int(h.height);
    // Sizes come from the dimensions (the text's linearSize*2 guess is wrong); each side stays >= 1.
    bool cpuFlip = false;
    for (uint32_t i = 0; i < levelCount; ++i) {
        const int w = std::max(1, out.width >> i), hh = std::max(1, out.height >> i);
        const u64 bytes = compressed
                              ? dds::compressedLevelSize(uint32_t(w), uint32_t(hh), uint32_t(blockBytes(out.format)))
                              : u64(w) * u64(hh) * u64(bitsPerPixel / 8);
        if (bytes > size - pos)
            return fail(error, "truncated: DDS mip level %u (%dx%d) needs %llu bytes at offset %llu, file has %zu", i,
                        w, hh, bytes, pos, size);
        out.levels.push_back({w, hh, std::vector<uint8_t>(data + pos, data + pos + bytes)});
        pos += bytes;
        if (flip && compressed && hh > 4 && hh % 4 != 0) cpuFlip = true;
    }

    for (DdsImage::Level& level : out.levels) {
        if (!compressed) {  // rows are packed (the header's pitch is not trusted), top row first
            const int channelCount = out.format == DdsImage::Format::RGBA8 ? 4 : 3, pixelBytes = bitsPerPixel / 8;
            std::vector<uint8_t> rgb(size_t(level.width) * size_t(level.height) * size_t(channelCount));
            for (size_t p = 0; p < size_t(level.width) * size_t(level.height); ++p) {
                const uint32_t v = readLE(&level.bytes[p * size_t(pixelBytes)], pixelBytes);
                for (int c = 0; c < channelCount; ++c) rgb[p * size_t(channelCount) + size_t(c)] = channels[c].get(v);
            }
            if (flip) flipRows(rgb, size_t(level.width) * size_t(channelCount), size_t(level.height));
            level.bytes.swap(rgb);
        } else if (cpuFlip) {  // blocks of 4 rows cannot be flipped exactly here: decode, then flip
            std::vector<uint8_t> rgba;
            decompressDXT(out.format, level.bytes.data(), level.bytes.size(), level.width, level.height, rgba);
            flipRows(rgba, size_t(level.width) * 4, size_t(level.height));
            level.bytes.swap(rgba);
        } else if (flip) {
            flipDxtLevel(out.format, level.bytes, level.width, level.height);
        }
    }
    out.fileFormat = out.format;
    if (cpuFlip) out.format = DdsImage::Format::RGBA8;
    return true;
}

// On failure the output is left empty, whatever was decoded before the error.
bool decodeBMP(const uint8_t* data, size_t size, Pixels& out, std::string& error) {
    if (decodeBMPInto(data, size, out, error)) return true;
    out = Pixels{};
    return false;
}
bool decodeTGA(const uint8_t* data, size_t size, Pixels& out, std::string& error) {
    if (decodeTGAInto(data, size, out, error)) return true;
    out = Pixels{};
    return false;
}
bool decodeDDS(const uint8_t* data, size_t size, DdsImage& out, std::string& error, bool flipRows) {
    if (decodeDDSInto(data, size, out, error, flipRows)) return true;
    out = DdsImage{};
    return false;
}

}  // namespace ogl
