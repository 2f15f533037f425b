#include "image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <stb_image.h>
#include <stb_image_write.h>

namespace ogl {

Image imageFromRGBA(int width, int height, const std::vector<uint8_t>& rgba) {
    Image img;
    img.width = width;
    img.height = height;
    img.rgb.resize(size_t(width) * size_t(height) * 3);
    for (size_t i = 0, n = size_t(width) * size_t(height); i < n; ++i)
        for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = rgba[i * 4 + c];
    return img;
}

bool writePNG(const std::string& path, const Image& image, std::string& error) {
    if (image.width <= 0 || image.height <= 0 || image.rgb.size() != size_t(image.width) * size_t(image.height) * 3) {
        error = path + ": empty image";
        return false;
    }
    if (!stbi_write_png(path.c_str(), image.width, image.height, 3, image.rgb.data(), image.width * 3)) {
        error = path + ": cannot write PNG";
        return false;
    }
    return true;
}

bool readPNG(const std::string& path, Image& image, std::string& error) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
    if (!data) {
        error = path + ": cannot read image (" + stbi_failure_reason() + ")";
        return false;
    }
    image.width = w;
    image.height = h;
    image.rgb.assign(data, data + size_t(w) * size_t(h) * 3);
    stbi_image_free(data);
    return true;
}

ImageDiff compareImages(const Image& a, const Image& b, int tolerance, Image* diff) {
    ImageDiff d;
    d.sameSize = a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size() &&
                 a.rgb.size() == size_t(a.width) * size_t(a.height) * 3;
    if (!d.sameSize || a.rgb.empty()) {
        // Pictures of different sizes, or no picture at all, match nowhere: every pixel fails,
        // so a test that reads only `failing` cannot pass on them.
        d.sameSize = false;
        d.pixels = std::max<size_t>({size_t(a.width) * size_t(a.height), size_t(b.width) * size_t(b.height), 1});
        d.failing = d.pixels;
        d.maxChannelDiff = 255;
        return d;
    }
    d.pixels = size_t(a.width) * size_t(a.height);
    if (diff) *diff = a;
    double squared = 0;
    for (size_t i = 0; i < d.pixels; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            int e = std::abs(int(a.rgb[i * 3 + c]) - int(b.rgb[i * 3 + c]));
            squared += double(e) * e;
            if (e > worst) worst = e;
        }
        if (worst > d.maxChannelDiff) d.maxChannelDiff = worst;
        bool fails = worst > tolerance;
        if (fails) ++d.failing;
        if (diff) {
            uint8_t* p = &diff->rgb[i * 3];
            if (fails) {
                p[0] = 255;
                p[1] = p[2] = 0;
            } else {
                for (int c = 0; c < 3; ++c) p[c] = uint8_t(p[c] / 4);
            }
        }
    }
    double mse = squared / double(d.pixels * 3);
    d.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return d;
}

}  // namespace ogl
