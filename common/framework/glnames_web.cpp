// glnames.hpp in the web build: emscripten hands out every GL name (of every kind) from one
// counter, GL.counter, so the highest name of any kind is below it.
#include "glnames.hpp"

#include <emscripten.h>

namespace ogl {

EM_JS(unsigned, nextGLName, (), { return GL.counter; });

void trackGLNames() {}  // nothing to wrap: the counter is there from the start

GLuint highestGLName(GLNameKind) { return nextGLName() - 1; }

}  // namespace ogl
