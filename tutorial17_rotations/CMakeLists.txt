ogl_add_lesson(tutorial17_rotations tutorial17.cpp)
ogl_lesson_assets(tutorial17_rotations suzanne.obj uvmap.DDS)
