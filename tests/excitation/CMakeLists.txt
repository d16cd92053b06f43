# Tests for quakerail::excitation, one file per source file, plus the bad-file catalogue (data/)
# and the bundled El Centro records (cases/data/ground_motions).
quakerail_add_test(excitation_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
    peer_at2_reader_test.cpp
    csv_reader_test.cpp
    bad_files_test.cpp
    fuzz_regression_test.cpp
    motion_table_test.cpp
    record_processing_test.cpp
    ground_motion3_test.cpp
    el_centro_test.cpp
    intensity_measures_test.cpp
    synthetic_record_test.cpp
  LIBS quakerail::excitation)
