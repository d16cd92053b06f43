# Benchmarks (Google Benchmark): micro benchmarks per hot path; see README.md for what each
# number means and the measured values.
add_executable(bench_multibody bench_multibody.cpp)
target_link_libraries(bench_multibody PRIVATE quakerail_solve benchmark::benchmark
  SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::nvecserial quakerail_warnings)
add_subdirectory(contact)
add_executable(bench_vehicle bench_vehicle.cpp)
target_link_libraries(bench_vehicle PRIVATE quakerail_io benchmark::benchmark
  SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu SUNDIALS::nvecserial quakerail_warnings)
target_compile_definitions(bench_vehicle PRIVATE QUAKERAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The macro runner (benchmarks/run_macro.py): `cmake --build build --target macro_benchmarks`
# measures the full cases (minutes; numbers in README.md); the test is a 0.1-s smoke run of it.
add_custom_target(macro_benchmarks
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_macro.py --exe $<TARGET_FILE:quakerail>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL)
if(QUAKERAIL_BUILD_TESTS)
  add_test(NAME benchmarks.macro_runner_smoke
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_macro.py --exe $<TARGET_FILE:quakerail>
            --end-s 0.1 --out ${CMAKE_BINARY_DIR}/macro_smoke.json)
endif()
