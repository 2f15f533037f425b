# The text's fscanf loader and the original code's AssImp one (`--loader text|assimp`), in a
# library because lesson 9, the unit tests and bench/cpu_benchmarks use them too.
if(EMSCRIPTEN)
  # Debian has no AssImp for emscripten: on the web `--loader assimp` says so (assimp_loader_web.cpp).
  add_library(lesson07_loaders STATIC text_objloader.cpp assimp_loader_web.cpp)
  target_link_libraries(lesson07_loaders PUBLIC ogl_common)
else()
  find_package(assimp REQUIRED)
  add_library(lesson07_loaders STATIC text_objloader.cpp assimp_loader.cpp)
  target_link_libraries(lesson07_loaders PUBLIC ogl_common PRIVATE assimp::assimp)
endif()
target_compile_options(lesson07_loaders PRIVATE ${OGL_WARNINGS})

ogl_add_lesson(tutorial07_model_loading tutorial07.cpp)
target_link_libraries(tutorial07_model_loading PRIVATE lesson07_loaders)
ogl_lesson_assets(tutorial07_model_loading cube.obj cube.mtl uvtemplate.DDS uvmap.DDS suzanne.obj)
