ogl_add_lesson(playground playground.cpp)
