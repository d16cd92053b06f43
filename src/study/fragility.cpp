// Lognormal fragility by maximum likelihood (binomial over levels) with a bootstrap over records.
#include "quakerail/study/fragility.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>

namespace quakerail::study {

namespace {

// ln Phi(z) and ln(1 - Phi(z)) without cancellation in the tails.
double log_phi(double z) { return std::log(std::max(0.5 * std::erfc(-z / std::sqrt(2.0)), 1e-300)); }

double log_likelihood(const std::vector<FragilityLevel>& levels, double ln_theta, double beta) {
  double ll = 0;
  for (const FragilityLevel& l : levels) {
    const double z = (std::log(l.im) - ln_theta) / beta;
    ll += l.derailed * log_phi(z) + (l.runs - l.derailed) * log_phi(-z);
  }
  return ll;
}

// Nelder-Mead minimisation of f over R^2 (Nelder & Mead 1965), standard coefficients.
template <class F>
std::array<double, 2> nelder_mead(F f, std::array<double, 2> x0, std::array<double, 2> step) {
  using P = std::array<double, 2>;
  std::array<P, 3> p{x0, {x0[0] + step[0], x0[1]}, {x0[0], x0[1] + step[1]}};
  std::array<double, 3> v{f(p[0]), f(p[1]), f(p[2])};
  auto lerp = [](const P& a, const P& b, double t) { return P{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])}; };
  for (int it = 0; it < 1000; ++it) {
    std::array<int, 3> o{0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return v[static_cast<std::size_t>(a)] < v[static_cast<std::size_t>(b)]; });
    const P best = p[static_cast<std::size_t>(o[0])], mid = p[static_cast<std::size_t>(o[1])];
    const P worst = p[static_cast<std::size_t>(o[2])];
    const double fb = v[static_cast<std::size_t>(o[0])], fm = v[static_cast<std::size_t>(o[1])];
    const double fw = v[static_cast<std::size_t>(o[2])];
    if (std::abs(fw - fb) < 1e-12 && std::hypot(worst[0] - best[0], worst[1] - best[1]) < 1e-9) break;
    const P c = lerp(best, mid, 0.5);
    const P r = lerp(worst, c, 2.0);
    const double fr = f(r);
    P next;
    double fn;
    if (fr < fb) {
      const P e = lerp(worst, c, 3.0);
      const double fe = f(e);
      next = fe < fr ? e : r, fn = std::min(fe, fr);
    } else if (fr < fm) {
      next = r, fn = fr;
    } else {
      const P k = lerp(worst, c, fr < fw ? 1.5 : 0.5);
      const double fk = f(k);
      if (fk < std::min(fr, fw)) {
        next = k, fn = fk;
      } else {  // shrink towards the best point
        for (int i : {o[1], o[2]}) {
          p[static_cast<std::size_t>(i)] = lerp(best, p[static_cast<std::size_t>(i)], 0.5);
          v[static_cast<std::size_t>(i)] = f(p[static_cast<std::size_t>(i)]);
        }
        continue;
      }
    }
    p[static_cast<std::size_t>(o[2])] = next;
    v[static_cast<std::size_t>(o[2])] = fn;
  }
  return p[static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin())];
}

// Percentile q of sorted values (linear between order statistics).
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const std::size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (pos - static_cast<double>(i)) * (sorted[j] - sorted[i]);
}

}  // namespace

double lognormal_fragility(double x, double median, double beta) {
  return 0.5 * std::erfc(-(std::log(x) - std::log(median)) / (beta * std::sqrt(2.0)));
}

std::vector<FragilityLevel> fragility_levels(const std::vector<FragilityObservation>& obs) {
  std::map<double, FragilityLevel> m;
  for (const FragilityObservation& o : obs) {
    FragilityLevel& l = m[o.im];
    l.im = o.im;
    ++l.runs;
    l.derailed += o.derailed;
  }
  std::vector<FragilityLevel> out;
  for (const auto& kv : m) out.push_back(kv.second);
  return out;
}

LognormalFit fit_lognormal_mle(const std::vector<FragilityLevel>& levels) {
  LognormalFit fit;
  int runs = 0, derailed = 0;
  double sum_ln = 0;
  for (const FragilityLevel& l : levels) runs += l.runs, derailed += l.derailed, sum_ln += l.runs * std::log(l.im);
  if (runs == 0) return fit;
  if (derailed == 0) return fit.status = "no_derailment", fit;
  if (derailed == runs) return fit.status = "all_derailed", fit;

  // Start at the mean log level with beta 0.5; search on (ln theta, ln beta), beta clamped.
  const double lo = std::log(kMinBeta), hi = std::log(kMaxBeta);
  auto f = [&](const std::array<double, 2>& x) {
    return -log_likelihood(levels, x[0], std::exp(std::clamp(x[1], lo, hi)));
  };
  const std::array<double, 2> x = nelder_mead(f, {sum_ln / runs, std::log(0.5)}, {0.3, 0.3});
  fit.status = "ok";
  fit.median = std::exp(x[0]);
  fit.beta = std::exp(std::clamp(x[1], lo, hi));
  fit.log_likelihood = -f(x);

  // Separation: all-safe levels, at most one mixed level, then all-derailed levels.
  int mixed = 0;
  bool seen_derailed = false, seen_safe_after = false;
  for (const FragilityLevel& l : levels) {
    if (l.runs == 0) continue;
    const bool any = l.derailed > 0, all = l.derailed == l.runs;
    if (any && !all) ++mixed;
    if (seen_derailed && l.derailed < l.runs) seen_safe_after = true;
    if (any) seen_derailed = true;
  }
  fit.separated = mixed <= 1 && !seen_safe_after;
  if (fit.separated) {
    for (const FragilityLevel& l : levels) {
      if (l.runs > 0 && l.derailed == 0) fit.bracket_lo = l.im;
      if (l.runs > 0 && l.derailed == l.runs && fit.bracket_hi == 0) fit.bracket_hi = l.im;
    }
  }
  return fit;
}

FragilityResult fragility(const std::vector<FragilityObservation>& obs, int replicates, std::uint64_t seed,
                          double confidence) {
  FragilityResult res;
  res.levels = fragility_levels(obs);
  res.fit = fit_lognormal_mle(res.levels);
  if (!res.fit.ok()) {
    res.message = res.fit.status == "no_derailment" ? "no run derailed at any level: raise the levels (no fragility fit)"
                  : res.fit.status == "all_derailed" ? "every run derailed at every level: lower the levels (no fragility fit)"
                                                     : "no run with a known outcome (no fragility fit)";
    return res;
  }

  // Records as bootstrap units: each replicate draws as many records as there are, with replacement.
  std::map<int, std::vector<const FragilityObservation*>> by_record;
  for (const FragilityObservation& o : obs) by_record[o.record].push_back(&o);
  std::vector<int> ids;
  for (const auto& kv : by_record) ids.push_back(kv.first);
  std::mt19937_64 rng(seed);
  const double lo_im = res.levels.front().im / 2, hi_im = res.levels.back().im * 2;
  for (int i = 0; i < 50; ++i) res.band_im.push_back(lo_im * std::pow(hi_im / lo_im, i / 49.0));
  std::vector<double> medians, betas;
  std::vector<std::vector<double>> band(res.band_im.size());
  res.bootstrap = replicates;
  for (int b = 0; b < replicates; ++b) {
    std::vector<FragilityObservation> sample;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const int id = ids[static_cast<std::size_t>(rng() % ids.size())];
      for (const FragilityObservation* o : by_record[id]) sample.push_back(*o);
    }
    const LognormalFit f = fit_lognormal_mle(fragility_levels(sample));
    if (!f.ok()) continue;
    medians.push_back(f.median);
    betas.push_back(f.beta);
    for (std::size_t g = 0; g < band.size(); ++g) band[g].push_back(lognormal_fragility(res.band_im[g], f.median, f.beta));
  }
  res.bootstrap_fitted = static_cast<int>(medians.size());

  // Percentile intervals.
  const double a = (1 - confidence) / 2;
  std::sort(medians.begin(), medians.end());
  std::sort(betas.begin(), betas.end());
  res.median_lo = percentile(medians, a), res.median_hi = percentile(medians, 1 - a);
  res.beta_lo = percentile(betas, a), res.beta_hi = percentile(betas, 1 - a);
  for (auto& v : band) {
    std::sort(v.begin(), v.end());
    res.band_lo.push_back(percentile(v, a));
    res.band_hi.push_back(percentile(v, 1 - a));
  }
  return res;
}

}  // namespace quakerail::study
