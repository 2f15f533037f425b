#include "writers.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <string_view>

#include <unistd.h>

#include <stb_dxt.h>
#include <stb_image_write.h>

#include "common/dds_format.hpp"

namespace assetgen {

namespace {

// "%.6f" without the locale; "-0.000000" becomes "0.000000" so a sign never depends on rounding noise.
void appendFixed(std::string& out, float value) {
    char buf[64];
    auto result = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, 6);
    std::string_view s(buf, size_t(result.ptr - buf));
    if (s == "-0.000000") s = "0.000000";
    out.append(s);
}

void appendUInt(std::string& out, uint32_t value) {
    char buf[16];
    auto result = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, result.ptr);
}

void put16(std::vector<uint8_t>& out, uint32_t v) {
    out.push_back(uint8_t(v)), out.push_back(uint8_t(v >> 8));
}
void put32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

}  // namespace

std::string encodeOBJ(const Mesh& mesh) {
    std::string out = "# ogl-tutorials assetgen OBJ File: '" + mesh.object + "'\n";
    out += "# generated at build time by tools/assetgen; do not edit\n";
    if (!mesh.mtllib.empty()) out += "mtllib " + mesh.mtllib + "\n";
    out += "o " + mesh.object + "\n";
    for (const glm::vec3& p : mesh.positions) {
        out += "v ", appendFixed(out, p.x), out += ' ', appendFixed(out, p.y), out += ' ', appendFixed(out, p.z);
        out += '\n';
    }
    for (const glm::vec2& t : mesh.uvs) {
        out += "vt ", appendFixed(out, t.x), out += ' ', appendFixed(out, t.y), out += '\n';
    }
    for (const glm::vec3& n : mesh.normals) {
        out += "vn ", appendFixed(out, n.x), out += ' ', appendFixed(out, n.y), out += ' ', appendFixed(out, n.z);
        out += '\n';
    }
    if (!mesh.mtllib.empty()) out += "usemtl " + mesh.material + "\n";
    out += mesh.smooth ? "s 1\n" : "s off\n";
    for (const auto& tri : mesh.triangles) {
        out += 'f';
        for (const Mesh::Corner& c : tri) {
            out += ' ', appendUInt(out, c.v + 1), out += '/', appendUInt(out, c.vt + 1), out += '/';
            appendUInt(out, c.vn + 1);
        }
        out += '\n';
    }
    return out;
}

std::vector<uint8_t> encodeBMP(const Canvas& image) {
    const uint32_t w = uint32_t(image.width()), h = uint32_t(image.height());
    const uint32_t rowBytes = (w * 3 + 3) / 4 * 4, dataBytes = rowBytes * h;
    std::vector<uint8_t> out;
    out.reserve(54 + dataBytes);
    // BITMAPFILEHEADER
    out.push_back('B'), out.push_back('M');
    put32(out, 54 + dataBytes), put32(out, 0), put32(out, 54);
    // BITMAPINFOHEADER: positive height = bottom-up rows; 2835 px/m = 72 dpi.
    put32(out, 40), put32(out, w), put32(out, h), put16(out, 1), put16(out, 24), put32(out, 0);
    put32(out, dataBytes), put32(out, 2835), put32(out, 2835), put32(out, 0), put32(out, 0);
    for (uint32_t row = 0; row < h; ++row) {
        int y = int(h - 1 - row);
        for (uint32_t x = 0; x < w; ++x) {
            Color c = image.get(int(x), y);
            out.push_back(c.b), out.push_back(c.g), out.push_back(c.r);
        }
        for (uint32_t pad = w * 3; pad < rowBytes; ++pad) out.push_back(0);
    }
    return out;
}

std::vector<uint8_t> encodeTGA(const Canvas& image) {
    std::vector<uint8_t> rgb;
    rgb.reserve(size_t(image.width()) * size_t(image.height()) * 3);
    for (size_t i = 0; i < image.rgba().size(); i += 4) rgb.insert(rgb.end(), &image.rgba()[i], &image.rgba()[i] + 3);
    std::vector<uint8_t> out;
    auto append = [](void* context, void* data, int size) {
        auto* bytes = static_cast<uint8_t*>(data);
        static_cast<std::vector<uint8_t>*>(context)->insert(static_cast<std::vector<uint8_t>*>(context)->end(), bytes,
                                                             bytes + size);
    };
    stbi_write_tga_with_rle = 1;
    stbi_flip_vertically_on_write(0);  // stb writes bottom row first itself, marking a bottom-left origin
    stbi_write_tga_to_func(append, &out, image.width(), image.height(), 3, rgb.data());
    return out;
}

const char* dxtName(DxtFormat f) {
    switch (f) {
        case DxtFormat::DXT1: return "DXT1";
        case DxtFormat::DXT3: return "DXT3";
        case DxtFormat::DXT5: return "DXT5";
        case DxtFormat::None: return "RGBA8";
    }
    return "?";
}

std::vector<Canvas> mipChain(const Canvas& image) {
    std::vector<Canvas> levels{image};
    while (levels.back().width() > 1 || levels.back().height() > 1) {
        const Canvas& src = levels.back();
        Canvas dst(std::max(src.width() / 2, 1), std::max(src.height() / 2, 1));
        for (int y = 0; y < dst.height(); ++y)
            for (int x = 0; x < dst.width(); ++x) {
                // A side already at 1 averages the same texel twice, so non-square chains reach 1x1.
                int xs[2] = {std::min(2 * x, src.width() - 1), std::min(2 * x + 1, src.width() - 1)};
                int ys[2] = {std::min(2 * y, src.height() - 1), std::min(2 * y + 1, src.height() - 1)};
                unsigned sum[4] = {0, 0, 0, 0};
                for (int j : ys)
                    for (int i : xs) {
                        Color c = src.get(i, j);
                        sum[0] += c.r, sum[1] += c.g, sum[2] += c.b, sum[3] += c.a;
                    }
                dst.set(x, y, Color{uint8_t((sum[0] + 2) / 4), uint8_t((sum[1] + 2) / 4), uint8_t((sum[2] + 2) / 4),
                                    uint8_t((sum[3] + 2) / 4)});
            }
        levels.push_back(std::move(dst));
    }
    return levels;
}

namespace {

// One 4x4 block, texels row by row from the top; levels under 4 texels repeat their edge.
void compressBlock(const Canvas& level, int bx, int by, DxtFormat format, uint8_t* dest) {
    uint8_t block[16 * 4];
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            Color c = level.get(std::min(bx * 4 + i, level.width() - 1), std::min(by * 4 + j, level.height() - 1));
            uint8_t* p = &block[(j * 4 + i) * 4];
            p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
        }
    switch (format) {
        case DxtFormat::DXT1: stb_compress_dxt_block(dest, block, 0, STB_DXT_HIGHQUAL); break;
        case DxtFormat::DXT5: stb_compress_dxt_block(dest, block, 1, STB_DXT_HIGHQUAL); break;
        case DxtFormat::DXT3:
            // Explicit alpha: 4 bits per texel, texel 0 in the low nibble of byte 0; stb has no DXT3 mode.
            for (int k = 0; k < 8; ++k) {
                unsigned lo = (unsigned(block[(2 * k) * 4 + 3]) * 15 + 127) / 255;
                unsigned hi = (unsigned(block[(2 * k + 1) * 4 + 3]) * 15 + 127) / 255;
                dest[k] = uint8_t(lo | hi << 4);
            }
            stb_compress_dxt_block(dest + 8, block, 0, STB_DXT_HIGHQUAL);
            break;
        case DxtFormat::None: break;  // not block-compressed: encodeDDS copies the texels
    }
}

}  // namespace

std::vector<uint8_t> encodeDDS(const Canvas& image, DxtFormat format, uint32_t* mipCount, int maxLevels) {
    namespace dds = ogl::dds;
    const uint32_t blockBytes = format == DxtFormat::DXT1 ? 8 : 16;
    const bool raw = format == DxtFormat::None;
    std::vector<Canvas> levels = mipChain(image);
    if (maxLevels > 0 && size_t(maxLevels) < levels.size()) levels.resize(size_t(maxLevels));
    const uint32_t w = uint32_t(image.width()), h = uint32_t(image.height());

    dds::Header header{};
    header.size = sizeof(dds::Header);
    header.flags = dds::kFlagCaps | dds::kFlagHeight | dds::kFlagWidth | dds::kFlagPixelFormat |
                   dds::kFlagMipMapCount | (raw ? dds::kFlagPitch : dds::kFlagLinearSize);
    header.height = h;
    header.width = w;
    header.pitchOrLinearSize = raw ? w * 4 : uint32_t(dds::compressedLevelSize(w, h, blockBytes));
    header.mipMapCount = uint32_t(levels.size());
    header.pixelFormat.size = sizeof(dds::PixelFormat);
    if (raw) {  // bytes R, G, B, A in that order: little-endian masks
        header.pixelFormat.flags = dds::kPfRGB | dds::kPfAlphaPixels;
        header.pixelFormat.rgbBitCount = 32;
        header.pixelFormat.rBitMask = 0x000000ffu, header.pixelFormat.gBitMask = 0x0000ff00u;
        header.pixelFormat.bBitMask = 0x00ff0000u, header.pixelFormat.aBitMask = 0xff000000u;
    } else {
        header.pixelFormat.flags = dds::kPfFourCC;
        header.pixelFormat.fourCC = format == DxtFormat::DXT1   ? dds::kDXT1
                                    : format == DxtFormat::DXT3 ? dds::kDXT3
                                                                : dds::kDXT5;
    }
    header.caps = dds::kCapsTexture | (levels.size() > 1 ? dds::kCapsComplex | dds::kCapsMipMap : 0);

    std::vector<uint8_t> out;
    put32(out, dds::kMagic);
    // Every header field is a uint32_t; write each little-endian whatever the host.
    uint32_t words[sizeof(dds::Header) / 4];
    std::memcpy(words, &header, sizeof header);
    for (uint32_t word : words) put32(out, word);
    for (const Canvas& level : levels) {
        if (raw) {  // the canvas is RGBA, top row first, as DirectX stores it
            out.insert(out.end(), level.rgba().begin(), level.rgba().end());
            continue;
        }
        const int bw = (level.width() + 3) / 4, bh = (level.height() + 3) / 4;
        size_t start = out.size();
        out.resize(start + size_t(bw) * size_t(bh) * blockBytes);
        for (int by = 0; by < bh; ++by)
            for (int bx = 0; bx < bw; ++bx)
                compressBlock(level, bx, by, format, &out[start + (size_t(by) * size_t(bw) + size_t(bx)) * blockBytes]);
    }
    if (mipCount) *mipCount = uint32_t(levels.size());
    return out;
}

bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error) {
    const std::string temp = path + ".tmp" + std::to_string(long(getpid()));
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) {
        error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    int err = 0;
    if (std::fwrite(data, 1, size, f) != size) err = errno ? errno : EIO;
    if (std::fclose(f) != 0 && !err) err = errno;
    if (!err && std::rename(temp.c_str(), path.c_str()) != 0) err = errno;
    if (err) {
        error = "cannot write " + path + ": " + std::strerror(err);
        std::remove(temp.c_str());
    }
    return err == 0;
}

}  // namespace assetgen
