add_executable(unit_tests
  args_test.cpp
  resources_test.cpp
  shader_test.cpp
  image_test.cpp
  context_test.cpp
)
target_link_libraries(unit_tests PRIVATE ogl_common GTest::gtest_main)
target_compile_options(unit_tests PRIVATE ${OGL_WARNINGS})
gtest_discover_tests(unit_tests
  PROPERTIES ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;GALLIUM_DRIVER=llvmpipe" LABELS unit
  DISCOVERY_TIMEOUT 30)

add_executable(app_tests app_test.cpp)
target_link_libraries(app_tests PRIVATE ogl_common GTest::gtest_main)
target_compile_options(app_tests PRIVATE ${OGL_WARNINGS})
gtest_discover_tests(app_tests
  PROPERTIES ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;GALLIUM_DRIVER=llvmpipe" LABELS unit
  DISCOVERY_TIMEOUT 30)
