// The overlay in the web build: the page's controls beside the canvas are the overlay there
// (common/web/shell.html, made from the same knob declarations); Debian has no Dear ImGui for
// emscripten. F1 or --ui on say so once.
#include "overlay.hpp"

namespace ogl {

struct Overlay::Impl {};

Overlay::Overlay() = default;
Overlay::~Overlay() = default;
bool Overlay::ready() const { return false; }
bool Overlay::init(void*, std::string& error) {
    error = "on the web the page's controls beside the canvas are the overlay";
    return false;
}
void Overlay::shutdown() {}
void Overlay::draw(App&, int, int, double, bool) {}
bool Overlay::wantsMouse() const { return false; }
bool Overlay::wantsKeyboard() const { return false; }
bool Overlay::covers(double, double) const { return false; }

}  // namespace ogl
