# Numerical-stability stress tests (issue 7, docs/stability.md). Each test runs the built `seiche`
# binary on a shipped case (or a test-local copy with one attribute changed) and judges every frame
# it wrote: values finite, no particle lost or outside the basin, no energy gained without wind.
# Label `stress`: the quick variants, run by ./test.sh. Labels `stress;long`: the full runs
# (25 h, 72 h, the cases' spacings), ./test.sh -L long.
# The frame and table readers are the shallow-water tests' (tests/swe, added before this folder).
add_library(seiche_stress_test_support STATIC stress_support.cpp run_checks.cpp)
target_include_directories(seiche_stress_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seiche_stress_test_support PRIVATE
  SEICHE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEICHE_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(seiche_stress_test_support PUBLIC seiche_flags seiche_swe_test_run GTest::gtest)

seiche_add_test(stress_extremes_test
  SOURCES extremes_test.cpp
  LIBS seiche_stress_test_support
  LABELS stress)
target_compile_definitions(stress_extremes_test PRIVATE STRESS_QUICK)
add_dependencies(stress_extremes_test seiche)

seiche_add_test(stress_extremes_long_test
  SOURCES extremes_test.cpp
  LIBS seiche_stress_test_support
  LABELS long)
add_dependencies(stress_extremes_long_test seiche)
# gtest_discover_tests (CMake 3.25) splits a list-valued property, so the helper can give a test
# one label only. This script, read by ctest after the discovered tests, labels every test of
# the long executable `stress;long`.
set(long_tests_file "${CMAKE_CURRENT_BINARY_DIR}/stress_extremes_long_test[1]_tests.cmake")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/stress_long_labels.cmake" "
if(EXISTS \"${long_tests_file}\")
  file(STRINGS \"${long_tests_file}\" lines REGEX \"^add_test\")
  foreach(line IN LISTS lines)
    if(line MATCHES \"^add_test\\\\(\\\\[=\\\\[([^]]+)\\\\]=\\\\]\")
      set_tests_properties(\"\${CMAKE_MATCH_1}\" PROPERTIES LABELS \"stress;long\")
    endif()
  endforeach()
endif()
")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  "${CMAKE_CURRENT_BINARY_DIR}/stress_long_labels.cmake")

seiche_add_test(stress_failure_detection_test
  SOURCES failure_detection_test.cpp
  LIBS seiche_stress_test_support
  LABELS stress)
add_dependencies(stress_failure_detection_test seiche)

seiche_add_test(stress_jittered_fill_test
  SOURCES jittered_fill_test.cpp
  LIBS seiche_stress_test_support
  LABELS stress)
add_dependencies(stress_jittered_fill_test seiche)

# The CFL sweep's error meter (scripts/stability_sweep.sh): not a test.
add_executable(stress_dam_break_error dam_break_error.cpp)
target_link_libraries(stress_dam_break_error PRIVATE seiche_flags seiche_swe_test_run
  seiche_test_support)
target_include_directories(stress_dam_break_error PRIVATE ${PROJECT_SOURCE_DIR}/tests)

seiche_add_test(stress_particle_order_test
  SOURCES particle_order_test.cpp
  LIBS seiche_stress_test_support
  LABELS stress)
add_dependencies(stress_particle_order_test seiche)
