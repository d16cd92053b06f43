# `cmake --install` gives a program that finds its figure scripts and bundled data on its own:
# installed into a fresh prefix, run from another folder on an installed case (its vehicle file
# and the bundled rail profile come from the prefix), its figures drawn by the installed
# scripts, and no build- or source-tree path in the installed binary.
# Usage: cmake -DBUILD=build-dir -DSOURCE=source-dir -DPREFIX=dir -P install.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
set(exe ${PREFIX}/bin/quakerail)
set(share ${PREFIX}/share/quakerail)
foreach(f ${exe} ${share}/scripts/plot/time_histories.py ${share}/scripts/plot_work_precision.py
          ${share}/cases/single_car_sine_2Hz.yaml ${share}/cases/data/vehicles/shinkansen_reference.yaml)
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# No path of the build or source tree in the program.
file(STRINGS ${exe} baked REGEX "(${SOURCE}|${BUILD})/(scripts|cases)")
if(baked)
  message(FATAL_ERROR "the installed program names a build-tree path: ${baked}")
endif()

# Run and plot from elsewhere, without the override variable.
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=QUAKERAIL_SHARE_DIR
                        ${exe} run ${share}/cases/single_car_sine_2Hz.yaml -o ${PREFIX}/out --set time.end_s=0.2
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed run failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=QUAKERAIL_SHARE_DIR ${exe} plot ${PREFIX}/out
                WORKING_DIRECTORY / RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed plot failed (${rc}): ${out}${err}")
endif()
file(GLOB figures ${PREFIX}/out/figures/*.png)
if(NOT figures)
  message(FATAL_ERROR "installed plot drew no figure: ${out}${err}")
endif()
message(STATUS "installed program ran and drew ${figures}")
