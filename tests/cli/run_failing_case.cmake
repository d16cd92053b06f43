# Shared by the failed-run checks: runs `${EXE} run ${CASE} -o ${OUT} --force` with the given extra
# arguments, requires exit code 1 (run failed) and status "failed" in summary.json, and leaves
# the summary's text in `summary`.
macro(run_failing_case)
  execute_process(COMMAND ${EXE} run ${CASE} -o ${OUT} --force ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "expected exit code 1 (run failed), got ${rc}: ${err}")
  endif()
  file(READ ${OUT}/summary.json summary)
  string(JSON status GET "${summary}" status)
  if(NOT status STREQUAL "failed")
    message(FATAL_ERROR "summary.json: status=${status}")
  endif()
endmacro()
