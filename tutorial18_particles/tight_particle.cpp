#include "tight_particle.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>

#include <glm/glm.hpp>

#include "common/framework/resources.hpp"
#include "make_buffer.hpp"
#include "particles.hpp"

std::vector<ogl::Knob> TightParticle::knobs() {
    const char* help = "particles: the text's quad, or the tight polygon of particle.mesh around the texture's "
                       "visible texels, for particles 24 pixels tall or more (fewer fragments, the same picture)";
    return {ogl::Knob::choice("particle-mesh", "tight", help, {"quad", "tight"})};
}

void TightParticle::make(GLuint Texture) {
    std::string path = ogl::findResourceOrComplain("particle.mesh"), text, error;
    ogl::ParticleMesh mesh;
    if (path.empty() || !ogl::readFile(path, text, error) || !ogl::parseParticleMesh(text, path, mesh, error)) {
        if (!error.empty()) std::fprintf(stderr, "%s\n", error.c_str());
        std::fprintf(stderr, "--particle-mesh tight: no mesh, drawing quads\n");
        return;
    }
    glBindTexture(GL_TEXTURE_2D, Texture);
    GLint pack = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const int used = std::min(int(mesh.levels.size()), kMaxLevels);
    for (int level = 0; level < used && error.empty(); ++level) {
        GLint width = 0, height = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &width);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &height);
        if (width == 0 || height == 0) {
            error = "particle.DDS has no mip level " + std::to_string(level);
            break;
        }
        std::vector<uint8_t> rgba(size_t(width) * size_t(height) * 4);
        glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        for (int polygon = level; polygon < used && error.empty(); ++polygon)  // every polygon that serves it
            if (!ogl::polygonCoversTexels(mesh.levels[size_t(polygon)], rgba, width, height, error))
                error = "level " + std::to_string(polygon) + "'s polygon, particle.DDS level " + std::to_string(level) +
                        ": " + error;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, pack);
    // Level by level, x y about the centre; each corner in the same quadrant on every level, none
    // on an axis.
    const std::vector<glm::vec2>& first = mesh.levels[0];
    for (int level = 0; level < used && error.empty(); ++level)
        for (size_t i = 0; i < first.size(); ++i) {
            glm::vec2 p = first[i] - glm::vec2(0.5f), q = mesh.levels[size_t(level)][i] - glm::vec2(0.5f);
            if (q.x * p.x <= 0 || q.y * p.y <= 0)
                error = "corner " + std::to_string(i) + " of level " + std::to_string(level) + " is on an axis or in another quadrant";
            corners.insert(corners.end(), {q.x, q.y});
        }
    if (!error.empty()) {
        std::fprintf(stderr, "%s: does not fit particle.DDS: %s; drawing quads\n", path.c_str(), error.c_str());
        corners.clear();
        return;
    }
    std::vector<GLfloat> quad;
    for (glm::vec2 c : first) quad.insert(quad.end(), {c.x > 0.5f ? 0.5f : -0.5f, c.y > 0.5f ? 0.5f : -0.5f});
    quadCorners = makeBuffer(GLsizeiptr(quad.size() * sizeof(GLfloat)), quad.data(), GL_STATIC_DRAW);
    cornerCount = GLsizei(first.size());
    levels = used;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &textureMaxLevel);
}

void TightParticle::destroy() {
    glDeleteBuffers(1, &quadCorners);
    *this = TightParticle();
}

bool TightParticle::drawn(ogl::App& app, bool animate) const {
    return !animate && app.knob("particle-mesh") == "tight" && cornerCount > 0;
}

void TightParticle::setUniforms(GLuint programID, bool tight) const {
    glUniform1i(glGetUniformLocation(programID, "TightLevels"), tight ? levels : 0);
    if (tight) {
        glUniform1i(glGetUniformLocation(programID, "TightCornerCount"), cornerCount);
        glUniform1i(glGetUniformLocation(programID, "TextureMaxLevel"), textureMaxLevel);
        glUniform2fv(glGetUniformLocation(programID, "TightCorners"), GLsizei(corners.size() / 2), corners.data());
    }
}
