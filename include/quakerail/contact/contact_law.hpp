// Contact laws: the penalty normal force of one wheel strip and the bristle friction of one zone.
//
// Normal force of a strip (elastic foundation over the overlap, docs/contact.md §3):
//   A circle of the revolved wheel profile (radius r) that penetrates a target by delta overlaps it
//   over a length 2 sqrt(2 rho delta) along the circle, with rho = r / |n_perp| (|n_perp| =
//   component of the target normal perpendicular to the axle). A Winkler foundation of modulus
//   k [N/m^3] (pressure per unit penetration) carries (4 sqrt(2) / 3) k sqrt(rho) delta^1.5 per
//   unit arc length of the profile. Across a strip (arc-length offset t in [-ds/2, ds/2]) the
//   penetration is the quadratic delta(t) = delta_c - g1 t - g2 t^2 / 2 (slope and relative
//   curvature of the two profiles at the strip centre), integrated exactly in its positive part:
//     F_el = k (4 sqrt(2) / 3) sqrt(rho) I,   I = integral max(0, delta(t))^1.5 dt,
//   so the force neither depends on where the strip centres fall nor jumps when a contact narrower
//   than a strip moves across them; it is C1 at first touch. Damping is of Hunt-Crossley form and
//   never pulls:  F = max(0, F_el (1 + c_hc * d(delta)/dt)).
// Friction of a zone (tread, flange, slab, guard): a 2-D elasto-plastic bristle z [m]
//   (Dupont et al. 2002, extended to 2-D), with z_ss = mu N / sigma0 and s = |z| / z_ss:
//     dz/dt = w(N) (v - lambda z_hat) - beta max(0, |z| - z_ss) z_hat,
//     lambda = alpha(s) max(0, z_hat . v),
//   alpha = 0 for s <= s_ba (true stick: the bristle is a pure spring, no creep), then
//   alpha = x^2, x = (s - s_ba)/(1 - s_ba), up to 1 at s = 1 (steady sliding at exactly mu N,
//   reached exponentially); w(N) ramps the kinematic coupling in over 0 < N < N_on and beta
//   relaxes a bristle left beyond z_ss when N drops (lift-off). Force:
//     F = -(sigma0 z min(1, z_ss/|z|) + sigma1 w (v - lambda z_hat)),
//   capped at |F| <= mu N.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "quakerail/common/math.hpp"

namespace quakerail::contact {

/// Penalty normal law of a contact zone.
struct NormalLaw {
  double foundation_modulus = 0.0;  ///< k, pressure per unit penetration [N/m^3]
  double hunt_crossley = 0.0;       ///< c_hc, damping per unit approach rate [s/m]
  double min_axial_cos = 0.1;       ///< regularises |n_perp| -> sqrt(|n_perp|^2 + c^2) [-]
};

/// Bristle (elasto-plastic) friction law of a contact zone.
struct FrictionLaw {
  double mu = 0.3;                 ///< Coulomb coefficient [-]
  double stiffness = 2.0e8;        ///< sigma0, bristle stiffness [N/m]
  double damping = 4.0e5;          ///< sigma1, bristle damping in stick [N s/m]
  double breakaway_ratio = 0.8;    ///< s_ba: below s_ba z_ss the contact sticks exactly [-]
  double relaxation_rate = 100.0;  ///< beta: relaxation of |z| beyond z_ss [1/s]
  double onset_force = 10.0;       ///< N_on: kinematic coupling fully on above this normal force [N]
};

/// Normal and tangential law of a zone.
struct ContactLaw {
  NormalLaw normal;
  FrictionLaw friction;
};

/// Steel wheel on a steel rail or guard. The foundation modulus is calibrated so that a 70 kN
/// wheel load on S1002 / UIC60 (1:40, centred) gives an approach of 0.10 mm (docs/contact.md).
ContactLaw wheel_rail_law();
/// Steel wheel on the concrete slab (assumed: foundation modulus 1/5 of steel on steel).
ContactLaw wheel_slab_law();

/// Overlap integral of one strip: I = integral over t in [-h, h] of max(0, q(t))^1.5 dt [m^2.5]
/// with q(t) = d0 - g1 t - g2 t^2 / 2, and its first moment M = integral t max(0, q)^1.5 dt
/// [m^3.5]. Exact roots, 5-point Gauss-Legendre on each positive interval.
struct OverlapIntegral {
  double I = 0.0;
  double M = 0.0;
  double max_penetration = 0.0;  ///< max of q over [-h, h] [m] (may be negative: no contact)
};

// (inline: the strip loop of the contact evaluation inlines it)
inline OverlapIntegral strip_overlap(double d0, double g1, double g2, double h) {
  OverlapIntegral out;
  const double a = -0.5 * g2;  // q(t) = a t^2 - g1 t + d0
  const double qa = d0 + g1 * h + a * h * h, qb = d0 - g1 * h + a * h * h;
  // Largest q on [-h, h]: at an end or at the vertex of the parabola.
  double qmax = std::max(qa, qb);
  if (g2 > 0.0) {
    const double tv = -g1 / g2;
    if (tv > -h && tv < h) qmax = std::max(qmax, d0 - 0.5 * g1 * tv);
  }
  out.max_penetration = qmax;
  if (!(qmax > 0.0)) return out;
  // Roots of q inside (-h, h) split the strip; q > 0 exactly on the pieces kept below.
  double cuts[4] = {-h, 0.0, 0.0, 0.0};
  int nc = 1;
  // No root can lie inside when both ends are positive and q is concave (g2 >= 0), or convex
  // with its vertex outside the strip or its minimum positive (no real roots).
  const bool inside = qa > 0.0 && qb > 0.0 &&
                      (g2 >= 0.0 || std::abs(g1) >= -g2 * h || g1 * g1 - 4.0 * a * d0 <= 0.0);
  if (!inside) {
    if (std::abs(g2) * h < 1e-9 * (std::abs(g1) + 1e-300)) {
      const double t = g1 != 0.0 ? d0 / g1 : 2.0 * h;
      if (t > -h && t < h) cuts[nc++] = t;
    } else {
      const double disc = g1 * g1 - 4.0 * a * d0;
      if (disc > 0.0) {
        const double qq = 0.5 * (g1 + std::copysign(std::sqrt(disc), g1));  // stable roots
        double r1 = qq / a, r2 = qq != 0.0 ? d0 / qq : r1;
        if (r1 > r2) std::swap(r1, r2);
        if (r1 > -h && r1 < h) cuts[nc++] = r1;
        if (r2 > -h && r2 < h && r2 != r1) cuts[nc++] = r2;
      }
    }
  }
  cuts[nc++] = h;
  // 5-point Gauss-Legendre on every positive piece.
  static constexpr double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                   0.5384693101056831, 0.9061798459386640};
  static constexpr double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                   0.4786286704993665, 0.2369268850561891};
  for (int k = 0; k + 1 < nc; ++k) {
    const double lo = cuts[k], hi = cuts[k + 1];
    const double c = 0.5 * (lo + hi), w = 0.5 * (hi - lo);
    if (!(w > 0.0) || !(d0 + c * (a * c - g1) > 0.0)) continue;
    double I = 0.0, M = 0.0;
    for (int g = 0; g < 5; ++g) {
      const double t = c + w * xg[g];
      const double v = std::max(d0 + t * (a * t - g1), 0.0);
      const double p = wg[g] * v * std::sqrt(v);
      I += p;
      M += p * t;
    }
    out.I += w * I;
    out.M += w * M;
  }
  return out;
}

/// Normal force of one strip [N] (>= 0) from its overlap integral I [m^2.5], approach rate
/// [m/s], circle radius r [m] and |n_perp| [-].
inline double strip_normal_force(const NormalLaw& law, double overlap, double delta_rate, double radius,
                          double n_perp) {
  if (!(overlap > 0.0)) return 0.0;
  // Effective radius of the overlap along the circle: r / |n_perp| (regularised).
  const double c = law.min_axial_cos;
  const double rho = radius / std::sqrt(n_perp * n_perp + c * c);
  constexpr double kOverlap = 4.0 * 1.4142135623730951 / 3.0;  // (4 sqrt 2)/3
  const double elastic = law.foundation_modulus * kOverlap * std::sqrt(rho) * overlap;
  return std::max(0.0, elastic * (1.0 + law.hunt_crossley * delta_rate));
}

/// Output of the bristle law for one zone.
struct BristleResult {
  Vec2 force = Vec2::Zero();  ///< tangential force on the body that slips with +v [N]
  Vec2 rate = Vec2::Zero();   ///< dz/dt [m/s]
  double alpha = 0.0;         ///< sliding fraction alpha(s) [-] (0 = stick)
};

/// Bristle friction for normal force N [N], slip velocity v [m/s] (2-D, in the zone's tangent
/// basis) and bristle state z [m]. Allocation-free.
BristleResult bristle_friction(const FrictionLaw& law, double N, const Vec2& v, const Vec2& z);

}  // namespace quakerail::contact
