# The particle containers, the GPU simulation and the billboard's screen-space maths: lesson 18's
# own code, in a library because the unit, stability and benchmark programs test it too.
add_library(lesson18_particles STATIC particles.cpp particles_gpu.cpp billboard.cpp)
target_link_libraries(lesson18_particles PUBLIC ogl_common)
target_compile_options(lesson18_particles PRIVATE ${OGL_WARNINGS})

# The lesson; its going further, each in its own file behind a few calls; colored_mesh: lesson 4's
# coloured triangles, for the billboards' cube and the yard's boxes.
ogl_add_lesson(tutorial18_particles tutorial18.cpp colored_mesh.cpp tight_particle.cpp particle_atlas.cpp
               particle_systems.cpp yard.cpp soft_particles.cpp gpu_simulation.cpp)
target_link_libraries(tutorial18_particles PRIVATE lesson18_particles)
ogl_lesson_assets(tutorial18_particles particle.DDS particle_atlas.DDS particle.mesh ExampleBillboard.DDS)
