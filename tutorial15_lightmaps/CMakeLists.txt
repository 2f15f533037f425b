ogl_add_lesson(tutorial15_lightmaps tutorial15.cpp)
ogl_lesson_assets(tutorial15_lightmaps room.obj lightmap.DDS)
