// Intensity measures: peaks, Nigam-Jennings response spectra, SI values, Arias intensity and
// significant duration (docs/ground_motions.md, section 7).
#include "quakerail/excitation/intensity_measures.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quakerail/common/error.hpp"

namespace quakerail::excitation {

namespace {

[[noreturn]] void reject(const GroundMotionRecord& r, const std::string& key, const std::string& message) {
  InputIssue i;
  i.where.file = r.source;
  i.key = key;
  i.message = message;
  throw InputError(std::move(i));
}

void check_record(const GroundMotionRecord& r) {
  if (r.size() < 2)
    reject(r, "record", fmt::format("a record needs at least 2 samples to compute intensity measures, it has {}", r.size()));
  if (!(r.dt >= 1e-6) || !std::isfinite(r.dt))
    reject(r, "dt", fmt::format("the time step must be at least 1e-6 s and finite, got {} s", r.dt));
  for (double a : r.acceleration)
    if (!std::isfinite(a)) reject(r, "record", "every acceleration value must be finite");
}

// Exact one-step map of u'' + 2 z w u' + w^2 u = -a(t), a linear over the step h (Nigam &
// Jennings 1969): [u; v]_{n+1} = A [u; v]_n + B [a_n; a_{n+1}].
struct StepMatrices {
  double a11, a12, a21, a22, b11, b12, b21, b22;
};

StepMatrices nigam_jennings(double w, double z, double h) {
  const double q = std::sqrt(1 - z * z), wd = w * q;
  const double e = std::exp(-z * w * h), s = std::sin(wd * h), c = std::cos(wd * h);
  const double w2 = w * w, w3 = w2 * w;
  StepMatrices m{};
  m.a11 = e * (z / q * s + c);
  m.a12 = e * s / wd;
  m.a21 = -w / q * e * s;
  m.a22 = e * (c - z / q * s);
  const double k1 = (2 * z * z - 1) / (w2 * h), k2 = 2 * z / (w3 * h);
  const double sd = e * s / wd, cd = e * (c - z / q * s), dd = e * (wd * s + z * w * c);
  m.b11 = (k1 + z / w) * sd + (k2 + 1 / w2) * e * c - k2;
  m.b12 = -k1 * sd - k2 * e * c - 1 / w2 + k2;
  m.b21 = (k1 + z / w) * cd - (k2 + 1 / w2) * dd + 1 / (w2 * h);
  m.b22 = -k1 * cd + k2 * dd - 1 / (w2 * h);
  return m;
}

// Trapezoidal integral of f(T) over 0.1..2.5 s on a 0.01 s grid.
template <class F>
double integrate_si_band(F f) {
  const int n = 240;
  double sum = 0;
  for (int i = 0; i <= n; ++i) sum += (i == 0 || i == n ? 0.5 : 1.0) * f(0.1 + 0.01 * i);
  return sum * 0.01;
}

}  // namespace

SpectralValue spectral_value(const GroundMotionRecord& record, double period_s, double damping) {
  check_record(record);
  if (!(period_s > 0) || !std::isfinite(period_s))
    reject(record, "period", fmt::format("the oscillator period must be > 0 s and finite, got {} s", period_s));
  if (!(damping >= 0 && damping < 1))
    reject(record, "damping", fmt::format("the damping ratio must be in [0, 1) (fraction of critical), got {}", damping));

  // Sub-steps: at least 100 per period (a sampled peak then errs by < 5e-4); the acceleration
  // stays linear inside each.
  const double w = 2 * std::numbers::pi / period_s;
  const double sub_steps = std::ceil(100 * record.dt / period_s);
  if (!(sub_steps <= 1e6))
    reject(record, "period", fmt::format("a period of {} s is too short for the record's step of {} s (more than 1e6 sub-steps)",
                                         period_s, record.dt));
  const int sub = std::max(1, static_cast<int>(sub_steps));
  const double h = record.dt / sub;
  const StepMatrices m = nigam_jennings(w, damping, h);

  // March from rest over the record, then one period of free vibration.
  double u = 0, v = 0, sd = 0, sv = 0, sa = 0;
  auto step = [&](double a0, double a1) {
    const double un = m.a11 * u + m.a12 * v + m.b11 * a0 + m.b12 * a1;
    const double vn = m.a21 * u + m.a22 * v + m.b21 * a0 + m.b22 * a1;
    u = un, v = vn;
    sd = std::max(sd, std::abs(u));
    sv = std::max(sv, std::abs(v));
    sa = std::max(sa, std::abs(2 * damping * w * v + w * w * u));
  };
  const auto& a = record.acceleration;
  for (std::size_t i = 0; i + 1 < a.size(); ++i)
    for (int k = 0; k < sub; ++k)
      step(a[i] + (a[i + 1] - a[i]) * k / sub, a[i] + (a[i + 1] - a[i]) * (k + 1) / sub);
  // Back to zero over one sample step (the zero pad of record_processing), then free vibration.
  for (int k = 0; k < sub; ++k) step(a.back() * (sub - k) / sub, a.back() * (sub - k - 1) / sub);
  const double free_span = std::ceil(period_s / h);
  if (!(free_span <= 1e8))
    reject(record, "period", fmt::format("a period of {} s needs more than 1e8 steps of the record's {} s", period_s, h));
  const int free_steps = static_cast<int>(free_span);
  for (int k = 0; k < free_steps; ++k) step(0, 0);
  return {period_s, damping, sd, sv, sa, w * sd, w * w * sd};
}

std::vector<SpectralValue> response_spectrum(const GroundMotionRecord& record, const std::vector<double>& periods_s,
                                             double damping) {
  std::vector<SpectralValue> out;
  out.reserve(periods_s.size());
  for (double t : periods_s) out.push_back(spectral_value(record, t, damping));
  return out;
}

std::vector<double> log_periods(double from_s, double to_s, int n) {
  if (!(from_s > 0 && to_s > from_s && std::isfinite(to_s)) || n < 2) {
    InputIssue i;
    i.key = "periods";
    i.message = fmt::format("expected 0 < from < to [s] and at least 2 periods, got from {} s, to {} s, {} periods", from_s, to_s, n);
    throw InputError(std::move(i));
  }
  std::vector<double> p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = from_s * std::pow(to_s / from_s, static_cast<double>(i) / (n - 1));
  p.back() = to_s;
  return p;
}

double housner_si(const GroundMotionRecord& record) {
  return integrate_si_band([&](double t) { return spectral_value(record, t, 0.05).psv; });
}

double japanese_si(const GroundMotionRecord& record) {
  return integrate_si_band([&](double t) { return spectral_value(record, t, 0.20).sv; }) / 2.4;
}

// Cumulative integral of a^2 at every sample (exact for a piecewise-linear a) [m^2/s^3].
static std::vector<double> cumulative_square(const GroundMotionRecord& r) {
  std::vector<double> c(r.size(), 0.0);
  const auto& a = r.acceleration;
  for (std::size_t i = 1; i < a.size(); ++i)
    c[i] = c[i - 1] + r.dt / 3 * (a[i - 1] * a[i - 1] + a[i - 1] * a[i] + a[i] * a[i]);
  return c;
}

double arias_intensity(const GroundMotionRecord& record) {
  check_record(record);
  return std::numbers::pi / (2 * kStandardGravity) * cumulative_square(record).back();
}

SignificantDuration significant_duration(const GroundMotionRecord& record, double from, double to) {
  check_record(record);
  if (!(from >= 0 && from < to && to <= 1))
    reject(record, "significant_duration", fmt::format("expected fractions 0 <= from < to <= 1, got {} and {}", from, to));
  const std::vector<double> c = cumulative_square(record);
  if (!(c.back() > 0)) reject(record, "significant_duration", "the record has no energy (every acceleration is zero)");

  // First time the normalised cumulative reaches the fraction, interpolated linearly in a step.
  auto when = [&](double f) {
    const double target = f * c.back();
    const auto it = std::lower_bound(c.begin(), c.end(), target);
    const auto i = static_cast<std::size_t>(it - c.begin());
    if (i == 0) return record.time(0);
    const double s = (target - c[i - 1]) / (c[i] - c[i - 1]);
    return record.time(i - 1) + s * record.dt;
  };
  return {when(from), when(to)};
}

IntensityMeasures intensity_measures(const GroundMotionRecord& record, const ProcessingOptions& options) {
  check_record(record);
  IntensityMeasures m;
  m.peaks = motion_peaks(build_motion_table(record, options));
  m.housner_si_m = housner_si(record);
  m.japanese_si_mps = japanese_si(record);
  m.arias_mps = arias_intensity(record);
  m.d5_95 = significant_duration(record);
  return m;
}

std::optional<ScalableMeasure> parse_scalable_measure(std::string_view text) {
  if (text == "pga") return ScalableMeasure::pga;
  if (text == "pgv") return ScalableMeasure::pgv;
  if (text == "housner_si") return ScalableMeasure::housner_si;
  if (text == "japanese_si" || text == "si") return ScalableMeasure::japanese_si;
  return std::nullopt;
}

std::string_view to_string(ScalableMeasure m) {
  switch (m) {
    case ScalableMeasure::pga: return "pga";
    case ScalableMeasure::pgv: return "pgv";
    case ScalableMeasure::housner_si: return "housner_si";
    case ScalableMeasure::japanese_si: return "japanese_si";
  }
  return "?";
}

std::string_view unit_of(ScalableMeasure m) {
  switch (m) {
    case ScalableMeasure::pga: return "m/s^2";
    case ScalableMeasure::pgv: return "m/s";
    case ScalableMeasure::housner_si: return "m";
    case ScalableMeasure::japanese_si: return "m/s";
  }
  return "?";
}

double measure_value(const GroundMotionRecord& record, ScalableMeasure m) {
  check_record(record);
  switch (m) {
    case ScalableMeasure::pga: return std::abs(peak_acceleration(record).value);
    case ScalableMeasure::pgv: return std::abs(motion_peaks(build_motion_table(record, {})).velocity.value);
    case ScalableMeasure::housner_si: return housner_si(record);
    case ScalableMeasure::japanese_si: return japanese_si(record);
  }
  return 0;
}

}  // namespace quakerail::excitation
