// Intensity measures against independent oracles: the closed-form steady state of a harmonically
// base-excited SDOF, a fine-step Newmark integration, closed-form Arias intensity, duration and
// peaks of a sine, and El Centro's spectrum as published by Chopra (Dynamics of Structures, Fig. 6.4.1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "expect_input_error.hpp"
#include "quakerail/excitation/intensity_measures.hpp"

namespace quakerail::excitation {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;

// A sin(2 pi f t), `cycles` whole periods, `per_period` samples per period.
GroundMotionRecord sine(double amp, double f, int cycles, int per_period) {
  GroundMotionRecord r;
  r.source = "sine";
  r.dt = 1 / (f * per_period);
  for (int i = 0; i <= cycles * per_period; ++i) r.acceleration.push_back(amp * std::sin(2 * kPi * f * i * r.dt));
  return r;
}

// Newmark average acceleration (independent of Nigam-Jennings) with `sub` steps per sample.
SpectralValue newmark(const GroundMotionRecord& r, double period, double zeta, int sub) {
  const double w = 2 * kPi / period, h = r.dt / sub;
  const double keff = w * w + 2 * zeta * w * 2 / h + 4 / (h * h);
  double u = 0, v = 0, acc = -r.acceleration[0], sd = 0, sv = 0, sa = 0;
  const std::size_t tail = static_cast<std::size_t>(std::ceil(period / r.dt)) + 2;
  for (std::size_t i = 0; i + 1 < r.size() + tail; ++i) {
    for (int k = 0; k < sub; ++k) {
      auto ag = [&](std::size_t j, double s) {
        const double a0 = j < r.size() ? r.acceleration[j] : 0, a1 = j + 1 < r.size() ? r.acceleration[j + 1] : 0;
        return a0 + (a1 - a0) * s;
      };
      const double p = -ag(i, (k + 1.0) / sub);
      const double rhs = p + (4 / (h * h) * u + 4 / h * v + acc) + 2 * zeta * w * (2 / h * u + v);
      const double un = rhs / keff;
      const double vn = 2 / h * (un - u) - v;
      acc = 4 / (h * h) * (un - u) - 4 / h * v - acc;
      u = un, v = vn;
      sd = std::max(sd, std::abs(u));
      sv = std::max(sv, std::abs(v));
      sa = std::max(sa, std::abs(2 * zeta * w * v + w * w * u));
    }
  }
  return {period, zeta, sd, sv, sa, w * sd, w * w * sd};
}

// At resonance the steady-state amplitudes are u = A / (2 zeta w^2), |u''+a_g| = A sqrt(1 + 4 zeta^2) / (2 zeta).
TEST(excitation_IntensityMeasures, HarmonicResonanceMatchesClosedForm) {
  const double amp = 1.5, f = 2.0, zeta = 0.2;
  const GroundMotionRecord r = sine(amp, f, 40, 100);
  const SpectralValue s = spectral_value(r, 1 / f, zeta);
  const double w = 2 * kPi * f;
  EXPECT_NEAR(s.sd / (amp / (2 * zeta * w * w)), 1, 1e-3);
  EXPECT_NEAR(s.sv / (amp / (2 * zeta * w)), 1, 1e-3);
  EXPECT_NEAR(s.sa / (amp * std::sqrt(1 + 4 * zeta * zeta) / (2 * zeta)), 1, 1e-3);
}

// The displacement spectrum of a lightly damped sine peaks at the sine's period.
TEST(excitation_IntensityMeasures, SineSpectrumPeaksAtItsPeriod) {
  const GroundMotionRecord r = sine(1.0, 1.25, 30, 64);
  const std::vector<double> periods = log_periods(0.4, 2.0, 161);
  const auto sp = response_spectrum(r, periods, 0.05);
  std::size_t best = 0;
  for (std::size_t i = 0; i < sp.size(); ++i)
    if (sp[i].sd > sp[best].sd) best = i;
  EXPECT_NEAR(sp[best].period_s, 0.8, 0.8 * 0.011);
}

// An irregular record: Nigam-Jennings equals Newmark with 400 sub-steps per sample.
TEST(excitation_IntensityMeasures, SpectrumMatchesFineNewmark) {
  GroundMotionRecord r;
  r.source = "irregular";
  r.dt = 0.02;
  for (int i = 0; i < 400; ++i) {
    const double t = i * r.dt;
    r.acceleration.push_back(2 * std::sin(7.1 * t) * std::exp(-0.2 * t) + 1.3 * std::cos(19.3 * t + 0.4) - 0.7 * std::sin(41 * t));
  }
  for (double period : {0.05, 0.3, 1.0, 3.0}) {
    for (double zeta : {0.0, 0.05, 0.2}) {
      const SpectralValue a = spectral_value(r, period, zeta);
      const SpectralValue b = newmark(r, period, zeta, 400);
      EXPECT_NEAR(a.sd / b.sd, 1, 2e-3) << period << " s, zeta " << zeta;
      EXPECT_NEAR(a.sv / b.sv, 1, 2e-3) << period << " s, zeta " << zeta;
      EXPECT_NEAR(a.sa / b.sa, 1, 2e-3) << period << " s, zeta " << zeta;
    }
  }
}

// Arias intensity of A sin over whole cycles: pi A^2 D / (4 g); the Husid curve is linear on
// average, so D5-95 = 0.9 D.
TEST(excitation_IntensityMeasures, AriasAndDurationOfASine) {
  const double amp = 3.0, f = 2.0;
  const GroundMotionRecord r = sine(amp, f, 20, 200);
  const double d = 10.0;
  // (the linear interpolation between samples lowers it by (w h)^2 / 6 = 1.6e-4 here)
  EXPECT_NEAR(arias_intensity(r) / (kPi * amp * amp * d / (4 * kG)), 1, 3e-4);
  const SignificantDuration sd = significant_duration(r);
  EXPECT_NEAR(sd.duration_s(), 0.9 * d, 0.26 / f);  // within a quarter period (the Husid ripple)
  EXPECT_NEAR(sd.t_from_s, 0.05 * d, 0.13 / f);
}

// PGA, PGV, PGD of A sin(W t) without baseline correction: A, 2A/W (v = A/W (1 - cos)), and
// A D / W at the end (d = A t / W - A sin(W t) / W^2).
TEST(excitation_IntensityMeasures, PeaksOfAnAnalyticRecord) {
  const double amp = 2.0, f = 1.0, w = 2 * kPi * f;
  const GroundMotionRecord r = sine(amp, f, 4, 400);
  ProcessingOptions o;
  o.baseline = Baseline::none;
  const IntensityMeasures m = intensity_measures(r, o);
  EXPECT_NEAR(std::abs(m.peaks.acceleration.value), amp, 1e-4);
  EXPECT_NEAR(m.peaks.velocity.value / (2 * amp / w), 1, 1e-4);
  EXPECT_NEAR(m.peaks.displacement.value / (amp * 4.0 / w), 1, 1e-3);
}

// Housner's SI against the same integral of a Newmark spectrum by Simpson's rule (0.05 s).
TEST(excitation_IntensityMeasures, SpectrumIntensitiesMatchNewmarkQuadrature) {
  GroundMotionRecord r;
  r.source = "irregular";
  r.dt = 0.01;
  for (int i = 0; i < 600; ++i) {
    const double t = i * r.dt;
    r.acceleration.push_back(std::sin(3.3 * t) * std::exp(-0.3 * t) + 0.6 * std::sin(11.7 * t + 1));
  }
  double h = 0, j = 0;
  for (int i = 0; i <= 48; ++i) {
    const double c = (i == 0 || i == 48) ? 1 : (i % 2 ? 4 : 2), t = 0.1 + 0.05 * i;
    h += c * newmark(r, t, 0.05, 20).psv;
    j += c * newmark(r, t, 0.20, 20).sv;
  }
  h *= 0.05 / 3;
  j *= 0.05 / 3 / 2.4;
  EXPECT_NEAR(housner_si(r) / h, 1, 5e-3);
  EXPECT_NEAR(japanese_si(r) / j, 1, 5e-3);
  EXPECT_NEAR(measure_value(r, ScalableMeasure::japanese_si), japanese_si(r), 1e-15);
}

// Chopra's El Centro N-S at 2 % damping (Dynamics of Structures, Fig. 6.4.1, the same digitised
// record; quoted from memory, not checked against the book here): D = 2.67 in at 0.5 s, 5.97 in at
// 1 s, 7.47 in at 2 s.
TEST(excitation_IntensityMeasures, ElCentroSpectrumMatchesChopra) {
  const GroundMotionRecord r = read_csv_record(std::string(QUAKERAIL_SOURCE_DIR) +
                                                   "/cases/data/ground_motions/elcentro1940_NS_chopra_g_dt0.02.csv",
                                               {AccelerationUnit::g, 0.0});
  const double in = 0.0254;
  EXPECT_NEAR(spectral_value(r, 0.5, 0.02).sd / (2.67 * in), 1, 0.02);
  EXPECT_NEAR(spectral_value(r, 1.0, 0.02).sd / (5.97 * in), 1, 0.02);
  EXPECT_NEAR(spectral_value(r, 2.0, 0.02).sd / (7.47 * in), 1, 0.02);
}

TEST(excitation_IntensityMeasures, BadInputIsAnInputError) {
  using testing::expect_input_error;
  GroundMotionRecord empty;
  empty.source = "empty.csv";
  empty.dt = 0.01;
  expect_input_error([&] { spectral_value(empty, 1, 0.05); }, "empty.csv", 0, 0, "at least 2 samples");
  GroundMotionRecord r = sine(1, 1, 2, 20);
  r.source = "r.csv";
  expect_input_error([&] { spectral_value(r, -1, 0.05); }, "r.csv", 0, 0, "period must be > 0 s");
  expect_input_error([&] { spectral_value(r, 1, 1.2); }, "r.csv", 0, 0, "damping ratio must be in [0, 1)");
  expect_input_error([&] { spectral_value(r, 1, std::nan("")); }, "r.csv", 0, 0, "damping ratio");
  // Periods whose step counts overflow (found by fuzz_ground_motion: a record with dt = 2e-132 s).
  expect_input_error([&] { spectral_value(r, 1e-300, 0.05); }, "r.csv", 0, 0, "too short for the record's step");
  expect_input_error([&] { spectral_value(r, 1e9, 0.05); }, "r.csv", 0, 0, "needs more than 1e8 steps");
  r.dt = 2e-132;
  expect_input_error([&] { spectral_value(r, 0.5, 0.05); }, "r.csv", 0, 0, "time step must be at least 1e-6 s");
  r.dt = 0;
  expect_input_error([&] { arias_intensity(r); }, "r.csv", 0, 0, "time step must be at least 1e-6 s");
  GroundMotionRecord zero = sine(0, 1, 2, 20);
  zero.source = "z.csv";
  expect_input_error([&] { significant_duration(zero); }, "z.csv", 0, 0, "no energy");
  EXPECT_THROW(log_periods(1, 0.5, 10), InputError);
}

}  // namespace
}  // namespace quakerail::excitation
