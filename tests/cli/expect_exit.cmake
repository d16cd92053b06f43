# A command ends with the expected exit code and prints the expected message (stdout or stderr).
# Usage: cmake -DCODE=2 -DMESSAGE=REGEX -DCMD="exe;arg;..." -P expect_exit.cmake
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "${CODE}")
  message(FATAL_ERROR "expected exit code ${CODE}, got '${rc}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT "${out}${err}" MATCHES "${MESSAGE}")
  message(FATAL_ERROR "output does not match '${MESSAGE}':\nstdout: ${out}\nstderr: ${err}")
endif()
message(STATUS "exit code ${rc}: ${out}${err}")
