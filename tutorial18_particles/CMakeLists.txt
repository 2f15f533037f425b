ogl_add_lesson(tutorial18_particles tutorial18.cpp soft_particles.cpp)
ogl_lesson_assets(tutorial18_particles particle.DDS particle_atlas.DDS particle.mesh ExampleBillboard.DDS)
