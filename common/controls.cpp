#include "controls.hpp"

#include <GL/glew.h>
#include <GLFW/glfw3.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "app.hpp"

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
    // Right vector: always horizontal (π/2 exactly; the text's 3.14f/2 tilts it a little)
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
    projection_ = glm::perspective(glm::radians(fov_), aspect, 0.1f, 100.0f);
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
    return Knob::text("camera", "0,0,5,180,0", "start pose x,y,z,yaw,pitch in degrees (yaw 180 looks toward -Z)",
                      [](const std::string& v) { return Controls().setPose(v); });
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

void captureCursor(GLFWwindow* window) {
    glfwSetInputMode(window, GLFW_CURSOR, GLFW_CURSOR_DISABLED);
    if (glfwRawMouseMotionSupported()) glfwSetInputMode(window, GLFW_RAW_MOUSE_MOTION, GLFW_TRUE);
    g_nextScroll = glfwSetScrollCallback(window, onScroll);
    g_nextEnter = glfwSetCursorEnterCallback(window, onCursorEnter);
    g_nextFocus = glfwSetWindowFocusCallback(window, onFocus);
    g_focused = glfwGetWindowAttrib(window, GLFW_FOCUSED) == GLFW_TRUE;
    g_settleFrames = kSettleFrames;
}
}  // namespace

}  // namespace ogl

void computeMatricesFromInputs() {
    using namespace ogl;
    App* app = App::current();
    Controls& c = controls();
    InputState in;
    static bool started = false;
    GLFWwindow* window = app ? static_cast<GLFWwindow*>(app->nativeWindow()) : nullptr;
    if (!started) {
        started = true;
        if (app && app->hasKnob("camera")) c.setPose(app->knob("camera"));  // checked by the parser
        if (window) captureCursor(window);
    }
    if (app) {
        in.width = app->width();
        in.height = app->height();
        in.deltaTime = app->deltaTime();
    }
    if (window) {
        glfwGetCursorPos(window, &in.cursorX, &in.cursorY);
        in.settle = g_settleFrames > 0 || !g_focused;  // an unfocused window has no mouse to follow
        if (g_settleFrames > 0) --g_settleFrames;
        auto down = [&](int a, int b) {
            return glfwGetKey(window, a) == GLFW_PRESS || glfwGetKey(window, b) == GLFW_PRESS;
        };
        in.forward = down(GLFW_KEY_UP, GLFW_KEY_W);
        in.back = down(GLFW_KEY_DOWN, GLFW_KEY_S);
        in.right = down(GLFW_KEY_RIGHT, GLFW_KEY_D);
        in.left = down(GLFW_KEY_LEFT, GLFW_KEY_A);
        in.scroll = g_scroll;
        g_scroll = 0;
    }
    c.update(in);
}

glm::mat4 getViewMatrix() { return ogl::controls().viewMatrix(); }
glm::mat4 getProjectionMatrix() { return ogl::controls().projectionMatrix(); }
