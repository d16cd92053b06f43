# Tests for quakerail::contact, one file per source area, plus the bad-profile catalogue (data/).
quakerail_add_test(contact_tests
  SOURCES
    profile_test.cpp
    profile_fuzz_regression_test.cpp
    rigid_geometry_test.cpp
    conicity_test.cpp
    wheel_contact_test.cpp
    friction_test.cpp
    contact_eval_fast_path_test.cpp
    part_contact_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS quakerail::contact)

# The `quakerail geometry` command, built here from its source so it is tested without the rest of
# the CLI.
quakerail_add_test(contact_cli_tests
  SOURCES
    geometry_command_test.cpp
    ${PROJECT_SOURCE_DIR}/src/cli/geometry_command.cpp
  LIBS quakerail::contact CLI11::CLI11)
target_include_directories(contact_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
