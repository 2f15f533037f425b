# Random knob walks (knob_walk.cpp): a fixed set of seeds for every lesson, in each preset.
# More: build/tests/walk/knob_walk --lesson NAME --walks N --seed S.
add_executable(knob_walk knob_walk.cpp ${CMAKE_SOURCE_DIR}/tests/render/run_command.cpp)
target_link_libraries(knob_walk PRIVATE ogl_common)
target_include_directories(knob_walk PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(knob_walk PRIVATE ${OGL_WARNINGS})
target_compile_definitions(knob_walk PRIVATE OGL_BUILD_DIR="${CMAKE_BINARY_DIR}")
get_property(lessons GLOBAL PROPERTY OGL_LESSONS)
add_dependencies(knob_walk ${lessons})
set(OGL_WALKS 10 CACHE STRING "knob walks per lesson in ctest (the asan preset: 4)")
# The playground and lessons 1 and 2 have no knobs: nothing to walk (knob_walk fails on a lesson
# without knobs, so one that loses its declarations is caught).
list(REMOVE_ITEM lessons playground tutorial01_window tutorial02_red_triangle)
foreach(lesson ${lessons})
  add_test(NAME walk.${lesson} COMMAND knob_walk --lesson ${lesson} --walks ${OGL_WALKS} --seed 1)
  set_tests_properties(walk.${lesson} PROPERTIES LABELS "walk" TIMEOUT 600)
endforeach()
