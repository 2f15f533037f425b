ogl_add_lesson(tutorial16_shadowmaps tutorial16.cpp scene.cpp light_maps.cpp point_light.cpp layered_maps.cpp
               cascades.cpp esm.cpp moving_box.cpp)
ogl_lesson_assets(tutorial16_shadowmaps room_thickwalls.obj shadow_field.obj uvmap.DDS)
