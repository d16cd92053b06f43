# A rejected input ends in exit code 2 (bad input) with the expected message on stderr: never an
# abort, a signal or exit code 3. Usage:
#   cmake -DEXE=... -DINPUT=FILE -DMESSAGE=REGEX [-DARGS="--set;K=V"] -P expect_rejected.cmake
execute_process(COMMAND ${EXE} check ${INPUT} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "2")
  message(FATAL_ERROR "expected exit code 2 (bad input), got '${rc}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "${MESSAGE}")
  message(FATAL_ERROR "stderr does not match '${MESSAGE}':\n${err}")
endif()
message(STATUS "rejected with exit code 2: ${err}")
