// The synthetic record generator: spectrum within the tolerance of its target after matching
// (recomputed from the CSV as read back, at periods between the matching ones too), the mean of a
// suite within 10 % at the matching periods, byte-identical with the same seed and different with another, the
// displacement baseline-corrected, and bad targets rejected at file:line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "expect_input_error.hpp"
#include "quakerail/excitation/record_processing.hpp"
#include "quakerail/excitation/synthetic_record.hpp"

namespace quakerail::excitation {
namespace {

// A design-type spectrum: plateau 0.8 g from 0.15 to 0.6 s, 1/T beyond.
const char* kTarget =
    "period_s,Sa_g\n0.05,0.45\n0.15,0.8\n0.6,0.8\n1.0,0.48\n2.0,0.24\n3.0,0.16\n";

SyntheticOptions options(std::uint64_t seed) {
  SyntheticOptions o;
  o.seed = seed;
  return o;
}

TEST(excitation_Synthetic, MatchesTargetWithinTolerance) {
  const TargetSpectrum target = parse_target_spectrum(kTarget, "target.csv");
  const SyntheticRecord s = generate_synthetic_record(target, options(7));
  EXPECT_LE(s.max_error, 0.10);
  // Independent check on the record as the sweep reads it, at periods between the matching ones.
  const GroundMotionRecord r = parse_csv_record(synthetic_record_csv(s.record), "synthetic.csv", {AccelerationUnit::g, 0.0});
  double worst = 0;
  for (double t : log_periods(0.06, 2.9, 23)) worst = std::max(worst, std::abs(spectral_value(r, t, 0.05).sa / target.at(t) - 1));
  EXPECT_LE(worst, 0.15);
  EXPECT_GT(s.iterations, 0);
}

TEST(excitation_Synthetic, SuiteMeanWithinTenPercent) {
  const TargetSpectrum target = parse_target_spectrum(kTarget, "target.csv");
  const std::vector<double> periods = log_periods(0.05, 3.0, SyntheticOptions{}.matching_periods);
  std::vector<double> mean(periods.size(), 0.0);
  const int n = 4;
  for (int k = 0; k < n; ++k) {
    const SyntheticRecord s = generate_synthetic_record(target, options(100 + k));
    EXPECT_LE(s.max_error, 0.10) << "seed " << 100 + k;
    for (std::size_t j = 0; j < periods.size(); ++j) mean[j] += spectral_value(s.record, periods[j], 0.05).sa / n;
  }
  for (std::size_t j = 0; j < periods.size(); ++j) EXPECT_NEAR(mean[j] / target.at(periods[j]), 1, 0.10) << periods[j];
}

TEST(excitation_Synthetic, SameSeedSameBytesOtherSeedOtherRecord) {
  const TargetSpectrum target = parse_target_spectrum(kTarget, "target.csv");
  SyntheticOptions o = options(3);
  o.iterations = 3;
  const std::string a = synthetic_record_csv(generate_synthetic_record(target, o).record);
  const std::string b = synthetic_record_csv(generate_synthetic_record(target, o).record);
  o.seed = 4;
  const std::string c = synthetic_record_csv(generate_synthetic_record(target, o).record);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// The record is already baseline-corrected: integrated without correction it ends at rest.
TEST(excitation_Synthetic, DisplacementEndsAtRest) {
  const TargetSpectrum target = parse_target_spectrum(kTarget, "target.csv");
  SyntheticOptions o = options(5);
  o.iterations = 3;
  const SyntheticRecord s = generate_synthetic_record(target, o);
  ProcessingOptions p;
  p.baseline = Baseline::none;
  const MotionTable t = build_motion_table(s.record, p);
  const MotionPeaks peaks = motion_peaks(t);
  EXPECT_LT(std::abs(t.velocity().back()), 1e-12 + 1e-9 * std::abs(peaks.velocity.value));
  EXPECT_LT(std::abs(t.displacement().back()), 1e-12 + 1e-9 * std::abs(peaks.displacement.value));
  EXPECT_GT(std::abs(peaks.displacement.value), 1e-3);
}

TEST(excitation_Synthetic, BadTargetsAndOptions) {
  using testing::expect_input_error;
  expect_input_error([] { parse_target_spectrum("0.1,0.5\n0.1,0.6\n", "t.csv"); }, "t.csv", 2, 1, "increase strictly");
  expect_input_error([] { parse_target_spectrum("T,Sa\n0.1,0.5\n0.2,-1\n", "t.csv"); }, "t.csv", 3, 5, "Sa must be > 0 g");
  expect_input_error([] { parse_target_spectrum("0.1,0.5\n", "t.csv"); }, "t.csv", 1, 0, "at least 2 rows");
  expect_input_error([] { parse_target_spectrum("0.1,0.5,3\n0.2,0.4\n", "t.csv"); }, "t.csv", 1, 0, "expected 2 columns");
  const TargetSpectrum target = parse_target_spectrum(kTarget, "target.csv");
  SyntheticOptions o = options(1);
  o.dt = 0.04;
  EXPECT_THROW(generate_synthetic_record(target, o), InputError);
  o = options(1);
  o.strong_end_s = 100;
  EXPECT_THROW(generate_synthetic_record(target, o), InputError);
  o = options(1);
  o.attempts = 0;
  EXPECT_THROW(generate_synthetic_record(target, o), InputError);
}

}  // namespace
}  // namespace quakerail::excitation
