# The command-line contract, tried on the real program.
set(cases ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli.version COMMAND quakerail --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "quakerail [0-9]+\\.[0-9]+")
add_test(NAME cli.check_good COMMAND quakerail check ${cases}/oscillator_base_excitation.yaml)
add_test(NAME cli.check_missing_file COMMAND quakerail check /nonexistent.yaml)
set_tests_properties(cli.check_missing_file PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.run_bad_set COMMAND quakerail run ${cases}/oscillator_base_excitation.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/bad_set --set solver.rtol=abc)
set_tests_properties(cli.run_bad_set PROPERTIES PASS_REGULAR_EXPRESSION "--set solver.rtol=abc.*expected a number")
add_test(NAME cli.run_two_body COMMAND quakerail run ${cases}/two_body_stopper_damper.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/two_body)
set_tests_properties(cli.run_two_body PROPERTIES PASS_REGULAR_EXPRESSION "two_body_stopper_damper: ok")
add_test(NAME cli.deterministic COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/two_body_stopper_damper.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism
         -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
# The railway level too (contact with the Embree broad phase, derailment monitors): 0.4 s of the
# derailing 2 Hz single car.
add_test(NAME cli.deterministic_single_car COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/single_car_sine_2Hz.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/determinism_car
         "-DARGS=--set;time.end_s=0.4" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
add_test(NAME cli.failed_run_keeps_outputs COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/two_body_stopper_damper.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/failed
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_failed_run.cmake)
add_test(NAME cli.failed_run_names_the_element COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/three_car_in_phase_1Hz.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/failed_element
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_failure_element.cmake)
# Animation output opened by VTK's own XML reader (python3-vtk9).
add_test(NAME cli.vtk_animation_opens_in_vtk COMMAND ${CMAKE_COMMAND} -E env
         sh -c "$<TARGET_FILE:quakerail> run ${cases}/two_body_stopper_damper.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/vtk_run --vtk --vtk-dt 0.2 && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/read_vtk.py ${CMAKE_CURRENT_BINARY_DIR}/vtk_run/vtk/animation.pvd 3")
# The paper's studies are valid study files with the expected task counts (nothing is run).
add_test(NAME cli.study_fig09_parses COMMAND quakerail sweep ${cases}/studies/fig09_single_car.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/fig09 --limits-only -q)
set_tests_properties(cli.study_fig09_parses PROPERTIES PASS_REGULAR_EXPRESSION "fig09_single_car: 56 tasks")
add_test(NAME cli.study_fig13_parses COMMAND quakerail sweep ${cases}/studies/fig13_three_car.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/fig13 --limits-only -q)
set_tests_properties(cli.study_fig13_parses PROPERTIES PASS_REGULAR_EXPRESSION "fig13_three_car: 64 tasks")
add_test(NAME cli.vtk_single_car_opens_in_vtk COMMAND ${CMAKE_COMMAND} -E env
         sh -c "$<TARGET_FILE:quakerail> run ${cases}/single_car_sine_2Hz.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/vtk_car --set time.end_s=0.3 --vtk --vtk-dt 0.1 && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/read_vtk.py ${CMAKE_CURRENT_BINARY_DIR}/vtk_car/vtk/animation.pvd 16")
# Rejected inputs: exit code 2 and the message (file:line), never an abort (expect_rejected.cmake).
function(quakerail_cli_rejects name input message)
  add_test(NAME cli.rejects_${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
           -DINPUT=${input} -DMESSAGE=${message} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_rejected.cmake)
endfunction()
quakerail_cli_rejects(missing_file /nonexistent.yaml "/nonexistent.yaml.*error")
quakerail_cli_rejects(malformed_yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed.yaml "malformed.yaml:4:1: error: YAML syntax")
quakerail_cli_rejects(bad_rail_profile ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_rail_profile.yaml
                      "bad_loop_guard.dat:3: error: profile is not monotonic.*bad_rail_profile.yaml:7:17: error: contact.rail_profile")
