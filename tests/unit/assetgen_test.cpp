// tools/assetgen: runs the program into temporary folders and checks its files from first principles,
// with stb_image (BMP, TGA) and tinyobjloader (OBJ) as oracles and a small DXT decoder for the DDS files.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <stb_image.h>
#include <tiny_obj_loader.h>

#include "common/dds_format.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kAssetgen = std::string(OGL_BUILD_DIR) + "/tools/assetgen";

// Runs assetgen with `args`, returning its exit code; stdout and stderr go to `output`.
int runAssetgen(const std::string& args, std::string& output) {
    std::string cmd = "'" + kAssetgen + "' " + args + " 2>&1";
    output.clear();
    std::FILE* p = popen(cmd.c_str(), "r");
    if (!p) return -1;
    char buf[512];
    while (size_t n = std::fread(buf, 1, sizeof buf, p)) output.append(buf, n);
    int status = pclose(p);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<uint8_t> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

uint32_t le32(const std::vector<uint8_t>& d, size_t at) {
    return uint32_t(d[at]) | uint32_t(d[at + 1]) << 8 | uint32_t(d[at + 2]) << 16 | uint32_t(d[at + 3]) << 24;
}

// An RGBA picture, top row first.
struct Picture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

Picture loadWithStb(const fs::path& path) {
    Picture p;
    int n = 0;
    uint8_t* data = stbi_load(path.c_str(), &p.width, &p.height, &n, 4);
    if (data) p.rgba.assign(data, data + size_t(p.width) * size_t(p.height) * 4);
    stbi_image_free(data);
    return p;
}

void color565(uint32_t c, int rgb[3]) {
    rgb[0] = int((c >> 11) & 31) * 255 / 31, rgb[1] = int((c >> 5) & 63) * 255 / 63, rgb[2] = int(c & 31) * 255 / 31;
}

// Decodes one level of a DXT1 or DXT3 DDS file written top row first (alpha of DXT1 is 255: our files
// are opaque and stb never writes the three-colour mode's transparent index for them).
Picture decodeDDS(const std::vector<uint8_t>& file, int level) {
    Picture p;
    uint32_t height = le32(file, 4 + 8), width = le32(file, 4 + 12), fourCC = le32(file, 4 + 80);
    const uint32_t blockBytes = fourCC == ogl::dds::kDXT1 ? 8 : 16;
    size_t offset = 4 + sizeof(ogl::dds::Header);
    for (int l = 0; l < level; ++l) {
        offset += ogl::dds::compressedLevelSize(width, height, blockBytes);
        width = std::max(width / 2, 1u), height = std::max(height / 2, 1u);
    }
    p.width = int(width), p.height = int(height);
    p.rgba.assign(size_t(width) * height * 4, 0);
    const uint32_t bw = (width + 3) / 4, bh = (height + 3) / 4;
    if (offset + size_t(bw) * bh * blockBytes > file.size()) return Picture{};
    for (uint32_t by = 0; by < bh; ++by)
        for (uint32_t bx = 0; bx < bw; ++bx) {
            size_t b = offset + (size_t(by) * bw + bx) * blockBytes;
            int alpha[16];
            for (int i = 0; i < 16; ++i)
                alpha[i] = blockBytes == 16 ? ((file[b + size_t(i / 2)] >> (4 * (i & 1))) & 15) * 17 : 255;
            if (blockBytes == 16) b += 8;
            uint32_t c0 = file[b] | uint32_t(file[b + 1]) << 8, c1 = file[b + 2] | uint32_t(file[b + 3]) << 8;
            int pal[4][3];
            color565(c0, pal[0]), color565(c1, pal[1]);
            bool fourColours = c0 > c1 || blockBytes == 16;
            for (int k = 0; k < 3; ++k) {
                pal[2][k] = fourColours ? (2 * pal[0][k] + pal[1][k]) / 3 : (pal[0][k] + pal[1][k]) / 2;
                pal[3][k] = fourColours ? (pal[0][k] + 2 * pal[1][k]) / 3 : 0;
            }
            uint32_t bits = le32(file, b + 4);
            for (int i = 0; i < 16; ++i) {
                uint32_t x = bx * 4 + uint32_t(i % 4), y = by * 4 + uint32_t(i / 4);
                if (x >= width || y >= height) continue;
                int k = int(bits >> (2 * i)) & 3;
                uint8_t* o = &p.rgba[(size_t(y) * width + x) * 4];
                for (int c = 0; c < 3; ++c) o[c] = uint8_t(pal[k][c]);
                o[3] = uint8_t(alpha[i]);
            }
        }
    return p;
}

double luma(const uint8_t* p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; }

// Each test writes into a folder of its own: CTest runs tests in parallel processes.
class Assetgen : public ::testing::Test {
protected:
    fs::path dir(const std::string& tag) {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        fs::path d = fs::temp_directory_path() /
                     ("ogl_assetgen_" + std::to_string(getpid()) + "_" + info->name() + "_" + tag);
        fs::remove_all(d);
        made_.push_back(d);
        return d;
    }
    // Generates `names` (all when empty) into a fresh folder; fails the test when assetgen fails.
    fs::path generate(const std::string& names = "") {
        fs::path d = dir("out");
        std::string output;
        int rc = runAssetgen("--out '" + d.string() + "' " + names, output);
        EXPECT_EQ(rc, 0) << output << "(is " << kAssetgen << " built? it is part of the default build)";
        return d;
    }
    void TearDown() override {
        for (const fs::path& d : made_) fs::remove_all(d);
    }

private:
    std::vector<fs::path> made_;
};

std::vector<std::string> listedAssets() {
    std::string output;
    runAssetgen("--list", output);
    std::vector<std::string> names;
    size_t start = 0;
    for (size_t nl; (nl = output.find('\n', start)) != std::string::npos; start = nl + 1)
        names.push_back(output.substr(start, nl - start));
    return names;
}

}  // namespace

TEST_F(Assetgen, WritesTheSameBytesOnEveryRun) {
    fs::path a = dir("a"), b = dir("b");
    std::string outA, outB;
    ASSERT_EQ(runAssetgen("--out '" + a.string() + "'", outA), 0) << outA;
    ASSERT_EQ(runAssetgen("--out '" + b.string() + "'", outB), 0) << outB;
    std::vector<std::string> names = listedAssets();
    ASSERT_GE(names.size(), 7u);
    std::set<std::string> inA, inB;
    for (const auto& e : fs::directory_iterator(a)) inA.insert(e.path().filename().string());
    for (const auto& e : fs::directory_iterator(b)) inB.insert(e.path().filename().string());
    EXPECT_EQ(inA, std::set<std::string>(names.begin(), names.end())) << "one file per asset, no temporaries left";
    EXPECT_EQ(inA, inB);
    for (const std::string& name : names) {
        SCOPED_TRACE(name);
        std::vector<uint8_t> x = readBytes(a / name), y = readBytes(b / name);
        EXPECT_FALSE(x.empty());
        EXPECT_TRUE(x == y) << "differs between two runs";
        EXPECT_NE(outA.find("assetgen: wrote " + (a / name).string() + " ("), std::string::npos) << outA;
    }
}

TEST_F(Assetgen, UnknownNameFailsWithOneLineAndWritesNothing) {
    fs::path d = dir("out");
    std::string output;
    EXPECT_EQ(runAssetgen("--out '" + d.string() + "' cube.obj no_such_asset.DDS", output), 1);
    EXPECT_NE(output.find("no_such_asset.DDS"), std::string::npos) << output;
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
    EXPECT_FALSE(fs::exists(d / "cube.obj"));
}

TEST_F(Assetgen, UnwritableFolderFailsWithOneLine) {
    fs::path d = dir("file");
    std::ofstream(d.string()) << "a file, not a folder";
    std::string output;
    EXPECT_EQ(runAssetgen("--out '" + (d / "sub").string() + "' cube.obj", output), 1);
    EXPECT_NE(output.find((d / "sub").string()), std::string::npos) << output;
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
}

TEST_F(Assetgen, MissingFontNamesThePathAndThePackage) {
    fs::path d = dir("out");
    std::string output;
    EXPECT_EQ(runAssetgen("--out '" + d.string() + "' --font /nonexistent/DejaVuSansMono.ttf uvtemplate.bmp", output),
              1);
    EXPECT_NE(output.find("/nonexistent/DejaVuSansMono.ttf"), std::string::npos) << output;
    EXPECT_NE(output.find("fonts-dejavu-core"), std::string::npos) << output;
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
}

TEST_F(Assetgen, UvTemplateBmpAndTgaAreTheSamePicture) {
    fs::path d = generate("uvtemplate.bmp uvtemplate.tga");
    std::vector<uint8_t> bmp = readBytes(d / "uvtemplate.bmp"), tga = readBytes(d / "uvtemplate.tga");
    ASSERT_GE(bmp.size(), 54u);
    ASSERT_GE(tga.size(), 18u);
    EXPECT_EQ(bmp[0], 'B');
    EXPECT_EQ(le32(bmp, 0x0A), 54u);                      // pixels right after the headers
    EXPECT_EQ(bmp[0x1C] | bmp[0x1D] << 8, 24);           // 24 bits per pixel
    EXPECT_EQ(le32(bmp, 0x1E), 0u);                       // uncompressed
    EXPECT_EQ(int32_t(le32(bmp, 0x16)), 512);             // positive height: bottom-up rows
    EXPECT_EQ(bmp.size(), 54u + 512u * 512u * 3u);
    EXPECT_EQ(tga[2], 10);                                // RLE true-colour
    EXPECT_EQ(tga[16], 24);
    EXPECT_EQ(tga[17] & 0x20, 0);                         // bottom-left origin
    Picture a = loadWithStb(d / "uvtemplate.bmp"), b = loadWithStb(d / "uvtemplate.tga");
    ASSERT_EQ(a.width, 512);
    ASSERT_EQ(a.height, 512);
    ASSERT_EQ(b.width, 512);
    ASSERT_EQ(b.height, 512);
    EXPECT_TRUE(a.rgba == b.rgba);
}

TEST_F(Assetgen, UvTemplateHasA1AtTheBottomLeft) {
    fs::path d = generate("uvtemplate.bmp");
    Picture p = loadWithStb(d / "uvtemplate.bmp");  // top row first
    ASSERT_EQ(p.width, 512);
    // A spot of plain background in a cell: right of its label, at its middle height.
    auto cell = [&](int column, int row) { return p.at(column * 64 + 58, (7 - row) * 64 + 30); };
    const uint8_t* a1 = cell(0, 0);
    const uint8_t* a8 = cell(0, 7);
    const uint8_t* h8 = cell(7, 7);
    EXPECT_GT(a1[0], a1[1] + 60) << "A1 (bottom-left) is red";
    EXPECT_GT(a1[0], a1[2] + 60);
    EXPECT_GT(h8[0], h8[1] + 60) << "H8 (top-right) is magenta";
    EXPECT_GT(h8[2], h8[1] + 60);
    EXPECT_LT(luma(a1), luma(a8)) << "rows get lighter upwards";
    // Every column has its own hue: neighbouring cells in row 1 differ clearly.
    for (int c = 0; c + 1 < 8; ++c) {
        const uint8_t *x = cell(c, 0), *y = cell(c + 1, 0);
        EXPECT_GT(std::abs(x[0] - y[0]) + std::abs(x[1] - y[1]) + std::abs(x[2] - y[2]), 40) << "column " << c;
    }
}

TEST_F(Assetgen, DdsHeadersDescribeFullMipChains) {
    fs::path d = generate("uvtemplate.DDS uvmap.DDS");
    struct Expect {
        const char* name;
        uint32_t fourCC, size, blockBytes;
    };
    const Expect files[] = {{"uvtemplate.DDS", ogl::dds::kDXT1, 512, 8}, {"uvmap.DDS", ogl::dds::kDXT3, 1024, 16}};
    for (const Expect& e : files) {
        SCOPED_TRACE(e.name);
        std::vector<uint8_t> f = readBytes(d / e.name);
        ASSERT_GE(f.size(), 128u);
        ogl::dds::Header h;
        std::memcpy(&h, &f[4], sizeof h);
        EXPECT_EQ(le32(f, 0), ogl::dds::kMagic);
        EXPECT_EQ(h.size, 124u);
        const uint32_t needed = ogl::dds::kFlagCaps | ogl::dds::kFlagHeight | ogl::dds::kFlagWidth |
                                ogl::dds::kFlagPixelFormat | ogl::dds::kFlagMipMapCount | ogl::dds::kFlagLinearSize;
        EXPECT_EQ(h.flags & needed, needed);
        EXPECT_EQ(h.flags & ogl::dds::kFlagPitch, 0u);
        EXPECT_EQ(h.width, e.size);
        EXPECT_EQ(h.height, e.size);
        EXPECT_EQ(h.pixelFormat.size, 32u);
        EXPECT_EQ(h.pixelFormat.flags, ogl::dds::kPfFourCC);
        EXPECT_EQ(h.pixelFormat.fourCC, e.fourCC);
        EXPECT_EQ(h.pitchOrLinearSize, ogl::dds::compressedLevelSize(e.size, e.size, e.blockBytes));
        uint32_t levels = 1;
        for (uint32_t s = e.size; s > 1; s /= 2) ++levels;
        EXPECT_EQ(h.mipMapCount, levels) << "every level down to 1x1";
        EXPECT_EQ(h.caps, ogl::dds::kCapsTexture | ogl::dds::kCapsComplex | ogl::dds::kCapsMipMap);
        uint64_t total = 128;
        for (uint32_t l = 0, s = e.size; l < levels; ++l, s = std::max(s / 2, 1u))
            total += ogl::dds::compressedLevelSize(s, s, e.blockBytes);
        EXPECT_EQ(f.size(), total);
    }
}

TEST_F(Assetgen, UvTemplateDdsIsTheBmpPictureTopRowFirst) {
    fs::path d = generate("uvtemplate.bmp uvtemplate.DDS");
    Picture bmp = loadWithStb(d / "uvtemplate.bmp");
    std::vector<uint8_t> file = readBytes(d / "uvtemplate.DDS");
    Picture dds = decodeDDS(file, 0);
    ASSERT_EQ(dds.width, bmp.width);
    ASSERT_EQ(dds.height, bmp.height);
    double sum = 0;
    size_t far = 0;
    for (size_t i = 0; i < bmp.rgba.size(); i += 4)
        for (int k = 0; k < 3; ++k) {
            int diff = std::abs(int(bmp.rgba[i + size_t(k)]) - int(dds.rgba[i + size_t(k)]));
            sum += diff;
            far += diff > 48;
        }
    double mean = sum / double(bmp.rgba.size() / 4 * 3);
    EXPECT_LT(mean, 4.0) << "DXT1 stays close to the picture";  // measured 1.5
    EXPECT_LT(double(far) / double(bmp.rgba.size() / 4 * 3), 0.005);
    // The smallest level is the picture's mean colour (a box filter keeps the mean).
    Picture last = decodeDDS(file, 9);
    ASSERT_EQ(last.width, 1);
    for (int k = 0; k < 3; ++k) {
        double m = 0;
        for (size_t i = 0; i < bmp.rgba.size(); i += 4) m += bmp.rgba[i + size_t(k)];
        m /= double(bmp.rgba.size() / 4);
        EXPECT_NEAR(double(last.rgba[size_t(k)]), m, 5.0) << "channel " << k;  // 5:6:5 rounding
    }
}

TEST_F(Assetgen, UvMapIsOpaqueWithALightFaceOnBrownFur) {
    fs::path d = generate("uvmap.DDS");
    Picture p = decodeDDS(readBytes(d / "uvmap.DDS"), 0);
    ASSERT_EQ(p.width, 1024);
    for (size_t i = 3; i < p.rgba.size(); i += 4) ASSERT_EQ(p.rgba[i], 255) << "texel " << i / 4;
    // UV (0.5, 0.33) is the muzzle, facing +Z; UV (0, 0.5) the back of the head. Rows are top first.
    auto uv = [&](double u, double v) { return p.at(int(u * 1023), int((1 - v) * 1023)); };
    EXPECT_GT(luma(uv(0.5, 0.33)), luma(uv(0.02, 0.5)) + 60);
}

namespace {

struct Obj {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    bool ok = false;
    static glm::vec3 at3(const std::vector<tinyobj::real_t>& a, int i) {
        return {a[size_t(3 * i)], a[size_t(3 * i + 1)], a[size_t(3 * i + 2)]};
    }
    glm::vec3 v(int i) const { return at3(attrib.vertices, i); }
    glm::vec3 n(int i) const { return at3(attrib.normals, i); }
    glm::vec2 t(int i) const { return {attrib.texcoords[size_t(2 * i)], attrib.texcoords[size_t(2 * i + 1)]}; }
};

Obj loadObj(const fs::path& path) {
    Obj o;
    std::string base = path.parent_path().string() + "/";
    o.ok = tinyobj::LoadObj(&o.attrib, &o.shapes, &o.materials, &o.warn, &o.err, path.c_str(), base.c_str());
    return o;
}

// Every normal unit length, every UV in [0,1], nothing NaN, every corner fully indexed.
void expectCleanAttributes(const Obj& o) {
    for (size_t i = 0; i < o.attrib.normals.size() / 3; ++i)
        ASSERT_NEAR(glm::length(o.n(int(i))), 1.0f, 1e-4f) << "normal " << i;
    for (float c : o.attrib.texcoords) ASSERT_TRUE(c >= 0.0f && c <= 1.0f) << c;
    for (float c : o.attrib.vertices) ASSERT_TRUE(std::isfinite(c));
    for (const auto& s : o.shapes)
        for (const auto& i : s.mesh.indices) {
            ASSERT_GE(i.vertex_index, 0);
            ASSERT_GE(i.texcoord_index, 0);
            ASSERT_GE(i.normal_index, 0);
        }
}

}  // namespace

TEST_F(Assetgen, CubeObjIsTheUnitCubeWithTheTutorialUvLayout) {
    fs::path d = generate("cube.obj cube.mtl");
    Obj o = loadObj(d / "cube.obj");
    ASSERT_TRUE(o.ok) << o.err;
    EXPECT_TRUE(o.warn.empty()) << o.warn;
    EXPECT_EQ(o.attrib.vertices.size(), 8u * 3);
    EXPECT_EQ(o.attrib.normals.size(), 6u * 3);
    ASSERT_EQ(o.shapes.size(), 1u);
    ASSERT_EQ(o.shapes[0].mesh.indices.size(), 36u);
    ASSERT_EQ(o.materials.size(), 1u);
    EXPECT_EQ(o.materials[0].name, "Material_ray.png");
    expectCleanAttributes(o);
    for (float c : o.attrib.vertices) EXPECT_EQ(std::fabs(c), 1.0f);
    // The layout table of tools/assetgen/meshes.cpp: normal -> (U, V).
    const std::map<std::array<int, 3>, std::pair<glm::vec3, glm::vec3>> layout = {
        {{1, 0, 0}, {{0, 0, -1}, {0, 1, 0}}},  {{-1, 0, 0}, {{0, 0, 1}, {0, 1, 0}}},
        {{0, 0, 1}, {{1, 0, 0}, {0, 1, 0}}},   {{0, 0, -1}, {{-1, 0, 0}, {0, 1, 0}}},
        {{0, 1, 0}, {{1, 0, 0}, {0, 0, -1}}},  {{0, -1, 0}, {{1, 0, 0}, {0, 0, 1}}}};
    std::set<std::array<int, 3>> faces;
    const auto& idx = o.shapes[0].mesh.indices;
    for (size_t t = 0; t < idx.size(); t += 3) {
        glm::vec3 p[3] = {o.v(idx[t].vertex_index), o.v(idx[t + 1].vertex_index), o.v(idx[t + 2].vertex_index)};
        glm::vec3 n = o.n(idx[t].normal_index);
        glm::vec3 geometric = glm::cross(p[1] - p[0], p[2] - p[0]);
        EXPECT_GT(glm::dot(geometric, n), 0.0f) << "triangle " << t / 3 << " is counter-clockwise seen from outside";
        EXPECT_GT(glm::dot(geometric, p[0] + p[1] + p[2]), 0.0f) << "and faces away from the centre";
        std::array<int, 3> key = {int(n.x), int(n.y), int(n.z)};
        faces.insert(key);
        auto uvAxes = layout.at(key);
        for (int c = 0; c < 3; ++c) {
            glm::vec2 expected((glm::dot(p[c], uvAxes.first) + 1) / 2, (glm::dot(p[c], uvAxes.second) + 1) / 2);
            glm::vec2 uv = o.t(idx[t + size_t(c)].texcoord_index);
            EXPECT_EQ(uv, expected) << "triangle " << t / 3 << " corner " << c;
        }
    }
    EXPECT_EQ(faces.size(), 6u);
}

TEST_F(Assetgen, SuzanneIsAClosedOutwardHeadWithSmoothNormals) {
    fs::path d = generate("suzanne.obj");
    Obj o = loadObj(d / "suzanne.obj");
    ASSERT_TRUE(o.ok) << o.err;
    EXPECT_TRUE(o.warn.empty()) << o.warn;
    const size_t positions = o.attrib.vertices.size() / 3;
    EXPECT_GE(positions, 500u);
    ASSERT_EQ(o.shapes.size(), 1u);
    const auto& idx = o.shapes[0].mesh.indices;
    EXPECT_GE(idx.size(), 2000u);
    EXPECT_LE(idx.size(), 9000u);
    expectCleanAttributes(o);

    glm::vec3 lo(1e9f), hi(-1e9f);
    for (size_t i = 0; i < positions; ++i) lo = glm::min(lo, o.v(int(i))), hi = glm::max(hi, o.v(int(i)));
    EXPECT_NEAR(hi.x - lo.x, 2.2f, 0.01f) << "about 2 units wide";
    EXPECT_LT(glm::length((lo + hi) * 0.5f), 0.01f) << "centred on the origin";
    EXPECT_GT(hi.y - lo.y, 1.2f);

    // Closed and consistently wound: each directed edge once, and its reverse once.
    std::map<std::pair<int, int>, int> edges;
    double volume = 0;
    size_t outward = 0, agreeing = 0;
    int frontmost = 0;
    for (size_t t = 0; t < idx.size(); t += 3) {
        int v[3] = {idx[t].vertex_index, idx[t + 1].vertex_index, idx[t + 2].vertex_index};
        glm::vec3 p[3] = {o.v(v[0]), o.v(v[1]), o.v(v[2])};
        glm::vec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
        ASSERT_GT(glm::length(cross), 1e-7f) << "triangle " << t / 3 << " is degenerate";
        for (int c = 0; c < 3; ++c) ++edges[{v[c], v[(c + 1) % 3]}];
        volume += double(glm::dot(p[0], glm::cross(p[1], p[2]))) / 6.0;
        outward += glm::dot(cross, (p[0] + p[1] + p[2]) / 3.0f) > 0;
        glm::vec3 smooth = o.n(idx[t].normal_index) + o.n(idx[t + 1].normal_index) + o.n(idx[t + 2].normal_index);
        agreeing += glm::dot(smooth, cross) > 0;
        for (int c = 0; c < 3; ++c)
            if (p[c].z > o.v(frontmost).z) frontmost = v[c];
    }
    size_t open = 0;
    for (const auto& e : edges) open += e.second != 1 || edges.count({e.first.second, e.first.first}) != 1;
    EXPECT_EQ(open, 0u) << "edges not shared by exactly two opposite triangles";
    EXPECT_GT(volume, 1.0) << "positive volume: the closed shells wind outwards";
    const size_t triangles = idx.size() / 3;
    EXPECT_EQ(agreeing, triangles) << "vertex normals agree with the winding";
    // Measured 0.93: the ears' inner sides face the skull.
    EXPECT_GT(double(outward) / double(triangles), 0.85) << "faces point away from the centre";
    EXPECT_LT(std::fabs(o.v(frontmost).x), 0.1f) << "the snout, on the mirror plane, is the frontmost point (+Z)";
    EXPECT_LT(o.v(frontmost).y, 0.0f) << "below the eyes";
}
