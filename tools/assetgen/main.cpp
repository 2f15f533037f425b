// assetgen: writes the lessons' asset files, under the tutorial's names, from code (DESIGN §5).
//   assetgen --out DIR [--font FILE.ttf] [NAME ...]     (default: every asset)
//   assetgen --list
// The same bytes on every run: no clock, no unseeded randomness, every byte of every header set.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bricks.hpp"
#include "cylinder.hpp"
#include "fontatlas.hpp"
#include "lightmap_room.hpp"
#include "meshes.hpp"
#include "particle_textures.hpp"
#include "raster.hpp"
#include "room_thickwalls.hpp"
#include "textures.hpp"
#include "writers.hpp"

namespace {

using namespace assetgen;

struct Context {
    std::string fontPath = kDefaultFontPath;
    std::unique_ptr<Font> font;
    std::optional<Canvas> uvtemplate;  // one picture for the .bmp, .tga and .DDS

    const Font* getFont(std::string& error) {
        if (!font) font = Font::load(fontPath, error);
        return font.get();
    }
    const Canvas* getUVTemplate(std::string& error) {
        if (!uvtemplate) {
            const Font* f = getFont(error);
            if (!f) return nullptr;
            uvtemplate = makeUVTemplate(*f);
        }
        return &*uvtemplate;
    }
};

struct Output {
    std::vector<uint8_t> bytes;
    std::string summary;  // what the log line says in brackets
};

// Makes one file's bytes, or fails with a one-line error.
using Make = std::function<bool(Context&, Output&, std::string&)>;
using Picture = std::function<const Canvas*(Context&, std::string&)>;

std::string size(const Canvas& c) { return std::to_string(c.width()) + "x" + std::to_string(c.height()); }

const Canvas* uvtemplate(Context& ctx, std::string& error) { return ctx.getUVTemplate(error); }
const Canvas* uvmap(Context&, std::string&) {
    static const Canvas map = makeUVMap(1024);
    return &map;
}
const Canvas* holstein(Context& ctx, std::string& error) {
    static std::optional<Canvas> atlas;
    if (!atlas) {
        const Font* f = ctx.getFont(error);
        if (!f) return nullptr;
        atlas = makeFontAtlas(*f, 512);
    }
    return &*atlas;
}

// An uncompressed picture file (BMP, TGA).
Make image(Picture picture, std::vector<uint8_t> (*encode)(const Canvas&), const char* format) {
    return [picture, encode, format](Context& ctx, Output& out, std::string& error) {
        const Canvas* c = picture(ctx, error);
        if (!c) return false;
        out.bytes = encode(*c), out.summary = std::string(format) + ", " + size(*c);
        return true;
    };
}

Make dds(Picture picture, DxtFormat format, int maxLevels = 0) {
    return [picture, format, maxLevels](Context& ctx, Output& out, std::string& error) {
        const Canvas* c = picture(ctx, error);
        if (!c) return false;
        uint32_t mips = 0;
        out.bytes = encodeDDS(*c, format, &mips, maxLevels);
        out.summary = std::string(dxtName(format)) + ", " + size(*c) + ", " + std::to_string(mips) + " mips";
        return true;
    };
}

Make obj(std::function<Mesh()> build) {
    return [build](Context&, Output& out, std::string&) {
        Mesh m = build();
        std::string text = encodeOBJ(m);
        out.bytes.assign(text.begin(), text.end());
        out.summary = "OBJ, " + std::to_string(m.positions.size()) + " v, " + std::to_string(m.uvs.size()) +
                      " vt, " + std::to_string(m.normals.size()) + " vn, " + std::to_string(m.triangles.size()) +
                      " triangles";
        return true;
    };
}

Make text(std::string (*build)(), const char* summary) {
    return [build, summary](Context&, Output& out, std::string&) {
        std::string t = build();
        out.bytes.assign(t.begin(), t.end()), out.summary = summary;
        return true;
    };
}

struct Asset {
    const char* name;
    Make make;
};

const std::vector<Asset>& assets() {
    static const std::vector<Asset> list = {
        {"uvtemplate.bmp", image(uvtemplate, encodeBMP, "BMP 24-bit")},
        {"uvtemplate.tga", image(uvtemplate, encodeTGA, "TGA RLE 24-bit")},
        {"uvtemplate.DDS", dds(uvtemplate, DxtFormat::DXT1)},
        // Lesson 5's exercises: the other DDS formats, and each exported without mipmaps.
        {"uvtemplate_dxt3.DDS", dds(uvtemplate, DxtFormat::DXT3)},
        {"uvtemplate_dxt5.DDS", dds(uvtemplate, DxtFormat::DXT5)},
        {"uvtemplate_rgba.DDS", dds(uvtemplate, DxtFormat::None)},
        {"uvtemplate_nomips.DDS", dds(uvtemplate, DxtFormat::DXT1, 1)},
        {"uvtemplate_dxt3_nomips.DDS", dds(uvtemplate, DxtFormat::DXT3, 1)},
        {"uvtemplate_dxt5_nomips.DDS", dds(uvtemplate, DxtFormat::DXT5, 1)},
        {"uvtemplate_rgba_nomips.DDS", dds(uvtemplate, DxtFormat::None, 1)},
        {"uvmap.DDS", dds(uvmap, DxtFormat::DXT3)},
        {"cube.obj", obj(makeCube)},
        {"cube.mtl", text(cubeMaterialFile, "MTL, material Material_ray.png")},
        {"suzanne.obj", obj(makeSuzanne)},
        {"room_thickwalls.obj", obj(makeRoomThickwalls)},
        {"shadow_field.obj", obj(makeShadowField)},
        {"room.obj", obj(makeLightmapRoom)},
        {"cylinder.obj", obj(makeCylinder)},
        {"cylinder.mtl", text(cylinderMaterialFile, "MTL, material Bricks")},
        {"diffuse.DDS", dds([](Context&, std::string&) { return &brickTextures().diffuse; }, DxtFormat::DXT1)},
        {"normal.bmp", image([](Context&, std::string&) { return &brickTextures().normal; }, encodeBMP, "BMP 24-bit")},
        {"specular.DDS", dds([](Context&, std::string&) { return &brickTextures().specular; }, DxtFormat::DXT1)},
        {"Holstein.DDS", dds(holstein, DxtFormat::DXT5)},
        {"particle.DDS", dds([](Context&, std::string&) {
             static const Canvas c = makeParticle(kParticleSide);
             return &c;
         }, DxtFormat::DXT5, kParticleLevels)},
        {"particle_atlas.DDS", dds([](Context&, std::string&) {
             static const Canvas c = makeParticleAtlas(64);
             return &c;
         }, DxtFormat::DXT5)},
        {"particle.mesh", text([] { return makeParticleMesh(makeParticle(kParticleSide)); }, "the tight particle's corners")},
        {"ExampleBillboard.DDS", dds([](Context&, std::string&) {
             static const Canvas c = makeHealthBar();
             return &c;
         }, DxtFormat::DXT5)},
    };
    return list;
}

int usage() {
    std::fprintf(stderr, "usage: assetgen --out DIR [--font FILE.ttf] [NAME ...]   (default: every asset)\n"
                         "       assetgen --list\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    Context ctx;
    std::string outDir;
    std::vector<const Asset*> chosen;
    bool list = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--out" && i + 1 < argc) {
            outDir = argv[++i];
        } else if (a == "--font" && i + 1 < argc) {
            ctx.fontPath = argv[++i];
        } else if (a == "--list") {
            list = true;
        } else if (a == "--help" || a == "-h") {
            usage();
            return 0;
        } else if (a.rfind("--", 0) == 0) {
            return usage();
        } else {
            const Asset* found = nullptr;
            for (const Asset& asset : assets())
                if (a == asset.name) found = &asset;
            if (!found) {
                std::fprintf(stderr, "assetgen: unknown asset '%s' (assetgen --list names them)\n", a.c_str());
                return 1;
            }
            chosen.push_back(found);
        }
    }
    if (list) {
        for (const Asset& asset : assets()) std::printf("%s\n", asset.name);
        return 0;
    }
    if (outDir.empty()) return usage();
    if (chosen.empty())
        for (const Asset& asset : assets()) chosen.push_back(&asset);

    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) {
        std::fprintf(stderr, "assetgen: cannot create output folder %s: %s\n", outDir.c_str(), ec.message().c_str());
        return 1;
    }
    for (const Asset* asset : chosen) {
        Output out;
        std::string error;
        std::string path = (std::filesystem::path(outDir) / asset->name).string();
        if (!asset->make(ctx, out, error) || !writeFileAtomic(path, out.bytes.data(), out.bytes.size(), error)) {
            std::fprintf(stderr, "assetgen: %s\n", error.c_str());
            return 1;
        }
        std::printf("assetgen: wrote %s (%s)\n", path.c_str(), out.summary.c_str());
    }
    return 0;
}
