// The GL half of common/texture: finding and reading the file, uploading, and the three loaders of
// lesson 5. The parsers are in texture_decode.cpp.
#include "texture.hpp"

#include <cstdio>

#include "framework/app.hpp"
#include "framework/resources.hpp"

namespace {

void complain(const std::string& path, const std::string& reason) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), reason.c_str());
}

bool readImage(const char* loader, const char* imagepath, std::string& path, std::string& bytes) {
    if (!imagepath || !*imagepath) {
        std::fprintf(stderr, "%s: no image file name given\n", loader);
        return false;
    }
    path = ogl::findResourceOrComplain(imagepath);
    if (path.empty()) return false;
    std::string error;
    if (!ogl::readFile(path, bytes, error)) {
        std::fprintf(stderr, "%s\n", error.c_str());  // readFile's reason already names the file
        return false;
    }
    return true;
}

const uint8_t* bytesOf(const std::string& s) { return reinterpret_cast<const uint8_t*>(s.data()); }

// Saves what an upload depends on, sets the plain values it needs, and puts everything back on
// destruction, so that a loader does not disturb the caller's state (or get disturbed by it).
class UploadState {
public:
    UploadState() {
        for (size_t i = 0; i < kCount; ++i) glGetIntegerv(kStore[i], &store_[i]);
        glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpackBuffer_);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding_);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        for (size_t i = 0; i < kCount; ++i) glPixelStorei(kStore[i], kStore[i] == GL_UNPACK_ALIGNMENT ? 1 : 0);
    }
    ~UploadState() {
        for (size_t i = 0; i < kCount; ++i) glPixelStorei(kStore[i], store_[i]);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, GLuint(unpackBuffer_));
        glActiveTexture(GLenum(activeTexture_));
        glBindTexture(GL_TEXTURE_2D, GLuint(binding_));
    }
    UploadState(const UploadState&) = delete;
    UploadState& operator=(const UploadState&) = delete;

private:
#ifdef GL_UNPACK_SWAP_BYTES
    static constexpr size_t kCount = 8;
    static constexpr GLenum kStore[kCount] = {GL_UNPACK_ALIGNMENT,   GL_UNPACK_ROW_LENGTH,   GL_UNPACK_SKIP_ROWS,
                                              GL_UNPACK_SKIP_PIXELS, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
                                              GL_UNPACK_SWAP_BYTES,  GL_UNPACK_LSB_FIRST};
#else  // OpenGL ES (the web build) has neither byte-swapping nor bit order to store
    static constexpr size_t kCount = 6;
    static constexpr GLenum kStore[kCount] = {GL_UNPACK_ALIGNMENT,   GL_UNPACK_ROW_LENGTH,   GL_UNPACK_SKIP_ROWS,
                                              GL_UNPACK_SKIP_PIXELS, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES};
#endif
    GLint store_[kCount] = {};
    GLint unpackBuffer_ = 0, activeTexture_ = GL_TEXTURE0, binding_ = 0;
};

bool fitsGL(const std::string& path, int width, int height) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (width <= maxSize && height <= maxSize) return true;
    complain(path, std::to_string(width) + "x" + std::to_string(height) + " exceeds GL_MAX_TEXTURE_SIZE " +
                       std::to_string(maxSize));
    return false;
}

void setWrapAndFilters(GLint minFilter) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
}

// Returns the texture, or deletes it and returns 0 when the upload raised a GL error.
GLuint finish(GLuint textureID, const std::string& path) {
    GLenum error = glGetError();
    if (error == GL_NO_ERROR) return textureID;
    for (int i = 0; i < 8 && glGetError() != GL_NO_ERROR; ++i) {  // the other flags set by the same failure
    }
    glDeleteTextures(1, &textureID);
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", error);
    complain(path, std::string("OpenGL error ") + code + " while uploading the texture");
    return 0;
}

GLuint uploadPixels(const std::string& path, const ogl::Pixels& pixels) {
    if (!fitsGL(path, pixels.width, pixels.height)) return 0;
    UploadState state;
    GLuint textureID = 0;
    glGenTextures(1, &textureID);
    glBindTexture(GL_TEXTURE_2D, textureID);
    const bool rgba = pixels.channels == 4;
    glTexImage2D(GL_TEXTURE_2D, 0, rgba ? GL_RGBA8 : GL_RGB8, pixels.width, pixels.height, 0, rgba ? GL_RGBA : GL_RGB,
                 GL_UNSIGNED_BYTE, pixels.data.data());
    // The text's first loadBMP_custom uses GL_NEAREST; its final version (and loadTGA_glfw) is trilinear.
    setWrapAndFilters(GL_LINEAR_MIPMAP_LINEAR);
    glGenerateMipmap(GL_TEXTURE_2D);
    return finish(textureID, path);
}

ogl::DdsStorage g_ddsStorage = ogl::DdsStorage::Auto;

bool keepsDxtBlocks() {
    if (g_ddsStorage != ogl::DdsStorage::Auto) return g_ddsStorage == ogl::DdsStorage::Compressed;
#ifdef __EMSCRIPTEN__
    // The web: decoded, in every browser. WebGL has S3TC only where WEBGL_compressed_texture_s3tc
    // is (not on most phones), and ES 3.0 generates no mipmaps for a compressed texture (lesson 5's
    // --mipmaps generate).
    return false;
#endif
    const GLubyte* r = glGetString(GL_RENDERER);
    std::string renderer = r ? reinterpret_cast<const char*>(r) : "";
    bool software = renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
    return !software;
}

GLenum s3tcFormat(ogl::DdsImage::Format f) {
    switch (f) {
    case ogl::DdsImage::Format::DXT1: return GL_COMPRESSED_RGBA_S3TC_DXT1_EXT;
    case ogl::DdsImage::Format::DXT3: return GL_COMPRESSED_RGBA_S3TC_DXT3_EXT;
    default: return GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
    }
}

GLuint uploadDds(const std::string& path, const ogl::DdsImage& image, bool limitLevels) {
    if (!fitsGL(path, image.width, image.height)) return 0;
    using Format = ogl::DdsImage::Format;
    const bool dxt = image.format == Format::DXT1 || image.format == Format::DXT3 || image.format == Format::DXT5;
    // S3TC is an extension, not core GL 3.3: without it the blocks are decoded here, and on a
    // software rasteriser too (setDdsStorage).
    const bool s3tc = GLEW_EXT_texture_compression_s3tc && keepsDxtBlocks();
    UploadState state;
    GLuint textureID = 0;
    glGenTextures(1, &textureID);
    glBindTexture(GL_TEXTURE_2D, textureID);
    std::vector<uint8_t> rgba;
    for (size_t i = 0; i < image.levels.size(); ++i) {
        const ogl::DdsImage::Level& level = image.levels[i];
        const GLint l = GLint(i);
        if (dxt && s3tc) {
            glCompressedTexImage2D(GL_TEXTURE_2D, l, s3tcFormat(image.format), level.width, level.height, 0,
                                   GLsizei(level.bytes.size()), level.bytes.data());
        } else if (dxt) {  // the blocks are flipped already, so the decoded rows come out bottom first
            ogl::decompressDXT(image.format, level.bytes.data(), level.bytes.size(), level.width, level.height, rgba);
            glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         rgba.data());
        } else {
            const bool alpha = image.format == Format::RGBA8;
            glTexImage2D(GL_TEXTURE_2D, l, alpha ? GL_RGBA8 : GL_RGB8, level.width, level.height, 0,
                         alpha ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE, level.bytes.data());
        }
    }
    // Only the levels in the file: MAX_LEVEL makes a partial chain complete, and one level needs a
    // non-mipmap filter (the text sets none, so a DDS without its full chain samples black).
    if (limitLevels) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(image.levels.size()) - 1);
    }
    setWrapAndFilters(image.levels.size() > 1 || !limitLevels ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    return finish(textureID, path);
}

}  // namespace

GLuint loadBMP_custom(const char* imagepath) {
    std::string path, bytes, error;
    if (!readImage("loadBMP_custom", imagepath, path, bytes)) return 0;
    ogl::Pixels pixels;
    if (!ogl::decodeBMP(bytesOf(bytes), bytes.size(), pixels, error)) {
        complain(path, error);
        return 0;
    }
    return uploadPixels(path, pixels);
}

GLuint loadTGA_glfw(const char* imagepath) {
    std::string path, bytes, error;
    if (!readImage("loadTGA_glfw", imagepath, path, bytes)) return 0;
    ogl::Pixels pixels;
    if (!ogl::decodeTGA(bytesOf(bytes), bytes.size(), pixels, error)) {
        complain(path, error);
        return 0;
    }
    return uploadPixels(path, pixels);
}

// The text flips V in the UVs for DDS ("反转UV坐标"); the rows are flipped here instead, so no UV change is needed.
GLuint loadDDS(const char* imagepath) { return ogl::loadDDS(imagepath, ogl::DdsLoadOptions()); }

GLuint ogl::loadDDS(const char* imagepath, const DdsLoadOptions& options) {
    std::string path, bytes, error;
    if (!readImage("loadDDS", imagepath, path, bytes)) return 0;
    ogl::DdsImage image;
    if (!ogl::decodeDDS(bytesOf(bytes), bytes.size(), image, error, options.flipRows)) {
        complain(path, error);
        return 0;
    }
    if (options.summary) {
        size_t rgba8 = 0;
        for (const DdsImage::Level& level : image.levels) rgba8 += size_t(level.width) * size_t(level.height) * 4;
        const char* names[] = {"DXT1", "DXT3", "DXT5", "RGB8", "RGBA8"};
        char line[256];
        std::snprintf(line, sizeof line, "%s: %s, %dx%d, %zu level%s, %zu bytes: 1/%.2f of RGBA8's %zu bytes",
                      imagepath, names[int(image.fileFormat)], image.width, image.height, image.levels.size(),
                      image.levels.size() == 1 ? "" : "s", bytes.size(), double(rgba8) / double(bytes.size()), rgba8);
        *options.summary = line;
    }
    return uploadDds(path, image, options.limitLevels);
}

namespace ogl {

static const std::vector<std::string> kTextureFilters = {"nearest", "linear", "nearest-mipmap-linear", "trilinear",
                                                         "anisotropic"};

Knob textureFilterKnob() {
    return Knob::choice("texture-filter", "trilinear",
                        "how textures are sampled (nearest-mipmap-linear: GL's default, which the original leaves "
                        "on its DDS textures)",
                        kTextureFilters);
}

void setDdsStorage(DdsStorage storage) { g_ddsStorage = storage; }

bool anisotropicFilteringSupported() {
    return GLEW_EXT_texture_filter_anisotropic || GLEW_ARB_texture_filter_anisotropic;
}

bool setTextureFilter(GLuint texture, const std::string& filter, std::string& error) {
    GLint minFilter = GL_LINEAR_MIPMAP_LINEAR, magFilter = GL_LINEAR;
    if (filter == "nearest") minFilter = magFilter = GL_NEAREST;  // the text's first loadBMP_custom: blocky
    else if (filter == "linear") minFilter = GL_LINEAR;           // the 4 nearest texels, no mipmaps
    else if (filter == "nearest-mipmap-linear") minFilter = GL_NEAREST_MIPMAP_LINEAR;
    else if (filter != "trilinear" && filter != "anisotropic") {
        error = "unknown texture filter '" + filter + "'";
        return false;
    }
    if (filter == "anisotropic" && !anisotropicFilteringSupported()) {
        error = "anisotropic filtering: this renderer has no GL_EXT_texture_filter_anisotropic";
        return false;
    }
    GLint bound = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magFilter);
    if (anisotropicFilteringSupported()) {  // the text gives no code for it: it needs an extension
        GLfloat anisotropy = 1.0f;
        if (filter == "anisotropic") glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &anisotropy);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
    }
    glBindTexture(GL_TEXTURE_2D, GLuint(bound));
    return true;
}

bool setTextureFilter(App& app, GLuint texture) {
    std::string error;
    if (setTextureFilter(texture, app.knob("texture-filter"), error)) return true;
    app.fail("--texture-filter: " + error);
    return false;
}

}  // namespace ogl
