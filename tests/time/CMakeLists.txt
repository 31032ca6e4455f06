seiche_add_test(time_schedule_test SOURCES output_schedule_test.cpp LIBS seiche_time)
seiche_add_test(time_integrator_test SOURCES integrator_oscillator_test.cpp LIBS seiche_time seiche_case)
seiche_add_test(time_run_test SOURCES run_control_test.cpp restart_test.cpp particle_setup_test.cpp
  LIBS seiche_time seiche_case)
seiche_add_test(time_heat_2d_test SOURCES heat_2d_test.cpp LIBS seiche_time seiche_case)
seiche_add_test(time_limit_check_test SOURCES limit_check_test.cpp LIBS seiche_time)
seiche_add_test(time_wall_image_terms_test SOURCES wall_image_terms_test.cpp LIBS seiche_time seiche_case)
seiche_add_test(time_previous_value_test SOURCES previous_value_test.cpp LIBS seiche_time seiche_case)
seiche_add_test(time_lake_rewrite_bitwise_test SOURCES lake_rewrite_bitwise_test.cpp
  LIBS seiche_time seiche_case)
seiche_add_test(time_lake_transport_off_bitwise_test SOURCES lake_transport_off_bitwise_test.cpp
  LIBS seiche_time seiche_case)
seiche_add_test(time_tensor_run_test SOURCES tensor_run_test.cpp LIBS seiche_time seiche_case)
# A kernel defined in the test through the registry alone; the kernel files' flags
# (src/particles/CMakeLists.txt) make its batch loops round like the built-in ones.
seiche_add_test(time_registered_kernel_test SOURCES registered_kernel_test.cpp
  LIBS seiche_time seiche_case)
set_source_files_properties(registered_kernel_test.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-ffp-contract=off")
seiche_add_test(time_run_profile_test SOURCES run_profile_test.cpp LIBS seiche_time seiche_case)
seiche_add_test(time_native_backend_bitwise_test SOURCES native_backend_bitwise_test.cpp
  LIBS seiche_time seiche_case)
seiche_add_test(time_native_backend_choice_test SOURCES native_backend_choice_test.cpp
  LIBS seiche_time seiche_case)
