# A run that fails in the integrator names the element involved: exit code 1, summary.json with
# failure.element (a body of the model: its channels are in the time series) and failure.state
# (one of that element's states). The case: 5-mm shake of car 1 of a train allowed only 2
# error-test failures per step (the default is 20), which fails at the first step that needs a
# second retry (t ~ 0.9 s; with 7, the failure depended on rounding).
# Usage: cmake -DEXE=... -DCASE=... -DOUT=... -P check_failure_element.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_failing_case.cmake)
run_failing_case(--set excitation.sine.start=tapered --set train.excited_cars=[1]
                 --set excitation.sine.frequency_hz=2 --set excitation.sine.amplitude_mm=5
                 --set time.end_s=7.5 --set solver.max_error_test_failures=2)
string(JSON element GET "${summary}" failure element)
string(JSON state GET "${summary}" failure state)
if(element STREQUAL "")
  message(FATAL_ERROR "summary.json: no failure.element")
endif()
string(FIND "${state}" "${element}." pos)
if(NOT pos EQUAL 0)
  message(FATAL_ERROR "state '${state}' does not belong to element '${element}'")
endif()
file(STRINGS ${OUT}/timeseries.csv header LIMIT_COUNT 1)
string(FIND "${header}" ",${element}." found)
if(found EQUAL -1)
  message(FATAL_ERROR "element '${element}' is not a body of the model (no channel in timeseries.csv)")
endif()
message(STATUS "failure names ${element} (${state})")
