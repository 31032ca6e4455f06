add_library(seiche_exec
  arithmetic.cpp
  check_stage.cpp
  data_failure.cpp
  prepared_code.cpp
  pointwise_stage.cpp
  pair_stage.cpp
  reduction_stage.cpp
  scalar_stage.cpp
  bytecode_backend.cpp
  executor.cpp
  work_profile.cpp
)
target_include_directories(seiche_exec PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(seiche_exec PUBLIC seiche_core seiche_particles seiche_expr OpenMP::OpenMP_CXX)
# OFF compiles the profile's hooks out (work_profile.hpp): the build its cost is measured against.
option(SEICHE_PROFILING "Compile the hooks of seiche run --profile" ON)
target_compile_definitions(seiche_exec PUBLIC SEICHE_PROFILING=$<BOOL:${SEICHE_PROFILING}>)
# A pair distance computes r_c and sqrt(sum r_c^2) in one loop (prepared_code.hpp): with its
# AVX-512F clone, GCC would otherwise fuse r_c * r_c + ... into multiply-adds and round
# differently from the unfused chain.
set_source_files_properties(pair_stage.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
