# tests for quakerail::io
include(schema_tests.cmake)
quakerail_add_test(test_case_file
  SOURCES test_case_file.cpp
  LIBS quakerail_io)

quakerail_add_test(test_bad_input SOURCES test_bad_input.cpp LIBS quakerail_io)

# Vehicle files: bundled files == parameter sets, precedence file < case < --set, bad files.
quakerail_add_test(test_vehicle_files SOURCES test_vehicle_files.cpp LIBS quakerail_io)

# Case-file parts (issue 15): pairs, laws, meshes from STL, bad input at file:line, a resting mesh.
quakerail_add_test(test_case_parts SOURCES test_case_parts.cpp LIBS quakerail_io quakerail_solve)
target_include_directories(test_case_parts PRIVATE ${PROJECT_SOURCE_DIR}/tests/solve)

# Output channels (issue 18): Y/Q, dQ/Q, wheel lift, floor and section accelerations.
quakerail_add_test(test_channels SOURCES test_channels.cpp LIBS quakerail_io)

# Compact outputs (issue 18): the outputs block, HDF5 against CSV.
quakerail_add_test(test_outputs SOURCES test_outputs.cpp LIBS quakerail_io fmt::fmt)
