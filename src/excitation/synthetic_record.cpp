// Synthetic spectrum-compatible records: SIMQKE-type sum of sinusoids with random phases, the
// Jennings-Housner-Tsai envelope, baseline correction and iterative spectral matching.
#include "quakerail/excitation/synthetic_record.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "quakerail/common/error.hpp"
#include "quakerail/excitation/record_processing.hpp"
#include "text_scan.hpp"

namespace quakerail::excitation {

namespace {

[[noreturn]] void bad_option(const std::string& key, const std::string& message) {
  InputIssue i;
  i.key = key;
  i.message = message;
  throw InputError(std::move(i));
}

// Linear interpolation of y(log x) on increasing xs, constant beyond the ends.
double interp_log(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  const double s = std::log(x / xs[i - 1]) / std::log(xs[i] / xs[i - 1]);
  return ys[i - 1] + s * (ys[i] - ys[i - 1]);
}

// Envelope of Jennings, Housner & Tsai (1968).
double envelope(const SyntheticOptions& o, double t) {
  if (t < o.rise_s) return (t / o.rise_s) * (t / o.rise_s);
  if (t <= o.strong_end_s) return 1;
  return std::exp(-o.decay_per_s * (t - o.strong_end_s));
}

void check_options(const TargetSpectrum& target, const SyntheticOptions& o) {
  if (!(o.dt > 0) || !std::isfinite(o.dt)) bad_option("dt", fmt::format("must be > 0 s, got {} s", o.dt));
  if (!(o.duration_s >= 10 * o.dt) || !(o.duration_s <= 1e5 * o.dt * 10))
    bad_option("duration", fmt::format("must be >= 10 dt ({} s) and at most 1e6 samples, got {} s", 10 * o.dt, o.duration_s));
  if (!(o.rise_s >= 0 && o.rise_s <= o.strong_end_s && o.strong_end_s <= o.duration_s))
    bad_option("envelope", fmt::format("expected 0 <= rise ({} s) <= strong_end ({} s) <= duration ({} s)", o.rise_s,
                                       o.strong_end_s, o.duration_s));
  if (!(o.decay_per_s >= 0) || !std::isfinite(o.decay_per_s))
    bad_option("decay", fmt::format("must be >= 0 1/s, got {}", o.decay_per_s));
  if (o.iterations < 0 || o.iterations > 200) bad_option("iterations", fmt::format("must be in 0..200, got {}", o.iterations));
  if (o.attempts < 1 || o.attempts > 100) bad_option("attempts", fmt::format("must be in 1..100, got {}", o.attempts));
  if (!(o.tolerance > 0)) bad_option("tolerance", fmt::format("must be > 0 (a fraction), got {}", o.tolerance));
  if (o.matching_periods < 2 || o.matching_periods > 500)
    bad_option("matching_periods", fmt::format("must be in 2..500, got {}", o.matching_periods));
  if (target.period_s.size() < 2 || target.period_s.size() != target.sa_mps2.size())
    bad_option("target", target.source + ": a target spectrum needs at least 2 (period, Sa) rows");
  if (target.period_s.front() < 2 * o.dt)
    bad_option("target", fmt::format("{}: the shortest target period {} s is below 2 dt = {} s, which a record sampled at "
                                     "dt cannot carry; use a smaller dt or cut the table",
                                     target.source, target.period_s.front(), 2 * o.dt));
  if (!(target.damping > 0 && target.damping < 1))
    bad_option("damping", fmt::format("the target's damping ratio must be in (0, 1), got {}", target.damping));
}

// The project's quadratic baseline correction applied to the samples (pads dropped).
std::vector<double> baseline_corrected(const GroundMotionRecord& r) {
  const MotionTable table = build_motion_table(r, {});
  const auto a = table.acceleration();
  return std::vector<double>(a.begin() + 1, a.end() - 1);
}

}  // namespace

double TargetSpectrum::at(double t) const {
  std::vector<double> log_sa(sa_mps2.size());
  std::transform(sa_mps2.begin(), sa_mps2.end(), log_sa.begin(), [](double v) { return std::log(v); });
  return std::exp(interp_log(period_s, log_sa, t));
}

TargetSpectrum parse_target_spectrum(std::string_view text, const std::string& source, double damping) {
  TargetSpectrum t;
  t.source = source;
  t.damping = damping;
  std::vector<detail::Token> tok;
  bool first = true;
  int last_line = 1;
  for (const detail::TextLine& line : detail::split_lines(text)) {
    last_line = line.number;
    if (detail::is_blank(line.text) || line.text.find_first_not_of(" \t") == line.text.find('#')) continue;
    std::string row(line.text);
    std::replace(row.begin(), row.end(), ',', ' ');
    tok.clear();
    detail::split_whitespace(row, tok);
    double v[2] = {0, 0};
    const bool numeric = tok.size() >= 1 && detail::parse_number(tok[0].text, v[0]) == detail::NumberStatus::ok;
    if (first && !numeric) {  // header
      first = false;
      continue;
    }
    first = false;
    if (tok.size() != 2)
      detail::fail(source, line.number, 0, fmt::format("expected 2 columns (period [s], Sa [g]), found {}", tok.size()));
    for (int k = 0; k < 2; ++k)
      if (detail::parse_number(tok[static_cast<std::size_t>(k)].text, v[k]) != detail::NumberStatus::ok)
        detail::fail(source, line.number, tok[static_cast<std::size_t>(k)].column,
                     detail::quoted(tok[static_cast<std::size_t>(k)].text) + " is not a finite number");
    if (!(v[0] > 0)) detail::fail(source, line.number, tok[0].column, fmt::format("the period must be > 0 s, got {}", v[0]));
    if (!t.period_s.empty() && !(v[0] > t.period_s.back()))
      detail::fail(source, line.number, tok[0].column,
                   fmt::format("periods must increase strictly: {} s after {} s", v[0], t.period_s.back()));
    if (!(v[1] > 0)) detail::fail(source, line.number, tok[1].column, fmt::format("Sa must be > 0 g, got {}", v[1]));
    t.period_s.push_back(v[0]);
    t.sa_mps2.push_back(v[1] * kStandardGravity);
  }
  if (t.period_s.size() < 2)
    detail::fail(source, last_line, 0,
                 fmt::format("a target spectrum needs at least 2 rows of period [s], Sa [g]; found {}", t.period_s.size()));
  return t;
}

TargetSpectrum read_target_spectrum(const std::filesystem::path& file, double damping) {
  return parse_target_spectrum(detail::read_text_file(file), file.string(), damping);
}

// One realisation: phases from `rng`, then the matching iterations; the best iterate.
static SyntheticRecord match_one(const TargetSpectrum& target, const SyntheticOptions& o, std::mt19937_64& rng) {
  const double zeta = target.damping;
  const std::size_t n = static_cast<std::size_t>(std::llround(o.duration_s / o.dt)) + 1;

  // Sinusoids f_k = k / D up to 0.4 / dt with random phases.
  const double d = static_cast<double>(n - 1) * o.dt;
  const double dw = 2 * std::numbers::pi / d;
  const std::size_t nk = static_cast<std::size_t>(std::floor(0.4 / o.dt * d));
  std::vector<double> w(nk), phase(nk), amp(nk);
  for (std::size_t k = 0; k < nk; ++k) {
    w[k] = dw * static_cast<double>(k + 1);
    phase[k] = 2 * std::numbers::pi * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    // Vanmarcke (1976): G(w) = zeta / (pi w) Sa^2 / r^2 with a peak factor r = 2.5; A = sqrt(2 G dw).
    const double sa = target.at(2 * std::numbers::pi / w[k]);
    amp[k] = std::sqrt(2 * dw * zeta / (std::numbers::pi * w[k])) * sa / 2.5;
  }

  // Matching periods over the target's range.
  const std::vector<double> tm = log_periods(target.period_s.front(), target.period_s.back(), o.matching_periods);
  std::vector<double> sa_target(tm.size());
  for (std::size_t j = 0; j < tm.size(); ++j) sa_target[j] = target.at(tm[j]);

  SyntheticRecord out;
  out.record.source = fmt::format("synthetic(seed {})", o.seed);
  out.record.dt = o.dt;
  out.target_sa_mps2 = sa_target;
  std::vector<double> ratio(tm.size());
  SyntheticRecord best;
  for (int it = 0;; ++it) {
    // Synthesis (each sinusoid advanced by a rotation per step), envelope, baseline correction.
    std::vector<double> a(n, 0.0);
    for (std::size_t k = 0; k < nk; ++k) {
      const double cs = std::cos(w[k] * o.dt), sn = std::sin(w[k] * o.dt);
      double s = std::sin(phase[k]), c = std::cos(phase[k]);
      for (std::size_t i = 0; i < n; ++i) {
        a[i] += amp[k] * s;
        const double s1 = s * cs + c * sn;
        c = c * cs - s * sn;
        s = s1;
      }
    }
    for (std::size_t i = 0; i < n; ++i) a[i] *= envelope(o, static_cast<double>(i) * o.dt);
    out.record.acceleration = std::move(a);
    out.record.acceleration = baseline_corrected(out.record);

    // Spectrum against the target.
    out.spectrum = response_spectrum(out.record, tm, zeta);
    out.max_error = 0;
    for (std::size_t j = 0; j < tm.size(); ++j) {
      ratio[j] = sa_target[j] / out.spectrum[j].sa;
      out.max_error = std::max(out.max_error, std::abs(out.spectrum[j].sa / sa_target[j] - 1));
    }
    out.iterations = it;
    if (it == 0 || out.max_error < best.max_error) best = out;  // the iterates need not improve monotonically
    if (out.max_error <= o.tolerance || it >= o.iterations) break;

    // Correct each amplitude by the ratio at its period.
    for (std::size_t k = 0; k < nk; ++k) amp[k] *= interp_log(tm, ratio, 2 * std::numbers::pi / w[k]);
  }
  best.iterations = out.iterations;
  return best;
}

SyntheticRecord generate_synthetic_record(const TargetSpectrum& target, const SyntheticOptions& o) {
  check_options(target, o);
  // Realisations from one stream seeded by `seed`, until one meets the tolerance (or the best).
  std::mt19937_64 rng(o.seed);
  SyntheticRecord best;
  for (int attempt = 1; attempt <= o.attempts; ++attempt) {
    SyntheticRecord r = match_one(target, o, rng);
    r.attempts = attempt;
    if (attempt == 1 || r.max_error < best.max_error) best = std::move(r);
    if (best.max_error <= o.tolerance) break;
  }
  return best;
}

std::string synthetic_record_csv(const GroundMotionRecord& record) {
  std::string s = "time_s,acc (g)\n";
  for (std::size_t i = 0; i < record.size(); ++i)
    s += fmt::format("{:.9g},{:.9g}\n", record.time(i), record.acceleration[i] / kStandardGravity);
  return s;
}

}  // namespace quakerail::excitation
