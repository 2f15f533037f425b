// room_thickwalls.obj (lesson 16), as tools/assetgen writes it and tinyobjloader reads it: closed
// boxes wound outwards with flat normals, the layout of room_thickwalls.hpp, and all of it inside
// both lights' shadow maps.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <tiny_obj_loader.h>

#include "tools/assetgen/room_thickwalls.hpp"

namespace {

namespace fs = std::filesystem;

struct Room {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    glm::vec3 v(int i) const { return {attrib.vertices[3 * size_t(i)], attrib.vertices[3 * size_t(i) + 1], attrib.vertices[3 * size_t(i) + 2]}; }
    glm::vec3 n(int i) const { return {attrib.normals[3 * size_t(i)], attrib.normals[3 * size_t(i) + 1], attrib.normals[3 * size_t(i) + 2]}; }
};

// Runs assetgen into a folder of this process and loads the room from there.
class RoomThickwalls : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("ogl_room_thickwalls_" + std::to_string(getpid()));
        std::string cmd = "'" + std::string(OGL_BUILD_DIR) + "/tools/assetgen' --out '" + dir_.string() +
                          "' room_thickwalls.obj >/dev/null 2>&1";
        int status = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
        std::string warn, err;
        room_ = new Room;
        loaded_ = tinyobj::LoadObj(&room_->attrib, &room_->shapes, &room_->materials, &warn, &err,
                                   (dir_ / "room_thickwalls.obj").c_str());
        loadError_ = err + warn;
    }
    static void TearDownTestSuite() {
        delete room_;
        room_ = nullptr;
        fs::remove_all(dir_);
    }
    void SetUp() override { ASSERT_TRUE(loaded_) << loadError_; }

    static inline fs::path dir_;
    static inline Room* room_ = nullptr;
    static inline bool loaded_ = false;
    static inline std::string loadError_;
};

glm::vec3 boxMin(const assetgen::RoomBox& b) { return {b.min[0], b.min[1], b.min[2]}; }
glm::vec3 boxMax(const assetgen::RoomBox& b) { return {b.max[0], b.max[1], b.max[2]}; }

}  // namespace

TEST_F(RoomThickwalls, EveryBoxIsClosedWoundOutwardsWithFlatNormals) {
    const Room& r = *room_;
    ASSERT_EQ(r.shapes.size(), 1u);
    const auto& idx = r.shapes[0].mesh.indices;
    ASSERT_EQ(idx.size(), assetgen::kRoomBoxes.size() * 12 * 3);
    ASSERT_EQ(r.attrib.vertices.size(), assetgen::kRoomBoxes.size() * 8 * 3);
    for (float c : r.attrib.texcoords) EXPECT_TRUE(c >= 0.0f && c <= 1.0f) << c;
    std::map<std::pair<int, int>, int> edges;
    for (size_t t = 0; t < idx.size(); t += 3) {
        const size_t b = t / 36;  // 12 triangles a box, in the table's order
        const glm::vec3 lo = boxMin(assetgen::kRoomBoxes[b]), hi = boxMax(assetgen::kRoomBoxes[b]);
        glm::vec3 p[3];
        for (int c = 0; c < 3; ++c) {
            p[c] = r.v(idx[t + size_t(c)].vertex_index);
            for (int k = 0; k < 3; ++k) EXPECT_TRUE(p[c][k] == lo[k] || p[c][k] == hi[k]) << "a corner of box " << b;
            ++edges[{idx[t + size_t(c)].vertex_index, idx[t + (size_t(c) + 1) % 3].vertex_index}];
        }
        glm::vec3 n = r.n(idx[t].normal_index);
        for (int c = 1; c < 3; ++c) EXPECT_EQ(r.n(idx[t + size_t(c)].normal_index), n) << "one normal a face";
        glm::vec3 geometric = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
        EXPECT_GT(glm::dot(geometric, n), 0.999f) << "triangle " << t / 3 << ": counter-clockwise, the normal's way";
        glm::vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
        EXPECT_GT(glm::dot(centroid - (lo + hi) * 0.5f, n), 0.0f) << "triangle " << t / 3 << " faces out of its box";
    }
    for (const auto& e : edges)
        EXPECT_TRUE(e.second == 1 && edges.count({e.first.second, e.first.first}) == 1)
            << "edge " << e.first.first << "-" << e.first.second << " is not shared by exactly two faces";
}

TEST_F(RoomThickwalls, FurnitureStandsOnTheFloorAndWallsAreThick) {
    for (const assetgen::RoomBox& b : assetgen::kRoomBoxes) {
        glm::vec3 extent = boxMax(b) - boxMin(b);
        EXPECT_GE(std::min({extent.x, extent.y, extent.z}), 0.5f) << "thicker than any bias (0.3 units at most here)";
        if (b.surface != assetgen::RoomSurface::Floor) {
            EXPECT_EQ(b.min[1], assetgen::kRoomFloorY);
        }
    }
}

TEST_F(RoomThickwalls, WholeRoomIsInsideBothLightsShadowMaps) {
    // tutorial16's two lights: the text's orthographic box and its spot light.
    const glm::vec3 lightInvDir(0.5f, 2, 2), lightPos(5, 20, 20);
    const glm::mat4 ortho = glm::ortho<float>(-10, 10, -10, 10, -10, 20) *
                            glm::lookAt(lightInvDir, glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 spot = glm::perspective<float>(glm::radians(45.0f), 1.0f, 2.0f, 50.0f) *
                           glm::lookAt(lightPos, lightPos - lightInvDir, glm::vec3(0, 1, 0));
    const Room& r = *room_;
    for (size_t i = 0; i < r.attrib.vertices.size() / 3; ++i)
        for (const glm::mat4* m : {&ortho, &spot}) {
            glm::vec4 clip = *m * glm::vec4(r.v(int(i)), 1);
            ASSERT_GT(clip.w, 0.0f);
            glm::vec3 ndc = glm::vec3(clip) / clip.w;
            for (int k = 0; k < 3; ++k)
                EXPECT_LT(std::fabs(ndc[k]), 0.99f) << "vertex " << i << (m == &ortho ? " ortho" : " spot") << " axis " << k;
        }
}
