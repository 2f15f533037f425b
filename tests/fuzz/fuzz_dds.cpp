// libFuzzer target: the DDS parser (the part of loadDDS before GL) and the DXT decoder.
#include <cstdlib>

#include "common/texture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    ogl::DdsImage image;
    std::string error;
    if (!ogl::decodeDDS(data, size, image, error)) {
        if (error.empty() || !image.levels.empty()) std::abort();
        return 0;
    }
    using F = ogl::DdsImage::Format;
    bool dxt = image.format == F::DXT1 || image.format == F::DXT3 || image.format == F::DXT5;
    int w = image.width, h = image.height;
    if (w < 1 || h < 1 || image.levels.empty()) std::abort();
    for (const auto& level : image.levels) {
        // Each level halves (at least 1) and holds exactly its blocks or pixels.
        if (level.width != w || level.height != h) std::abort();
        size_t expected = dxt ? size_t((w + 3) / 4) * size_t((h + 3) / 4) * (image.format == F::DXT1 ? 8 : 16)
                              : size_t(w) * size_t(h) * (image.format == F::RGB8 ? 3 : 4);
        if (level.bytes.size() != expected) std::abort();
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
    }
    if (dxt) {
        std::vector<uint8_t> rgba;
        const auto& top = image.levels[0];
        if (!ogl::decompressDXT(image.format, top.bytes.data(), top.bytes.size(), top.width, top.height, rgba) ||
            rgba.size() != size_t(top.width) * size_t(top.height) * 4)
            std::abort();
    }
    return 0;
}
