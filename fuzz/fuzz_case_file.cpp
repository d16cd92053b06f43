// Fuzz target: a whole case file (YAML text), both levels. The input is loaded with
// io::load_case_text as if it were a file in cases/, so relative paths of the seed cases (profiles,
// ground-motion records under cases/data) resolve and the railway level (vehicle, track, contact
// set-up, car builder, compile) is reached as well as the generic level (bodies, elements,
// motions). load_case does not run the static equilibrium (the run command does), so one input
// costs a parse, validation and the model build; the slowest seed (three cars) takes ~0.05 s
// in the release build.
#include "fuzz_common.hpp"
#include "quakerail/io/case_file.hpp"

#ifndef QUAKERAIL_CASES_DIR
#error "QUAKERAIL_CASES_DIR must name the cases/ folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return -1;  // case files are a few kB; keep the inputs meaningful
  const std::string text(quakerail::fuzz::as_text(data, size));
  quakerail::fuzz::accept_or_reject(
      [&] { (void)quakerail::io::load_case_text(text, QUAKERAIL_CASES_DIR "/fuzz_input.yaml"); });
  return 0;
}
