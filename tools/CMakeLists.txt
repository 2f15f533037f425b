add_executable(imgdiff imgdiff.cpp)
target_link_libraries(imgdiff PRIVATE ogl_common)
target_compile_options(imgdiff PRIVATE ${OGL_WARNINGS})
set_target_properties(imgdiff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# assetgen: every lesson asset, generated from code at build time into ${CMAKE_BINARY_DIR}/assets/ (DESIGN §5).
file(GLOB assetgen_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/*.cpp)
add_executable(assetgen ${assetgen_sources})
target_link_libraries(assetgen PRIVATE ogl_common)
target_compile_options(assetgen PRIVATE ${OGL_WARNINGS})
set_target_properties(assetgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# The files assetgen writes (`assetgen --list`; the test below keeps the two lists equal).
set(OGL_ASSET_FILES
  uvtemplate.bmp uvtemplate.tga uvtemplate.DDS uvmap.DDS
  cube.obj cube.mtl suzanne.obj
  cylinder.obj cylinder.mtl diffuse.DDS normal.bmp specular.DDS
  Holstein.DDS
  particle.DDS ExampleBillboard.DDS)
set(OGL_ASSET_DIR ${CMAKE_BINARY_DIR}/assets)
set_property(GLOBAL PROPERTY OGL_ASSET_FILES ${OGL_ASSET_FILES})
set_property(GLOBAL PROPERTY OGL_ASSET_DIR ${OGL_ASSET_DIR})
list(TRANSFORM OGL_ASSET_FILES PREPEND ${OGL_ASSET_DIR}/ OUTPUT_VARIABLE asset_paths)
add_custom_command(OUTPUT ${asset_paths}
  COMMAND assetgen --out ${OGL_ASSET_DIR} ${OGL_ASSET_FILES}
  DEPENDS assetgen
  COMMENT "Generating lesson assets in ${OGL_ASSET_DIR}" VERBATIM)
add_custom_target(ogl_assets ALL DEPENDS ${asset_paths})

# ogl_lesson_assets(<lesson-target> <file>...)
# Copies generated assets next to the lesson: ${CMAKE_BINARY_DIR}/assets/<file> to
# ${CMAKE_BINARY_DIR}/<lesson-target>/<file>, as build steps, so `cmake --build` alone regenerates and
# recopies. `copy` rather than copy_if_different: a regenerated file has the same bytes but a newer
# time, and a copy left older than its source would be redone on every build.
function(ogl_lesson_assets target)
  get_property(known GLOBAL PROPERTY OGL_ASSET_FILES)
  get_property(asset_dir GLOBAL PROPERTY OGL_ASSET_DIR)
  set(out_dir ${CMAKE_BINARY_DIR}/${target})
  set(copies)
  foreach(file ${ARGN})
    if(NOT file IN_LIST known)
      message(FATAL_ERROR "ogl_lesson_assets(${target}): '${file}' is not an asset of tools/assetgen (${known})")
    endif()
    add_custom_command(OUTPUT ${out_dir}/${file}
      COMMAND ${CMAKE_COMMAND} -E copy ${asset_dir}/${file} ${out_dir}/${file}
      DEPENDS ${asset_dir}/${file} COMMENT "Copying ${target}/${file}" VERBATIM)
    list(APPEND copies ${out_dir}/${file})
  endforeach()
  add_custom_target(${target}_assets DEPENDS ${copies})
  add_dependencies(${target}_assets ogl_assets)
  add_dependencies(${target} ${target}_assets)
endfunction()

if(OGL_BUILD_TESTS)
  add_test(NAME assetgen.ListMatchesCMake
    COMMAND ${CMAKE_COMMAND} -DASSETGEN=$<TARGET_FILE:assetgen> "-DEXPECTED=${OGL_ASSET_FILES}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/check_list.cmake)
  set_tests_properties(assetgen.ListMatchesCMake PROPERTIES LABELS unit)
endif()
