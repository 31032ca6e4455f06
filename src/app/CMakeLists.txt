# The command line as a library (tested in tests/app) plus the `seiche` executable.
add_library(seiche_app
  command_line.cpp
  progress.cpp
  commands.cpp
  wait_policy.cpp
)
target_include_directories(seiche_app PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(seiche_app PUBLIC seiche_case seiche_expr seiche_exec seiche_time seiche_io
  OpenMP::OpenMP_CXX)
target_compile_definitions(seiche_app PRIVATE SEICHE_VERSION="${PROJECT_VERSION}")

add_executable(seiche main.cpp)
target_link_libraries(seiche PRIVATE seiche_app)
set_target_properties(seiche PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
