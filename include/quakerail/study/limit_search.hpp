// Derailment-limit search over the amplitude of a sine excitation at one frequency.
//
// The amplitudes form a grid a_k = from_mm + k * resolution_mm, k = 0..K (the last point <=
// to_mm). An oracle says, for one amplitude, whether the run derailed (Derailed), did not
// (Safe), or could not tell (Unknown: the run failed before any counted derailment). The search
// is a pure function of the options and the oracle, so it is tested against synthetic oracles and
// replayed exactly from a results file.
//
// Reported limit (both methods, as the seed paper): the first derailing amplitude minus one step,
// where "first derailing" is the lowest derailing amplitude among those evaluated.
//   stepping   the paper's procedure: a_0, a_1, ... until the first derailing amplitude.
//   bisection  bracket (the whole range, doubling steps from a_0, or steps 1, 2, 4, ... away from
//              a guessed limit), then bisection on the grid down to one step.
// Both then check the grid amplitudes around the limit (check_steps below the limit and above the
// first derailing one); a derailing amplitude found below continues the search downwards until a
// safe one is found. Derailment versus amplitude need not be monotone: if any evaluated derailing
// amplitude lies below an evaluated safe one, the result says monotone = false.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace quakerail::study {

/// What one run says about derailment.
enum class Outcome { Safe, Derailed, Unknown };

enum class SearchMethod { Stepping, Bisection };
/// How bisection finds its first bracket: the whole range [a_0, a_K], or a_0, a_1, a_2, a_4, ...
enum class Bracket { Range, Doubling };

struct SearchOptions {
  double from_mm = 5;         ///< first amplitude [mm]
  double to_mm = 1000;        ///< largest amplitude tried [mm]
  double resolution_mm = 5;   ///< grid step [mm]
  SearchMethod method = SearchMethod::Stepping;
  Bracket bracket = Bracket::Range;
  int check_steps = 1;        ///< grid points checked on each side of the limit (0 = none)
  /// Bisection only: a guessed limit [mm] (e.g. another excitation case's at the same frequency).
  /// When set, the first bracket comes from it instead of `bracket`: the nearest grid point a_g,
  /// then a_{g+1}, a_{g+2}, a_{g+4}, ... upwards while safe, or a_{g-1}, a_{g-2}, a_{g-4}, ...
  /// downwards while derailing. The reported limit keeps its definition; only the runs differ.
  std::optional<double> guess_mm;
};

/// The grid amplitudes a_0..a_K [mm], rounded to 1e-9 mm so that equal amplitudes print alike.
/// Throws std::invalid_argument if resolution_mm <= 0 or to_mm < from_mm.
std::vector<double> amplitude_grid(const SearchOptions& opt);

struct Evaluation {
  double amplitude_mm = 0;
  Outcome outcome = Outcome::Unknown;
};

struct LimitResult {
  enum class Status {
    Found,           ///< safe below the first derailing amplitude, which is inside the range
    NeverDerails,    ///< no evaluated amplitude up to to_mm derailed
    DerailsAtFrom,   ///< already the first amplitude derailed: the limit is below the range
  };
  Status status = Status::NeverDerails;
  std::optional<double> limit_mm;            ///< first derailing amplitude minus one step
  std::optional<double> first_derailing_mm;  ///< lowest derailing amplitude evaluated
  bool monotone = true;        ///< no evaluated derailing amplitude below an evaluated safe one
  bool limit_verified = true;  ///< the limit amplitude itself was evaluated and is safe
  std::vector<Evaluation> evaluations;  ///< in the order evaluated, each amplitude once
  int unknown = 0;                      ///< evaluations with Outcome::Unknown
  int runs() const { return static_cast<int>(evaluations.size()); }
};

/// "found" | "never_derails" | "derails_at_from".
std::string status_name(LimitResult::Status s);

/// Runs the search; calls the oracle once per amplitude it needs (never twice for one amplitude).
/// Unknown outcomes are neither safe nor derailing: stepping goes on past them, bisection tries
/// the nearest untried grid point instead.
LimitResult search_limit(const SearchOptions& opt, const std::function<Outcome(double amplitude_mm)>& oracle);

}  // namespace quakerail::study
