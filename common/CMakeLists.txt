# Every .cpp here and in framework/ is part of ogl_common (one concern per file, see STYLE.md):
# the top level holds the text's common/ (shader, texture and its decoders, objloader, vboindexer,
# tangentspace, text2D, controls, quaternion_utils); framework/ holds the suite's own machinery.
file(GLOB ogl_common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/framework/*.cpp)
# *_web.cpp: the web build's context, overlay, GL names and page bridge, in place of the
# native contexts, the ImGui overlay and GLEW's function pointers.
set(ogl_web_sources ${ogl_common_sources})
list(FILTER ogl_web_sources INCLUDE REGEX "_web\\.cpp$")
list(FILTER ogl_common_sources EXCLUDE REGEX "_web\\.cpp$")
if(EMSCRIPTEN)
  list(FILTER ogl_common_sources EXCLUDE REGEX "framework/(context_(egl|osmesa|headless|window)|overlay|glnames|mapwatch_x11)\\.cpp$")
  list(APPEND ogl_common_sources ${ogl_web_sources})
endif()
add_library(ogl_common STATIC ${ogl_common_sources})
target_include_directories(ogl_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR})
target_include_directories(ogl_common SYSTEM PUBLIC ${STB_INCLUDE_DIR})
target_compile_options(ogl_common PRIVATE ${OGL_WARNINGS})
if(EMSCRIPTEN)
  # common/web/GL/glew.h before emscripten's own GL/glew.h, for every user of ogl_common.
  target_include_directories(ogl_common BEFORE PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/web)
  target_link_libraries(ogl_common PUBLIC glm::glm)
else()
  target_link_libraries(ogl_common PUBLIC
    GLEW::GLEW OpenGL::GL OpenGL::EGL glfw X11::X11 glm::glm PkgConfig::OSMESA PkgConfig::IMGUI ${CMAKE_DL_LIBS})
  # glXGetProcAddressARB in context_osmesa.cpp must reach libGLEW from the executable.
  target_link_options(ogl_common INTERFACE "LINKER:--export-dynamic-symbol=glXGetProcAddressARB")
endif()
