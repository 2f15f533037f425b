// libFuzzer target: what LoadShaders does before GL — read the file, and turn a driver's
// info log into `file:line:` lines. The input is used as both the file and the log.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

#include "common/framework/resources.hpp"
#include "common/shader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = "/tmp/ogl_fuzz_shader_" + std::to_string(getpid()) + ".glsl";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
    std::string code, error;
    if (!ogl::readFile(path, code, error) || code != std::string(reinterpret_cast<const char*>(data), size)) std::abort();
    std::string annotated = ogl::annotateShaderLog("shader.glsl", code);
    // Every output line names the file.
    for (size_t start = 0; start < annotated.size();) {
        if (annotated.compare(start, 11, "shader.glsl") != 0) std::abort();
        size_t end = annotated.find('\n', start);
        if (end == std::string::npos) std::abort();
        start = end + 1;
    }
    return 0;
}
