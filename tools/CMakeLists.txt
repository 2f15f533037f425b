add_executable(imgdiff imgdiff.cpp)
target_link_libraries(imgdiff PRIVATE ogl_common)
target_compile_options(imgdiff PRIVATE ${OGL_WARNINGS})
set_target_properties(imgdiff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# assetgen: every lesson asset, generated from code at build time into ${CMAKE_BINARY_DIR}/assets/ (DESIGN §5).
file(GLOB assetgen_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/*.cpp)
# Its canvas and file writers are a library of their own: tools/lightmapbaker writes its DDS with them.
set(assetgen_format_sources ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/raster.cpp ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/writers.cpp)
list(REMOVE_ITEM assetgen_sources ${assetgen_format_sources})
add_library(assetgen_formats STATIC ${assetgen_format_sources})
target_link_libraries(assetgen_formats PUBLIC ogl_common)
target_compile_options(assetgen_formats PRIVATE ${OGL_WARNINGS})
add_executable(assetgen ${assetgen_sources})
target_link_libraries(assetgen PRIVATE assetgen_formats ogl_common)
target_compile_options(assetgen PRIVATE ${OGL_WARNINGS})
set_target_properties(assetgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)

# The files assetgen writes (`assetgen --list`; the test below keeps the two lists equal).
set(OGL_ASSET_FILES
  uvtemplate.bmp uvtemplate.tga uvtemplate.DDS uvmap.DDS
  uvtemplate_dxt3.DDS uvtemplate_dxt5.DDS uvtemplate_rgba.DDS
  uvtemplate_nomips.DDS uvtemplate_dxt3_nomips.DDS uvtemplate_dxt5_nomips.DDS uvtemplate_rgba_nomips.DDS
  cube.obj cube.mtl suzanne.obj room_thickwalls.obj shadow_field.obj room.obj
  cylinder.obj cylinder.mtl diffuse.DDS normal.bmp specular.DDS
  Holstein.DDS
  particle.DDS particle_atlas.DDS particle.mesh ExampleBillboard.DDS)
set(OGL_ASSET_DIR ${CMAKE_BINARY_DIR}/assets)
set_property(GLOBAL PROPERTY OGL_ASSET_FILES ${OGL_ASSET_FILES})
set_property(GLOBAL PROPERTY OGL_ASSET_DIR ${OGL_ASSET_DIR})
list(TRANSFORM OGL_ASSET_FILES PREPEND ${OGL_ASSET_DIR}/ OUTPUT_VARIABLE asset_paths)
add_custom_command(OUTPUT ${asset_paths}
  COMMAND assetgen --out ${OGL_ASSET_DIR} ${OGL_ASSET_FILES}
  DEPENDS assetgen
  COMMENT "Generating lesson assets in ${OGL_ASSET_DIR}" VERBATIM)

# lightmapbaker: bakes lesson 15's lightmap.DDS from the generated room.obj. Baked files are a list of
# their own (`assetgen --list` does not name them), which ogl_lesson_assets accepts as well.
find_package(Threads REQUIRED)
add_library(lightmap_bake STATIC lightmapbaker/bvh.cpp lightmapbaker/bake.cpp)
target_link_libraries(lightmap_bake PUBLIC assetgen_formats ogl_common Threads::Threads)
target_compile_options(lightmap_bake PRIVATE ${OGL_WARNINGS})
add_executable(lightmapbaker lightmapbaker/main.cpp)
target_link_libraries(lightmapbaker PRIVATE lightmap_bake)
target_compile_options(lightmapbaker PRIVATE ${OGL_WARNINGS})
set_target_properties(lightmapbaker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
set(OGL_BAKED_ASSET_FILES lightmap.DDS)
set_property(GLOBAL APPEND PROPERTY OGL_ASSET_FILES ${OGL_BAKED_ASSET_FILES})
# 1024 texels, 32 samples: about 6 s of CPU (3 s on 2 idle cores), noise 1.4/255.
add_custom_command(OUTPUT ${OGL_ASSET_DIR}/lightmap.DDS
  COMMAND lightmapbaker --obj ${OGL_ASSET_DIR}/room.obj --out ${OGL_ASSET_DIR}/lightmap.DDS --size 1024 --samples 32
  DEPENDS lightmapbaker ${OGL_ASSET_DIR}/room.obj
  COMMENT "Baking ${OGL_ASSET_DIR}/lightmap.DDS" VERBATIM)
add_custom_target(ogl_assets ALL DEPENDS ${asset_paths} ${OGL_ASSET_DIR}/lightmap.DDS)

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

# shadowtruth: lesson 16's shadows against ray-traced ones, through the baker's BVH.
add_library(shadow_truth STATIC shadowtruth/truth.cpp)
target_link_libraries(shadow_truth PUBLIC lightmap_bake ogl_common Threads::Threads)
target_compile_options(shadow_truth PRIVATE ${OGL_WARNINGS})
add_executable(shadowtruth shadowtruth/main.cpp)
target_link_libraries(shadowtruth PRIVATE shadow_truth)
target_compile_options(shadowtruth PRIVATE ${OGL_WARNINGS})
set_target_properties(shadowtruth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
