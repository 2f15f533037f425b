# The window tests (DESIGN §6): every render case again in a GLFW window under Xvfb, matched with
# its headless golden; and input, resizing, focus and the window's defaults, driven by xdotool
# (window_checks). Each test starts an X server of its own.
set(golden_dir ${CMAKE_SOURCE_DIR}/tests/golden)
set(out_dir ${CMAKE_BINARY_DIR}/tests/window/out)
file(STRINGS ${CMAKE_SOURCE_DIR}/tests/render/cases.txt case_lines ENCODING UTF-8)
foreach(line ${case_lines})
  if(line MATCHES "^#" OR line STREQUAL "")
    continue()
  endif()
  separate_arguments(parts UNIX_COMMAND "${line}")
  list(POP_FRONT parts name lesson)
  add_test(NAME window.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window_case.sh ${CMAKE_BINARY_DIR} ${golden_dir} ${out_dir}
            ${name} ${lesson} ${parts})
  set_tests_properties(window.${name} PROPERTIES LABELS "render;window;window-case" TIMEOUT 300)
endforeach()

add_executable(window_checks window_test.cpp xsession.cpp ${CMAKE_SOURCE_DIR}/tests/render/lesson_runner.cpp
  ${CMAKE_SOURCE_DIR}/tests/render/run_command.cpp)
target_link_libraries(window_checks PRIVATE ogl_common GTest::gtest_main)
target_include_directories(window_checks PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(window_checks PRIVATE ${OGL_WARNINGS})
target_compile_definitions(window_checks PRIVATE OGL_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(window_checks imgdiff bare_loops)
get_property(lessons GLOBAL PROPERTY OGL_LESSONS)
add_dependencies(window_checks ${lessons})
gtest_discover_tests(window_checks TEST_PREFIX window. PROPERTIES LABELS "window" TIMEOUT 300 DISCOVERY_TIMEOUT 30)
