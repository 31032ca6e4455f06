seiche_add_test(test_particles
  SOURCES
    kernel_properties_test.cpp
    particle_store_test.cpp
    neighbour_search_test.cpp
    ghost_boundary_test.cpp
    neighbour_skin_test.cpp
  LIBS seiche_particles
  LABELS particles)
