ogl_add_lesson(tutorial13_normal_mapping tutorial13.cpp debug_lines.cpp)
ogl_lesson_assets(tutorial13_normal_mapping cylinder.obj cylinder.mtl diffuse.DDS normal.bmp specular.DDS)
