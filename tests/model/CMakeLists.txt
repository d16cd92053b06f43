# tests for quakerail::model: force elements against the conservation laws of isolated systems.
quakerail_add_test(test_model
  SOURCES test_element_balance.cpp test_structure_envelope.cpp test_part_contact_physics.cpp
    test_breakable_spring.cpp test_viaduct_sdof.cpp
  LIBS quakerail_solve)
target_include_directories(test_model PRIVATE ${PROJECT_SOURCE_DIR}/tests/solve)
