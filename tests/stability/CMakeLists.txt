# The numerically hard cases (DESIGN §8), one table-driven program.
add_executable(stability_tests stability_test.cpp)
target_link_libraries(stability_tests PRIVATE ogl_common lesson18_particles GTest::gtest_main)
target_compile_options(stability_tests PRIVATE ${OGL_WARNINGS})
gtest_discover_tests(stability_tests PROPERTIES LABELS stability DISCOVERY_TIMEOUT 30)
