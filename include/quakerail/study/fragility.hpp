// Derailment fragility from a suite of records run at several intensity levels (multiple-stripe
// analysis; docs/studies.md, "Suites and fragility").
//
//   P(derail | IM = x) = Phi((ln x - ln theta) / beta)
//
// fitted by maximum likelihood with the binomial likelihood over the levels (Baker 2015,
// Earthquake Spectra 31(1), eq. 11):  max over (theta, beta) of
//   sum_j [ z_j ln p_j + (n_j - z_j) ln(1 - p_j) ],   p_j = P(derail | x_j),
// z_j derailed runs of n_j at level x_j. Confidence intervals by the bootstrap over records (a
// record and all its levels are drawn together, as they share the record's character), with
// percentile intervals (Efron & Tibshirani 1993).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace quakerail::study {

/// Counts at one intensity level.
struct FragilityLevel {
  double im = 0;     ///< level of the intensity measure
  int runs = 0;      ///< runs with a known outcome
  int derailed = 0;  ///< of which derailed
};

/// One run with a known outcome.
struct FragilityObservation {
  int record = 0;    ///< which record (the bootstrap unit)
  double im = 0;
  bool derailed = false;
};

struct LognormalFit {
  /// "ok"; "no_derailment" or "all_derailed" (no fit: the likelihood has no maximum; median and
  /// beta are 0); "no_runs".
  std::string status = "no_runs";
  double median = 0;          ///< theta, in the unit of the measure
  double beta = 0;            ///< logarithmic standard deviation [-]
  double log_likelihood = 0;
  /// The outcomes switch from no derailment to only derailments across at most one mixed level:
  /// the likelihood grows as beta -> 0, so beta (and the median's position inside that step) is
  /// not identified by the data; the fitted beta is wherever the search stopped near kMinBeta.
  bool separated = false;
  /// With `separated`: the highest level where nothing derailed and the lowest where everything
  /// did; the median lies between them, all the data say (0 where there is no such level).
  double bracket_lo = 0, bracket_hi = 0;
  bool ok() const { return status == "ok"; }
};

/// Smallest and largest beta the fit may reach (a perfectly separated data set drives beta to 0).
inline constexpr double kMinBeta = 0.01;
inline constexpr double kMaxBeta = 10;

/// Phi((ln x - ln median) / beta).
double lognormal_fragility(double x, double median, double beta);

/// The counts per level, sorted by level.
std::vector<FragilityLevel> fragility_levels(const std::vector<FragilityObservation>& obs);

/// Maximum-likelihood fit (Nelder-Mead on ln theta, ln beta; beta kept in [kMinBeta, kMaxBeta]).
LognormalFit fit_lognormal_mle(const std::vector<FragilityLevel>& levels);

struct FragilityResult {
  std::vector<FragilityLevel> levels;
  LognormalFit fit;
  double median_lo = 0, median_hi = 0;   ///< bootstrap percentile interval of theta
  double beta_lo = 0, beta_hi = 0;       ///< and of beta
  int bootstrap = 0;                     ///< replicates drawn
  int bootstrap_fitted = 0;              ///< replicates with a fit (the others had no derailment or only derailments)
  std::vector<double> band_im;           ///< IM grid of the band
  std::vector<double> band_lo, band_hi;  ///< percentile band of P at each grid IM
  std::string message;                   ///< why there is no fit, for the user
};

/// Fit and bootstrap (`replicates` resamplings of the records, `seed` for std::mt19937_64,
/// `confidence` e.g. 0.95). With no derailment (or only derailments) at every level the result
/// has no fit and says so in `message`.
FragilityResult fragility(const std::vector<FragilityObservation>& obs, int replicates, std::uint64_t seed,
                          double confidence = 0.95);

}  // namespace quakerail::study
