ogl_add_lesson(tutorial12_extensions tutorial12.cpp)
ogl_lesson_assets(tutorial12_extensions suzanne.obj uvmap.DDS)
