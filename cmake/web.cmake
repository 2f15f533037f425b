# The web build: every lesson and the playground as a page in out/web/, through emscripten
# (Debian's 3.1.6) on WebGL 2. Included by the top CMakeLists.txt when EMSCRIPTEN is set; the
# lesson folders' own CMakeLists.txt are the same as for the native build.
#
# Not built here: tools/ (assetgen and imgdiff come from the native build, OGL_HOST_BUILD), the
# tests of the native build, bench/ and misc05_picking (the original code's picking program is
# not one of the text's lessons, and its physics method needs Bullet).

# The files each page preloads: build-web/files/<lesson>/, apart from CMake's own files.
set(OGL_FILES_ROOT ${CMAKE_BINARY_DIR}/files)
set(OGL_HOST_BUILD "${CMAKE_SOURCE_DIR}/build" CACHE PATH
    "The native build whose generated assets (assets/) and tools (tools/imgdiff) the web build uses")
set(OGL_WEB_OUT "${CMAKE_SOURCE_DIR}/out/web" CACHE PATH "Where the pages go")
if(NOT EXISTS "${OGL_HOST_BUILD}/assets/suzanne.obj")
  message(FATAL_ERROR "The web build takes its assets from the native build, and ${OGL_HOST_BUILD}/assets "
          "has none: build it first (cmake --preset default && cmake --build --preset default), "
          "or run scripts/web.sh, which does")
endif()

# glm and stb are header-only: their Debian folders, without the rest of /usr/include (which is
# the host's libc, not emscripten's).
find_path(GLM_PARENT glm/glm.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATHS /usr/include/stb NO_CMAKE_FIND_ROOT_PATH REQUIRED)
set(OGL_WEB_INCLUDE "${CMAKE_BINARY_DIR}/web-include")
file(MAKE_DIRECTORY ${OGL_WEB_INCLUDE})
file(CREATE_LINK ${GLM_PARENT}/glm ${OGL_WEB_INCLUDE}/glm SYMBOLIC)
add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${OGL_WEB_INCLUDE})

# emscripten's <GLFW/glfw3.h> includes desktop GL 1.x declarations unless told ES 3 (our GLEW's).
add_compile_definitions(GLFW_INCLUDE_ES3)
set(OGL_WEB_LINK_OPTIONS
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  # The lessons' `while (app.frame())` loop stays as the text writes it: App::frame() yields to
  # the browser once a frame (common/framework/context_web.cpp), which ASYNCIFY makes possible.
  # emscripten_set_main_loop would need each lesson's loop body cut out into a callback.
  -sASYNCIFY -sASYNCIFY_STACK_SIZE=65536
  -sALLOW_MEMORY_GROWTH=1 -sEXIT_RUNTIME=1 -sFORCE_FILESYSTEM=1
  -sEXPORTED_RUNTIME_METHODS=FS,UTF8ToString,stringToUTF8,lengthBytesUTF8
  "-sEXPORTED_FUNCTIONS=_main,_malloc,_free,_ogl_web_knobs,_ogl_web_set,_ogl_web_status,_ogl_web_screenshot"
  -sMINIFY_HTML=0  # Debian packages no htmlmin
  -sGL_PREINITIALIZED_CONTEXT=0)

# ogl_web_lesson(<lesson>): called by ogl_add_lesson. The page out/web/<lesson>.html, with the
# lesson's folder (its shaders and assets, as the native build lays them out) preloaded as
# /<lesson> in the page's file system.
function(ogl_web_lesson name)
  set(files_dir ${OGL_FILES_ROOT}/${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${OGL_WEB_OUT} SUFFIX ".html")
  target_link_options(${name} PRIVATE ${OGL_WEB_LINK_OPTIONS}
    "SHELL:--shell-file ${CMAKE_SOURCE_DIR}/common/web/shell.html")
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${CMAKE_SOURCE_DIR}/common/web/shell.html)
  if(shaders)  # ogl_add_lesson's; a lesson without files (lesson 1) has nothing to preload
    ogl_web_preload(${name})
  endif()
endfunction()

function(ogl_web_preload name)
  get_property(done TARGET ${name} PROPERTY OGL_WEB_PRELOADED)
  if(NOT done)
    target_link_options(${name} PRIVATE "SHELL:--preload-file ${OGL_FILES_ROOT}/${name}@/${name}")
    set_property(TARGET ${name} PROPERTY OGL_WEB_PRELOADED TRUE)
  endif()
endfunction()

# ogl_lesson_assets(<lesson-target> <file>...): the native build's generated assets, copied next
# to the lesson's shaders so that they are preloaded with them.
function(ogl_lesson_assets target)
  set(out_dir ${OGL_FILES_ROOT}/${target})
  set(copies)
  foreach(file ${ARGN})
    add_custom_command(OUTPUT ${out_dir}/${file}
      COMMAND ${CMAKE_COMMAND} -E copy ${OGL_HOST_BUILD}/assets/${file} ${out_dir}/${file}
      DEPENDS ${OGL_HOST_BUILD}/assets/${file} COMMENT "Copying ${target}/${file}" VERBATIM)
    list(APPEND copies ${out_dir}/${file})
  endforeach()
  add_custom_target(${target}_assets DEPENDS ${copies})
  add_dependencies(${target} ${target}_assets)
  ogl_web_preload(${target})
endfunction()

# ogl_web_pages(): the gallery (out/web/index.html) and the tests that load every page in
# headless Chromium (tests/web).
function(ogl_web_pages)
  get_property(lessons GLOBAL PROPERTY OGL_LESSONS)
  add_custom_target(web_index ALL
    COMMAND ${CMAKE_SOURCE_DIR}/tests/web/make_index.py ${CMAKE_SOURCE_DIR} ${OGL_WEB_OUT} ${lessons}
    DEPENDS ${CMAKE_SOURCE_DIR}/tests/web/make_index.py
    COMMENT "Writing ${OGL_WEB_OUT}/index.html" VERBATIM)
  if(OGL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(${CMAKE_SOURCE_DIR}/tests/web ${CMAKE_BINARY_DIR}/tests/web)
  endif()
endfunction()
