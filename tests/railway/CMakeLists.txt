# Tests for quakerail::railway: the car builder against physics oracles (equilibrium, symmetry,
# natural frequencies, stopper engagement) and the case-file readers.
quakerail_add_test(test_railway
  SOURCES test_car_builder.cpp test_vehicle_dynamics.cpp test_input.cpp test_wheel_rail_contact.cpp
  LIBS quakerail_railway quakerail_solve)
quakerail_add_test(test_train
  SOURCES test_train.cpp
  LIBS quakerail_io)

# The single car end to end (issue 4): case file, real contact, real integrator, physics oracles.
quakerail_add_test(test_single_car SOURCES test_single_car.cpp LIBS quakerail_io quakerail_railway quakerail_solve)

# The single-car case files are valid (`quakerail check` exits 0).
foreach(case single_car_sine_2Hz single_car_elcentro single_car_viaduct_elcentro)
  add_test(NAME test_single_car.check_${case} COMMAND quakerail check ${PROJECT_SOURCE_DIR}/cases/${case}.yaml)
endforeach()

# The derailment criteria at rail level (issue 14): rigid-body geometry of a rolled wheelset.
quakerail_add_test(test_derailment_criteria SOURCES test_derailment_criteria.cpp LIBS quakerail_io quakerail_railway quakerail_solve)

# Part contact on the real cross-section (issue 15): a derailed wheel against the rail's side, the
# flagship car on the structure after it derails.
quakerail_add_test(test_part_contact_railway SOURCES test_part_contact_railway.cpp LIBS quakerail_io quakerail_railway quakerail_solve)
target_include_directories(test_part_contact_railway PRIVATE ${PROJECT_SOURCE_DIR}/tests/solve)

# Countermeasures (issue 16): each device stops a pushed wheelset where its geometry says; on the
# derailing input no device lets the car go farther than none.
quakerail_add_test(test_countermeasures SOURCES test_countermeasures.cpp LIBS quakerail_io quakerail_railway quakerail_solve)
target_include_directories(test_countermeasures PRIVATE ${PROJECT_SOURCE_DIR}/tests/solve)

# The responding viaduct (issue 19): a stiff viaduct gives the prescribed run, the deck without
# interaction is the SDOF alone, bad keys are reported with file:line.
quakerail_add_test(test_viaduct_response SOURCES test_viaduct_response.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS quakerail_io quakerail_railway quakerail_solve)

# Partial Jacobian refresh by car (issue 17): equal to a fresh Jacobian where it refreshes, cheaper.
quakerail_add_test(test_partial_jacobian SOURCES test_partial_jacobian.cpp LIBS quakerail_io quakerail_solve)
