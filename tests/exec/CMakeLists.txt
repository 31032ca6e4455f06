seiche_add_test(test_exec
  SOURCES
    backend_opcodes_test.cpp
    backend_pair_test.cpp
    chunk_queues_test.cpp
    pair_distance_test.cpp
    executor_threads_test.cpp
    executor_test.cpp
    neighbour_skin_executor_test.cpp
  LIBS seiche_exec seiche_expr muparser::muparser
  LABELS exec)

# SPH operator accuracy through compile_model and the executor (docs/operators.md).
seiche_add_test(test_sph_operators
  SOURCES
    sph_sum_test.cpp
    sph_grad_test.cpp
    sph_tensor_grad_test.cpp
    sph_div_test.cpp
    sph_laplace_test.cpp
  LIBS seiche_exec seiche_expr
  LABELS exec)

# The accuracy study behind the tables of docs/operators.md (a program, not a test).
add_executable(operator_study operator_study.cpp)
target_link_libraries(operator_study PRIVATE seiche_exec seiche_expr GTest::gtest seiche_flags)
target_include_directories(operator_study PRIVATE ${PROJECT_SOURCE_DIR}/tests)
