seiche_add_test(test_case
  SOURCES
    bad_cases_test.cpp
    case_hash_test.cpp
    good_case_test.cpp
    limit_test.cpp
    lattice_test.cpp
    parameters_test.cpp
    schema_reference_test.cpp
    source_position_test.cpp
  LIBS seiche_case
  LABELS case)
