#include "controls.hpp"

#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#endif

#include <GL/glew.h>
#include <GLFW/glfw3.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "framework/app.hpp"

namespace ogl {

glm::vec3 Controls::direction() const {
    // Spherical coordinates to Cartesian coordinates conversion
    return glm::vec3(std::cos(verticalAngle) * std::sin(horizontalAngle), std::sin(verticalAngle),
                     std::cos(verticalAngle) * std::cos(horizontalAngle));
}

void Controls::update(const InputState& in) {
    if (!haveCursor_ || in.settle) {  // no previous position to compare with: no turn
        lastX_ = in.cursorX;
        lastY_ = in.cursorY;
        haveCursor_ = true;
    }
    // Compute new orientation from how far the mouse moved since the last frame.
    horizontalAngle += mouseSpeed * float(lastX_ - in.cursorX);
    verticalAngle += mouseSpeed * float(lastY_ - in.cursorY);
    lastX_ = in.cursorX;
    lastY_ = in.cursorY;
    if (std::fabs(horizontalAngle) > float(M_PI))  // keep the yaw in [-π, π]: no precision lost to hours of turning
        horizontalAngle = float(std::remainder(double(horizontalAngle), 2.0 * M_PI));
    verticalAngle = glm::clamp(verticalAngle, -kMaxPitch, kMaxPitch);
    if (!std::isfinite(horizontalAngle)) horizontalAngle = 3.14159265f;
    if (!std::isfinite(verticalAngle)) verticalAngle = 0.0f;

    glm::vec3 dir = direction();
    // Right vector: horizontal, at exactly π/2 from the view (the text's 3.14f/2 is a little off)
    const float halfPi = 1.57079633f;
    glm::vec3 right = glm::vec3(std::sin(horizontalAngle - halfPi), 0, std::cos(horizontalAngle - halfPi));
    glm::vec3 up = glm::cross(right, dir);

    float step = float(in.deltaTime) * speed;
    if (in.forward) position += dir * step;
    if (in.back) position -= dir * step;
    if (in.right) position += right * step;
    if (in.left) position -= right * step;

    // The text's FoV = initialFoV - 5 * wheel; here the wheel steps the current value, within limits.
    fov_ = glm::clamp(fov_ - 5.0f * float(in.scroll), kMinFoV, kMaxFoV);

    float aspect = in.height > 0 ? float(in.width) / float(in.height) : 4.0f / 3.0f;
    projection_ = glm::perspective(glm::radians(fov_), aspect, 0.1f, farPlane);
    // Camera matrix
    view_ = glm::lookAt(position, position + dir, up);
}

bool Controls::setPose(const std::string& xyzYawPitch) {
    std::vector<double> v;
    if (!parseNumberList(xyzYawPitch, v, 5) || std::fabs(v[4]) > 90.0) return false;
    position = glm::vec3(float(v[0]), float(v[1]), float(v[2]));
    horizontalAngle = float(std::remainder(glm::radians(v[3]), 2.0 * M_PI));
    verticalAngle = glm::clamp(float(glm::radians(v[4])), -kMaxPitch, kMaxPitch);
    return true;
}

Knob cameraKnob() {
    return Knob::text("camera", "0,0,5,180,0", "the pose x,y,z,yaw,pitch in degrees (yaw 180 looks toward -Z)",
                      [](const std::string& v) { return Controls().setPose(v); },
                      // Poses that look at the origin, where every lesson's scene is.
                      {"0,0,5,180,0", "4,1,3,-126.87,-11.3", "3,2,4,-143.13,-21.8", "-3,1.5,4,143.13,-16.7"});
}

Controls& controls() {
    static Controls c;
    return c;
}

namespace {
// Why the camera no longer jumps when a lesson starts in a window (and why the text's code,
// which re-centres the cursor itself, does not need this): with GLFW_CURSOR_DISABLED, GLFW
// keeps a virtual cursor position, and three things move it without any mouse motion.
//  - Capturing the cursor warps the pointer to the window's centre; the X server delivers that
//    warp (and the one undoing a focus change) a poll or two later, when GLFW no longer
//    recognises it, so it reads as a move (measured under Xvfb: +128,+128 px on the 2nd frame).
//  - Entering the window sets the virtual position to the pointer's place in the window.
//  - Losing and regaining focus releases and re-captures the pointer (a warp again).
// So: raw motion where GLFW offers it (device deltas: no warp, no pointer acceleration), and
// for the frame of a capture, an enter or a focus change and the kSettleFrames - 1 after it, the
// cursor position is taken as the new reference instead of as motion. Motion in those few frames
// is dropped; none is invented.
constexpr int kSettleFrames = 3;
double g_scroll = 0;
int g_settleFrames = 0;
bool g_focused = true;
// The callbacks chain to any set before ours (an overlay may want the same events).
GLFWscrollfun g_nextScroll = nullptr;
GLFWcursorenterfun g_nextEnter = nullptr;
GLFWwindowfocusfun g_nextFocus = nullptr;
GLFWmousebuttonfun g_nextButton = nullptr;
std::vector<glm::ivec2> g_clicks;
bool g_wantClicks = false;  // kept only once a lesson takes them, so no other lesson's pile up
bool g_captured = false;

void onScroll(GLFWwindow* w, double xoffset, double yoffset) {
    g_scroll += yoffset;
    if (g_nextScroll) g_nextScroll(w, xoffset, yoffset);
}
void onCursorEnter(GLFWwindow* w, int entered) {
    g_settleFrames = kSettleFrames;
    if (g_nextEnter) g_nextEnter(w, entered);
}
void onFocus(GLFWwindow* w, int focused) {
    g_focused = focused == GLFW_TRUE;
    g_settleFrames = kSettleFrames;
    if (g_nextFocus) g_nextFocus(w, focused);
}

bool g_dragging = false;  // overlay shown: the right button went down outside it and is held

// A press is kept with where it happened: a quick click presses and releases between two
// polls, so polling the button each frame would miss it.
void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
    App* app = App::current();
    if (g_wantClicks && button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS && app) {
        double x = 0, y = 0;
        glfwGetCursorPos(w, &x, &y);
        bool onOverlay = !g_captured && (app->uiWantsMouse() || app->uiCovers(x, y));
        int ww = 0, wh = 0, fw = 0, fh = 0;
        glfwGetWindowSize(w, &ww, &wh);
        glfwGetFramebufferSize(w, &fw, &fh);
        if (!onOverlay && fw > 0 && fh > 0) g_clicks.push_back(clickPixel(x, y, ww, wh, fw, fh, !g_captured));
    }
    if (g_nextButton) g_nextButton(w, button, action, mods);
}

void listen(GLFWwindow* window) {
    g_nextButton = glfwSetMouseButtonCallback(window, onMouseButton);
#ifdef GLFW_RAW_MOUSE_MOTION  // GLFW 3.3; emscripten's GLFW is 3.2, and a page gets the browser's motion
    if (glfwRawMouseMotionSupported()) glfwSetInputMode(window, GLFW_RAW_MOUSE_MOTION, GLFW_TRUE);
#endif
    g_nextScroll = glfwSetScrollCallback(window, onScroll);
    g_nextEnter = glfwSetCursorEnterCallback(window, onCursorEnter);
    g_nextFocus = glfwSetWindowFocusCallback(window, onFocus);
    g_focused = glfwGetWindowAttrib(window, GLFW_FOCUSED) == GLFW_TRUE;
}

// The text's behaviour: the cursor disabled, every motion turns. While the overlay is shown the
// cursor is free, and captured only for a right-button drag begun outside the overlay.
void capture(GLFWwindow* window, bool captured) {
    if (captured == g_captured) return;
    g_captured = captured;
#ifdef __EMSCRIPTEN__
    (void)window;  // a page locks the pointer itself, on a click (wantsTurning)
#else
    glfwSetInputMode(window, GLFW_CURSOR, captured ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
#endif
    g_settleFrames = kSettleFrames;
}

bool wantsTurning(GLFWwindow* window, const App& app) {
#ifdef __EMSCRIPTEN__
    // A page may lock the pointer only inside a click's handler: a click on the canvas locks it
    // (the page's Module.elementPointerLock), ESC gives it back, and the camera turns while locked.
    (void)window;
    (void)app;
    EmscriptenPointerlockChangeEvent lock;
    return emscripten_get_pointerlock_status(&lock) == EMSCRIPTEN_RESULT_SUCCESS && lock.isActive;
#endif
    if (!app.uiShown()) return true;
    bool held = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    if (!held) {
        g_dragging = false;
    } else if (!g_dragging) {
        // A press where the overlay is (or while it has the mouse, a combo open) is the overlay's.
        double x = 0, y = 0;
        glfwGetCursorPos(window, &x, &y);
        g_dragging = !app.uiWantsMouse() && !app.uiCovers(x, y);
    }
    return g_dragging;
}
}  // namespace

}  // namespace ogl

namespace ogl {

namespace {
// The window of the current App, its callbacks installed on the first call.
GLFWwindow* listenedWindow() {
    App* app = App::current();
    static bool started = false;
    GLFWwindow* window = app ? static_cast<GLFWwindow*>(app->nativeWindow()) : nullptr;
    if (!started) {
        started = true;
        if (window) listen(window);
    }
    return window;
}
}  // namespace

glm::ivec2 clickPixel(double cursorX, double cursorY, int windowW, int windowH, int framebufferW, int framebufferH,
                      bool cursorFree) {
    if (!cursorFree || windowW <= 0 || windowH <= 0) return glm::ivec2(framebufferW / 2, framebufferH / 2);
    int x = int(std::floor(cursorX * framebufferW / windowW)), y = int(std::floor(cursorY * framebufferH / windowH));
    return glm::clamp(glm::ivec2(x, y), glm::ivec2(0), glm::ivec2(framebufferW - 1, framebufferH - 1));
}

std::vector<glm::ivec2> takeClicks() {
    listenedWindow();
    g_wantClicks = true;
    std::vector<glm::ivec2> clicks;
    clicks.swap(g_clicks);
    return clicks;
}

InputState readInputs() {
    App* app = App::current();
    Controls& c = controls();
    InputState in;
    GLFWwindow* window = listenedWindow();
    // The start pose, and a new one whenever --camera changes (checked by the parser or set()).
    if (app && app->hasKnob("camera") && app->changed("camera")) c.setPose(app->knob("camera"));
    if (app) {
        in.width = app->width();
        in.height = app->height();
        in.deltaTime = app->deltaTime();
    }
    if (window) {
        capture(window, wantsTurning(window, *app));
        glfwGetCursorPos(window, &in.cursorX, &in.cursorY);
        // An unfocused window has no mouse to follow; a free cursor (overlay shown) turns nothing.
        in.settle = g_settleFrames > 0 || !g_focused || !g_captured;
        if (g_settleFrames > 0) --g_settleFrames;
        auto down = [&](int a, int b) {
            return glfwGetKey(window, a) == GLFW_PRESS || glfwGetKey(window, b) == GLFW_PRESS;
        };
        if (!app->uiWantsKeyboard()) {  // keys typed into the overlay's text fields move nothing
            in.forward = down(GLFW_KEY_UP, GLFW_KEY_W);
            in.back = down(GLFW_KEY_DOWN, GLFW_KEY_S);
            in.right = down(GLFW_KEY_RIGHT, GLFW_KEY_D);
            in.left = down(GLFW_KEY_LEFT, GLFW_KEY_A);
        }
        if (!app->uiWantsMouse()) in.scroll = g_scroll;  // the wheel over the overlay scrolls it
        g_scroll = 0;
    }
    return in;
}

}  // namespace ogl

void computeMatricesFromInputs() { ogl::controls().update(ogl::readInputs()); }

glm::mat4 getViewMatrix() { return ogl::controls().viewMatrix(); }
glm::mat4 getProjectionMatrix() { return ogl::controls().projectionMatrix(); }
