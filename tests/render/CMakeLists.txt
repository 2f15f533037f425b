# Headless screenshot tests of every lesson on egl and osmesa (DESIGN §6), driven by cases.txt.
set(golden_dir ${CMAKE_SOURCE_DIR}/tests/golden)
set(out_dir ${CMAKE_BINARY_DIR}/tests/render/out)
file(STRINGS cases.txt case_lines ENCODING UTF-8)  # UTF-8: a case may print "àéç"
# A new line in cases.txt makes its tests at the next build, without a re-configure by hand.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cases.txt)
foreach(line ${case_lines})
  if(line MATCHES "^#" OR line STREQUAL "")
    continue()
  endif()
  separate_arguments(parts UNIX_COMMAND "${line}")
  list(POP_FRONT parts name lesson)
  # A lesson's later cases differ from its first in lesson code only, which the egl run covers;
  # their osmesa runs are labelled osmesa-variant so the sanitizer run can skip them (scripts/test.sh).
  set(osmesa_labels render)
  if(lesson IN_LIST lessons_seen)
    set(osmesa_labels "render;osmesa-variant")
  endif()
  list(APPEND lessons_seen ${lesson})
  foreach(backend egl osmesa)
    set(labels render)
    if(backend STREQUAL osmesa)
      set(labels "${osmesa_labels}")
    endif()
    add_test(NAME render.${name}.${backend}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_test.sh ${CMAKE_BINARY_DIR} ${golden_dir} ${out_dir}
              ${name} ${backend} ${lesson} ${parts})
    set_tests_properties(render.${name}.${backend} PROPERTIES
      FIXTURES_SETUP render.${name}.${backend} LABELS "${labels}" TIMEOUT 300)
  endforeach()
  # The two software paths must agree to within 2/255 on every pixel.
  add_test(NAME render.${name}.egl_vs_osmesa
    COMMAND imgdiff ${out_dir}/${name}.egl.png ${out_dir}/${name}.osmesa.png --tolerance 2 --max-fail 0)
  set_tests_properties(render.${name}.egl_vs_osmesa PROPERTIES
    FIXTURES_REQUIRED "render.${name}.egl;render.${name}.osmesa" LABELS "${osmesa_labels}")
endforeach()

# Checks from first principles, and how the lessons behave as programs (files, flags).
add_executable(render_checks firstprinciples_test.cpp lessons_test.cpp text_test.cpp shadow_test.cpp knobs_test.cpp
  overlay_test.cpp shadow_truth_test.cpp golden_cases_test.cpp flags_test.cpp lesson_runner.cpp run_command.cpp cases.cpp)
target_link_libraries(render_checks PRIVATE ogl_common shadow_truth GTest::gtest_main)
target_compile_options(render_checks PRIVATE ${OGL_WARNINGS})
target_compile_definitions(render_checks PRIVATE OGL_BUILD_DIR="${CMAKE_BINARY_DIR}" OGL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(render_checks imgdiff)
get_property(lessons GLOBAL PROPERTY OGL_LESSONS)
add_dependencies(render_checks ${lessons})
gtest_discover_tests(render_checks PROPERTIES LABELS render DISCOVERY_TIMEOUT 30)

# The window cases' check that a picture is nearer its own golden than its base's (window_case.sh).
add_executable(nearer_than_base nearer_than_base.cpp cases.cpp run_command.cpp)
target_link_libraries(nearer_than_base PRIVATE ogl_common)
target_include_directories(nearer_than_base PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(nearer_than_base PRIVATE ${OGL_WARNINGS})
set_target_properties(nearer_than_base PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
