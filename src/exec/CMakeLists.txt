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
  native_source.cpp
  native_source_hoist.cpp
  native_source_guard.cpp
  native_pointwise_source.cpp
  native_compiler.cpp
  native_stages.cpp
  native_backend.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/native_prelude.cpp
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
# The native backend's generated code starts with Seiche's scalar functions and the kernels'
# helpers (native_source.hpp): the headers' text, read when CMake configures (and again whenever
# they change).
foreach(header IN ITEMS expr/scalar_functions particles/kernel_math)
  set(path ${PROJECT_SOURCE_DIR}/include/seiche/${header}.hpp)
  file(READ ${path} text)
  string(REPLACE "#pragma once" "" text "${text}")
  get_filename_component(stem ${header} NAME)
  string(TOUPPER "SEICHE_${stem}" variable)
  set(${variable} "${text}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
endforeach()
configure_file(native_prelude.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/native_prelude.cpp @ONLY)
target_include_directories(seiche_exec PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The compiler the generated code is built with (SEICHE_NATIVE_CXX overrides it at run time).
target_compile_definitions(seiche_exec PRIVATE SEICHE_NATIVE_CXX="${CMAKE_CXX_COMPILER}")
target_link_libraries(seiche_exec PRIVATE ${CMAKE_DL_LIBS})
