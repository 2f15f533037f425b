// The overlay (DESIGN §9): Dear ImGui over the lesson, in a `ui` pass at the end of the frame.
// The lesson's title and renderer, the last few hundred frame times with their median, each
// pass's CPU and GPU times (rolling medians), and one widget per knob, made from its declaration:
// flag -> checkbox, choice -> combo, number -> slider, vec3 -> three drags, text -> input field.
// A widget's change goes through App::set, the path --set takes too. F1 shows and hides it.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace ogl {

class App;

class Overlay {
public:
    Overlay();
    ~Overlay();
    // ImGui's context, its GLFW input when there is a window (nullptr headless), and the GL
    // objects to draw it. False, with the reason in `error`, if they cannot be made.
    bool init(void* glfwWindow, std::string& error);
    // Deletes the GL objects and ImGui's context (the GL context must still be current).
    void shutdown();
    bool ready() const;
    // Lays out and draws one frame of the overlay into the bound framebuffer. `verbose`: print
    // where each knob's widget is, the first time (for scripted clicks).
    void draw(App& app, int width, int height, double deltaTime, bool verbose);
    // Whether the last frame's overlay had the mouse (hovered, or a widget held) or the
    // keyboard (a text field): then the camera leaves them alone.
    bool wantsMouse() const;
    bool wantsKeyboard() const;
    // Whether the overlay's window covers this point (window pixels), as last drawn: a press
    // there belongs to the overlay even before ImGui has seen it.
    bool covers(double x, double y) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ogl
