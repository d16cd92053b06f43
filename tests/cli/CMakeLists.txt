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
         -o ${CMAKE_CURRENT_BINARY_DIR}/two_body --force)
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
         sh -c "$<TARGET_FILE:quakerail> run ${cases}/two_body_stopper_damper.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/vtk_run --force --vtk --vtk-dt 0.2 && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/read_vtk.py ${CMAKE_CURRENT_BINARY_DIR}/vtk_run/vtk/animation.pvd 3")
# The paper's studies are valid study files with the expected task counts (nothing is run).
add_test(NAME cli.study_fig09_parses COMMAND quakerail sweep ${cases}/studies/fig09_single_car.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/fig09 --limits-only -q)
set_tests_properties(cli.study_fig09_parses PROPERTIES PASS_REGULAR_EXPRESSION "fig09_single_car: 56 tasks")
add_test(NAME cli.study_fig13_parses COMMAND quakerail sweep ${cases}/studies/fig13_three_car.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/fig13 --limits-only -q)
set_tests_properties(cli.study_fig13_parses PROPERTIES PASS_REGULAR_EXPRESSION "fig13_three_car: 64 tasks")
add_test(NAME cli.study_fragility_demo_parses COMMAND quakerail sweep ${cases}/studies/fragility_demo_single_car.yaml
         -o ${CMAKE_CURRENT_BINARY_DIR}/fragility_demo --limits-only -q)
set_tests_properties(cli.study_fragility_demo_parses PROPERTIES PASS_REGULAR_EXPRESSION "fragility_demo_single_car: 3 tasks \\(3 records x 3 levels of pga\\)")
add_test(NAME cli.vtk_single_car_opens_in_vtk COMMAND ${CMAKE_COMMAND} -E env
         sh -c "$<TARGET_FILE:quakerail> run ${cases}/single_car_sine_2Hz.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/vtk_car --force --set time.end_s=0.3 --vtk --vtk-dt 0.1 && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/read_vtk.py ${CMAKE_CURRENT_BINARY_DIR}/vtk_car/vtk/animation.pvd 16 0 10")
# A train with unexcited sections: those are the static part (static.vtp, written once).
add_test(NAME cli.vtk_three_car_static_part COMMAND ${CMAKE_COMMAND} -E env
         sh -c "$<TARGET_FILE:quakerail> run ${cases}/three_car_car1_only_0p5Hz_520mm.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/vtk_train --force --set time.end_s=0.3 --vtk --vtk-dt 0.1 && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/read_vtk.py ${CMAKE_CURRENT_BINARY_DIR}/vtk_train/vtk/animation.pvd 46 2")
# Rejected inputs: exit code 2 and the message (file:line), never an abort (expect_rejected.cmake).
function(quakerail_cli_rejects name input message)
  add_test(NAME cli.rejects_${name} COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
           -DINPUT=${input} -DMESSAGE=${message} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_rejected.cmake)
endfunction()
quakerail_cli_rejects(missing_file /nonexistent.yaml "/nonexistent.yaml.*error")
quakerail_cli_rejects(malformed_yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/malformed.yaml "malformed.yaml:4:1: error: YAML syntax")
quakerail_cli_rejects(bad_rail_profile ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_rail_profile.yaml
                      "bad_loop_guard.dat:3: error: profile is not monotonic.*bad_rail_profile.yaml:7:17: error: contact.rail_profile")

# The console states the outcome of a derailing run (0.6 s of the 2 Hz car: derails at 0.45 s).
add_test(NAME cli.run_states_derailment COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/single_car_sine_2Hz.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/outcome
         "-DARGS=--set;time.end_s=0.6" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_outcome.cmake)
# Provenance: OUTDIR/resolved_case.yaml reproduces the run byte for byte (records, vehicle file).
# provenance.git_commit is the commit the sources are at (read at build time, not at configure).
find_package(Git QUIET)
add_test(NAME cli.resolved_case_reproduces COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/single_car_elcentro.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/resolved
         "-DGIT=${GIT_EXECUTABLE}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         "-DARGS=--set;time.end_s=0.2;--set;solver.rtol=2e-4" -P ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_resolved.cmake)
# Used output folders, --force, and output paths that cannot be used.
add_test(NAME cli.output_folder_rules COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/two_body_stopper_damper.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/used_folder
         -P ${CMAKE_CURRENT_SOURCE_DIR}/output_folder.cmake)
# Ctrl-C and SIGTERM: the run stops, summary.json says "interrupted", exit code 130.
foreach(sig INT TERM)
  add_test(NAME cli.interrupted_by_SIG${sig} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.py
           $<TARGET_FILE:quakerail> ${cases}/single_car_sine_2Hz.yaml ${CMAKE_CURRENT_BINARY_DIR}/interrupted_${sig} ${sig})
endforeach()
# Rough edges: a mistyped subcommand, a zero frame interval, a missing results folder, an output
# interval longer than the run.
function(quakerail_cli_exits name code message)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DCODE=${code} -DMESSAGE=${message}
           "-DCMD=$<TARGET_FILE:quakerail>;${ARGN}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()
quakerail_cli_exits(unknown_subcommand 2 "unknown subcommand 'rn' \\(did you mean run\\?\\)" rn case.yaml)
quakerail_cli_exits(vtk_dt_zero 2 "--vtk-dt: must be > 0 s, got 0" run ${cases}/two_body_stopper_damper.yaml
                    -o ${CMAKE_CURRENT_BINARY_DIR}/vtk_dt_zero --vtk --vtk-dt 0)
quakerail_cli_exits(plot_missing_folder 2 "/nonexistent_results: error: results folder not found" plot /nonexistent_results)
quakerail_cli_exits(output_dt_longer_than_run 2 "time.output_dt_s: the output interval.*time.end_s" check
                    ${cases}/two_body_stopper_damper.yaml --set time.end_s=0.5 --set time.output_dt_s=1)

# Intensity measures and synthetic records on the command line.
set(ground_motions ${PROJECT_SOURCE_DIR}/cases/data/ground_motions)
add_test(NAME cli.motion_elcentro COMMAND quakerail motion ${ground_motions}/elcentro1940_NS_chopra_g_dt0.02.csv)
set_tests_properties(cli.motion_elcentro PROPERTIES PASS_REGULAR_EXPRESSION "PGA +-3\\.12[0-9]+ m/s\\^2 \\(-0\\.318[78] g\\)")
add_test(NAME cli.synth_reproducible_and_read_back COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DTARGET=${ground_motions}/synthetic/target_broadband.csv -DOUT=${CMAKE_CURRENT_BINARY_DIR}/synth
         -P ${CMAKE_CURRENT_SOURCE_DIR}/synth_motion.cmake)
quakerail_cli_exits(motion_bad_damping 2 "key.*damping.*damping ratio must be in \\[0, 1\\)|damping: the damping ratio must be in \\[0, 1\\)"
                    motion ${ground_motions}/elcentro1940_NS_chopra_g_dt0.02.csv --spectrum --damping 1.5)
quakerail_cli_exits(motion_negative_period 2 "periods: expected 0 < from < to \\[s\\].*got from -1 s"
                    motion ${ground_motions}/elcentro1940_NS_chopra_g_dt0.02.csv --spectrum --period-from -1)
quakerail_cli_exits(motion_missing_file 2 "/nonexistent.csv: error: cannot open" motion /nonexistent.csv)
quakerail_cli_exits(synth_bad_target 2 "bad_target.csv:3:1: error: periods must increase strictly"
                    synth --target ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_target.csv -o ${CMAKE_CURRENT_BINARY_DIR}/bad_synth.csv)

# HDF5 outputs read from Python (h5py): the docs example runs, every dataset equals the CSV.
add_test(NAME cli.hdf5_python COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
         sh -c "rm -rf hdf5_run && $<TARGET_FILE:quakerail> run ${cases}/single_car_sine_2Hz.yaml -o hdf5_run --set time.end_s=0.6 --set outputs.format=both > /dev/null && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hdf5_python.py ${PROJECT_SOURCE_DIR}/docs/outputs.md hdf5_run")

# `cmake --install`: the installed program finds its scripts and data (install.cmake).
add_test(NAME cli.install_finds_scripts_and_data COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
         -DSOURCE=${PROJECT_SOURCE_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_prefix
         -P ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
# `check` validates study files: the bundled ones, and a typo in an override named at its study line.
foreach(study fig09_single_car fig13_three_car fragility_demo_single_car structure_period_single_car)
  add_test(NAME cli.check_study_${study} COMMAND quakerail check ${cases}/studies/${study}.yaml)
  set_tests_properties(cli.check_study_${study} PROPERTIES PASS_REGULAR_EXPRESSION "valid study")
endforeach()
quakerail_cli_rejects(study_override_typo ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_study.yaml
                      "bad_study.yaml:10:[0-9]+: error: derailment.lateral_limt_mm.*did you mean.*excitation_cases.typo")
# A run written as HDF5 only is plotted from timeseries.h5 (time_histories.py reads it with h5py).
add_test(NAME cli.plot_hdf5_only COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
         sh -c "rm -rf hdf5_only && $<TARGET_FILE:quakerail> run ${cases}/single_car_sine_2Hz.yaml -o hdf5_only --set time.end_s=0.3 --set outputs.format=hdf5 > /dev/null && test ! -e hdf5_only/timeseries.csv && $<TARGET_FILE:quakerail> plot hdf5_only && ls hdf5_only/figures/wheel_rail.png hdf5_only/figures/carbody.png")
# Checkpoints (issue 18, item 6): a resumed run gives the uninterrupted run's time series byte for byte.
add_test(NAME cli.resume_from_checkpoint COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail>
         -DCASE=${cases}/single_car_sine_2Hz.yaml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/resume
         -P ${CMAKE_CURRENT_SOURCE_DIR}/resume.cmake)
add_test(NAME cli.resume_without_checkpoint COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
         sh -c "rm -rf no_cp && $<TARGET_FILE:quakerail> run ${cases}/two_body_stopper_damper.yaml -o no_cp > /dev/null; $<TARGET_FILE:quakerail> run --resume no_cp; test $? -eq 2 && echo exit-2")
add_test(NAME cli.resume_with_a_case COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
         sh -c "$<TARGET_FILE:quakerail> run ${cases}/two_body_stopper_damper.yaml --resume no_cp; test $? -eq 2 && echo exit-2")
set_tests_properties(cli.resume_with_a_case PROPERTIES DEPENDS cli.resume_without_checkpoint)
set_tests_properties(cli.resume_without_checkpoint PROPERTIES PASS_REGULAR_EXPRESSION "no checkpoint in.*exit-2")
set_tests_properties(cli.resume_with_a_case PROPERTIES PASS_REGULAR_EXPRESSION "give no case file.*exit-2")
# Figures fit for a report (issue 18): 300 dpi PNG + SVG, threshold lines from the case,
# --channels / --groups, a generic case, bad selections exit 2 (plot_figures.py).
add_test(NAME cli.plot_figures COMMAND ${CMAKE_COMMAND} -E chdir ${CMAKE_CURRENT_BINARY_DIR}
         sh -c "$<TARGET_FILE:quakerail> run ${cases}/single_car_sine_2Hz.yaml -o plot_car --force --set time.end_s=0.5 > /dev/null && $<TARGET_FILE:quakerail> run ${cases}/two_body_stopper_damper.yaml -o plot_generic --force --set time.end_s=3 > /dev/null && /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_figures.py $<TARGET_FILE:quakerail> plot_car plot_generic")
# The examples of the case-file reference, docs/outputs.md and docs/ground_motions.md run
# (doc_examples.py); the synth example reproduces the bundled synthetic records.
add_test(NAME cli.doc_examples_run COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.py $<TARGET_FILE:quakerail>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/doc_examples 0.3 ${PROJECT_SOURCE_DIR}/docs/case_file.md ${PROJECT_SOURCE_DIR}/docs/outputs.md
         ${PROJECT_SOURCE_DIR}/docs/ground_motions.md)
