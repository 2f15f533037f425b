// The lessons as programs: found files, bad flags, missing files, --gpu without a GPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <glm/glm.hpp>

#include "common/controls.hpp"
#include "lesson_runner.hpp"

namespace fs = std::filesystem;

namespace {
bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }
}  // namespace

TEST(Lesson, StartedFromRootFindsItsShaders) {
    std::string png = tempPath("from_root.png");
    LessonRun run = runCommand("cd / && " + lessonPath("tutorial02_red_triangle") + " --backend egl --screenshot " + png);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(fs::exists(png));
    EXPECT_TRUE(contains(run.output, "wrote " + png)) << run.output;
}

TEST(Lesson, MissingVertexShaderFailsFastNamingTheFile) {
    // A copy of the lesson with only its fragment shader beside it, and the source tree out of reach.
    fs::path dir = tempPath("lonely_lesson");
    fs::create_directories(dir);
    fs::path exe = dir / "tutorial02_red_triangle";
    fs::copy_file(lessonPath("tutorial02_red_triangle"), exe, fs::copy_options::overwrite_existing);
    fs::copy_file(fs::path(lessonPath("tutorial02_red_triangle")).parent_path() / "SimpleFragmentShader.fragmentshader",
                  dir / "SimpleFragmentShader.fragmentshader", fs::copy_options::overwrite_existing);
    LessonRun run = runCommand("cd " + dir.string() + " && OGL_TUTORIALS_SOURCE=" + dir.string() + "/nowhere " +
                                   exe.string() + " --backend egl </dev/null",
                               5);
    EXPECT_NE(run.exitCode, 0) << run.output;
    EXPECT_NE(run.exitCode, 124) << "did not exit within 5 s: " << run.output;
    EXPECT_TRUE(contains(run.output, "SimpleVertexShader.vertexshader: not found (tried " + dir.string() +
                                         "/SimpleVertexShader.vertexshader, " + dir.string() +
                                         "/nowhere/tutorial02_red_triangle/SimpleVertexShader.vertexshader)"))
        << run.output;
    EXPECT_TRUE(contains(run.output, "cannot build the shader program")) << run.output;
    fs::remove_all(dir);
}

TEST(Lesson, UnknownFlagPrintsUsageAndExitsWithTwo) {
    LessonRun run = runCommand(lessonPath("tutorial03_matrices") + " --frobnicate");
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(contains(run.output, "unknown flag '--frobnicate'")) << run.output;
    EXPECT_TRUE(contains(run.output, "usage:")) << run.output;
}

TEST(Lesson, MalformedValueExitsWithTwo) {
    LessonRun run = runCommand(lessonPath("tutorial03_matrices") + " --projection fisheye");
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(contains(run.output, "--projection expects perspective|ortho, got 'fisheye'")) << run.output;
}

TEST(Lesson, HelpListsTheLessonKnobsAndTheSharedFlags) {
    LessonRun run = runCommand(lessonPath("tutorial04_colored_cube") + " --help");
    EXPECT_EQ(run.exitCode, 0);
    for (const char* flag : {"--colors random|position", "--animate-colors", "--depth-test on|off", "--cull none|back",
                             "--with-triangle", "--backend", "--msaa", "--screenshot", "--benchmark", "--warmup",
                             "--stats"})
        EXPECT_TRUE(contains(run.output, flag)) << flag << "\n" << run.output;
}

TEST(Lesson, AssetsFolderMustExist) {
    LessonRun run = runCommand(lessonPath("tutorial02_red_triangle") + " --backend egl --assets /no/such/folder");
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(contains(run.output, "--assets /no/such/folder: not a folder")) << run.output;
}

TEST(Lesson, AssetsFolderComesFirst) {
    // A fragment shader in --assets that paints green wins over the lesson's red one.
    fs::path dir = tempPath("assets_first");
    fs::create_directories(dir);
    std::string png = (dir / "green.png").string();
    {
        std::FILE* f = std::fopen((dir / "SimpleFragmentShader.fragmentshader").c_str(), "w");
        std::fputs("#version 330 core\nout vec3 color;\nvoid main(){ color = vec3(0,1,0); }\n", f);
        std::fclose(f);
    }
    LessonRun run = runCommand(lessonPath("tutorial02_red_triangle") + " --backend egl --size 64x64 --assets " +
                               dir.string() + " --screenshot " + png);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    ogl::Image img;
    std::string error;
    ASSERT_TRUE(ogl::readPNG(png, img, error)) << error;
    const uint8_t* centre = img.at(32, 40);
    EXPECT_EQ(centre[0], 0);
    EXPECT_EQ(centre[1], 255);
    fs::remove_all(dir);
}

TEST(Lesson, GpuFlagFailsClearlyWithoutHardware) {
    LessonRun run = runCommand("unset LIBGL_ALWAYS_SOFTWARE; " + lessonPath("tutorial02_red_triangle") +
                               " --backend egl --gpu --verbose");
    if (run.exitCode == 0) {  // a machine with a GPU: then it must not be llvmpipe
        EXPECT_FALSE(contains(run.output, "renderer: llvmpipe")) << run.output;
        return;
    }
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_TRUE(contains(run.output, "--gpu:")) << run.output;
}

TEST(Lesson, MsaaBeyondTheRendererIsRefused) {
    LessonRun run = runCommand(lessonPath("tutorial01_window") + " --backend egl --msaa 32");
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_TRUE(contains(run.output, "--msaa 32: this renderer offers at most")) << run.output;
}

TEST(Lesson, DeliberateErrorsAreEachCaughtOnBothPaths) {
    for (const char* path : {"", " --fallback"}) {
        LessonRun run = runCommand(lessonPath("tutorial12_extensions") + " --backend egl --size 64x64 --demo-errors" + path);
        EXPECT_EQ(run.exitCode, 0) << run.output;
        EXPECT_TRUE(contains(run.output, "caught 3 of 3 deliberate errors")) << run.output;
        EXPECT_TRUE(contains(run.output, "StandardShading_WithSyntaxErrors.fragmentshader:27: error:")) << run.output;
        EXPECT_TRUE(contains(run.output, "the shader with syntax errors was rejected")) << run.output;
        EXPECT_FALSE(contains(run.output, "GL error in")) << run.output;
    }
    LessonRun normal = runCommand(lessonPath("tutorial12_extensions") + " --backend egl --size 64x64");
    EXPECT_EQ(normal.exitCode, 0) << normal.output;
    EXPECT_FALSE(contains(normal.output, "OpenGL debug output: source API, type error")) << normal.output;
    EXPECT_TRUE(contains(normal.output, "GL_KHR_debug: ")) << normal.output;
    EXPECT_TRUE(contains(normal.output, "path: errors reported by the")) << normal.output;
}

// Lesson 18: with nothing alive no particle pass runs at all (DESIGN §7); with particles, all four.
TEST(Lesson, ParticlesWithNothingAliveRunNoParticlePass) {
    auto frameLines = [](const std::string& output) {
        std::vector<std::string> lines;
        for (size_t at = 0; (at = output.find("stats: frame ", at)) != std::string::npos; ++at)
            lines.push_back(output.substr(at, output.find('\n', at) - at));
        return lines;
    };
    const std::string run18 = lessonPath("tutorial18_particles") + " --backend egl --size 64x64 --stats --frames 3";
    LessonRun idle = runCommand(run18 + " --rate 0");
    EXPECT_EQ(idle.exitCode, 0) << idle.output;
    ASSERT_EQ(frameLines(idle.output).size(), 3u) << idle.output;
    for (const std::string& line : frameLines(idle.output)) EXPECT_FALSE(contains(line, "particles.")) << line;
    LessonRun busy = runCommand(run18);
    EXPECT_EQ(busy.exitCode, 0) << busy.output;
    ASSERT_EQ(frameLines(busy.output).size(), 3u) << busy.output;
    for (const std::string& line : frameLines(busy.output))
        for (const char* pass : {"particles.sim ", "particles.sort ", "particles.upload ", "particles.draw "})
            EXPECT_TRUE(contains(line, pass)) << pass << " missing in: " << line;
}

// Lesson 18: the radix sort draws exactly the image std::sort does (equal distances aside).
TEST(Lesson, ParticlesFastSortDrawsWhatStdSortDraws) {
    LessonRun bySort[2] = {renderLesson("tutorial18_particles", "egl", "--frames 60 --sort std"),
                           renderLesson("tutorial18_particles", "egl", "--frames 60 --sort fast")};
    for (const LessonRun& run : bySort) ASSERT_EQ(run.exitCode, 0) << run.output;
    ogl::ImageDiff d = ogl::compareImages(bySort[0].image, bySort[1].image, 0);
    EXPECT_TRUE(d.sameSize);
    EXPECT_EQ(d.failing, 0u) << "max channel difference " << d.maxChannelDiff;
}

// Lesson 18: a health bar behind the camera is not drawn in the screen-space solutions (the text's
// z < 0 test after the w division would draw it, mirrored). Looking away from it, only the clear
// colour is left; turned round at the same place, the camera sees the bar drawn above the cube
// (the top 60 % of the picture holds the bar alone: 2000 px, measured).
TEST(Lesson, ScreenSpaceBillboardBehindTheCameraIsNotDrawn) {
    auto drawn = [](const ogl::Image& image, int rows) {  // pixels other than the dark blue clear colour
        size_t other = 0;
        for (int y = 0; y < rows; ++y)
            for (int x = 0; x < image.width; ++x) {
                const uint8_t* p = image.at(x, y);
                other += p[0] != 0 || p[1] != 0 || p[2] != 102;
            }
        return other;
    };
    for (const char* solution : {"2d", "fixed"}) {
        const std::string flags = std::string("--variant billboards --billboard ") + solution;
        LessonRun away = renderLesson("tutorial18_particles", "egl", flags + " --camera 0,0.5,2,0,0");
        LessonRun facing = renderLesson("tutorial18_particles", "egl", flags + " --camera 0,0.5,2,180,0");
        ASSERT_EQ(away.exitCode, 0) << away.output;
        ASSERT_EQ(facing.exitCode, 0) << facing.output;
        EXPECT_EQ(drawn(away.image, away.image.height), 0u) << solution << ": drawn behind the camera";
        EXPECT_GT(drawn(facing.image, facing.image.height * 3 / 5), 1000u) << solution << ": not drawn in front of it";
    }
}

namespace {
const std::string kYard = "--scene yard --rate 6000 --dt 0.05 --frames 110";

// Lesson 18's yard: the pixels other than the clear colour in the picture's bottom rows, below the
// floor slab's front edge (particles that fell through the floor).
size_t belowTheSlab(const ogl::Image& image) {
    size_t n = 0;
    for (int y = image.height * 7 / 8; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const uint8_t* p = image.at(x, y);
            n += p[0] != 0 || p[1] != 0 || p[2] != 102;
        }
    return n;
}

// The particles' pixels (off by more than 8/255 from the empty yard) in the sky above the floor
// and over the floor's top. Where particles are killed or hidden at the floor, both counts drop; where
// they bounce, they gather over the floor's top.
struct YardParticles {
    size_t above = 0, onFloor = 0;
};
YardParticles yardParticles(const ogl::Image& empty, const ogl::Image& run) {
    // The floor's top as the lesson lights it: its colour times 0.45 + 0.55 cos(sun), sun (0.3,1,0.5).
    const glm::vec3 top = glm::vec3(0.35f, 0.45f, 0.3f) * (0.45f + 0.55f * glm::normalize(glm::vec3(0.3f, 1, 0.5f)).y);
    auto is = [](const uint8_t* p, glm::vec3 c) {
        for (int k = 0; k < 3; ++k)
            if (std::abs(int(p[k]) - int(std::lround(c[k] * 255))) > 1) return false;
        return true;
    };
    YardParticles n;
    for (int x = 0; x < empty.width; ++x) {
        int floorBottom = -1;  // the lowest row of the floor's top in this column
        for (int y = 0; y < empty.height; ++y)
            if (is(empty.at(x, y), top)) floorBottom = y;
        for (int y = 0; y <= floorBottom; ++y) {
            const uint8_t *e = empty.at(x, y), *p = run.at(x, y);
            bool particle = false;
            for (int k = 0; k < 3; ++k) particle = particle || std::abs(int(e[k]) - int(p[k])) > 8;
            if (!particle) continue;
            n.above += is(e, glm::vec3(0, 0, 0.4f));
            n.onFloor += is(e, top);
        }
    }
    return n;
}
}  // namespace

// Lesson 18's yard: without collisions the particles fall through the floor and show below its
// slab; with --collide planes none is ever below it, so under the slab (the picture's bottom rows,
// below the slab's front edge) there is only the clear colour. They are not lost at the floor:
// more fly in the sky above it than when they fall through, and bouncing they gather over its
// top, more than 1.6 times as many as pass in front of it falling (measured: sky 27404 px against
// 23895, floor's top 2305 against 958). The collision pass runs only then.
TEST(Lesson, ParticlesInTheYardStayAboveTheFloorOnlyWhenTheyCollide) {
    LessonRun empty = renderLesson("tutorial18_particles", "egl", kYard + " --rate 0");
    LessonRun through = renderLesson("tutorial18_particles", "egl", kYard);
    LessonRun bounced = renderLesson("tutorial18_particles", "egl", kYard + " --collide planes");
    for (const LessonRun* r : {&empty, &through, &bounced}) ASSERT_EQ(r->exitCode, 0) << r->output;
    EXPECT_GT(belowTheSlab(through.image), 100u) << "particles fell through the floor";
    EXPECT_EQ(belowTheSlab(bounced.image), 0u) << "none below the floor";
    const YardParticles fell = yardParticles(empty.image, through.image);
    const YardParticles bounce = yardParticles(empty.image, bounced.image);
    EXPECT_GT(bounce.above, fell.above) << "particles in the air above the floor";
    EXPECT_GT(bounce.onFloor, 1.6 * double(fell.onFloor)) << "particles gathered on the floor";
    const std::string stats = lessonPath("tutorial18_particles") + " --backend egl --size 64x64 --stats --frames 3";
    LessonRun fountain = runCommand(stats + " --collide planes");  // the fountain's scene: nothing to hit
    LessonRun inYard = runCommand(stats + " --scene yard --collide planes");
    EXPECT_FALSE(contains(fountain.output, "particles.collide")) << fountain.output;
    EXPECT_TRUE(contains(inYard.output, "particles.collide")) << inYard.output;
}

// Lesson 18's tight particle (--particle-mesh tight, the default) against the text's quad: the
// same picture within the goldens' tolerance (what it leaves out is transparent). Inside the
// fountain, where many particles are larger than their texture, it draws less than 70 % of the
// quad's fragments (GL_SAMPLES_PASSED); from the default pose at this size every particle is under
// the shader's 24 pixels and keeps the quad: the same fragments. (The frame time follows the
// fragments only where they dominate: measured by scripts/accuracy-sweep.sh, not here.)
TEST(Lesson, TheTightParticleDrawsTheQuadsPictureWithAThirdFewerFragmentsWhereParticlesAreLarge) {
    for (const char* pose : {" --camera 0,4,-14,180,-5", ""}) {
        const std::string run = lessonPath("tutorial18_particles") + " --backend egl --size 512x384 --rate 30000 --dt 0.05" +
                                " --benchmark --frames 60 --warmup 59" + pose;
        LessonRun quad = runCommand(run + " --particle-mesh quad --screenshot " + tempPath("quad.png"));
        LessonRun tight = runCommand(run + " --particle-mesh tight --screenshot " + tempPath("tight.png"));
        ASSERT_EQ(quad.exitCode, 0) << quad.output;
        ASSERT_EQ(tight.exitCode, 0) << tight.output;
        ogl::Image quadImage, tightImage;
        std::string error;
        ASSERT_TRUE(ogl::readPNG(tempPath("quad.png"), quadImage, error)) << error;
        ASSERT_TRUE(ogl::readPNG(tempPath("tight.png"), tightImage, error)) << error;
        ogl::ImageDiff d = ogl::compareImages(quadImage, tightImage, 8);
        EXPECT_TRUE(d.sameSize);
        EXPECT_LE(d.failing, size_t(quadImage.width * quadImage.height) / 1000) << pose << ": PSNR " << d.psnr;
        // The median fragments of particles.draw (GL_SAMPLES_PASSED), from the benchmark line.
        const double quadFragments = benchmarkPassNumber(quad.output, "particles.draw", "fragments"),
                     tightFragments = benchmarkPassNumber(tight.output, "particles.draw", "fragments");
        ASSERT_GT(quadFragments, 100000) << quad.output;
        if (*pose) EXPECT_LE(tightFragments, 0.7 * quadFragments) << tightFragments << " of " << quadFragments;
        else EXPECT_EQ(tightFragments, quadFragments) << "small particles keep the quad";
    }
}

// Lesson 18's soft particles from first principles. With --restitution 0 the particles that fall
// on the yard's floor stay on it, their centres in its plane: the floor cuts each in half. A hard
// particle ends in a line there, at full alpha: a step in what the particles add to the picture
// (the image less the yard without particles). A soft one has faded out by then. Measured on the
// floor within 5 m of the camera (where particles are tens of pixels tall, so their texture's own
// fall-off is gentle, and the fade's 0.5 m of depth spans more than a few rows: steps of 10/255 at
// most; hard ones are cut at 30/255 and more) and away from the boxes, between vertically
// adjacent pixels. The depth pass for it runs only with --soft on, in the yard.
TEST(Lesson, SoftParticlesMeetTheFloorWithoutAStep) {
    const std::string camera = "0,-1.8,-13,180,-15";
    const std::string yard = "--scene yard --collide planes --restitution 0 --rate 900 --gravity -20 --dt 0.05 --frames 100 "
                             "--camera " + camera;
    LessonRun hard = renderLesson("tutorial18_particles", "egl", yard);
    LessonRun soft = renderLesson("tutorial18_particles", "egl", yard + " --soft on");
    LessonRun empty = renderLesson("tutorial18_particles", "egl", yard + " --rate 0");
    for (const LessonRun* r : {&hard, &soft, &empty}) ASSERT_EQ(r->exitCode, 0) << r->output;
    const ogl::Image& e = empty.image;
    // The first row of the near floor: where the floor 5 m ahead is on screen.
    ogl::Controls c;
    ASSERT_TRUE(c.setPose(camera));
    ogl::InputState in;
    in.width = e.width, in.height = e.height;
    c.update(in);
    glm::vec4 clip = c.projectionMatrix() * c.viewMatrix() * glm::vec4(0, -3, -18.0f, 1);
    const int top = int((1 - clip.y / clip.w) * 0.5f * float(e.height));
    ASSERT_GT(top, e.height / 4);
    ASSERT_LT(top, e.height / 2);
    const uint8_t* floor = e.at(e.width / 2, e.height - 10);
    auto isFloor = [&](int x, int y) {  // the floor's colour all around: no box or edge near
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
                int px = std::clamp(x + dx, 0, e.width - 1), py = std::clamp(y + dy, 0, e.height - 1);
                for (int k = 0; k < 3; ++k)
                    if (std::abs(int(e.at(px, py)[k]) - int(floor[k])) > 1) return false;
            }
        return true;
    };
    auto maxStep = [&](const ogl::Image& img) {
        auto added = [&](int x, int y) {
            int d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(img.at(x, y)[k]) - int(e.at(x, y)[k])));
            return d;
        };
        int step = 0;
        for (int y = top; y + 1 < e.height; ++y)
            for (int x = 0; x < e.width; ++x)
                if (isFloor(x, y) && isFloor(x, y + 1)) step = std::max(step, std::abs(added(x, y + 1) - added(x, y)));
        return step;
    };
    EXPECT_GT(maxStep(hard.image), 30) << "the floor cuts the hard particles in a line";
    EXPECT_LE(maxStep(soft.image), 10) << "soft particles fade out before the floor";

    const std::string stats = lessonPath("tutorial18_particles") + " --backend egl --size 64x64 --stats --frames 3";
    LessonRun fountain = runCommand(stats + " --soft on");  // the fountain's scene: nothing to meet
    LessonRun inYard = runCommand(stats + " --scene yard --soft on");
    LessonRun hardYard = runCommand(stats + " --scene yard");
    EXPECT_FALSE(contains(fountain.output, "particles.scene_depth")) << fountain.output;
    EXPECT_TRUE(contains(inYard.output, "particles.scene_depth")) << inYard.output;
    EXPECT_FALSE(contains(hardYard.output, "particles.scene_depth")) << hardYard.output;
}

// --systems 2: the first fountain (tinted red) stands nearer the camera than the second (blue),
// and their clouds overlap on screen. Sorted together (--container shared) the near red particles
// are drawn last, over the blue ones; sorted alone and drawn one system after the other
// (separate), the far blue system comes last and covers the near red one: the picture is bluer.
TEST(Lesson, SeparateSystemsDrawTheFarOneOverTheNearOne) {
    const std::string flags = "--systems 2 --rate 20000 --dt 0.05 --frames 80 --camera 3,3,-6,190,6";
    LessonRun shared = renderLesson("tutorial18_particles", "egl", flags);
    LessonRun separate = renderLesson("tutorial18_particles", "egl", flags + " --container separate");
    for (const LessonRun* r : {&shared, &separate}) ASSERT_EQ(r->exitCode, 0) << r->output;
    // Where the two pictures differ (the clouds' overlap), mean red minus mean blue of each.
    double shared_ = 0, separate_ = 0;
    size_t differ = 0;
    for (size_t i = 0; i < shared.image.rgb.size(); i += 3) {
        const uint8_t *a = &shared.image.rgb[i], *b = &separate.image.rgb[i];
        bool differs = false;
        for (int k = 0; k < 3; ++k) differs = differs || std::abs(int(a[k]) - int(b[k])) > 8;
        if (!differs) continue;
        ++differ;
        shared_ += double(a[0]) - double(a[2]), separate_ += double(b[0]) - double(b[2]);
    }
    ASSERT_GT(differ, shared.image.rgb.size() / 3 / 10) << "the clouds overlap over a tenth of the picture";
    EXPECT_GT(shared_ / double(differ), separate_ / double(differ) + 2.5) << "the near red system on top";
}

// --sim gpu: the particles are stepped by transform feedback (pass particles.sim_gpu) and drawn
// from the buffer it wrote: no CPU simulation, sort or upload pass; the CPU path runs no GPU
// pass. (The positions equal the CPU's: unit_tests' GpuParticles.) Additive blending brightens
// where particles pile up, so the picture is brighter than the sorted fountain's, never darker.
TEST(Lesson, GpuSimulationRunsOnlyItsOwnPassAndAddsLight) {
    const std::string stats = lessonPath("tutorial18_particles") + " --backend egl --size 64x64 --stats --frames 3";
    LessonRun gpu = runCommand(stats + " --sim gpu");
    LessonRun cpu = runCommand(stats);
    ASSERT_EQ(gpu.exitCode, 0) << gpu.output;
    ASSERT_EQ(cpu.exitCode, 0) << cpu.output;
    EXPECT_TRUE(contains(gpu.output, "particles.sim_gpu")) << gpu.output;
    for (const char* pass : {"particles.sim ", "particles.sort", "particles.upload"})
        EXPECT_FALSE(contains(gpu.output, pass)) << pass << "\n" << gpu.output;
    EXPECT_FALSE(contains(cpu.output, "particles.sim_gpu")) << cpu.output;
    EXPECT_TRUE(contains(cpu.output, "particles.sort")) << cpu.output;

    LessonRun sorted = renderLesson("tutorial18_particles", "egl", "--rate 9000 --dt 0.05 --frames 80");
    LessonRun added = renderLesson("tutorial18_particles", "egl", "--rate 9000 --dt 0.05 --frames 80 --sim gpu");
    ASSERT_EQ(added.exitCode, 0) << added.output;
    size_t darker = 0, brighter = 0;
    for (size_t i = 0; i < sorted.image.rgb.size(); ++i) {
        int d = int(added.image.rgb[i]) - int(sorted.image.rgb[i]);
        darker += d < -2, brighter += d > 8;
    }
    EXPECT_EQ(darker, 0u) << "a sum of the same particles over the same background is never darker";
    EXPECT_GT(brighter, sorted.image.rgb.size() / 20) << "it brightens where they overlap";
}

// --collide depth: the particles bounce off what the camera sees, in the yard's depth drawn into a
// texture (read back to the CPU with --sim cpu, read by the transform feedback pass with --sim
// gpu). Falling on the floor's top, in view, they bounce as with --collide planes: none shows below
// the slab, where without it they fall through. --collide planes on the GPU too. The depth pass
// runs for depth collisions only; on the CPU the collision pass does, on the GPU none (its pass
// collides). Each path keeps its particles in the sky above the floor and gathers them on it, as
// --collide planes on the CPU does (measured against falling through with the same simulation,
// sky and floor's top: gpu depth 29008 and 2827 px against 24675 and 1261, cpu depth 28129 and
// 2142 against 23895 and 958, gpu planes 28290 and 3104).
TEST(Lesson, ParticlesBounceOffTheDepthsTheCameraSeesAndOffTheBoxesOnTheGpu) {
    LessonRun empty = renderLesson("tutorial18_particles", "egl", kYard + " --rate 0");
    LessonRun through = renderLesson("tutorial18_particles", "egl", kYard + " --sim gpu");
    LessonRun cpuThrough = renderLesson("tutorial18_particles", "egl", kYard);
    LessonRun gpuDepth = renderLesson("tutorial18_particles", "egl", kYard + " --sim gpu --collide depth");
    LessonRun cpuDepth = renderLesson("tutorial18_particles", "egl", kYard + " --collide depth");
    LessonRun gpuPlanes = renderLesson("tutorial18_particles", "egl", kYard + " --sim gpu --collide planes");
    for (const LessonRun* r : {&empty, &through, &cpuThrough, &gpuDepth, &cpuDepth, &gpuPlanes})
        ASSERT_EQ(r->exitCode, 0) << r->output;
    EXPECT_GT(belowTheSlab(through.image), 100u) << "particles fell through the floor";
    const struct {
        const char* what;
        const LessonRun& run;
        const LessonRun& fellThrough;
    } paths[] = {{"--sim gpu --collide depth", gpuDepth, through},
                 {"--sim cpu --collide depth", cpuDepth, cpuThrough},
                 {"--sim gpu --collide planes", gpuPlanes, through}};
    for (const auto& path : paths) {
        EXPECT_EQ(belowTheSlab(path.run.image), 0u) << "none below the floor, " << path.what;
        const YardParticles fell = yardParticles(empty.image, path.fellThrough.image),
                            kept = yardParticles(empty.image, path.run.image);
        EXPECT_GT(kept.above, fell.above) << "particles in the air above the floor, " << path.what;
        EXPECT_GT(kept.onFloor, 1.6 * double(fell.onFloor)) << "particles gathered on the floor, " << path.what;
    }
    const std::string stats = lessonPath("tutorial18_particles") + " --backend egl --size 64x64 --stats --frames 3 --scene yard";
    LessonRun gpu = runCommand(stats + " --sim gpu --collide depth"), cpu = runCommand(stats + " --collide depth");
    LessonRun planes = runCommand(stats + " --sim gpu --collide planes");
    EXPECT_TRUE(contains(gpu.output, "particles.scene_depth")) << gpu.output;
    EXPECT_FALSE(contains(gpu.output, "particles.collide")) << gpu.output;
    EXPECT_TRUE(contains(cpu.output, "particles.scene_depth")) << cpu.output;
    EXPECT_TRUE(contains(cpu.output, "particles.collide")) << cpu.output;
    EXPECT_FALSE(contains(planes.output, "particles.scene_depth")) << planes.output;
}

// --animate on with --sim gpu: each particle's atlas frame comes from its remaining life in the
// GPU's state. The positions are the CPU's (GpuParticles.SameLivePositionsAsTheCpuWithinRounding),
// so where the particles cover the picture (any channel 4/255 off the background; the blending,
// additive or sorted, changes only how bright) is where the CPU's animated ones do, within the
// edges of faint puffs; particle.DDS's unanimated disc covers a different footprint.
TEST(Lesson, GpuParticlesPickTheAtlasFrameOfTheirAgeAsTheCpuDoes) {
    const std::string flags = "--rate 9000 --dt 0.05 --frames 80";
    LessonRun cpu = renderLesson("tutorial18_particles", "egl", flags + " --animate on --sort none");
    LessonRun gpu = renderLesson("tutorial18_particles", "egl", flags + " --animate on --sim gpu");
    LessonRun plain = renderLesson("tutorial18_particles", "egl", flags + " --sim gpu");
    for (const LessonRun* r : {&cpu, &gpu, &plain}) ASSERT_EQ(r->exitCode, 0) << r->output;
    auto covered = [](const ogl::Image& image, int x, int y) {
        const uint8_t* p = image.at(x, y);
        return std::max({std::abs(p[0] - 0), std::abs(p[1] - 0), std::abs(p[2] - 102)}) > 3;
    };
    auto mismatch = [&](const ogl::Image& a, const ogl::Image& b) {
        size_t either = 0, one = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                bool ca = covered(a, x, y), cb = covered(b, x, y);
                either += ca || cb, one += ca != cb;
            }
        return double(one) / double(std::max<size_t>(either, 1));
    };
    EXPECT_LT(mismatch(gpu.image, cpu.image), 0.06) << "the same frames where the same particles are";
    EXPECT_GT(mismatch(plain.image, cpu.image), 0.08) << "the test tells frames apart";
}

