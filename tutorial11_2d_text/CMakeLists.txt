ogl_add_lesson(tutorial11_2d_text tutorial11.cpp)
ogl_lesson_assets(tutorial11_2d_text suzanne.obj uvmap.DDS Holstein.DDS)
