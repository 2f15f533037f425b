#include "mapwatch_x11.hpp"

#include <GLFW/glfw3.h>
#include <X11/Xlib.h>

// GLFW's native-access functions for X11, declared here: <GLFW/glfw3native.h> would also need
// the XRandR headers (libxrandr-dev) for a type these two do not use.
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}

namespace ogl {

MapWatch::~MapWatch() {
    if (display_) XCloseDisplay(static_cast<Display*>(display_));
}

bool MapWatch::start(GLFWwindow* window) {
    window_ = window;
    Display* glfwDisplay = glfwGetX11Display();
    Window xwindow = glfwGetX11Window(window);
    if (!glfwDisplay || !xwindow) return false;
    Display* display = XOpenDisplay(DisplayString(glfwDisplay));
    if (!display) return false;
    // Listening before asking the state: a change between the two still arrives as an event.
    XSelectInput(display, xwindow, StructureNotifyMask);
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(display, xwindow, &attributes)) {
        XCloseDisplay(display);
        return false;
    }
    display_ = display;
    xwindow_ = xwindow;
    mapped_ = attributes.map_state != IsUnmapped;
    return true;
}

bool MapWatch::mapped() {
    if (!display_) return window_ && glfwGetWindowAttrib(window_, GLFW_VISIBLE);
    Display* display = static_cast<Display*>(display_);
    while (XPending(display) > 0) {
        XEvent event;
        XNextEvent(display, &event);
        if (event.type == MapNotify) mapped_ = true;
        if (event.type == UnmapNotify) mapped_ = false;
    }
    return mapped_;
}

}  // namespace ogl
