ogl_add_lesson(tutorial07_model_loading tutorial07.cpp)
ogl_lesson_assets(tutorial07_model_loading cube.obj cube.mtl uvtemplate.DDS uvmap.DDS suzanne.obj)
