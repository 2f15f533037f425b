// assimp_loader.hpp in the web build: Debian packages AssImp for the host only, so the web
// pages read models with the text's loader or ours, and `--loader assimp` fails in one line.
#include "assimp_loader.hpp"

#include <cstdio>

static bool notOnTheWeb(const char* path) {
    std::fprintf(stderr, "%s: --loader assimp: AssImp is not in the web build; use --loader ours or text\n", path);
    return false;
}

bool loadAssImp(const char* path, std::vector<unsigned int>&, std::vector<glm::vec3>&, std::vector<glm::vec2>&,
                std::vector<glm::vec3>&) {
    return notOnTheWeb(path);
}

bool loadAssImpCorners(const char* path, std::vector<glm::vec3>&, std::vector<glm::vec2>&, std::vector<glm::vec3>&) {
    return notOnTheWeb(path);
}
