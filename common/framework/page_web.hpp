// The web build's page (page_web.cpp): what the App tells it.
#pragma once

namespace ogl::web {

// The lesson is done and main() returns `status` (shown on the page, read by the tests).
void lessonEnded(int status);

}  // namespace ogl::web
