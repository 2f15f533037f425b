cmake_minimum_required(VERSION 3.25)
project(Tutorials LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Please build outside the source folder, e.g. cmake --preset default")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(OGL_BUILD_TESTS "Build the tests" ON)

# Dependencies: all from Debian's packages (scripts/install-deps.sh).
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_package(GLEW 2.1 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

set(OGL_WARNINGS -Wall -Wextra)
if(OGL_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(common)
add_subdirectory(tools)

# ogl_add_lesson(<name> <sources...>)
# Builds build/<name>/<name> and copies the lesson's shaders beside it. The copies are
# build steps with the source shader as dependency, so `cmake --build` refreshes them.
function(ogl_add_lesson name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ogl_common)
  target_compile_options(${name} PRIVATE ${OGL_WARNINGS})
  target_compile_definitions(${name} PRIVATE OGL_LESSON_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  set(out_dir ${CMAKE_BINARY_DIR}/${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${out_dir})
  file(GLOB shaders CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/*.vertexshader ${CMAKE_CURRENT_SOURCE_DIR}/*.fragmentshader)
  set(copies)
  foreach(shader ${shaders})
    get_filename_component(file ${shader} NAME)
    add_custom_command(OUTPUT ${out_dir}/${file}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${shader} ${out_dir}/${file}
      DEPENDS ${shader} COMMENT "Copying ${name}/${file}" VERBATIM)
    list(APPEND copies ${out_dir}/${file})
  endforeach()
  add_custom_target(${name}_files DEPENDS ${copies})
  add_dependencies(${name} ${name}_files)
  set_property(GLOBAL APPEND PROPERTY OGL_LESSONS ${name})
endfunction()

add_subdirectory(playground)
add_subdirectory(tutorial01_window)
add_subdirectory(tutorial02_red_triangle)
add_subdirectory(tutorial03_matrices)
add_subdirectory(tutorial04_colored_cube)
add_subdirectory(tutorial05_textured_cube)
add_subdirectory(tutorial06_keyboard_and_mouse)
add_subdirectory(tutorial07_model_loading)
add_subdirectory(tutorial08_basic_shading)
add_subdirectory(tutorial09_vbo_indexing)
add_subdirectory(tutorial10_transparency)
add_subdirectory(tutorial11_2d_text)
add_subdirectory(tutorial12_extensions)
add_subdirectory(tutorial13_normal_mapping)
add_subdirectory(tutorial14_render_to_texture)
add_subdirectory(tutorial17_rotations)
add_subdirectory(tutorial18_particles)

add_subdirectory(bench)

if(OGL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
