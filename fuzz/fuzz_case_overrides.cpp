// Fuzz target: `--set KEY=VALUE` overrides on top of a valid case, one override per input line.
// The first byte picks the base case: even -> cases/single_car_sine_2Hz.yaml (railway level:
// vehicle, track, contact, excitation, derailment keys), odd -> cases/two_body_stopper_damper.yaml
// (generic level: bodies, spring-dampers, stoppers, windowed dampers, motions). Random YAML
// rarely keeps a railway case valid enough to reach its semantic checks; overrides of one key at
// a time do (masses, stiffnesses, gauges, profiles, record files, ...).
#include <fstream>
#include <sstream>
#include <vector>

#include "fuzz_common.hpp"
#include "quakerail/io/case_file.hpp"

namespace {

std::string read(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (s.str().empty()) __builtin_trap();  // the base case must exist
  return s.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string railway = read(QUAKERAIL_CASES_DIR "/single_car_sine_2Hz.yaml");
  static const std::string generic = read(QUAKERAIL_CASES_DIR "/two_body_stopper_damper.yaml");
  if (size < 1 || size > 4096) return -1;
  const bool use_railway = (data[0] & 1) == 0;
  std::vector<std::string> sets;
  std::string line;
  for (char c : quakerail::fuzz::as_text(data + 1, size - 1)) {
    if (c == '\n') {
      sets.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  if (!line.empty()) sets.push_back(line);
  if (sets.size() > 16) return -1;
  quakerail::fuzz::accept_or_reject([&] {
    (void)quakerail::io::load_case_text(use_railway ? railway : generic,
                                        QUAKERAIL_CASES_DIR "/fuzz_base.yaml", sets);
  });
  return 0;
}
