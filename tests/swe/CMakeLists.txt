# Acceptance tests of the shipped shallow-water cases (issue 5, docs/validation.md). Each test runs
# the built `seiche` binary on a case in xml_cases/ as a user does, reads what it wrote (the last
# .vtp frame, diagnostics.csv) and judges it against an exact solution (tests/support) or an
# independent reference solver (bench/reference) computed in the test.
# Label `swe`: run by default. Label `long`: the 25 h lake runs and the resolution study
# (./test.sh -L long).
add_library(seiche_swe_test_run STATIC swe_run.cpp)
target_include_directories(seiche_swe_test_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(seiche_swe_test_run PRIVATE
  SEICHE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEICHE_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(seiche_swe_test_run PUBLIC seiche_flags seiche_io VTK::IOXML VTK::CommonCore
  VTK::CommonDataModel)

# The fetch-limited wind stress of the lake model on a rectangle against its formula (one step).
seiche_add_test(swe_fetch_stress_test
  SOURCES fetch_stress_test.cpp ${PROJECT_SOURCE_DIR}/tests/errors/seiche_process.cpp
  LIBS seiche_swe_test_run
  LABELS swe)
add_dependencies(swe_fetch_stress_test seiche)

# The reference solvers live in bench/ (added after tests/): they exist when benchmarks are built.
if(SEICHE_BUILD_BENCH)
  seiche_add_test(swe_dam_break_test
    SOURCES dam_break_test.cpp
    LIBS seiche_swe_test_run seiche_test_support seiche_reference_fv1d
    LABELS swe)
  add_dependencies(swe_dam_break_test seiche)

  # Every depth ratio of issue 22 at N = 100 ... 800: 16 runs, minutes on the shared machine.
  seiche_add_test(swe_dam_break_ratios_test
    SOURCES dam_break_ratios_test.cpp
    LIBS seiche_swe_test_run seiche_test_support seiche_reference_fv1d
    LABELS long)
  add_dependencies(swe_dam_break_ratios_test seiche)

  seiche_add_test(swe_lake_gyres_test
    SOURCES lake_gyres_test.cpp lake_measures.cpp lake_grid_figures.cpp
    LIBS seiche_swe_test_run seiche_test_support seiche_reference_lake
    LABELS long)
  add_dependencies(swe_lake_gyres_test seiche)

  # lake_island from its GIS files, against the grid reference on the same files.
  seiche_add_test(swe_lake_island_test
    SOURCES lake_island_test.cpp lake_measures.cpp lake_grid_figures.cpp
    LIBS seiche_swe_test_run seiche_test_support seiche_reference_lake seiche_gis
    LABELS long)
  target_compile_definitions(swe_lake_island_test PRIVATE SEICHE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(swe_lake_island_test seiche)

  # lake_balaton: a real shoreline (GSHHG) and a synthetic raster bed, against the grid reference.
  seiche_add_test(swe_lake_balaton_test
    SOURCES lake_balaton_test.cpp lake_measures.cpp lake_grid_figures.cpp
    LIBS seiche_swe_test_run seiche_test_support seiche_reference_lake seiche_gis
    LABELS long)
  target_compile_definitions(swe_lake_balaton_test PRIVATE SEICHE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(swe_lake_balaton_test seiche)

  # lake_wind_reversal: a wind series that reverses, against the grid reference on the same CSV.
  seiche_add_test(swe_lake_wind_series_test
    SOURCES lake_wind_series_test.cpp lake_measures.cpp lake_grid_figures.cpp
    LIBS seiche_swe_test_run seiche_test_support seiche_reference_lake seiche_series
    LABELS long)
  add_dependencies(swe_lake_wind_series_test seiche)
else()
  message(STATUS "tests/swe: the dam-break and lake-gyre tests need bench/reference (SEICHE_BUILD_BENCH=ON)")
endif()

seiche_add_test(swe_dam_break_dry_test
  SOURCES dam_break_dry_test.cpp
  LIBS seiche_swe_test_run seiche_test_support
  LABELS swe)
add_dependencies(swe_dam_break_dry_test seiche)

seiche_add_test(swe_thacker_test
  SOURCES thacker_test.cpp
  LIBS seiche_swe_test_run seiche_test_support
  LABELS swe)
add_dependencies(swe_thacker_test seiche)

# The lake at rest and the flat lake: at coarse spacings by default (label swe), at the cases' own
# in `long`.
seiche_add_test(swe_lake_rest_test
  SOURCES lake_rest_test.cpp lake_measures.cpp
  LIBS seiche_swe_test_run seiche_test_support
  LABELS swe)
target_compile_definitions(swe_lake_rest_test PRIVATE SWE_LAKE_COARSE)
add_dependencies(swe_lake_rest_test seiche)
seiche_add_test(swe_lake_rest_long_test
  SOURCES lake_rest_test.cpp lake_measures.cpp
  LIBS seiche_swe_test_run seiche_test_support
  LABELS long)
add_dependencies(swe_lake_rest_long_test seiche)
