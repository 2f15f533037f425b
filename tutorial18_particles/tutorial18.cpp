// Tutorial 18: billboards and particles. `--variant billboards`: lesson 4's cube with a health bar
// above it, in the text's four ways (--billboard). `--variant particles` (the default): a fountain
// of instanced, sorted, blended particles; the container is in tutorial18_particles/particles. Going further:
// --scene yard stands the fountain on a floor beside two boxes, which --collide planes makes solid
// and --soft on makes the particles fade into (soft_particles.cpp); --systems N fountains share one
// container (sorted together) or have one each (sorted alone: --container separate); --sim gpu
// moves the simulation to the GPU (tutorial18_particles/particles_gpu).
#include <GL/glew.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "common/framework/app.hpp"
#include "billboard.hpp"
#include "common/controls.hpp"
#include "common/framework/cube.hpp"
#include "particles.hpp"
#include "particles_gpu.hpp"
#include "common/framework/resources.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "soft_particles.hpp"

// The 4 corners of a billboard or particle, drawn as a GL_TRIANGLE_STRIP (the text's prose says
// 6 vertices and two triangles; its data and draw call use these 4).
static const GLfloat g_vertex_buffer_data[] = {
    -0.5f, -0.5f, 0.0f,  0.5f, -0.5f, 0.0f,  -0.5f, 0.5f, 0.0f,  0.5f, 0.5f, 0.0f,
};

// A new GL_ARRAY_BUFFER with `size` bytes of `data` (NULL: allocated, not filled).
static GLuint makeBuffer(GLsizeiptr size, const void* data, GLenum usage) {
    GLuint buffer;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, size, data, usage);
    return buffer;
}

// The first half of the lesson: the health bar. Made when --variant billboards starts, one frame
// drawn by draw(), deleted when the variant changes or the lesson ends.
struct Billboards {
    ogl::ShaderVariants billboardShaders{"Billboard.vertexshader", "Billboard.fragmentshader"};
    GLuint programID = 0, cubeProgramID = 0, Texture = 0;
    GLuint vertexbuffer = 0, colorbuffer = 0, billboard_vertex_buffer = 0;
    GLuint CameraRight_worldspace_ID, CameraUp_worldspace_ID, ViewProjMatrixID, BillboardPosID, BillboardSizeID,
        LifeLevelID, TextureID, MatrixID;
    int mode = 0;

    bool make(ogl::App& app) {
        cubeProgramID = LoadShaders("TransformVertexShader.vertexshader", "ColorFragmentShader.fragmentshader");
        Texture = loadDDS("ExampleBillboard.DDS");
        if (!cubeProgramID || !Texture) return false;
        MatrixID = glGetUniformLocation(cubeProgramID, "MVP");
        // Lesson 4's cube with random vertex colours from --seed.
        GLfloat g_color_buffer_data[12 * 3 * 3];
        std::mt19937 rng(app.seed());
        for (GLfloat& c : g_color_buffer_data) c = float(rng() >> 8) * (1.0f / 16777216.0f);
        vertexbuffer = makeBuffer(sizeof(ogl::cube::g_vertex_buffer_data), ogl::cube::g_vertex_buffer_data, GL_STATIC_DRAW);
        colorbuffer = makeBuffer(sizeof(g_color_buffer_data), g_color_buffer_data, GL_STATIC_DRAW);
        billboard_vertex_buffer = makeBuffer(sizeof(g_vertex_buffer_data), g_vertex_buffer_data, GL_STATIC_DRAW);
        return true;
    }

    // The shader's code path for the solution, compiled in (see Billboard.vertexshader).
    bool pickShader(const std::string& solution) {
        mode = solution == "fixed" ? 1 : solution == "2d" ? 2 : 0;
        programID = billboardShaders.get({{"BILLBOARD_MODE", mode}});
        if (!programID) return false;
        CameraRight_worldspace_ID = glGetUniformLocation(programID, "CameraRight_worldspace");
        CameraUp_worldspace_ID = glGetUniformLocation(programID, "CameraUp_worldspace");
        ViewProjMatrixID = glGetUniformLocation(programID, "VP");
        BillboardPosID = glGetUniformLocation(programID, "BillboardPos");
        BillboardSizeID = glGetUniformLocation(programID, "BillboardSize");
        LifeLevelID = glGetUniformLocation(programID, "LifeLevel");
        TextureID = glGetUniformLocation(programID, "myTextureSampler");
        return true;
    }

    void draw(ogl::App& app) {
        const std::string solution = app.knob("billboard");
        auto pass = app.pass("scene");
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        computeMatricesFromInputs();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::mat4 ViewProjectionMatrix = getProjectionMatrix() * ViewMatrix;

        // The cube, scaled down to 0.4 m.
        glm::mat4 MVP = ViewProjectionMatrix * glm::scale(glm::mat4(1.0f), glm::vec3(0.2f));
        glUseProgram(cubeProgramID);
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, colorbuffer);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glDrawArrays(GL_TRIANGLES, 0, 12 * 3);
        glDisableVertexAttribArray(1);

        // The health bar: 1m*12cm, matching its texture's 256*32, above the cube.
        glm::vec3 BillboardPos(0.0f, 0.5f, 0.0f);
        glm::vec2 BillboardSize(1.0f, 0.125f);
        // The camera's right and up in world space: the view matrix's first two rows.
        glm::vec3 CameraRight_worldspace(ViewMatrix[0][0], ViewMatrix[1][0], ViewMatrix[2][0]);
        glm::vec3 CameraUp_worldspace(ViewMatrix[0][1], ViewMatrix[1][1], ViewMatrix[2][1]);
        if (solution == "vertical") {  // solution 4: turn about the world's Y axis only
            CameraRight_worldspace =
                ogl::verticalBillboardRight(BillboardPos, ogl::controls().position, CameraRight_worldspace);
            CameraUp_worldspace = glm::vec3(0.0f, 1.0f, 0.0f);
        } else if (solution == "2d" || solution == "fixed") {
            // Screen-space solutions: nothing to draw for a centre behind the camera. The text
            // divides by w, then tests z < 0, which lets points behind the camera through.
            glm::vec2 ndc;
            if (!ogl::billboardScreenPosition(ViewProjectionMatrix, BillboardPos, ndc)) return;
            // A constant size in pixels: half the texture's 256x32.
            BillboardSize = glm::vec2(2.0f * 128.0f / float(app.width()), 2.0f * 16.0f / float(app.height()));
            if (mode == 2) BillboardPos = glm::vec3(ndc, 0.0f);
        }
        float LifeLevel = float(std::sin(app.time()) * 0.1 + 0.7);

        // Blending for the bar only: the cube's shader writes no alpha (a vec3 colour).
        glEnable(GL_BLEND);
        if (mode == 2) glDisable(GL_DEPTH_TEST);  // solution 1 is always on top
        glUseProgram(programID);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);
        glUniform3fv(CameraRight_worldspace_ID, 1, &CameraRight_worldspace[0]);
        glUniform3fv(CameraUp_worldspace_ID, 1, &CameraUp_worldspace[0]);
        glUniform3fv(BillboardPosID, 1, &BillboardPos[0]);
        glUniform2fv(BillboardSizeID, 1, &BillboardSize[0]);
        glUniform1f(LifeLevelID, LifeLevel);
        glUniformMatrix4fv(ViewProjMatrixID, 1, GL_FALSE, &ViewProjectionMatrix[0][0]);
        glBindBuffer(GL_ARRAY_BUFFER, billboard_vertex_buffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glDisableVertexAttribArray(0);
        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
    }

    void destroy() {
        for (GLuint buffer : {vertexbuffer, colorbuffer, billboard_vertex_buffer}) glDeleteBuffers(1, &buffer);
        billboardShaders.deleteAll();
        glDeleteProgram(cubeProgramID);
        glDeleteTextures(1, &Texture);
    }
};

// Going further (--scene yard): a floor slab and two boxes around the fountain, drawn with the
// cube's shader, each face's colour lit once on the CPU by a fixed sun. The same boxes are what
// the particles bounce off with --collide planes.
static const std::vector<ogl::ParticleCollider> kYardBoxes = {
    {{-12.0f, -3.5f, -32.0f}, {12.0f, -3.0f, -8.0f}},  // the floor, its top 3 m below the emitter
    {{2.0f, -3.0f, -19.0f}, {4.0f, -1.0f, -17.0f}},     // a box in front of the fountain, right
    {{-5.0f, -3.0f, -24.0f}, {-3.0f, 0.0f, -22.0f}},    // a taller one behind it, left
};

struct Yard {
    // Its own vertex array: its attributes 0 and 1 are not the particles' (per-instance) ones.
    GLuint VertexArrayID = 0, programID = 0, vertexbuffer = 0, colorbuffer = 0, MatrixID = 0;
    GLsizei vertexCount = 0;

    bool make() {
        programID = LoadShaders("TransformVertexShader.vertexshader", "ColorFragmentShader.fragmentshader");
        if (!programID) return false;
        MatrixID = glGetUniformLocation(programID, "MVP");
        std::vector<glm::vec3> positions, colors;
        const glm::vec3 sun = glm::normalize(glm::vec3(0.3f, 1.0f, 0.5f));
        for (size_t b = 0; b < kYardBoxes.size(); ++b) {
            const ogl::ParticleCollider& box = kYardBoxes[b];
            const glm::vec3 base = b == 0 ? glm::vec3(0.35f, 0.45f, 0.3f) : glm::vec3(0.6f, 0.45f, 0.3f);
            // The cube's 36 corners (counter-clockwise from outside) scaled onto the box.
            for (int t = 0; t < 12; ++t) {
                glm::vec3 tri[3];
                for (int c = 0; c < 3; ++c) {
                    const GLfloat* v = &ogl::cube::g_vertex_buffer_data[9 * t + 3 * c];
                    tri[c] = box.min + (glm::vec3(v[0], v[1], v[2]) + 1.0f) * 0.5f * (box.max - box.min);
                }
                glm::vec3 n = glm::normalize(glm::cross(tri[1] - tri[0], tri[2] - tri[0]));
                glm::vec3 color = base * (0.45f + 0.55f * std::max(glm::dot(n, sun), 0.0f));
                for (const glm::vec3& v : tri) positions.push_back(v), colors.push_back(color);
            }
        }
        vertexCount = GLsizei(positions.size());
        vertexbuffer = makeBuffer(GLsizeiptr(positions.size() * sizeof(glm::vec3)), positions.data(), GL_STATIC_DRAW);
        colorbuffer = makeBuffer(GLsizeiptr(colors.size() * sizeof(glm::vec3)), colors.data(), GL_STATIC_DRAW);
        GLint lessonVertexArray = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &lessonVertexArray);
        glGenVertexArrays(1, &VertexArrayID);
        glBindVertexArray(VertexArrayID);
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, vertexbuffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, colorbuffer);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glBindVertexArray(GLuint(lessonVertexArray));
        return true;
    }

    // Opaque, before the particles: its depth hides the particles behind it.
    void draw(const glm::mat4& ViewProjectionMatrix) {
        GLint lessonVertexArray = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &lessonVertexArray);
        glBindVertexArray(VertexArrayID);
        glUseProgram(programID);
        glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &ViewProjectionMatrix[0][0]);
        glDrawArrays(GL_TRIANGLES, 0, vertexCount);
        glBindVertexArray(GLuint(lessonVertexArray));
    }

    void destroy() {
        glDeleteVertexArrays(1, &VertexArrayID);
        for (GLuint buffer : {vertexbuffer, colorbuffer}) glDeleteBuffers(1, &buffer);
        glDeleteProgram(programID);
        *this = Yard();
    }
};

// The tight particle (--particle-mesh tight): particle.mesh's polygons, one for each of the
// texture's finest mip levels, each checked against the texels with alpha of its level and the
// finer ones (read back), so what they leave out is transparent: the picture is the quad's. The
// shader picks a particle's polygon by the coarsest level its size on screen reads; coarser than
// the last, or under 24 pixels tall, the quad. Each corner goes in the fan with the quad's corner
// of its quadrant, which the shader takes there (a fan with zero-area triangles). 0 corners:
// quads, and why on stderr.
struct TightParticle {
    GLsizei cornerCount = 0;
    GLint levels = 0, textureMaxLevel = 0;
    std::vector<GLfloat> corners;  // levels x cornerCount corners, x y about the quad's centre
    GLuint quadCorners = 0;        // the fan's attribute 0: each corner's quad corner

    static constexpr int kMaxLevels = 8;  // TightCorners[] in Particle.vertexshader holds 8 x 8

    void make(GLuint Texture) {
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
    void destroy() {
        glDeleteBuffers(1, &quadCorners);
        *this = TightParticle();
    }
};

// The quad's 4 corners, a triangle strip, for the particle shader.
static const GLfloat g_particle_quad_data[] = {
    -0.5f, -0.5f, 0.5f, -0.5f, -0.5f, 0.5f, 0.5f, 0.5f,
};

// The second half: the fountain.
struct Particles {
    // The text's one container; --systems N --container separate: one a fountain.
    std::vector<std::unique_ptr<ogl::ParticleSystem>> ParticlesContainers;
    ogl::GpuParticleSystem gpuContainer;  // --sim gpu: the container on the GPU instead
    // The shaders compiled with or without the atlas's frames (ANIMATE, see Particle.vertexshader);
    // Texture is the one drawn: particle.DDS, or with --animate on particle_atlas.DDS.
    ogl::ShaderVariants particleShaders{"Particle.vertexshader", "Particle.fragmentshader"};
    GLuint programID = 0, Texture = 0, particleTexture = 0, atlasTexture = 0;
    GLuint billboard_vertex_buffer = 0, particles_position_buffer = 0, particles_color_buffer = 0;
    GLuint particles_age_buffer = 0;  // --animate on: one age a particle
    TightParticle tightParticle;  // --particle-mesh tight (its corners 0: the quad is drawn)
    Yard yard;                 // --scene yard, made when first asked for
    SceneDepth sceneDepth;     // --soft on in the yard: the yard's depth in a texture
    GLuint CameraRight_worldspace_ID, CameraUp_worldspace_ID, ViewProjMatrixID, TextureID, ViewportHeightID;

    // --systems: N fountains side by side and one behind the other, so that their clouds overlap,
    // each tinted (the systems differ by colour: they share the one particle texture); sharing one
    // container (its sources taken in turn) or one each, each with 1/N of the size and the rate.
    static std::vector<ogl::ParticleSource> systemSources(ogl::App& app) {
        static const glm::vec3 tints[4] = {{1.0f, 0.55f, 0.45f}, {0.45f, 0.65f, 1.0f}, {0.55f, 1.0f, 0.5f},
                                           {1.0f, 0.9f, 0.4f}};
        const int systems = int(app.knobNumber("systems"));
        std::vector<ogl::ParticleSource> sources;
        for (int i = 0; i < systems && systems > 1; ++i)
            sources.push_back({ogl::kParticleEmitter + glm::vec3(2.0f * (float(i) - float(systems - 1) / 2), 0.0f,
                                                                 -2.5f * float(i)),
                               tints[i]});
        return sources;
    }

    void makeContainers(ogl::App& app) {
        const int systems = int(app.knobNumber("systems"));
        const bool separate = systems > 1 && app.knob("container") == "separate";
        std::vector<ogl::ParticleSource> sources = systemSources(app);
        ParticlesContainers.clear();
        for (int i = 0; i < (separate ? systems : 1); ++i) {
            ogl::ParticleSettings settings;
            settings.maxParticles = std::max(1, int(app.knobNumber("max-particles")) / (separate ? systems : 1));
            settings.rate = app.knobNumber("rate") / (separate ? systems : 1);
            settings.gravity = float(app.knobNumber("gravity"));
            settings.seed = app.seed() + uint32_t(i);
            if (separate) settings.sources = {sources[size_t(i)]};
            else settings.sources = sources;
            ParticlesContainers.push_back(std::make_unique<ogl::ParticleSystem>(settings));
        }
    }

    bool make(ogl::App& app) {
        makeContainers(app);

        Texture = particleTexture = loadDDS("particle.DDS");
        if (!Texture) return false;

        // The quad, shared by every instance; then one x,y,z,size and one r,g,b,a per particle,
        // streamed every frame (sized there: --max-particles may change).
        billboard_vertex_buffer = makeBuffer(sizeof(g_particle_quad_data), g_particle_quad_data, GL_STATIC_DRAW);
        particles_position_buffer = makeBuffer(0, NULL, GL_STREAM_DRAW);
        particles_color_buffer = makeBuffer(0, NULL, GL_STREAM_DRAW);
        particles_age_buffer = makeBuffer(0, NULL, GL_STREAM_DRAW);

        tightParticle.make(particleTexture);

        // The attributes, once: the VAO keeps them, and orphaning keeps the buffers' names
        // (attribute 0, the corners, is set where --particle-mesh picks them).
        glEnableVertexAttribArray(0);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ARRAY_BUFFER, particles_position_buffer);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, (void*)0);  // x + y + z + size => 4
        glEnableVertexAttribArray(2);
        glBindBuffer(GL_ARRAY_BUFFER, particles_color_buffer);
        // normalized: the unsigned char[4] arrives in the shader as a vec4 in 0..1
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, (void*)0);
        glVertexAttribDivisor(0, 0);  // particles vertices : always reuse the same 4 vertices -> 0
        glVertexAttribDivisor(1, 1);  // positions : one per quad (its center) -> 1
        glVertexAttribDivisor(2, 1);  // color : one per quad -> 1
        glBindBuffer(GL_ARRAY_BUFFER, particles_age_buffer);
        glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, (void*)0);  // enabled with --animate on
        glVertexAttribDivisor(3, 1);
        return true;
    }

    // --animate: the program and texture for it (the atlas loaded when first asked for), with the
    // texture filter of --texture-filter, and the age attribute on only when it is read; --soft:
    // the program that fades by the scene's depth.
    bool pickProgram(ogl::App& app, bool animate, bool soft) {
        if (animate && !atlasTexture && !(atlasTexture = loadDDS("particle_atlas.DDS"))) return false;
        Texture = animate ? atlasTexture : particleTexture;
        if (!ogl::setTextureFilter(app, Texture)) return false;
        programID = particleShaders.get({{"ANIMATE", animate}, {"SOFT", soft}});
        if (!programID) return false;
        CameraRight_worldspace_ID = glGetUniformLocation(programID, "CameraRight_worldspace");
        CameraUp_worldspace_ID = glGetUniformLocation(programID, "CameraUp_worldspace");
        ViewProjMatrixID = glGetUniformLocation(programID, "VP");
        TextureID = glGetUniformLocation(programID, "myTextureSampler");
        ViewportHeightID = glGetUniformLocation(programID, "ViewportHeight");
        if (animate) glEnableVertexAttribArray(3);
        else glDisableVertexAttribArray(3);
        return true;
    }

    // --sim gpu: the container on the GPU, every system in it (their sources taken in turn).
    bool makeGpuContainer(ogl::App& app) {
        ParticlesContainers.clear();
        ogl::ParticleSettings settings;
        settings.maxParticles = int(app.knobNumber("max-particles"));
        settings.rate = app.knobNumber("rate");
        settings.gravity = float(app.knobNumber("gravity"));
        settings.seed = app.seed();
        settings.sources = systemSources(app);
        std::string error = gpuContainer.make(settings, "ParticleSimulation.vertexshader");
        if (!error.empty()) app.fail(error);
        return error.empty();
    }

    bool draw(ogl::App& app) {  // false: it could not (said why)
        const bool gpuSim = app.knob("sim") == "gpu";
        if (gpuSim && app.changed({"sim", "systems", "max-particles", "variant"})) {
            if (!makeGpuContainer(app)) return false;
        } else if (!gpuSim && app.changed("sim") && !app.changed("variant")) {
            gpuContainer.destroy();
            makeContainers(app);
        } else if (!gpuSim && app.changed({"systems", "container"}) && !app.changed("variant")) {
            makeContainers(app);
        }
        // The cheap knobs, each frame; a new size keeps the particles alive.
        const int containers = int(ParticlesContainers.size());
        int MaxParticles = 0, ParticlesCount = 0;
        for (auto& container : ParticlesContainers) {
            if (app.changed("max-particles")) container->resize(std::max(1, int(app.knobNumber("max-particles")) / containers));
            container->setRate(app.knobNumber("rate") / containers);
            container->setGravity(float(app.knobNumber("gravity")));
            MaxParticles += container->MaxParticles();
        }
        ogl::ParticleSort sort = ogl::ParticleSort::Fast;
        ogl::parseParticleSort(app.knob("sort"), sort);  // the knob allows only the three names
        const bool animate = app.knob("animate") == "on";
        const bool inYard = app.knob("scene") == "yard";
        const bool soft = inYard && app.knob("soft") == "on";  // the fountain alone meets nothing
        const bool depthCollide = inYard && app.knob("collide") == "depth";
        // The corners: the quad (GL_TRIANGLE_STRIP of 4), or the tight polygon (a fan): fewer
        // fragments for the same picture, which pays where they are the cost (large particles).
        // (The atlas's frames are not particle.DDS: the mesh was made for that, so animated
        // particles are quads.)
        const bool tight = !animate && app.knob("particle-mesh") == "tight" && tightParticle.cornerCount > 0;
        if (app.changed({"variant", "animate", "soft", "scene", "sim"}) && !pickProgram(app, animate, soft)) {
            app.fail("cannot set up --animate " + app.knob("animate") + " --soft " + app.knob("soft"));
            return false;
        }

        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        double delta = app.deltaTime();
        computeMatricesFromInputs();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::vec3 CameraPosition(glm::inverse(ViewMatrix)[3]);  // the text uses it without defining it
        glm::mat4 ViewProjectionMatrix = getProjectionMatrix() * ViewMatrix;
        if (inYard) {
            if (!yard.programID && !yard.make()) {
                app.fail("cannot build the yard's shader program");
                return false;
            }
            auto pass = app.pass("yard");
            yard.draw(ViewProjectionMatrix);
        }
        if (soft || depthCollide) {  // the yard's depth again, into a texture the particles read
            auto pass = app.pass("particles.scene_depth");
            std::string error = sceneDepth.ensure(app.width(), app.height());
            if (!error.empty()) {
                app.fail(error);
                return false;
            }
            glBindFramebuffer(GL_FRAMEBUFFER, sceneDepth.framebuffer);
            glViewport(0, 0, app.width(), app.height());
            glClear(GL_DEPTH_BUFFER_BIT);
            yard.draw(ViewProjectionMatrix);
            glBindFramebuffer(GL_FRAMEBUFFER, app.screenFramebuffer());
        }

        if (gpuSim) return drawSimulatedOnGpu(app, ViewMatrix, ViewProjectionMatrix, delta, inYard, soft, depthCollide, tight);

        // Nothing alive and nothing to spawn: no particle work at all.
        bool idle = true;
        for (auto& container : ParticlesContainers) idle = idle && container->ParticlesCount() == 0 && container->rate() == 0;
        if (idle) return true;
        {
            auto pass = app.pass("particles.sim");
            for (auto& container : ParticlesContainers) container->simulate(delta, CameraPosition);
        }
        // Only the yard has something to hit: the fountain's scene runs no collision pass at all.
        if (inYard && app.knob("collide") == "planes") {
            auto pass = app.pass("particles.collide");
            for (auto& container : ParticlesContainers)
                container->collide(delta, kYardBoxes, float(app.knobNumber("restitution")));
        } else if (depthCollide) {  // the depths read back, each particle tested against them
            auto pass = app.pass("particles.collide");
            ogl::ParticleSystem::SceneDepths scene{sceneDepth.read().data(), sceneDepth.width, sceneDepth.height,
                                                   ViewProjectionMatrix};
            for (auto& container : ParticlesContainers)
                container->collideWithDepths(delta, scene, float(app.knobNumber("restitution")));
        }
        for (auto& container : ParticlesContainers) ParticlesCount += container->ParticlesCount();
        if (app.showsValues()) {  // the overlay's read-outs (and --stats's, which the knob walks check)
            app.showValue("particles", std::to_string(ParticlesCount) + " of " + std::to_string(MaxParticles));
            if (inYard && app.knob("collide") != "none") {
                int inside = 0;
                for (auto& container : ParticlesContainers) inside += container->countInside(kYardBoxes);
                app.showValue("inside a box", std::to_string(inside));
            }
        }
        if (ParticlesCount == 0) return true;
        if (sort != ogl::ParticleSort::None) {  // far to near, before the upload: this frame's order
            // Each container alone: with one a system, a far particle of a system drawn later
            // still covers a near one drawn earlier (the text's warning).
            auto pass = app.pass("particles.sort");
            for (auto& container : ParticlesContainers) container->sort(sort);
        }
        {
            auto pass = app.pass("particles.upload");
            // Buffer orphaning: a fresh store each frame, so the driver need not wait for the GPU
            // to finish drawing the last one (http://www.opengl.org/wiki/Buffer_Object_Streaming).
            glBindBuffer(GL_ARRAY_BUFFER, particles_position_buffer);
            glBufferData(GL_ARRAY_BUFFER, MaxParticles * 4 * sizeof(GLfloat), NULL, GL_STREAM_DRAW);
            glBindBuffer(GL_ARRAY_BUFFER, particles_color_buffer);
            glBufferData(GL_ARRAY_BUFFER, MaxParticles * 4 * sizeof(GLubyte), NULL, GL_STREAM_DRAW);
            if (animate) {
                glBindBuffer(GL_ARRAY_BUFFER, particles_age_buffer);
                glBufferData(GL_ARRAY_BUFFER, MaxParticles * sizeof(GLfloat), NULL, GL_STREAM_DRAW);
            }
            // The containers one after another (one, but for --container separate).
            GLintptr first = 0;
            for (auto& c : ParticlesContainers) {
                ogl::ParticleSystem& container = *c;
                const GLsizeiptr n = container.ParticlesCount();
                container.fillBuffers(animate);  // the ages too, where the atlas's frames are picked by them
                glBindBuffer(GL_ARRAY_BUFFER, particles_position_buffer);
                glBufferSubData(GL_ARRAY_BUFFER, first * 4 * GLintptr(sizeof(GLfloat)), n * sizeof(GLfloat) * 4,
                                container.g_particule_position_size_data());
                glBindBuffer(GL_ARRAY_BUFFER, particles_color_buffer);
                glBufferSubData(GL_ARRAY_BUFFER, first * 4 * GLintptr(sizeof(GLubyte)), n * sizeof(GLubyte) * 4,
                                container.g_particule_color_data());
                if (animate) {
                    glBindBuffer(GL_ARRAY_BUFFER, particles_age_buffer);
                    glBufferSubData(GL_ARRAY_BUFFER, first * GLintptr(sizeof(GLfloat)), n * sizeof(GLfloat),
                                    container.g_particule_age_data());
                }
                first += n;
            }
        }
        auto pass = app.fragmentCountingPass("particles.draw");  // its fragments are its cost
        glEnable(GL_BLEND);
        // The text's fountain has nothing opaque in front of it, so every depth test would pass:
        // none is made (llvmpipe pays for it on every fragment: 6 % of this frame); the yard's
        // boxes hide what is behind them, so there it is. With depth writes off, a particle never
        // hides the ones drawn after it (with --sort none too).
        if (!inYard) glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        useProgram(app, ViewMatrix, ViewProjectionMatrix, soft, tight);
        glUniform2f(glGetUniformLocation(programID, "AgeFromAttribute"), 1.0f, 0.0f);  // the ages themselves
        // ParticlesCount instances of the 4-vertex strip: like that many glDrawArrays, but faster.
        // With one container a system, one draw each, its instances where its upload put them.
        GLintptr first = 0;
        for (auto& container : ParticlesContainers) {
            const GLsizei n = container->ParticlesCount();
            if (containers > 1) {
                glBindBuffer(GL_ARRAY_BUFFER, particles_position_buffer);
                glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, (void*)(first * 4 * GLintptr(sizeof(GLfloat))));
                glBindBuffer(GL_ARRAY_BUFFER, particles_color_buffer);
                glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, (void*)(first * 4 * GLintptr(sizeof(GLubyte))));
                glBindBuffer(GL_ARRAY_BUFFER, particles_age_buffer);
                glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, (void*)(first * GLintptr(sizeof(GLfloat))));
            }
            if (n > 0 && tight) glDrawArraysInstanced(GL_TRIANGLE_FAN, 0, tightParticle.cornerCount, n);
            else if (n > 0) glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, n);
            first += n;
        }
        glDepthMask(GL_TRUE);  // glClear writes depth only through the mask
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        return true;
    }

    // The particle program with this frame's camera (the yard's depth, --soft), and its corners:
    // the quad's, or the tight particle's.
    void useProgram(ogl::App& app, const glm::mat4& ViewMatrix, const glm::mat4& ViewProjectionMatrix, bool soft,
                    bool tight) {
        glBindBuffer(GL_ARRAY_BUFFER, tight ? tightParticle.quadCorners : billboard_vertex_buffer);
        glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glUseProgram(programID);
        glUniform1i(glGetUniformLocation(programID, "TightLevels"), tight ? tightParticle.levels : 0);
        if (tight) {
            glUniform1i(glGetUniformLocation(programID, "TightCornerCount"), tightParticle.cornerCount);
            glUniform1i(glGetUniformLocation(programID, "TextureMaxLevel"), tightParticle.textureMaxLevel);
            glUniform2fv(glGetUniformLocation(programID, "TightCorners"), GLsizei(tightParticle.corners.size() / 2),
                         tightParticle.corners.data());
        }
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);
        glUniform3f(CameraRight_worldspace_ID, ViewMatrix[0][0], ViewMatrix[1][0], ViewMatrix[2][0]);
        glUniform3f(CameraUp_worldspace_ID, ViewMatrix[0][1], ViewMatrix[1][1], ViewMatrix[2][1]);
        glUniformMatrix4fv(ViewProjMatrixID, 1, GL_FALSE, &ViewProjectionMatrix[0][0]);
        glUniform1f(ViewportHeightID, float(app.height()));
        if (soft) {
            glActiveTexture(GL_TEXTURE1);
            glBindTexture(GL_TEXTURE_2D, sceneDepth.depthTexture);
            glActiveTexture(GL_TEXTURE0);
            glUniform1i(glGetUniformLocation(programID, "sceneDepth"), 1);
            glUniform2f(glGetUniformLocation(programID, "NearFar"), 0.1f, ogl::controls().farPlane);
            glUniform1f(glGetUniformLocation(programID, "SoftDistance"), float(app.knobNumber("soft-distance")));
        }
    }

    // --sim gpu: the CPU spawns into the GPU's ring, one transform feedback pass steps it, and the
    // live runs are drawn straight from the buffer the pass wrote, never read back. Blending is
    // additive (GL_ONE): a sum does not depend on the order, so nothing needs sorting; what it
    // costs in accuracy against the sorted CPU fountain is measured (README). Collisions here are
    // off the yard's boxes (--collide planes) or the depths the camera sees (--collide depth), in
    // the same transform feedback pass.
    bool drawSimulatedOnGpu(ogl::App& app, const glm::mat4& ViewMatrix, const glm::mat4& ViewProjectionMatrix,
                            double delta, bool inYard, bool soft, bool depthCollide, bool tight) {
        gpuContainer.setRate(app.knobNumber("rate"));
        gpuContainer.setGravity(float(app.knobNumber("gravity")));
        if (gpuContainer.ParticlesCount() == 0 && app.knobNumber("rate") == 0) return true;
        {
            auto pass = app.pass("particles.sim_gpu");
            ogl::GpuParticleSystem::DepthCollision collision;
            collision.depthTexture = sceneDepth.depthTexture;
            collision.viewProjection = ViewProjectionMatrix;
            collision.restitution = float(app.knobNumber("restitution"));
            ogl::GpuParticleSystem::PlaneCollision planes{&kYardBoxes, collision.restitution};
            const bool planeCollide = inYard && app.knob("collide") == "planes";
            std::string error = gpuContainer.simulate(delta, depthCollide ? &collision : nullptr, planeCollide ? &planes : nullptr);
            if (!error.empty()) {
                app.fail(error);
                return false;
            }
        }
        if (gpuContainer.ParticlesCount() == 0) return true;
        auto pass = app.fragmentCountingPass("particles.draw");
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE);
        if (!inYard) glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        useProgram(app, ViewMatrix, ViewProjectionMatrix, soft, tight);
        // --animate: the age from each slot's remaining life, which the state holds after x y z size
        // and the speed: age = 1 - life / kParticleLife.
        glUniform2f(glGetUniformLocation(programID, "AgeFromAttribute"), -1.0f / ogl::kParticleLife, 1.0f);
        for (ogl::GpuParticleSystem::Run run : gpuContainer.liveRuns()) {
            glBindBuffer(GL_ARRAY_BUFFER, gpuContainer.stateBuffer());
            glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, ogl::GpuParticleSystem::kStride,
                                  (void*)(GLintptr(run.first) * ogl::GpuParticleSystem::kStride));
            glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, ogl::GpuParticleSystem::kStride,
                                  (void*)(GLintptr(run.first) * ogl::GpuParticleSystem::kStride + 7 * GLintptr(sizeof(GLfloat))));
            glBindBuffer(GL_ARRAY_BUFFER, gpuContainer.colorBuffer());
            glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, (void*)(GLintptr(run.first) * 4));
            if (tight) glDrawArraysInstanced(GL_TRIANGLE_FAN, 0, tightParticle.cornerCount, run.count);
            else glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, run.count);
        }
        // The CPU path's pointers back (its buffers, from their start) and its blending.
        glBindBuffer(GL_ARRAY_BUFFER, particles_position_buffer);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glBindBuffer(GL_ARRAY_BUFFER, particles_color_buffer);
        glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, (void*)0);
        glBindBuffer(GL_ARRAY_BUFFER, particles_age_buffer);
        glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_TRUE);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        return true;
    }

    void destroy() {
        gpuContainer.destroy();
        for (int attribute : {0, 1, 2, 3}) {
            glVertexAttribDivisor(GLuint(attribute), 0);
            glDisableVertexAttribArray(GLuint(attribute));
        }
        for (GLuint buffer : {billboard_vertex_buffer, particles_position_buffer, particles_color_buffer, particles_age_buffer})
            glDeleteBuffers(1, &buffer);
        tightParticle.destroy();
        particleShaders.deleteAll();
        for (GLuint texture : {particleTexture, atlasTexture}) glDeleteTextures(1, &texture);
        yard.destroy();
        sceneDepth.destroy();
        ParticlesContainers.clear();
    }
};

int main(int argc, char** argv) {
    ogl::App app(argc, argv, "Tutorial 18 - Billboards and particles",
                 {ogl::Knob::choice("variant", "particles", "a health-bar billboard, or the particle fountain",
                                    {"billboards", "particles"}),
                  ogl::Knob::choice("billboard", "3d",
                                    "billboards: 2d (screen position from the CPU), 3d (faces the camera), "
                                    "fixed (constant pixel size), vertical (turns about Y only)",
                                    {"2d", "3d", "fixed", "vertical"}),
                  ogl::Knob::integer("max-particles", 100000, "particles: container size", 1, 10000000),
                  ogl::Knob::number("rate", 10000, "particles: new ones a second, at most 16 ms worth a frame", 0, 1e7),
                  ogl::Knob::number("gravity", -9.81, "particles: g along y (they fall with g/2)", -1e3, 1e3),
                  ogl::Knob::choice("sort", "fast", "particles: far-to-near sort: std::sort, radix sort, or none",
                                    {"std", "fast", "none"}),
                  ogl::Knob::choice("particle-mesh", "tight",
                                    "particles: the text's quad, or the tight polygon of particle.mesh around the "
                                    "texture's visible texels, for particles 24 pixels tall or more (fewer "
                                    "fragments, the same picture)",
                                    {"quad", "tight"}),
                  ogl::Knob::choice("animate", "off",
                                    "particles: on picks each particle's frame of particle_atlas.DDS (4x4 frames of "
                                    "a puff that swells and fades) by its age",
                                    {"off", "on"}),
                  ogl::Knob::choice("scene", "fountain",
                                    "particles: the text's fountain alone, or in a yard (a floor and two boxes)",
                                    {"fountain", "yard"}),
                  ogl::Knob::choice("collide", "none",
                                    "particles in the yard: none; planes (they bounce off the floor's and the "
                                    "boxes' faces); depth (off the depths the camera sees, read back to the CPU "
                                    "with --sim cpu)",
                                    {"none", "planes", "depth"}),
                  ogl::Knob::number("restitution", 0.5, "particles: the speed across a face kept at a bounce", 0, 1),
                  ogl::Knob::integer("systems", 1, "particles: that many fountains, tinted, side by side and one "
                                                   "behind the other (2..4)",
                                     1, 4),
                  ogl::Knob::choice("container", "shared",
                                    "particles with --systems: one container for all, sorted together; or separate, "
                                    "one each, sorted alone and drawn one system after another (where their clouds "
                                    "overlap, a far particle drawn later covers a near one)",
                                    {"shared", "separate"}),
                  ogl::Knob::choice("sim", "cpu",
                                    "particles: cpu (the text's), or gpu: transform feedback steps them between two "
                                    "buffers, spawning stays on the CPU; drawn unsorted with additive blending "
                                    "(so --sort is not used there; --systems share the one container)",
                                    {"cpu", "gpu"}),
                  ogl::Knob::choice("soft", "off",
                                    "particles in the yard: on fades each one out where it comes within "
                                    "--soft-distance of the floor or a box behind it (no hard line where it cuts in)",
                                    {"off", "on"}),
                  ogl::Knob::number("soft-distance", 0.5, "particles: --soft's fade, in metres", 0.01, 10),
                  ogl::cameraKnob(), ogl::textureFilterKnob()});
    if (!app.ok()) return app.exitCode();

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);  // enabled only where something is translucent
    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    // One half of the lesson at a time; --variant switches between them while it runs.
    Billboards billboards;
    Particles particles;
    while (app.frame()) {
        const bool billboard = app.knob("variant") == "billboards";
        if (app.changed("variant")) {
            billboards.destroy();
            particles.destroy();
            billboards = Billboards();
            particles = Particles();
            if (!(billboard ? billboards.make(app) : particles.make(app))) {
                app.fail("cannot make the " + app.knob("variant"));
                break;
            }
        }
        if (billboard && app.changed({"variant", "billboard"}) && !billboards.pickShader(app.knob("billboard"))) {
            app.fail("cannot build the billboard's shader program");
            break;
        }
        GLuint texture = billboard ? billboards.Texture : particles.Texture;
        if (app.changed({"variant", "texture-filter"}) && !ogl::setTextureFilter(app, texture)) break;
        if (billboard) billboards.draw(app);
        else if (!particles.draw(app)) break;
    }
    billboards.destroy();
    particles.destroy();

    glDeleteVertexArrays(1, &VertexArrayID);
    return app.exitCode();
}
