# Contact micro benchmarks (Google Benchmark): contact evaluation per wheel, the broad phase, the
# plain Embree ray rate on this machine, the contact Jacobian and the rigid geometry solver.
# README.md says what each number means.
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE quakerail::contact embree benchmark::benchmark quakerail_warnings)
target_compile_definitions(bench_contact PRIVATE QUAKERAIL_SHARED_DIR="${QUAKERAIL_SHARED_DIR}")
add_executable(bench_part_contact bench_part_contact.cpp)
target_link_libraries(bench_part_contact PRIVATE quakerail::contact benchmark::benchmark quakerail_warnings)
