// Strip normal force (elastic foundation + Hunt-Crossley damping) and 2-D bristle friction.
#include "quakerail/contact/contact_law.hpp"

#include <algorithm>
#include <cmath>

namespace quakerail::contact {

namespace {

// C1 step from 0 (x <= 0) to 1 (x >= 1).
double smoothstep(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace

ContactLaw wheel_rail_law() {
  ContactLaw law;
  // Calibrated in tests/contact/wheel_contact_test.cpp (StaticWheelsetOnRails): 70 kN -> 0.10 mm.
  law.normal.foundation_modulus = 2.76e12;
  law.normal.hunt_crossley = 3.0;
  return law;
}

ContactLaw wheel_slab_law() {
  ContactLaw law = wheel_rail_law();
  law.normal.foundation_modulus *= 0.2;
  law.normal.hunt_crossley = 5.0;
  return law;
}

BristleResult bristle_friction(const FrictionLaw& law, double N, const Vec2& v, const Vec2& z) {
  BristleResult out;
  N = std::max(N, 0.0);
  const double zss = law.mu * N / law.stiffness;  // steady-sliding deflection [m]
  const double zn = z.norm();
  const Vec2 zhat = zn > 0.0 ? Vec2(z / zn) : Vec2::Zero();
  // Sliding fraction: 0 in stick (s <= s_ba), alpha = x^2 with x = (s - s_ba) / (1 - s_ba) up
  // to 1 at s = 1 (C1 at breakaway; 1 - alpha linear at s = 1 so that steady sliding, |z| = z_ss,
  // is reached exponentially fast).
  const double s = zss > 0.0 ? zn / zss : (zn > 0.0 ? 2.0 : 0.0);
  const double x = std::clamp((s - law.breakaway_ratio) / (1.0 - law.breakaway_ratio), 0.0, 1.0);
  out.alpha = x * x;
  // Kinematic part of dz/dt (only loading in the direction of z slips).
  const double w = smoothstep(law.onset_force > 0.0 ? N / law.onset_force : 1.0);
  const double lambda = out.alpha * std::max(0.0, zhat.dot(v));
  const Vec2 kin = w * (v - lambda * zhat);
  out.rate = kin - law.relaxation_rate * std::max(0.0, zn - zss) * zhat;
  // Force: saturated spring + bristle damping, capped at mu N.
  const double sat = zn > zss ? (zn > 0.0 ? zss / zn : 0.0) : 1.0;
  Vec2 f = -(law.stiffness * sat * z + law.damping * kin);
  const double fmax = law.mu * N, fn = f.norm();
  if (fn > fmax) f *= fmax / fn;
  out.force = f;
  return out;
}

}  // namespace quakerail::contact
