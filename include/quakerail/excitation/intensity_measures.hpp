// Intensity measures of a ground-acceleration record (docs/ground_motions.md, section 7).
//
//   PGA, PGV, PGD      peaks of the processed motion (record_processing.hpp: pads, exact
//                      integration, baseline correction as chosen)
//   response spectra   linear SDOF u'' + 2 zeta w u' + w^2 u = -a_g(t), a_g piecewise linear,
//                      stepped by the exact recursion of Nigam & Jennings (1969, BSSA 59(2));
//                      Sd = max|u|, Sv = max|u'|, Sa = max|u'' + a_g|, PSv = w Sd, PSa = w^2 Sd
//   Housner SI         integral of PSv(T, 5 %) over T = 0.1..2.5 s (Housner 1952) [m]
//   Japanese SI        (1/2.4) * integral of Sv(T, 20 %) over T = 0.1..2.5 s, the mean relative
//                      velocity response (Katayama, Sato & Saito 1988, 9WCEE) [m/s]
//   Arias intensity    (pi / 2g) * integral of a_g^2 dt (Arias 1970) [m/s]
//   significant        time between 5 % and 95 % of the Arias intensity (Trifunac & Brady 1975) [s]
//   duration
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quakerail/excitation/ground_motion_record.hpp"
#include "quakerail/excitation/record_processing.hpp"

namespace quakerail::excitation {

/// Peak responses of one SDOF oscillator.
struct SpectralValue {
  double period_s = 0;  ///< natural period T [s]
  double damping = 0;   ///< damping ratio zeta [-]
  double sd = 0;        ///< max |relative displacement| [m]
  double sv = 0;        ///< max |relative velocity| [m/s]
  double sa = 0;        ///< max |absolute acceleration| [m/s^2]
  double psv = 0;       ///< pseudo-velocity w Sd [m/s]
  double psa = 0;       ///< pseudo-acceleration w^2 Sd [m/s^2]
};

/// Peak response of the oscillator (T, zeta) to the record, from rest at the first sample, the
/// acceleration linear between samples and back to zero one step after the last sample, followed
/// by one period of free vibration (the peak of the free decay lies within it). Each step is cut
/// into ceil(100 dt / T) exact sub-steps so that peaks between samples are not missed. Throws InputError (file = record.source, key `period`
/// or `damping`) for T <= 0 or not finite, zeta outside [0, 1), a record with fewer than 2 samples
/// or dt <= 0.
SpectralValue spectral_value(const GroundMotionRecord& record, double period_s, double damping);

/// spectral_value at every period.
std::vector<SpectralValue> response_spectrum(const GroundMotionRecord& record, const std::vector<double>& periods_s,
                                             double damping);

/// n periods spaced logarithmically from `from_s` to `to_s` (both included). Throws InputError
/// (key `periods`) unless 0 < from_s < to_s and n >= 2.
std::vector<double> log_periods(double from_s, double to_s, int n);

/// Housner's spectrum intensity: integral of PSv(T, 5 %) over 0.1..2.5 s (trapezoids, 0.01 s) [m].
double housner_si(const GroundMotionRecord& record);

/// The Japanese SI value: (1/2.4) integral of Sv(T, 20 %) over 0.1..2.5 s [m/s].
double japanese_si(const GroundMotionRecord& record);

/// Arias intensity (pi / 2g) integral a^2 dt, exact for a piecewise-linear record [m/s].
double arias_intensity(const GroundMotionRecord& record);

/// Times at which the normalised Arias intensity (Husid plot) reaches `from` and `to` [s].
struct SignificantDuration {
  double t_from_s = 0;
  double t_to_s = 0;
  double duration_s() const { return t_to_s - t_from_s; }
};

/// Significant duration between fractions `from` and `to` of the Arias intensity (default 5-95 %).
/// Throws InputError (key `significant_duration`) for a record without energy or 0 <= from < to <= 1
/// not holding.
SignificantDuration significant_duration(const GroundMotionRecord& record, double from = 0.05, double to = 0.95);

/// Every scalar measure of one record.
struct IntensityMeasures {
  MotionPeaks peaks;            ///< PGA [m/s^2], PGV [m/s], PGD [m] with their times
  double housner_si_m = 0;      ///< [m]
  double japanese_si_mps = 0;   ///< [m/s]
  double arias_mps = 0;         ///< [m/s]
  SignificantDuration d5_95;    ///< [s]
};

/// All of the above; PGV and PGD after the processing in `options` (scale, window and baseline
/// apply; time_offset does not matter). The spectra, SI and Arias values are of the record as
/// given (multiply by |scale| for a scaled one: every measure is linear in the record except
/// Arias, which is quadratic).
IntensityMeasures intensity_measures(const GroundMotionRecord& record, const ProcessingOptions& options = {});

/// Names of the measures a record can be scaled to: pga, pgv, housner_si, japanese_si.
enum class ScalableMeasure { pga, pgv, housner_si, japanese_si };

/// "pga", "pgv", "housner_si", "japanese_si" (also "si" for the Japanese SI); nullopt otherwise.
std::optional<ScalableMeasure> parse_scalable_measure(std::string_view text);
std::string_view to_string(ScalableMeasure m);
/// SI unit of the measure: "m/s^2", "m/s", "m", "m/s".
std::string_view unit_of(ScalableMeasure m);

/// The value of one measure of the record (positive; PGV after quadratic baseline correction).
double measure_value(const GroundMotionRecord& record, ScalableMeasure m);

}  // namespace quakerail::excitation
