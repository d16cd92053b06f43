// Fuzz target: ground-motion readers (src/excitation): PEER NGA .AT2 and two-column CSV, and for
// an accepted record the processing a case file applies (window, scale, exact integration,
// quadratic baseline correction -> MotionTable) and, for a short record, its intensity measures
// (one spectral value, Arias intensity, significant duration); and the target-spectrum table of
// `quakerail synth`. The first byte picks the reader: 0 AT2, 1 CSV in g, 2 CSV in m/s^2 (a
// record's `format` and `unit` in a case file), 3 target spectrum.
#include <cmath>

#include "fuzz_common.hpp"
#include "quakerail/excitation/ground_motion_record.hpp"
#include "quakerail/excitation/intensity_measures.hpp"
#include "quakerail/excitation/record_processing.hpp"
#include "quakerail/excitation/synthetic_record.hpp"

using namespace quakerail::excitation;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return -1;
  const int reader = data[0] % 4;
  const std::string_view text = quakerail::fuzz::as_text(data + 1, size - 1);
  quakerail::fuzz::accept_or_reject([&] {
    if (reader == 3) {
      const TargetSpectrum t = parse_target_spectrum(text, "fuzz_target.csv");
      if (!(t.at(0.5) > 0) || !std::isfinite(t.at(0.5))) __builtin_trap();
      return;
    }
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
    if (rec.size() > 20'000 || !(rec.dt < 0.5)) return;  // sub-steps per period grow with dt
    const SpectralValue s = spectral_value(rec, 0.5, 0.05);
    if (std::isnan(s.sa) || std::isnan(arias_intensity(rec))) __builtin_trap();
    (void)significant_duration(rec);
  });
  return 0;
}
