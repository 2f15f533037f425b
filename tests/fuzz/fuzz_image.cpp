// libFuzzer target: the BMP or TGA parser (the part of the loaders before GL). Built twice,
// with OGL_FUZZ_DECODER = ogl::decodeBMP or ogl::decodeTGA, which share one contract.
#include <cstdlib>

#include "common/texture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    ogl::Pixels pixels;
    std::string error;
    if (OGL_FUZZ_DECODER(data, size, pixels, error)) {
        // A success must describe exactly the bytes it returns.
        if (pixels.width < 1 || pixels.height < 1 || (pixels.channels != 3 && pixels.channels != 4) ||
            pixels.data.size() != size_t(pixels.width) * size_t(pixels.height) * size_t(pixels.channels))
            std::abort();
    } else if (error.empty() || !pixels.data.empty()) {
        std::abort();  // a failure says why and returns nothing
    }
    return 0;
}
