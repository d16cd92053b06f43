# libFuzzer targets (clang only; -DQUAKERAIL_BUILD_FUZZERS=ON, scripts/fuzz.sh builds and runs
# them in build-fuzz). Every project library of that build is compiled with
# -fsanitize=fuzzer-no-link,address,undefined (coverage feedback and sanitizers inside the
# readers, see the top CMakeLists.txt); the targets link libFuzzer's main.
function(quakerail_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS} quakerail_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE QUAKERAIL_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
endfunction()

quakerail_add_fuzzer(fuzz_case_file LIBS quakerail_io)
quakerail_add_fuzzer(fuzz_case_overrides LIBS quakerail_io)
quakerail_add_fuzzer(fuzz_profile LIBS quakerail::contact)
quakerail_add_fuzzer(fuzz_ground_motion LIBS quakerail::excitation)
