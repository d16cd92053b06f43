# tests for quakerail::study
quakerail_add_test(test_study
  SOURCES test_limit_search.cpp test_study_file.cpp test_run_record.cpp test_sweep.cpp test_fragility.cpp
          test_suite_study.cpp
  LIBS quakerail_study)

# The real program on the small real study (data/two_body.study.yaml).
set(study_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(study_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
find_package(MPI COMPONENTS CXX)
set(sanitized OFF)
if(QUAKERAIL_SANITIZE)
  set(sanitized ON)
endif()

# -j 1, -j 2 and mpirun -n 2 give byte-identical limits.csv (the mpirun leg only with MPI).
add_test(NAME study.sweep_identical_across_workers
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail> -DSTUDY=${study_data}/two_body.study.yaml
                 -DOUT=${study_out}/parallel -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                 -DMPI_NO_LEAK_CHECK=${sanitized}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_identical.cmake)
set_tests_properties(study.sweep_identical_across_workers PROPERTIES FIXTURES_SETUP study_results TIMEOUT 120)

# The same with tasks that wait for their guess (amplitude.guess_from); three ranks, so that two
# MPI workers run and one waits for a guess.
add_test(NAME study.sweep_identical_across_workers_guessed
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail> -DSTUDY=${study_data}/two_body_guessed.study.yaml
                 -DOUT=${study_out}/parallel_guessed -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DMPI_RANKS=3
                 -DMPI_NO_LEAK_CHECK=${sanitized}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_identical.cmake)
set_tests_properties(study.sweep_identical_across_workers_guessed PROPERTIES TIMEOUT 120)

# Figures from the saved results: limit diagrams from limits.csv, time histories from a real run
# and from a synthetic run with every channel group; valid PNG and SVG files.
add_test(NAME study.plot_figures
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail> -DRESULTS=${study_out}/parallel/j1
                 -DCASE=${study_data}/two_body_study.yaml -DSYNTHETIC=${study_data}/synthetic_run
                 -DOUT=${study_out}/plots -DPYTHON=/usr/bin/python3
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_images.py
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_figures.cmake)
set_tests_properties(study.plot_figures PROPERTIES FIXTURES_REQUIRED study_results TIMEOUT 120)

# A typo in a study file: exit code 2 and the file:line:column of the key.
add_test(NAME study.bad_study_key
         COMMAND quakerail sweep ${study_data}/bad_key.study.yaml -o ${study_out}/bad)
set_tests_properties(study.bad_study_key PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_key.study.yaml:6:3: error: amplitude.resolution: unknown key in amplitude; did you mean `resolution_mm`")
add_test(NAME study.bad_study_exit_code
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail> -DSTUDY=${study_data}/bad_key.study.yaml
                 -DOUT=${study_out}/bad -DEXPECT=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

# A suite of records (data/suite.study.yaml, 2 runs of the single car): -j 1, -j 2, MPI, resume
# and shards give byte-identical suite.csv, fragility.csv and fragility_fit.json.
add_test(NAME study.suite_identical_across_workers_resume_shards
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quakerail> -DSTUDY=${study_data}/suite.study.yaml
                 -DOUT=${study_out}/suite -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DMPI_NO_LEAK_CHECK=${sanitized}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/suite_identical.cmake)
set_tests_properties(study.suite_identical_across_workers_resume_shards PROPERTIES TIMEOUT 180)
