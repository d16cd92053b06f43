// The S1002 wheel profile (EN 13715) from its piecewise analytic definition.
//
// Coefficients and section limits from docs/reference_data.md (S and F in mm, flange at
// negative S). Polynomial and straight sections are sampled uniformly in S; the circle sections
// (D, F, G, H) uniformly in angle, so that the vertical tangent at the flange back (S = -70) is
// represented exactly.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "quakerail/contact/profile.hpp"

namespace quakerail::contact {

namespace {

// Section limits [mm].
constexpr double kSA = 60.0, kSAB = 32.15796, kSBC = -26.0, kSCD = -35.0, kSDE = -38.426669071,
                 kSEF = -39.764473993, kSFG = -49.662510381, kSGH = -62.764705882, kSH = -70.0;

// Section A (straight) and E (straight).
constexpr double AA = 1.364323640, BA = 0.066666667;
constexpr double AE = 93.576667419, BE = 2.747477419;
// Section B: polynomial of degree 8.
constexpr double AB = 0.0, BB = 3.358537058e-2, CB = 1.565681624e-3, DB = 2.810427944e-5,
                 EB = 5.844240864e-8, FB = 1.562379023e-8, GB = 5.309217349e-15,
                 HB = 5.957839843e-12, IB = 2.646656573e-13;
// Section C: polynomial of degree 7.
constexpr double AC = 4.320221063e+3, BC = 1.038384026e+3, CC = 1.065501873e+2, DC = 6.051367875,
                 EC = 2.054332446e-1, FC = 4.169739389e-3, GC = 4.687195829e-5,
                 HC = 2.252755540e-7;
// Circle sections: F = A -/+ sqrt(B² - (S + C)²).
constexpr double AD = 16.446, BD = 13.0, CD = 26.210665;
constexpr double AF = 8.834924130, BF = 20.0, CF = 58.558326413;
constexpr double AG = 16.0, BG = 12.0, CG = 55.0;
constexpr double AH = 9.519259302, BH = 20.5, CH = 49.5;

// Polynomial value and derivative from coefficients c[0] + c[1] S + ... (Horner).
template <std::size_t N>
S1002Value poly(const double (&c)[N], double S) {
  double f = 0.0, d = 0.0;
  for (std::size_t k = N; k-- > 0;) {
    d = d * S + f;
    f = f * S + c[k];
  }
  return {f, d};
}

// Circle section value: sign = +1 upper half, -1 lower half.
S1002Value circle(double A, double B, double C, double sign, double S) {
  const double w = std::sqrt(std::max(B * B - (S + C) * (S + C), 0.0));
  return {A + sign * w, w > 0.0 ? -sign * (S + C) / w : -sign * std::copysign(1e300, S + C)};
}

}  // namespace

S1002Value s1002_height_mm(double S) {
  if (S > kSA + 1e-9 || S < kSH - 1e-9)
    throw std::domain_error("s1002_height_mm: S outside [-70, 60] mm");
  if (S >= kSAB) return {AA - BA * S, -BA};
  if (S >= kSBC) {
    static constexpr double c[9] = {AB, -BB, CB, -DB, EB, -FB, GB, -HB, IB};
    return poly(c, S);
  }
  if (S >= kSCD) {
    static constexpr double c[8] = {-AC, -BC, -CC, -DC, -EC, -FC, -GC, -HC};
    return poly(c, S);
  }
  if (S >= kSDE) return circle(AD, BD, CD, -1.0, S);
  if (S >= kSEF) return {-AE - BE * S, -BE};
  if (S >= kSFG) return circle(AF, BF, CF, +1.0, S);
  if (S >= kSGH) return circle(AG, BG, CG, +1.0, S);
  return circle(AH, BH, CH, +1.0, S);
}

WheelProfile s1002_wheel(double step) {
  if (!(step > 0.0)) throw std::invalid_argument("s1002_wheel: step must be > 0");
  const double step_mm = step * 1e3;
  std::vector<Vec2> p;   // [mm] while sampling
  std::vector<Vec2> t;   // unit tangents
  // Graph section [S0, S1] sampled uniformly in S (S0 < S1), excluding S1.
  auto graph = [&](double S0, double S1) {
    const int n = std::max(2, static_cast<int>(std::ceil((S1 - S0) / step_mm)));
    for (int k = 0; k < n; ++k) {
      const double S = S0 + (S1 - S0) * k / n;
      const S1002Value v = s1002_height_mm(S);
      p.emplace_back(S, v.F_mm);
      t.push_back(Vec2(1.0, v.dF_dS).normalized());
    }
  };
  // Circle section with centre (cS, cF), radius R, upper (+1) or lower (-1) half, S0 < S1,
  // sampled uniformly in angle, excluding S1.
  auto arc = [&](double cS, double cF, double R, double sign, double S0, double S1) {
    auto angle = [&](double S) {
      const double a = std::acos(std::clamp((S - cS) / R, -1.0, 1.0));
      return sign > 0 ? a : 2.0 * kPi - a;
    };
    const double a0 = angle(S0), a1 = angle(S1);
    const int n = std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) * R / step_mm)));
    for (int k = 0; k < n; ++k) {
      const double a = a0 + (a1 - a0) * k / n;
      p.emplace_back(cS + R * std::cos(a), cF + R * std::sin(a));
      // Direction of increasing S: decreasing angle on the upper half, increasing on the lower.
      t.push_back(sign > 0 ? Vec2(std::sin(a), -std::cos(a)) : Vec2(-std::sin(a), std::cos(a)));
    }
  };
  // Flange back to outer face: H, G, F, E, D, C, B, A.
  arc(-CH, AH, BH, +1.0, kSH, kSGH);
  arc(-CG, AG, BG, +1.0, kSGH, kSFG);
  arc(-CF, AF, BF, +1.0, kSFG, kSEF);
  graph(kSEF, kSDE);
  arc(-CD, AD, BD, -1.0, kSDE, kSCD);
  graph(kSCD, kSBC);
  graph(kSBC, kSAB);
  graph(kSAB, kSA);
  {
    const S1002Value v = s1002_height_mm(kSA);
    p.emplace_back(kSA, v.F_mm);
    t.push_back(Vec2(1.0, v.dF_dS).normalized());
  }
  // Convert to metres and a chord-length parameter.
  std::vector<double> s(p.size(), 0.0);
  for (auto& q : p) q *= 1e-3;
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  WheelProfile w;
  w.curve = ProfileCurve::hermite(s, p, t);
  w.flange_back_u = kSH * 1e-3;
  w.source = "S1002 (EN 13715 analytic)";
  return w;
}

}  // namespace quakerail::contact
