// The DDS file layout, shared by the loader (common/texture) and the writer (tools/assetgen).
// All fields little-endian. A file is: magic "DDS ", DdsHeader (124 bytes), optionally
// DdsHeaderDX10 (20 bytes, when pixelFormat.fourCC == "DX10"), then every mip level in order.
#pragma once
#include <cstdint>

namespace ogl::dds {

constexpr uint32_t fourCC(char a, char b, char c, char d) {
    return uint32_t(uint8_t(a)) | uint32_t(uint8_t(b)) << 8 | uint32_t(uint8_t(c)) << 16 | uint32_t(uint8_t(d)) << 24;
}

constexpr uint32_t kMagic = fourCC('D', 'D', 'S', ' ');
constexpr uint32_t kDXT1 = fourCC('D', 'X', 'T', '1');
constexpr uint32_t kDXT3 = fourCC('D', 'X', 'T', '3');
constexpr uint32_t kDXT5 = fourCC('D', 'X', 'T', '5');
constexpr uint32_t kDX10 = fourCC('D', 'X', '1', '0');

// DdsHeader::flags
constexpr uint32_t kFlagCaps = 0x1, kFlagHeight = 0x2, kFlagWidth = 0x4, kFlagPitch = 0x8,
                   kFlagPixelFormat = 0x1000, kFlagMipMapCount = 0x20000, kFlagLinearSize = 0x80000;
// DdsPixelFormat::flags
constexpr uint32_t kPfAlphaPixels = 0x1, kPfFourCC = 0x4, kPfRGB = 0x40;
// DdsHeader::caps
constexpr uint32_t kCapsComplex = 0x8, kCapsTexture = 0x1000, kCapsMipMap = 0x400000;

// DXGI formats of the DX10 header that map to BC1-3 (plain and sRGB).
constexpr uint32_t kDxgiBC1 = 71, kDxgiBC1sRGB = 72, kDxgiBC2 = 74, kDxgiBC2sRGB = 75, kDxgiBC3 = 77,
                   kDxgiBC3sRGB = 78;
constexpr uint32_t kDimensionTexture2D = 3;

#pragma pack(push, 1)
struct PixelFormat {
    uint32_t size;  // 32
    uint32_t flags;
    uint32_t fourCC;
    uint32_t rgbBitCount;
    uint32_t rBitMask, gBitMask, bBitMask, aBitMask;
};

struct Header {
    uint32_t size;  // 124
    uint32_t flags;
    uint32_t height;
    uint32_t width;
    uint32_t pitchOrLinearSize;
    uint32_t depth;
    uint32_t mipMapCount;
    uint32_t reserved1[11];
    PixelFormat pixelFormat;
    uint32_t caps, caps2, caps3, caps4;
    uint32_t reserved2;
};

struct HeaderDX10 {
    uint32_t dxgiFormat;
    uint32_t resourceDimension;
    uint32_t miscFlag;
    uint32_t arraySize;
    uint32_t miscFlags2;
};
#pragma pack(pop)

static_assert(sizeof(PixelFormat) == 32, "DDS pixel format is 32 bytes");
static_assert(sizeof(Header) == 124, "DDS header is 124 bytes");
static_assert(sizeof(HeaderDX10) == 20, "DX10 header is 20 bytes");

// Bytes of one mip level: 4x4 blocks of 8 (DXT1) or 16 (DXT3/5) bytes, each side rounded up.
inline uint64_t compressedLevelSize(uint32_t width, uint32_t height, uint32_t blockBytes) {
    return uint64_t((width + 3) / 4) * uint64_t((height + 3) / 4) * blockBytes;
}

}  // namespace ogl::dds
