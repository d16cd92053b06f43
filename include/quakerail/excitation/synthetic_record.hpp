// Synthetic spectrum-compatible ground accelerations (docs/ground_motions.md, section 8).
//
// The method of SIMQKE (Gasparini & Vanmarcke 1976, MIT report R76-4): a stationary Gaussian
// process as a sum of sinusoids at f_k = k / duration with independent uniform random phases and
// amplitudes from the target spectrum through Vanmarcke's (1976) relation between a spectral
// density and the expected peak response, multiplied by the deterministic envelope of Jennings,
// Housner & Tsai (1968: (t/t1)^2, 1, exp(-c (t - t2))). The baseline correction of
// record_processing.hpp (quadratic) is applied to every iterate, and the Fourier amplitudes are
// corrected iteratively by the ratio target Sa / computed Sa at each sinusoid's period until the
// 5 %-damped (or the target's damping) spectrum is within the tolerance over the target's period
// range. A realisation whose iterations stall above the tolerance is replaced by the next one
// (new phases drawn from the same stream), up to `attempts`; the best is returned. Reproducible:
// the phases come from std::mt19937_64 (whose sequence the C++ standard fixes) seeded by `seed`,
// so the same options give byte-identical records.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "quakerail/excitation/ground_motion_record.hpp"
#include "quakerail/excitation/intensity_measures.hpp"

namespace quakerail::excitation {

/// A target pseudo-acceleration spectrum: strictly increasing periods and Sa at `damping`.
struct TargetSpectrum {
  std::string source;           ///< where it came from, for messages
  std::vector<double> period_s;  ///< [s], > 0, strictly increasing, at least 2
  std::vector<double> sa_mps2;   ///< [m/s^2], > 0
  double damping = 0.05;         ///< [-]

  /// Sa at period t, linear in log T - log Sa between points, constant beyond the ends [m/s^2].
  double at(double t) const;
};

/// Reads a target spectrum table: two columns, period [s] and Sa [g]; comma or blank separated,
/// an optional header line, '#' comment lines. Throws InputError (file:line:column) for anything
/// else: fewer than 2 rows, periods not > 0 or not increasing, Sa not > 0.
TargetSpectrum read_target_spectrum(const std::filesystem::path& file, double damping = 0.05);

/// As read_target_spectrum, from text in memory; `source` names it in messages.
TargetSpectrum parse_target_spectrum(std::string_view text, const std::string& source, double damping = 0.05);

struct SyntheticOptions {
  std::uint64_t seed = 1;      ///< random phases
  double dt = 0.01;            ///< sample interval [s]
  double duration_s = 20;      ///< record length [s]
  double rise_s = 2;           ///< envelope: end of the (t/t1)^2 rise, t1 [s]
  double strong_end_s = 10;    ///< envelope: end of the strong phase, t2 [s]
  double decay_per_s = 0.4;    ///< envelope: decay rate c after t2 [1/s]
  int iterations = 50;         ///< largest number of spectral-matching corrections
  double tolerance = 0.10;     ///< stop when |Sa / target - 1| <= tolerance at every matching period
  int matching_periods = 40;   ///< log-spaced periods over the target's range where the spectrum is matched
  int attempts = 5;            ///< realisations (phase sets, drawn in turn from the seeded stream) tried until one meets the tolerance
};

struct SyntheticRecord {
  GroundMotionRecord record;            ///< baseline-corrected acceleration from t = 0 [m/s^2]
  std::vector<SpectralValue> spectrum;  ///< its spectrum at the matching periods (target damping)
  std::vector<double> target_sa_mps2;   ///< the target there
  double max_error = 0;                 ///< max |Sa / target - 1| over the matching periods
  int iterations = 0;                   ///< corrections applied (the best iterate is returned)
  int attempts = 1;                     ///< realisation returned (1 = the seed's first phase set)
};

/// Generates one record. Throws InputError (key and range) for options out of range: dt > 0,
/// duration >= 10 dt, 0 <= t1 <= t2 <= duration, c >= 0, iterations in 0..200, attempts in
/// 1..100, tolerance > 0,
/// matching periods in 2..500, and a target whose periods reach below 2 dt (the record cannot
/// carry that frequency).
SyntheticRecord generate_synthetic_record(const TargetSpectrum& target, const SyntheticOptions& options);

/// The record as the two-column CSV that read_csv_record accepts: header `time_s,acc (g)`, then
/// time [s] and acceleration [g], 9 significant digits.
std::string synthetic_record_csv(const GroundMotionRecord& record);

}  // namespace quakerail::excitation
