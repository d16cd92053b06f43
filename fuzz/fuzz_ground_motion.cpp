// Fuzz target: ground-motion readers (src/excitation): PEER NGA .AT2 and two-column CSV, and for
// an accepted record the processing a case file applies (window, scale, exact integration,
// quadratic baseline correction -> MotionTable). The first byte picks the reader: 0 AT2, 1 CSV in
// g, 2 CSV in m/s^2 (a record's `format` and `unit` in a case file).
#include "fuzz_common.hpp"
#include "quakerail/excitation/ground_motion_record.hpp"
#include "quakerail/excitation/record_processing.hpp"

using namespace quakerail::excitation;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return -1;
  const int reader = data[0] % 3;
  const std::string_view text = quakerail::fuzz::as_text(data + 1, size - 1);
  quakerail::fuzz::accept_or_reject([&] {
    GroundMotionRecord rec;
    if (reader == 0) {
      rec = parse_peer_at2(text, "fuzz.AT2");
    } else {
      CsvRecordOptions opt;
      opt.unit = reader == 1 ? AccelerationUnit::g : AccelerationUnit::m_per_s2;
      rec = parse_csv_record(text, "fuzz.csv", opt);
    }
    if (rec.size() > 2'000'000) return;  // processing a huge record says nothing new
    ProcessingOptions p;
    (void)build_motion_table(rec, p);
  });
  return 0;
}
