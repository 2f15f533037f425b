add_executable(imgdiff imgdiff.cpp)
target_link_libraries(imgdiff PRIVATE ogl_common)
target_compile_options(imgdiff PRIVATE ${OGL_WARNINGS})
set_target_properties(imgdiff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
