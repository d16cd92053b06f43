// Derailment-limit search on the amplitude grid: stepping, bracketing + bisection, check.
#include "quakerail/study/limit_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quakerail::study {

namespace {

// The grid with what is known at each point; evaluates through the oracle at most once per point.
class Grid {
 public:
  Grid(const SearchOptions& opt, const std::function<Outcome(double)>& oracle)
      : a_(amplitude_grid(opt)), known_(a_.size()), oracle_(oracle) {}

  int last() const { return static_cast<int>(a_.size()) - 1; }
  double amplitude(int k) const { return a_[k]; }
  bool tried(int k) const { return known_[k].has_value(); }
  bool is(int k, Outcome o) const { return known_[k] && *known_[k] == o; }

  Outcome at(int k) {
    if (!known_[k]) {
      known_[k] = oracle_(a_[k]);
      evaluations_.push_back({a_[k], *known_[k]});
    }
    return *known_[k];
  }

  // Lowest derailing grid index tried, or -1.
  int first_derailing() const {
    for (int k = 0; k <= last(); ++k)
      if (is(k, Outcome::Derailed)) return k;
    return -1;
  }

  // Highest safe grid index tried, or -1.
  int last_safe() const {
    for (int k = last(); k >= 0; --k)
      if (is(k, Outcome::Safe)) return k;
    return -1;
  }

  std::vector<Evaluation>& evaluations() { return evaluations_; }

 private:
  std::vector<double> a_;
  std::vector<std::optional<Outcome>> known_;
  const std::function<Outcome(double)>& oracle_;
  std::vector<Evaluation> evaluations_;
};

// The paper's procedure: a_0, a_1, ... until the first derailing amplitude.
void stepping(Grid& g) {
  for (int k = 0; k <= g.last(); ++k)
    if (g.at(k) == Outcome::Derailed) return;
}

// Bracket, then bisection on the grid. Invariant: lo is safe (or -1, below the grid), hi derails
// (or last + 1, above the grid); only points strictly between them are evaluated.
void bisection(Grid& g, Bracket bracket, std::optional<int> guess) {
  int lo = -1, hi = g.last() + 1;
  auto record = [&](int k) {
    const Outcome o = g.at(k);
    if (o == Outcome::Safe) lo = std::max(lo, k);
    if (o == Outcome::Derailed) hi = std::min(hi, k);
  };

  // Bracket: steps 1, 2, 4, ... away from a guessed limit, in the direction its outcome points
  // (an unknown guess counts as safe); else both ends of the range, or doubling steps from a_0.
  if (guess) {
    const int k0 = *guess;
    record(k0);
    if (g.is(k0, Outcome::Derailed)) {
      for (int step = 1; lo < 0 && k0 - step / 2 > 0; step *= 2) record(std::max(k0 - step, 0));
    } else {
      for (int step = 1; hi > g.last() && k0 + step / 2 < g.last(); step *= 2) record(std::min(k0 + step, g.last()));
    }
  } else {
    record(0);
    if (hi == 0) return;
    if (bracket == Bracket::Range) {
      if (g.last() > 0) record(g.last());
    } else {
      for (int k = 1; hi > g.last() && k <= g.last(); k = std::min(2 * k, g.last())) {
        record(k);
        if (k == g.last()) break;
      }
    }
  }

  // Bisection: the untried point nearest to the middle of (lo, hi); unknowns are stepped around.
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    int pick = -1;
    for (int d = 0; pick < 0 && (mid - d > lo || mid + d < hi); ++d) {
      if (mid + d < hi && !g.tried(mid + d)) pick = mid + d;
      else if (mid - d > lo && !g.tried(mid - d)) pick = mid - d;
    }
    if (pick < 0) return;  // every point in the bracket was tried and is unknown
    record(pick);
  }
}

// The grid point nearest to a guessed limit, if any.
std::optional<int> guess_index(const Grid& g, std::optional<double> guess_mm) {
  if (!guess_mm) return std::nullopt;
  int best = 0;
  for (int k = 1; k <= g.last(); ++k)
    if (std::abs(g.amplitude(k) - *guess_mm) < std::abs(g.amplitude(best) - *guess_mm)) best = k;
  return best;
}

// Evaluates the grid points around the limit; a derailing point below restarts the check lower.
void check(Grid& g, int steps) {
  for (int f = g.first_derailing(); f >= 0;) {
    const int limit = f - 1;
    if (limit >= 0) g.at(limit);
    for (int j = 1; j <= steps; ++j) {
      if (limit - j >= 0) g.at(limit - j);
      if (f + j <= g.last()) g.at(f + j);
    }
    const int next = g.first_derailing();
    if (next == f) return;
    f = next;
  }
}

}  // namespace

std::vector<double> amplitude_grid(const SearchOptions& opt) {
  if (!(opt.resolution_mm > 0)) throw std::invalid_argument("amplitude_grid: resolution_mm must be > 0");
  if (!(opt.to_mm >= opt.from_mm)) throw std::invalid_argument("amplitude_grid: to_mm must be >= from_mm");
  const int n = static_cast<int>(std::floor((opt.to_mm - opt.from_mm) / opt.resolution_mm + 1e-9));
  std::vector<double> a(n + 1);
  for (int k = 0; k <= n; ++k) a[k] = std::round((opt.from_mm + k * opt.resolution_mm) * 1e9) / 1e9;
  return a;
}

std::string status_name(LimitResult::Status s) {
  switch (s) {
    case LimitResult::Status::Found: return "found";
    case LimitResult::Status::NeverDerails: return "never_derails";
    case LimitResult::Status::DerailsAtFrom: return "derails_at_from";
  }
  return "?";
}

LimitResult search_limit(const SearchOptions& opt, const std::function<Outcome(double)>& oracle) {
  if (opt.check_steps < 0) throw std::invalid_argument("search_limit: check_steps must be >= 0");
  Grid g(opt, oracle);

  // Search, then check around what was found.
  if (opt.method == SearchMethod::Stepping) stepping(g);
  else bisection(g, opt.bracket, guess_index(g, opt.guess_mm));
  check(g, opt.check_steps);

  // Classify: limit = first derailing amplitude minus one step.
  LimitResult r;
  const int f = g.first_derailing();
  if (f < 0) {
    r.status = LimitResult::Status::NeverDerails;
    r.limit_verified = false;
  } else if (f == 0) {
    r.status = LimitResult::Status::DerailsAtFrom;
    r.first_derailing_mm = g.amplitude(0);
    r.limit_verified = false;
  } else {
    r.status = LimitResult::Status::Found;
    r.first_derailing_mm = g.amplitude(f);
    r.limit_mm = g.amplitude(f - 1);
    r.limit_verified = g.is(f - 1, Outcome::Safe);
  }
  r.monotone = f < 0 || g.last_safe() < f;
  r.evaluations = std::move(g.evaluations());
  r.unknown = static_cast<int>(std::count_if(r.evaluations.begin(), r.evaluations.end(),
                                             [](const Evaluation& e) { return e.outcome == Outcome::Unknown; }));
  return r;
}

}  // namespace quakerail::study
