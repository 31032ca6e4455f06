# Test support: exact solutions and error metrics for the validation tests (never linked by the
# solver). Its own unit tests are the Exact* and Metric* suites.
add_library(seiche_test_support STATIC
  exact_solutions.cpp
  error_metrics.cpp
  plane_fit.cpp
  stream_function.cpp
  islands.cpp
  rings.cpp
)
target_include_directories(seiche_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(seiche_test_support PUBLIC seiche_flags Eigen3::Eigen)

seiche_add_test(test_support
  SOURCES exact_solutions_test.cpp thacker_test.cpp error_metrics_test.cpp plane_fit_test.cpp
          stream_function_test.cpp islands_test.cpp rings_test.cpp
  LIBS seiche_test_support
  LABELS support)
