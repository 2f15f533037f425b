// Tutorial 18: billboards and particles. `--variant billboards`: lesson 4's cube with a health bar
// above it, in the text's four ways (--billboard). `--variant particles` (the default): a fountain
// of instanced, sorted, blended particles; the container is in tutorial18_particles/particles. Going
// further, each in its own file behind a few calls: --particle-mesh tight (tight_particle),
// --animate on (particle_atlas), --systems N (particle_systems), --scene yard and --collide (yard),
// --soft on (soft_particles), --sim gpu (gpu_simulation, on particles_gpu).
#include <GL/glew.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "billboard.hpp"
#include "colored_mesh.hpp"
#include "common/controls.hpp"
#include "common/framework/app.hpp"
#include "common/framework/cube.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"
#include "gpu_simulation.hpp"
#include "make_buffer.hpp"
#include "particle_atlas.hpp"
#include "particle_systems.hpp"
#include "particles.hpp"
#include "soft_particles.hpp"
#include "tight_particle.hpp"
#include "yard.hpp"

// The 4 corners of a billboard or particle, drawn as a GL_TRIANGLE_STRIP (the text's prose says
// 6 vertices and two triangles; its data and draw call use these 4).
static const GLfloat g_vertex_buffer_data[] = {
    -0.5f, -0.5f, 0.0f,  0.5f, -0.5f, 0.0f,  -0.5f, 0.5f, 0.0f,  0.5f, 0.5f, 0.0f,
};

// The first half of the lesson: the health bar. Made when --variant billboards starts, one frame
// drawn by draw(), deleted when the variant changes or the lesson ends.
struct Billboards {
    ogl::ShaderVariants billboardShaders{"Billboard.vertexshader", "Billboard.fragmentshader"};
    ColoredMesh cube;  // lesson 4's
    GLuint programID = 0, Texture = 0, billboard_vertex_buffer = 0;
    GLuint CameraRight_worldspace_ID, CameraUp_worldspace_ID, ViewProjMatrixID, BillboardPosID, BillboardSizeID,
        LifeLevelID, TextureID;
    int mode = 0;

    bool make(ogl::App& app) {
        // Lesson 4's cube with random vertex colours from --seed.
        GLfloat g_color_buffer_data[12 * 3 * 3];
        std::mt19937 rng(app.seed());
        for (GLfloat& c : g_color_buffer_data) c = float(rng() >> 8) * (1.0f / 16777216.0f);
        const bool cubeMade = cube.make(ogl::cube::g_vertex_buffer_data, g_color_buffer_data, 12 * 3);
        Texture = loadDDS("ExampleBillboard.DDS");
        if (!cubeMade || !Texture) return false;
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
        cube.draw(ViewProjectionMatrix * glm::scale(glm::mat4(1.0f), glm::vec3(0.2f)));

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
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, billboard_vertex_buffer);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        glDisableVertexAttribArray(0);
        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
    }

    void destroy() {
        cube.destroy();
        glDeleteBuffers(1, &billboard_vertex_buffer);
        billboardShaders.deleteAll();
        glDeleteTextures(1, &Texture);
    }
};

// The second half: the fountain. The text's Particle (life, cameradistance), ParticlesContainer,
// FindUnusedParticle, simulation loop and SortParticles are ogl::ParticleSystem's (particles.cpp).
struct Particles {
    ParticleContainers ParticlesContainers;  // the text's one; --systems: particle_systems.hpp
    ogl::ShaderVariants particleShaders{"Particle.vertexshader", "Particle.fragmentshader"};  // ANIMATE, SOFT
    GLuint programID = 0, Texture = 0, particleTexture = 0;  // Texture: particle.DDS or --animate's atlas
    GLuint billboard_vertex_buffer = 0, particles_position_buffer = 0, particles_color_buffer = 0;
    GLuint CameraRight_worldspace_ID, CameraUp_worldspace_ID, ViewProjMatrixID, TextureID, ViewportHeightID;
    TightParticle tightParticle;  // --particle-mesh tight (its corners 0: the quad is drawn)
    ParticleAtlas atlas;          // --animate on
    Yard yard;                    // --scene yard, --collide
    SceneDepth sceneDepth;        // --soft on, --collide depth: the yard's depth in a texture
    GpuSimulation gpu;            // --sim gpu: the container on the GPU instead

    bool make(ogl::App& app) {
        makeContainers(app, ParticlesContainers);

        Texture = particleTexture = loadDDS("particle.DDS");
        if (!Texture) return false;

        // The quad, shared by every instance; then one x,y,z,size and one r,g,b,a per particle,
        // streamed every frame (sized there: --max-particles may change).
        billboard_vertex_buffer = makeBuffer(sizeof(g_vertex_buffer_data), g_vertex_buffer_data, GL_STATIC_DRAW);
        particles_position_buffer = makeBuffer(0, NULL, GL_STREAM_DRAW);
        particles_color_buffer = makeBuffer(0, NULL, GL_STREAM_DRAW);
        atlas.make();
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
        return true;
    }

    bool draw(ogl::App& app) {  // false: it could not (said why)
        if (!gpu.update(app, ParticlesContainers)) return false;  // --sim gpu: its container instead
        const int MaxParticles = updateContainers(app, ParticlesContainers);  // and the cheap knobs
        const bool gpuSim = app.knob("sim") == "gpu", animate = app.knob("animate") == "on";
        const bool inYard = app.knob("scene") == "yard", soft = inYard && app.knob("soft") == "on";
        const bool tight = tightParticle.drawn(app, animate);  // else the text's quad
        if (app.changed({"variant", "animate", "soft", "scene", "sim"})) {  // the program, its texture
            Texture = atlas.use(animate, particleTexture);
            if (!Texture || !ogl::setTextureFilter(app, Texture) ||
                !(programID = particleShaders.get({{"ANIMATE", animate}, {"SOFT", soft}}))) {
                app.fail("cannot set up --animate " + app.knob("animate") + " --soft " + app.knob("soft"));
                return false;
            }
            CameraRight_worldspace_ID = glGetUniformLocation(programID, "CameraRight_worldspace");
            CameraUp_worldspace_ID = glGetUniformLocation(programID, "CameraUp_worldspace");
            ViewProjMatrixID = glGetUniformLocation(programID, "VP");
            TextureID = glGetUniformLocation(programID, "myTextureSampler");
            ViewportHeightID = glGetUniformLocation(programID, "ViewportHeight");
        }

        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        double delta = app.deltaTime();
        computeMatricesFromInputs();
        glm::mat4 ViewMatrix = getViewMatrix();
        glm::vec3 CameraPosition(glm::inverse(ViewMatrix)[3]);  // the text uses it without defining it
        glm::mat4 ViewProjectionMatrix = getProjectionMatrix() * ViewMatrix;
        // The yard's boxes, then their depth again where --soft or --collide depth reads it.
        if (inYard && !(yard.draw(app, ViewProjectionMatrix) && sceneDepth.render(app, yard, ViewProjectionMatrix)))
            return false;

        // Simulate, sort, upload: the text's, on the CPU; --sim gpu simulates there, draws unsorted.
        int ParticlesCount = 0;
        if (gpuSim) {
            ParticlesCount = gpu.simulate(app, delta, ViewProjectionMatrix, sceneDepth.depthTexture);
            if (ParticlesCount <= 0) return ParticlesCount == 0;  // -1: it failed (said why)
        } else {
            bool idle = true;  // nothing alive and nothing to spawn: no particle work at all
            for (auto& container : ParticlesContainers) idle = idle && container->ParticlesCount() == 0 && container->rate() == 0;
            if (idle) return true;
            {
                auto pass = app.pass("particles.sim");
                for (auto& container : ParticlesContainers) container->simulate(delta, CameraPosition);
            }
            yard.collide(app, ParticlesContainers, delta, ViewProjectionMatrix, sceneDepth);  // in the yard
            for (auto& container : ParticlesContainers) ParticlesCount += container->ParticlesCount();
            if (app.showsValues()) {  // the overlay's read-outs (and --stats's, which the knob walks check)
                app.showValue("particles", std::to_string(ParticlesCount) + " of " + std::to_string(MaxParticles));
                yard.showInside(app, ParticlesContainers);
            }
            if (ParticlesCount == 0) return true;
            ogl::ParticleSort sort = ogl::ParticleSort::Fast;
            ogl::parseParticleSort(app.knob("sort"), sort);  // the knob allows only the three names
            if (sort != ogl::ParticleSort::None) {  // far to near, before the upload: this frame's order
                auto pass = app.pass("particles.sort");  // each container alone (particle_systems.hpp)
                for (auto& container : ParticlesContainers) container->sort(sort);
            }
            auto pass = app.pass("particles.upload");
            // Buffer orphaning: a fresh store each frame, so the driver need not wait for the GPU
            // to finish drawing the last one (http://www.opengl.org/wiki/Buffer_Object_Streaming).
            glBindBuffer(GL_ARRAY_BUFFER, particles_position_buffer);
            glBufferData(GL_ARRAY_BUFFER, MaxParticles * 4 * sizeof(GLfloat), NULL, GL_STREAM_DRAW);
            glBindBuffer(GL_ARRAY_BUFFER, particles_color_buffer);
            glBufferData(GL_ARRAY_BUFFER, MaxParticles * 4 * sizeof(GLubyte), NULL, GL_STREAM_DRAW);
            if (animate) atlas.orphan(MaxParticles);
            GLintptr first = 0;  // the containers one after another (one, but for --container separate)
            for (auto& container : ParticlesContainers) {
                const GLsizeiptr n = container->ParticlesCount();
                container->fillBuffers(animate);  // the ages too, where the atlas's frames are picked by them
                glBindBuffer(GL_ARRAY_BUFFER, particles_position_buffer);
                glBufferSubData(GL_ARRAY_BUFFER, first * 4 * GLintptr(sizeof(GLfloat)), n * sizeof(GLfloat) * 4,
                                container->g_particule_position_size_data());
                glBindBuffer(GL_ARRAY_BUFFER, particles_color_buffer);
                glBufferSubData(GL_ARRAY_BUFFER, first * 4 * GLintptr(sizeof(GLubyte)), n * sizeof(GLubyte) * 4,
                                container->g_particule_color_data());
                if (animate) atlas.upload(first, *container);
                first += n;
            }
        }

        auto pass = app.fragmentCountingPass("particles.draw");  // its fragments are its cost
        glEnable(GL_BLEND);
        // The text's fountain has nothing opaque in front of it: no depth test (llvmpipe pays for
        // it on every fragment: 6 % of this frame); the yard's boxes hide what is behind them, so
        // there it is. Depth writes off: a particle never hides those drawn after it (--sort none too).
        if (!inYard) glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        glBindBuffer(GL_ARRAY_BUFFER, tight ? tightParticle.quadCorners : billboard_vertex_buffer);
        glVertexAttribPointer(0, tight ? 2 : 3, GL_FLOAT, GL_FALSE, 0, (void*)0);  // the shader reads x, y
        glUseProgram(programID);
        tightParticle.setUniforms(programID, tight);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, Texture);
        glUniform1i(TextureID, 0);
        glUniform3f(CameraRight_worldspace_ID, ViewMatrix[0][0], ViewMatrix[1][0], ViewMatrix[2][0]);
        glUniform3f(CameraUp_worldspace_ID, ViewMatrix[0][1], ViewMatrix[1][1], ViewMatrix[2][1]);
        glUniformMatrix4fv(ViewProjMatrixID, 1, GL_FALSE, &ViewProjectionMatrix[0][0]);
        glUniform1f(ViewportHeightID, float(app.height()));
        if (soft) sceneDepth.setUniforms(app, programID);
        if (gpuSim) {
            gpu.draw(programID, tight ? &tightParticle : nullptr);
            pointAttributesAt(0);  // the CPU path's pointers back
        } else {
            glUniform2f(glGetUniformLocation(programID, "AgeFromAttribute"), 1.0f, 0.0f);  // the ages themselves
            // ParticlesCount instances of the 4-vertex strip: like that many glDrawArrays, but faster.
            // With one container a system, one draw each, its instances where its upload put them.
            GLintptr first = 0;
            for (auto& container : ParticlesContainers) {
                const GLsizei n = container->ParticlesCount();
                if (ParticlesContainers.size() > 1) pointAttributesAt(first);
                if (n > 0 && tight) tightParticle.draw(n);
                else if (n > 0) glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, n);
                first += n;
            }
            // Back to the first particle: one container next frame (--container shared) reads from there.
            if (ParticlesContainers.size() > 1) pointAttributesAt(0);
        }
        glDepthMask(GL_TRUE);  // glClear writes depth only through the mask
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        return true;
    }

    void pointAttributesAt(GLintptr first) {  // 1 to 3 from particle `first` on
        pointInstanceAttributes(first, particles_position_buffer, particles_color_buffer, atlas.particles_age_buffer);
    }

    void destroy() {
        gpu.destroy();
        for (int attribute : {0, 1, 2, 3}) {
            glVertexAttribDivisor(GLuint(attribute), 0);
            glDisableVertexAttribArray(GLuint(attribute));
        }
        for (GLuint buffer : {billboard_vertex_buffer, particles_position_buffer, particles_color_buffer})
            glDeleteBuffers(1, &buffer);
        particleShaders.deleteAll();
        glDeleteTextures(1, &particleTexture);
        atlas.destroy();
        tightParticle.destroy();
        yard.destroy();
        sceneDepth.destroy();
        ParticlesContainers.clear();
    }
};

int main(int argc, char** argv) {
    std::vector<ogl::Knob> knobs = {
        ogl::Knob::choice("variant", "particles", "a health-bar billboard, or the particle fountain",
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
    };
    // Each going further's knobs are declared beside its code; --help lists them after the text's.
    for (const std::vector<ogl::Knob>& more : {TightParticle::knobs(), ParticleAtlas::knobs(), Yard::knobs(),
                                                particleSystemsKnobs(), GpuSimulation::knobs(), SceneDepth::knobs(),
                                                std::vector<ogl::Knob>{ogl::cameraKnob(), ogl::textureFilterKnob()}})
        knobs.insert(knobs.end(), more.begin(), more.end());
    ogl::App app(argc, argv, "Tutorial 18 - Billboards and particles", knobs);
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
