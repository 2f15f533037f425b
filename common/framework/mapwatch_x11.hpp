// Whether a GLFW window is mapped on its X server, known without asking the server each frame.
// GLFW 3.3 tells of iconify (the window manager's WM_STATE) but not of a bare unmap (no window
// manager, or one that only unmaps), and glfwGetWindowAttrib(GLFW_VISIBLE) is a round trip to the
// server. This keeps a second connection that only listens for the window's map and unmap events.
#pragma once

struct GLFWwindow;

namespace ogl {

class MapWatch {
public:
    MapWatch() = default;
    MapWatch(const MapWatch&) = delete;
    MapWatch& operator=(const MapWatch&) = delete;
    ~MapWatch();
    // False when the window is not an X11 one or the display cannot be opened a second time;
    // then mapped() asks GLFW each time.
    bool start(GLFWwindow* window);
    // Reads the events that came since it last read them (no round trip: a read of what is
    // queued), every 8th call while the window is mapped.
    bool mapped();

private:
    GLFWwindow* window_ = nullptr;
    void* display_ = nullptr;  // Display*, kept out of this header: Xlib's macros (None, Bool...) leak
    unsigned long xwindow_ = 0;
    bool mapped_ = true;
    unsigned calls_ = 0;
};

}  // namespace ogl
