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
    // Reading the connection is a system call or two (3 us a frame here, 1 % of lesson 1's
    // window frame): while shown, read it every 8th call, so an unmap stops the drawing within 8
    // frames; while hidden, at every call (the App's wait asks 10 times a second).
    if (mapped_ && ++calls_ % 8 != 0) return true;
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
