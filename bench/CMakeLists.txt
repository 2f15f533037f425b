# CPU benchmarks (DESIGN §7): programs that print numbers, not tests, so nothing here is added
# to ctest. `cmake --build <dir> --target bench` builds and runs them.
find_package(benchmark REQUIRED)
find_package(tinyobjloader REQUIRED)

add_executable(cpu_benchmarks cpu_benchmarks.cpp)
# lesson07_loaders: the text's fscanf loader and the AssImp one (tutorial07_model_loading/).
target_link_libraries(cpu_benchmarks PRIVATE ogl_common lesson07_loaders lesson18_particles benchmark::benchmark tinyobjloader::tinyobjloader)
target_compile_options(cpu_benchmarks PRIVATE ${OGL_WARNINGS})
set_target_properties(cpu_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The floor of a lesson's window frame: the text's loops of lessons 1-4 and 18's health bar with
# no ogl::App (scripts/bench-lessons.sh --window).
add_executable(bare_loops bare_loops.cpp)
target_link_libraries(bare_loops PRIVATE ogl_common)
target_compile_options(bare_loops PRIVATE ${OGL_WARNINGS})
set_target_properties(bare_loops PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_custom_target(bench COMMAND cpu_benchmarks USES_TERMINAL
  COMMENT "Running cpu_benchmarks (about 1-3 minutes)")
