// The floor a lesson's window frame is measured against: the text's loops of lessons 1, 2, 3, 4
// and 18's health bar, each as the text writes it (GLFW window, clear, draw, swap, poll), with no
// ogl::App. Same shaders and texture as the lessons (read from their build folders), same GL
// state, same timing as --benchmark: glFinish after each swap, a frame is swap to swap.
// scripts/bench-lessons.sh --window runs these interleaved with the lessons.
//
//   bare_loops --loop 04 [--size 1024x768] [--frames 330] [--warmup 30] [--msaa 0] [--screenshot F.png]
//
// Prints one JSON line: {"loop":"04","frame_ms":{"median":..,"p95":..,"min":..,"max":..},...}.
#include <GL/glew.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "common/framework/context_internal.hpp"  // pinMesaDrivers, readFramebufferTopDown
#include "common/framework/cube.hpp"
#include "common/framework/image.hpp"
#include "common/framework/resources.hpp"
#include "common/shader.hpp"
#include "common/texture.hpp"

namespace {

struct Options {
    std::string loop, screenshot;
    int width = 1024, height = 768, frames = 330, warmup = 30, msaa = 0;
};

const char* kUsage =
    "usage: bare_loops --loop 01|02|03|04|18 [--size WxH] [--frames N] [--warmup W] [--msaa N] [--screenshot F.png]\n"
    "       [--backend window]\n"
    "  the text's loop of that lesson (18: the health bar over lesson 4's cube), no ogl::App,\n"
    "  in a window without vsync; prints its frame times as one JSON line\n";

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
        auto number = [&](int& out) {
            char* end = nullptr;
            long n = v ? std::strtol(v, &end, 10) : -1;
            if (!v || *end || n < 0 || n > 1000000) return false;
            out = int(n);
            ++i;
            return true;
        };
        bool ok = true;
        if (a == "--loop" && v) {
            o.loop = v;
            ++i;
        } else if (a == "--backend" && v && std::string(v) == "window") {
            ++i;  // the lessons' flag, so that a script runs both alike: a bare loop has a window only
        } else if (a == "--screenshot" && v) {
            o.screenshot = v;
            ++i;
        } else if (a == "--size" && v) {
            ok = std::sscanf(v, "%dx%d", &o.width, &o.height) == 2 && o.width > 0 && o.height > 0;
            ++i;
        } else if (a == "--frames") {
            ok = number(o.frames);
        } else if (a == "--warmup") {
            ok = number(o.warmup);
        } else if (a == "--msaa") {
            ok = number(o.msaa);
        } else if (a == "--help") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else {
            ok = false;
        }
        if (!ok) {
            std::fprintf(stderr, "bare_loops: bad argument '%s'\n", a.c_str());
            return false;
        }
    }
    const char* loops[] = {"01", "02", "03", "04", "18"};
    if (std::find_if(std::begin(loops), std::end(loops), [&](const char* l) { return o.loop == l; }) ==
        std::end(loops)) {
        std::fprintf(stderr, "bare_loops: --loop must be 01, 02, 03, 04 or 18\n");
        return false;
    }
    if (o.frames <= o.warmup) {
        std::fprintf(stderr, "bare_loops: --frames must be more than --warmup\n");
        return false;
    }
    return true;
}

// The lesson's build folder, beside this program's (build/bench → build/tutorialNN_...).
std::string lessonDir(const std::string& loop) {
    const char* names[] = {"tutorial01_window", "tutorial02_red_triangle", "tutorial03_matrices",
                           "tutorial04_colored_cube", "tutorial18_particles"};
    int i = loop == "18" ? 4 : std::stoi(loop) - 1;
    return ogl::executableDir() + "/../" + names[i];
}

GLuint makeBuffer(GLsizeiptr size, const void* data) {
    GLuint buffer;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, size, data, GL_STATIC_DRAW);
    return buffer;
}

void attribute(GLuint index, GLuint buffer) {
    glEnableVertexAttribArray(index);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glVertexAttribPointer(index, 3, GL_FLOAT, GL_FALSE, 0, (void*)0);
}

// The last frame's back buffer, top row first (the contexts' read-back), so a test can check that
// a loop draws its lesson's picture.
bool saveScreenshot(const std::string& path, int w, int h) {
    std::vector<uint8_t> rgba;
    std::string error;
    bool ok = ogl::readFramebufferTopDown(0, true, w, h, rgba);
    if (!ok) error = path + ": cannot read the frame back";
    else ok = ogl::writePNG(path, ogl::imageFromRGBA(w, h, rgba), error);
    if (!ok) std::fprintf(stderr, "bare_loops: %s\n", error.c_str());
    return ok;
}

double seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (!parse(argc, argv, o)) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    ogl::setResourceDirs({lessonDir(o.loop)});

    if (!glfwInit()) {
        std::fprintf(stderr, "bare_loops: glfwInit failed (no display?)\n");
        return 1;
    }
    // Lesson 1's hints, as the lessons' window context sets them (debug context included).
    glfwWindowHint(GLFW_SAMPLES, o.msaa);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    GLFWwindow* window = glfwCreateWindow(o.width, o.height, ("bare loop " + o.loop).c_str(), nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "bare_loops: cannot open a 3.3 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(0);
    glewExperimental = GL_TRUE;
    if (glewInit() != GLEW_OK) {
        std::fprintf(stderr, "bare_loops: glewInit failed\n");
        return 1;
    }
    glGetError();  // GLEW's glGetString(GL_EXTENSIONS) on a core context
    glfwSetInputMode(window, GLFW_STICKY_KEYS, GL_TRUE);
    if (o.loop == "18") glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_DISABLED);  // lesson 6's camera
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    glViewport(0, 0, fw, fh);

    glClearColor(0.0f, 0.0f, 0.4f, 0.0f);
    GLuint VertexArrayID;
    glGenVertexArrays(1, &VertexArrayID);
    glBindVertexArray(VertexArrayID);

    const bool cube = o.loop == "04" || o.loop == "18";
    static const GLfloat triangle[] = {-1.0f, -1.0f, 0.0f, 1.0f, -1.0f, 0.0f, 0.0f, 1.0f, 0.0f};
    static const GLfloat corners[] = {-0.5f, -0.5f, 0.0f, 0.5f, -0.5f, 0.0f, -0.5f, 0.5f, 0.0f, 0.5f, 0.5f, 0.0f};
    // The lessons' random colours from their default --seed 1 (lesson 4 draws a colour and the
    // exercise's phase in turn; lesson 18 colours only).
    GLfloat colors[12 * 3 * 3];
    std::mt19937 rng(1);
    for (GLfloat& c : colors) {
        c = float(rng() >> 8) * (1.0f / 16777216.0f);
        if (o.loop == "04") rng();
    }

    GLuint programID = 0, billboardProgram = 0, Texture = 0, vertexbuffer = 0, colorbuffer = 0, cornerbuffer = 0;
    if (o.loop == "02") programID = LoadShaders("SimpleVertexShader.vertexshader", "SimpleFragmentShader.fragmentshader");
    if (o.loop == "03") programID = LoadShaders("SimpleTransform.vertexshader", "SingleColor.fragmentshader");
    if (cube) programID = LoadShaders("TransformVertexShader.vertexshader", "ColorFragmentShader.fragmentshader");
    if (o.loop != "01" && !programID) return 1;  // LoadShaders said why
    if (o.loop == "02" || o.loop == "03") vertexbuffer = makeBuffer(sizeof(triangle), triangle);
    if (cube) {
        vertexbuffer = makeBuffer(sizeof(ogl::cube::g_vertex_buffer_data), ogl::cube::g_vertex_buffer_data);
        colorbuffer = makeBuffer(sizeof(colors), colors);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
    }
    if (o.loop == "18") {
        billboardProgram = LoadShaders("Billboard.vertexshader", "Billboard.fragmentshader", {{"BILLBOARD_MODE", 0}});
        Texture = loadDDS("ExampleBillboard.DDS");
        if (!billboardProgram || !Texture) return 1;
        glBindTexture(GL_TEXTURE_2D, Texture);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);  // the lesson's trilinear
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        cornerbuffer = makeBuffer(sizeof(corners), corners);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    GLint MatrixID = programID ? glGetUniformLocation(programID, "MVP") : -1;
    // The health bar's uniforms, found once as the text does (not each frame: the floor would be slower).
    GLint TextureID = -1, CameraRightID = -1, CameraUpID = -1, BillboardPosID = -1, BillboardSizeID = -1,
          LifeLevelID = -1, ViewProjMatrixID = -1;
    if (billboardProgram) {
        TextureID = glGetUniformLocation(billboardProgram, "myTextureSampler");
        CameraRightID = glGetUniformLocation(billboardProgram, "CameraRight_worldspace");
        CameraUpID = glGetUniformLocation(billboardProgram, "CameraUp_worldspace");
        BillboardPosID = glGetUniformLocation(billboardProgram, "BillboardPos");
        BillboardSizeID = glGetUniformLocation(billboardProgram, "BillboardSize");
        LifeLevelID = glGetUniformLocation(billboardProgram, "LifeLevel");
        ViewProjMatrixID = glGetUniformLocation(billboardProgram, "VP");
    }
    glm::mat4 Projection = glm::perspective(glm::radians(45.0f), float(fw) / float(fh), 0.1f, 100.0f);

    // Lesson 18's camera: the text's computeMatricesFromInputs (cursor, arrows, its start pose).
    glm::vec3 position(0, 0, 5);
    float horizontalAngle = 3.14159265f, verticalAngle = 0.0f, speed = 3.0f, mouseSpeed = 0.005f;
    double lastTime = glfwGetTime();
    if (o.loop == "18") glfwSetCursorPos(window, fw / 2.0, fh / 2.0);

    std::vector<double> frameMs;
    double frameStart = seconds();
    for (int frame = 0; frame < o.frames && !glfwWindowShouldClose(window); ++frame) {
        if (cube) glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        else glClear(GL_COLOR_BUFFER_BIT);

        glm::mat4 View = glm::lookAt(glm::vec3(4, 3, o.loop == "03" ? 3 : -3), glm::vec3(0), glm::vec3(0, 1, 0));
        glm::mat4 Model = o.loop == "18" ? glm::scale(glm::mat4(1.0f), glm::vec3(0.2f)) : glm::mat4(1.0f);
        if (o.loop == "18") {
            double now = glfwGetTime();
            float deltaTime = float(now - lastTime);
            lastTime = now;
            // The text's mouse: the turn is the cursor's distance from the centre, put back there.
            double xpos, ypos;
            glfwGetCursorPos(window, &xpos, &ypos);
            glfwSetCursorPos(window, fw / 2.0, fh / 2.0);
            horizontalAngle += mouseSpeed * float(fw / 2.0 - xpos);
            verticalAngle += mouseSpeed * float(fh / 2.0 - ypos);
            glm::vec3 direction(std::cos(verticalAngle) * std::sin(horizontalAngle), std::sin(verticalAngle),
                                std::cos(verticalAngle) * std::cos(horizontalAngle));
            glm::vec3 right(std::sin(horizontalAngle - 3.14159265f / 2.0f), 0,
                            std::cos(horizontalAngle - 3.14159265f / 2.0f));
            if (glfwGetKey(window, GLFW_KEY_UP) == GLFW_PRESS) position += direction * deltaTime * speed;
            if (glfwGetKey(window, GLFW_KEY_DOWN) == GLFW_PRESS) position -= direction * deltaTime * speed;
            if (glfwGetKey(window, GLFW_KEY_RIGHT) == GLFW_PRESS) position += right * deltaTime * speed;
            if (glfwGetKey(window, GLFW_KEY_LEFT) == GLFW_PRESS) position -= right * deltaTime * speed;
            View = glm::lookAt(position, position + direction, glm::cross(right, direction));
        }
        glm::mat4 MVP = Projection * View * Model;

        if (programID) {
            glUseProgram(programID);
            if (MatrixID >= 0) glUniformMatrix4fv(MatrixID, 1, GL_FALSE, &MVP[0][0]);
            attribute(0, vertexbuffer);
            if (cube) attribute(1, colorbuffer);
            glDrawArrays(GL_TRIANGLES, 0, cube ? 12 * 3 : 3);
            glDisableVertexAttribArray(0);
            glDisableVertexAttribArray(1);
        }
        if (o.loop == "18") {  // the health bar, solution 2 (3D, facing the camera)
            glm::mat4 VP = Projection * View;
            glm::vec3 CameraRight(View[0][0], View[1][0], View[2][0]), CameraUp(View[0][1], View[1][1], View[2][1]);
            glm::vec3 BillboardPos(0.0f, 0.5f, 0.0f);
            glm::vec2 BillboardSize(1.0f, 0.125f);
            // The text uses glfwGetTime(); the lessons' default --dt 1/60 gives a picture a test can compare.
            float LifeLevel = float(std::sin(frame / 60.0) * 0.1 + 0.7);
            glEnable(GL_BLEND);
            glUseProgram(billboardProgram);
            glActiveTexture(GL_TEXTURE0);
            glBindTexture(GL_TEXTURE_2D, Texture);
            glUniform1i(TextureID, 0);
            glUniform3fv(CameraRightID, 1, &CameraRight[0]);
            glUniform3fv(CameraUpID, 1, &CameraUp[0]);
            glUniform3fv(BillboardPosID, 1, &BillboardPos[0]);
            glUniform2fv(BillboardSizeID, 1, &BillboardSize[0]);
            glUniform1f(LifeLevelID, LifeLevel);
            glUniformMatrix4fv(ViewProjMatrixID, 1, GL_FALSE, &VP[0][0]);
            attribute(0, cornerbuffer);
            glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
            glDisableVertexAttribArray(0);
            glDisable(GL_BLEND);
        }

        if (frame + 1 == o.frames && !o.screenshot.empty() && !saveScreenshot(o.screenshot, fw, fh)) return 1;
        glfwSwapBuffers(window);
        glfwPollEvents();
        glFinish();
        double now = seconds();
        if (frame >= o.warmup) frameMs.push_back((now - frameStart) * 1000.0);
        frameStart = now;
    }
    GLenum error = glGetError();

    glDeleteBuffers(1, &vertexbuffer);
    glDeleteBuffers(1, &colorbuffer);
    glDeleteBuffers(1, &cornerbuffer);
    glDeleteTextures(1, &Texture);
    glDeleteProgram(programID);
    glDeleteProgram(billboardProgram);
    glDeleteVertexArrays(1, &VertexArrayID);
    ogl::pinMesaDrivers();  // as the lessons' window does: LeakSanitizer then names Mesa's allocations
    glfwTerminate();
    if (error != GL_NO_ERROR || frameMs.empty()) {
        std::fprintf(stderr, "bare_loops: %s\n", frameMs.empty() ? "the window closed early" : "a GL error");
        return 1;
    }

    std::vector<double> sorted = frameMs;
    std::sort(sorted.begin(), sorted.end());
    auto at = [&](double q) { return sorted[std::min(sorted.size() - 1, size_t(q * double(sorted.size())))]; };
    std::printf("{\"loop\":\"%s\",\"size\":[%d,%d],\"frames\":%d,\"warmup\":%d,"
                "\"frame_ms\":{\"median\":%.4f,\"p95\":%.4f,\"min\":%.4f,\"max\":%.4f}}\n",
                o.loop.c_str(), fw, fh, o.frames, o.warmup, at(0.5), at(0.95), sorted.front(), sorted.back());
    return 0;
}
