// The lognormal fragility fit against independent oracles: the closed-form maximum-likelihood
// fit through two levels, recovery of a known curve from synthetic Bernoulli outcomes (and the
// coverage of its bootstrap interval over many data sets), and the no-fit cases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quakerail/study/fragility.hpp"

namespace quakerail::study {
namespace {

// Inverse standard normal CDF by bisection on erfc (independent of the fit's code).
double inverse_phi(double p) {
  double lo = -10, hi = 10;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// With two levels the likelihood is maximal where the curve passes through both fractions:
// beta = ln(x2/x1) / (z2 - z1), ln theta = ln x1 - beta z1 with z = inverse Phi of the fraction.
TEST(Fragility, TwoLevelsMatchClosedForm) {
  const std::vector<FragilityLevel> levels{{1.0, 10, 2}, {3.0, 10, 7}};
  const LognormalFit f = fit_lognormal_mle(levels);
  ASSERT_TRUE(f.ok());
  const double z1 = inverse_phi(0.2), z2 = inverse_phi(0.7);
  const double beta = std::log(3.0) / (z2 - z1);
  EXPECT_NEAR(f.beta / beta, 1, 1e-5);
  EXPECT_NEAR(f.median / std::exp(-beta * z1), 1, 1e-5);
}

// Outcomes of `records` records at 8 levels drawn from the curve (median, beta).
std::vector<FragilityObservation> draw(double median, double beta, int records, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<FragilityObservation> obs;
  for (int r = 0; r < records; ++r)
    for (int j = 0; j < 8; ++j) {
      const double x = 0.8 * std::pow(5.0, j / 7.0);  // 0.8 .. 4
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      obs.push_back({r, x, u < lognormal_fragility(x, median, beta)});
    }
  return obs;
}

TEST(Fragility, RecoversAKnownCurveWithinItsInterval) {
  const FragilityResult r = fragility(draw(2.0, 0.4, 40, 42), 300, 7);
  ASSERT_TRUE(r.fit.ok()) << r.message;
  EXPECT_NEAR(r.fit.median / 2.0, 1, 0.08);
  EXPECT_NEAR(r.fit.beta / 0.4, 1, 0.3);
  EXPECT_LE(r.median_lo, 2.0);
  EXPECT_GE(r.median_hi, 2.0);
  EXPECT_LE(r.beta_lo, 0.4);
  EXPECT_GE(r.beta_hi, 0.4);
  EXPECT_EQ(r.levels.size(), 8u);
  EXPECT_EQ(r.bootstrap_fitted, 300);
  ASSERT_EQ(r.band_lo.size(), r.band_im.size());
  for (std::size_t g = 0; g < r.band_im.size(); ++g) {
    const double p = lognormal_fragility(r.band_im[g], r.fit.median, r.fit.beta);
    EXPECT_LE(r.band_lo[g], p + 1e-9);
    EXPECT_GE(r.band_hi[g], p - 1e-9);
  }
}

// The 95 % interval of the median covers the true median in most of 40 independent data sets.
TEST(Fragility, BootstrapIntervalCoversTheTruth) {
  int covered = 0;
  for (std::uint64_t s = 0; s < 40; ++s) {
    const FragilityResult r = fragility(draw(1.5, 0.5, 20, 1000 + s), 200, s);
    covered += r.median_lo <= 1.5 && 1.5 <= r.median_hi;
  }
  EXPECT_GE(covered, 33);  // nominal 38 of 40; percentile intervals run a little narrow
}

TEST(Fragility, NoDerailmentOrOnlyDerailmentsIsNotAFit) {
  std::vector<FragilityObservation> none{{0, 1, false}, {1, 1, false}, {0, 2, false}, {1, 2, false}};
  const FragilityResult r = fragility(none, 100, 1);
  EXPECT_EQ(r.fit.status, "no_derailment");
  EXPECT_NE(r.message.find("no run derailed at any level"), std::string::npos);
  for (auto& o : none) o.derailed = true;
  EXPECT_EQ(fragility(none, 100, 1).fit.status, "all_derailed");
  EXPECT_EQ(fragility({}, 100, 1).fit.status, "no_runs");
}

// None derailed below 12, one of three at 12, all above: beta is not identified (flagged); data
// with overlap are not flagged.
TEST(Fragility, SeparatedOutcomesAreFlagged) {
  const LognormalFit f = fit_lognormal_mle({{8, 3, 0}, {12, 3, 1}, {16, 3, 3}});
  ASSERT_TRUE(f.ok());
  EXPECT_TRUE(f.separated);
  EXPECT_LT(f.beta, 0.1);
  EXPECT_EQ(f.bracket_lo, 8);
  EXPECT_EQ(f.bracket_hi, 16);
  const LognormalFit g = fit_lognormal_mle({{8, 3, 0}, {12, 3, 0}, {16, 3, 3}});
  EXPECT_TRUE(g.separated);
  EXPECT_EQ(g.bracket_lo, 12);
  EXPECT_EQ(g.bracket_hi, 16);
  EXPECT_GT(g.median, 12);
  EXPECT_LT(g.median, 16);
  EXPECT_FALSE(fit_lognormal_mle({{1.0, 10, 2}, {3.0, 10, 7}}).separated);
  EXPECT_FALSE(fit_lognormal_mle({{1.0, 10, 0}, {2.0, 10, 3}, {3.0, 10, 7}, {4.0, 10, 10}}).separated);
}

TEST(Fragility, SameSeedSameIntervals) {
  const auto obs = draw(2.0, 0.4, 15, 3);
  const FragilityResult a = fragility(obs, 100, 9), b = fragility(obs, 100, 9);
  EXPECT_EQ(a.median_lo, b.median_lo);
  EXPECT_EQ(a.beta_hi, b.beta_hi);
}

}  // namespace
}  // namespace quakerail::study
