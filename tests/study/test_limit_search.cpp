// Limit search against synthetic oracles whose limit is known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "quakerail/study/limit_search.hpp"

namespace quakerail::study {
namespace {

// An oracle that counts its calls and fails the test if an amplitude is asked twice.
struct CountingOracle {
  std::function<Outcome(double)> truth;
  std::set<double> asked;
  Outcome operator()(double a) {
    EXPECT_TRUE(asked.insert(a).second) << "amplitude " << a << " mm evaluated twice";
    return truth(a);
  }
};

LimitResult search(const SearchOptions& o, const std::function<Outcome(double)>& truth, int* calls = nullptr) {
  CountingOracle c{truth, {}};
  LimitResult r = search_limit(o, [&](double a) { return c(a); });
  if (calls) *calls = static_cast<int>(c.asked.size());
  return r;
}

Outcome threshold(double a, double t) { return a >= t ? Outcome::Derailed : Outcome::Safe; }

// The paper's answer by brute force: walk the grid from from_mm until the first derailment.
std::optional<double> paper_limit(const SearchOptions& o, const std::function<Outcome(double)>& truth) {
  for (int k = 0; o.from_mm + k * o.resolution_mm <= o.to_mm + 1e-9; ++k)
    if (truth(o.from_mm + k * o.resolution_mm) == Outcome::Derailed)
      return k == 0 ? std::nullopt : std::optional<double>(o.from_mm + (k - 1) * o.resolution_mm);
  return std::nullopt;
}

SearchOptions options(SearchMethod m, Bracket b = Bracket::Range) {
  SearchOptions o;
  o.from_mm = 5;
  o.to_mm = 1000;
  o.resolution_mm = 5;
  o.method = m;
  o.bracket = b;
  return o;
}

TEST(AmplitudeGrid, StepsFromFromToTo) {
  SearchOptions o = options(SearchMethod::Stepping);
  const auto a = amplitude_grid(o);
  ASSERT_EQ(a.size(), 200u);
  EXPECT_EQ(a.front(), 5.0);
  EXPECT_EQ(a.back(), 1000.0);
  o.from_mm = 0.1, o.to_mm = 1.0, o.resolution_mm = 0.3;  // 0.1 + 3 * 0.3 must not fall off
  const auto b = amplitude_grid(o);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[3], 1.0);
  o.to_mm = 0.05;
  EXPECT_THROW(amplitude_grid(o), std::invalid_argument);
}

// Every method finds the paper's limit of a sharp threshold anywhere in the range.
TEST(LimitSearch, KnownThresholdAllMethods) {
  const std::vector<SearchOptions> methods = {options(SearchMethod::Stepping), options(SearchMethod::Bisection),
                                              options(SearchMethod::Bisection, Bracket::Doubling)};
  for (const double t : {7.0, 10.0, 12.5, 47.0, 520.0, 998.0, 1000.0}) {
    auto truth = [t](double a) { return threshold(a, t); };
    for (const auto& o : methods) {
      const LimitResult r = search(o, truth);
      const auto expected = paper_limit(o, truth);
      SCOPED_TRACE("threshold " + std::to_string(t) + " mm, method " + std::to_string(int(o.method)) +
                   ", bracket " + std::to_string(int(o.bracket)));
      ASSERT_EQ(r.status, LimitResult::Status::Found);
      ASSERT_TRUE(r.limit_mm && expected);
      EXPECT_DOUBLE_EQ(*r.limit_mm, *expected);
      EXPECT_DOUBLE_EQ(*r.first_derailing_mm, *expected + 5);
      EXPECT_LT(*r.limit_mm, t);
      EXPECT_GE(*r.first_derailing_mm, t);
      EXPECT_TRUE(r.monotone);
      EXPECT_TRUE(r.limit_verified);
      EXPECT_EQ(r.unknown, 0);
    }
  }
}

// Stepping costs one run per step up to the first derailment, plus the check above it.
TEST(LimitSearch, SteppingRunCount) {
  const LimitResult r = search(options(SearchMethod::Stepping), [](double a) { return threshold(a, 520); });
  EXPECT_EQ(r.runs(), 104 + 1);  // 5..520 mm, then 525 mm
  SearchOptions o = options(SearchMethod::Stepping);
  o.check_steps = 0;
  EXPECT_EQ(search(o, [](double a) { return threshold(a, 520); }).runs(), 104);
}

// Bisection over the range needs log2(range / resolution) runs plus the ends and the check.
TEST(LimitSearch, BisectionRunCountIsLogarithmic) {
  const SearchOptions o = options(SearchMethod::Bisection);
  const int bound = static_cast<int>(std::ceil(std::log2((o.to_mm - o.from_mm) / o.resolution_mm))) + 4;
  for (double t = 7; t < 1000; t += 13.7) {
    int calls = 0;
    const LimitResult r = search(o, [t](double a) { return threshold(a, t); }, &calls);
    EXPECT_LE(r.runs(), bound) << "threshold " << t;
    EXPECT_EQ(r.runs(), calls);
  }
  // Doubling brackets in log2 of the limit's grid index, so low limits are cheap.
  const SearchOptions d = options(SearchMethod::Bisection, Bracket::Doubling);
  for (double t = 7; t < 1000; t += 13.7) {
    const double k = (t - d.from_mm) / d.resolution_mm + 1;
    const int dbound = 2 * static_cast<int>(std::ceil(std::log2(k + 1))) + 4;
    EXPECT_LE(search(d, [t](double a) { return threshold(a, t); }).runs(), dbound) << "threshold " << t;
  }
}

// A guessed limit (another excitation case's): the same limit wherever the guess is, 4 runs when
// it is right (the limit, the first derailing amplitude and the check on each side), and a cost
// growing with log2 of the distance between guess and limit when it is wrong.
TEST(LimitSearch, GuessedBracketFindsTheSameLimit) {
  SearchOptions o = options(SearchMethod::Bisection);
  for (const double t : {7.0, 12.5, 47.0, 232.0, 520.0, 998.0}) {
    auto truth = [t](double a) { return threshold(a, t); };
    const auto expected = paper_limit(o, truth);
    ASSERT_TRUE(expected);
    for (const double guess : {-50.0, 5.0, 100.0, 225.0, 230.0, 235.0, 515.0, 520.0, 990.0, 1000.0, 2000.0}) {
      o.guess_mm = guess;
      int calls = 0;
      const LimitResult r = search(o, truth, &calls);
      SCOPED_TRACE("threshold " + std::to_string(t) + " mm, guess " + std::to_string(guess) + " mm");
      ASSERT_EQ(r.status, LimitResult::Status::Found);
      EXPECT_DOUBLE_EQ(*r.limit_mm, *expected);
      EXPECT_TRUE(r.limit_verified);
      EXPECT_TRUE(r.monotone);
      // Grid steps between the guess (clamped to the grid) and the limit.
      const double g = std::clamp(guess, o.from_mm, o.to_mm);
      const double d = std::abs(g - *expected) / o.resolution_mm;
      if (d == 0 && *expected > o.from_mm && *expected + 10 <= o.to_mm) {
        EXPECT_EQ(calls, 4);
      }
      EXPECT_LE(calls, 2 * static_cast<int>(std::ceil(std::log2(d + 1))) + 4);
    }
  }
  // The guess replaces only the first bracket: without it, the range is bracketed as before.
  o.guess_mm.reset();
  int calls = 0;
  search(o, [](double a) { return threshold(a, 232); }, &calls);
  EXPECT_GT(calls, 8);
}

// Guessed brackets at the ends: a limit below the range and no derailment up to to_mm.
TEST(LimitSearch, GuessedBracketAtTheEndsOfTheRange) {
  SearchOptions o = options(SearchMethod::Bisection);
  o.guess_mm = 300;
  const LimitResult below = search(o, [](double) { return Outcome::Derailed; });
  EXPECT_EQ(below.status, LimitResult::Status::DerailsAtFrom);
  EXPECT_EQ(*below.first_derailing_mm, 5.0);
  const LimitResult never = search(o, [](double) { return Outcome::Safe; });
  EXPECT_EQ(never.status, LimitResult::Status::NeverDerails);
  EXPECT_LE(never.runs(), 10);
}

// A safe window above the first derailing amplitude and a derailing one below a guessed limit:
// the check sees both, as from the range bracket.
TEST(LimitSearch, GuessedBracketFlagsNonMonotoneWindows) {
  SearchOptions o = options(SearchMethod::Bisection);
  o.guess_mm = 195;
  auto above = [](double a) { return (a >= 200 && a < 205) || a >= 210 ? Outcome::Derailed : Outcome::Safe; };
  const LimitResult r = search(o, above);
  EXPECT_DOUBLE_EQ(*r.limit_mm, 195);
  EXPECT_FALSE(r.monotone);
  o.guess_mm = 195;
  auto below = [](double a) { return a == 190 || a >= 200 ? Outcome::Derailed : Outcome::Safe; };
  const LimitResult b = search(o, below);
  EXPECT_DOUBLE_EQ(*b.limit_mm, 185);
  EXPECT_FALSE(b.monotone);
  EXPECT_EQ(b.limit_mm, paper_limit(o, below));
}

TEST(LimitSearch, NeverDerailsUpToTo) {
  for (const auto& o : {options(SearchMethod::Stepping), options(SearchMethod::Bisection),
                        options(SearchMethod::Bisection, Bracket::Doubling)}) {
    const LimitResult r = search(o, [](double) { return Outcome::Safe; });
    EXPECT_EQ(r.status, LimitResult::Status::NeverDerails);
    EXPECT_FALSE(r.limit_mm);
    EXPECT_FALSE(r.first_derailing_mm);
    EXPECT_TRUE(r.monotone);
    if (o.method == SearchMethod::Bisection && o.bracket == Bracket::Range) {
      EXPECT_EQ(r.runs(), 2);  // from_mm and to_mm
    }
  }
}

TEST(LimitSearch, DerailsAlreadyAtFrom) {
  for (const auto& o : {options(SearchMethod::Stepping), options(SearchMethod::Bisection)}) {
    const LimitResult r = search(o, [](double) { return Outcome::Derailed; });
    EXPECT_EQ(r.status, LimitResult::Status::DerailsAtFrom);
    EXPECT_FALSE(r.limit_mm);
    ASSERT_TRUE(r.first_derailing_mm);
    EXPECT_EQ(*r.first_derailing_mm, 5.0);
    EXPECT_EQ(r.runs(), 2);  // from_mm and the check above it
  }
}

// A safe window just above the first derailing amplitude: found by the check, flagged.
TEST(LimitSearch, NonMonotoneWindowAboveIsFlagged) {
  auto truth = [](double a) { return (a >= 200 && a < 205) || a >= 210 ? Outcome::Derailed : Outcome::Safe; };
  for (const auto& o : {options(SearchMethod::Stepping), options(SearchMethod::Bisection),
                        options(SearchMethod::Bisection, Bracket::Doubling)}) {
    const LimitResult r = search(o, truth);
    ASSERT_TRUE(r.limit_mm);
    EXPECT_DOUBLE_EQ(*r.limit_mm, 195);
    EXPECT_FALSE(r.monotone);
  }
}

// A derailing amplitude just below where bisection converges: the check finds it, the search
// continues down, and both methods report the paper's limit.
TEST(LimitSearch, DerailmentBelowBracketFoundByCheck) {
  auto truth = [](double a) { return a == 190 || a >= 200 ? Outcome::Derailed : Outcome::Safe; };
  for (const auto& o : {options(SearchMethod::Stepping), options(SearchMethod::Bisection)}) {
    const LimitResult r = search(o, truth);
    ASSERT_TRUE(r.limit_mm);
    EXPECT_DOUBLE_EQ(*r.limit_mm, 185);
    EXPECT_DOUBLE_EQ(*r.first_derailing_mm, 190);
    EXPECT_FALSE(r.monotone);
    EXPECT_EQ(r.limit_mm, paper_limit(o, truth));
  }
}

// An isolated derailing amplitude far below the threshold: stepping meets it (the paper's
// definition), bisection cannot see it. This is the documented price of bisection.
TEST(LimitSearch, IsolatedIslandOnlySteppingSees) {
  auto truth = [](double a) { return a == 100 || a >= 300 ? Outcome::Derailed : Outcome::Safe; };
  const LimitResult s = search(options(SearchMethod::Stepping), truth);
  EXPECT_DOUBLE_EQ(*s.limit_mm, 95);
  EXPECT_FALSE(s.monotone);  // 105 mm (the check above) is safe
  const LimitResult b = search(options(SearchMethod::Bisection), truth);
  EXPECT_DOUBLE_EQ(*b.limit_mm, 295);
}

// Failed runs are unknown: stepping walks past them, bisection steps around them.
TEST(LimitSearch, UnknownOutcomesAreSkipped) {
  auto truth = [](double a) {
    if (a == 300 || a == 500 || a == 255 || a == 505) return Outcome::Unknown;
    return threshold(a, 403);
  };
  const LimitResult s = search(options(SearchMethod::Stepping), truth);
  ASSERT_TRUE(s.limit_mm);
  EXPECT_DOUBLE_EQ(*s.limit_mm, 400);
  EXPECT_EQ(s.unknown, 2);  // 255 and 300 mm on the way up
  for (const auto b : {Bracket::Range, Bracket::Doubling}) {
    const LimitResult r = search(options(SearchMethod::Bisection, b), truth);
    ASSERT_TRUE(r.limit_mm);
    EXPECT_DOUBLE_EQ(*r.limit_mm, 400);
    EXPECT_TRUE(r.limit_verified);
    EXPECT_TRUE(r.monotone);
  }
  // The limit amplitude itself unknown: reported, but not verified.
  auto hole = [](double a) { return a == 400 ? Outcome::Unknown : threshold(a, 403); };
  const LimitResult r = search(options(SearchMethod::Bisection), hole);
  ASSERT_TRUE(r.limit_mm);
  EXPECT_DOUBLE_EQ(*r.limit_mm, 400);
  EXPECT_FALSE(r.limit_verified);
  EXPECT_EQ(r.unknown, 1);
}

TEST(LimitSearch, StatusNames) {
  EXPECT_EQ(status_name(LimitResult::Status::Found), "found");
  EXPECT_EQ(status_name(LimitResult::Status::NeverDerails), "never_derails");
  EXPECT_EQ(status_name(LimitResult::Status::DerailsAtFrom), "derails_at_from");
}

}  // namespace
}  // namespace quakerail::study
