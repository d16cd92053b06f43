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
