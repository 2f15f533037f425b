ogl_add_lesson(tutorial16_shadowmaps tutorial16.cpp moving_box.cpp cascades.cpp esm.cpp point_light.cpp)
ogl_lesson_assets(tutorial16_shadowmaps room_thickwalls.obj shadow_field.obj uvmap.DDS)
