add_library(seiche_time
  output_schedule.cpp
  step_context.cpp
  symplectic_euler.cpp
  heun.cpp
  integrator_registry.cpp
  particle_setup.cpp
  failure_check.cpp
  probe_sampler.cpp
  run_output.cpp
  track_recorder.cpp
  simulation.cpp
  run_profile.cpp
  backend_choice.cpp
)
target_include_directories(seiche_time PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(seiche_time PUBLIC seiche_core seiche_particles seiche_expr seiche_exec seiche_io)
