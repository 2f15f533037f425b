// libFuzzer target: the OBJ parser behind loadOBJ.
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "common/objloader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::vector<glm::vec3> vertices, normals;
    std::vector<glm::vec2> uvs;
    std::string error;
    std::string_view text(reinterpret_cast<const char*>(data), size);
    if (!ogl::parseOBJ(text, "fuzz.obj", vertices, uvs, normals, error)) {
        if (error.rfind("fuzz.obj:", 0) != 0 || !vertices.empty()) std::abort();  // file:line: reason
        return 0;
    }
    // Whole triangles, one uv and one finite normal per corner.
    if (vertices.empty() || vertices.size() % 3 || uvs.size() != vertices.size() || normals.size() != vertices.size())
        std::abort();
    for (const glm::vec3& n : normals)
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) std::abort();
    return 0;
}
