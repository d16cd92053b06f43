// Breakable spring-dampers (rail-fastener clips, issue 16): a spring loaded past its strength
// breaks once, at the event located at the analytic time of the loading, and exerts nothing (or,
// as a bearing, compression and Coulomb friction) from then on.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

constexpr double kMass_kg = 10.0;
constexpr double kOmega_radps = 2 * std::numbers::pi * 5.0;
constexpr double kG = 9.80665;

// A block at the origin on a spring to the ground (coincident points, ground axes), K = m w^2 on
// every axis, released from rest under the gravity `g_W`.
model::Model block_on_spring(const Vec3& g_W, const Vec3& strength_N, model::SpringDamper::Broken broken,
                             const Vec3& preload_N = Vec3::Zero(), double mu = 0.3) {
  model::Model m;
  m.gravity_W = g_W;
  m.bodies.push_back(test::ground_body("ground"));
  m.bodies.push_back(test::free_body("block", kMass_kg, Vec3(1, 1, 1), Vec3::Zero()));
  model::SpringDamper s;
  s.name = "clip";
  s.a = {0, Vec3::Zero()};
  s.b = {1, Vec3::Zero()};
  s.frame_body = 0;
  s.stiffness_N_per_m = Vec3::Constant(kMass_kg * kOmega_radps * kOmega_radps);
  s.preload_N = preload_N;
  s.strength_N = strength_N;
  s.broken = broken;
  // The bearing sticks through the pad's shear stiffness (the spring's), critically half-damped.
  s.bearing_friction.mu = mu;
  s.bearing_friction.stiffness = s.stiffness_N_per_m.y();
  s.bearing_friction.damping = std::sqrt(s.stiffness_N_per_m.y() * kMass_kg);
  m.spring_dampers.push_back(s);
  model::compile(m);
  return m;
}

struct Outcome {
  solve::RunResult result;
  std::vector<test::Sample> samples;
};

Outcome run(const model::Model& m, double t_end, double rtol = 1e-10) {
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.rtol = rtol;
  opt.atol_position_m = 1e-12;
  opt.atol_velocity_mps = 1e-11;
  opt.atol_internal = 1e-12;
  solve::RunOptions ro;
  ro.t_end_s = t_end;
  ro.output_dt_s = 0.01;
  Outcome r;
  r.result = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
  r.samples = rec.samples;
  return r;
}

int breaks(const solve::RunResult& r) {
  int n = 0;
  for (const auto& e : r.events) n += e.element == "clip" && e.what.rfind("breaks", 0) == 0;
  return n;
}

}  // namespace

// Loaded from rest by a constant force m g along an axis, the spring force is m g (1 - cos w t):
// a strength of 1.5 m g is reached at w t = 2 pi / 3; the block then flies freely from there, at
// the spring's displacement and velocity of that instant. Lateral (|f_y|) and uplift (tension f_z).
TEST(BreakableSpring, BreaksOnceAtTheAnalyticTimeThenTheBlockFliesFreely) {
  for (int axis : {1, 2}) {
    // Uplift: the block is pulled up (+z) so the clip is in tension; lateral: pushed along -y.
    const double sign = axis == 2 ? 1.0 : -1.0;
    Vec3 g_W = Vec3::Zero(), strength = Vec3::Zero();
    g_W[axis] = sign * kG;
    strength[axis] = 1.5 * kMass_kg * kG;
    const model::Model m = block_on_spring(g_W, strength, model::SpringDamper::Broken::Nothing);
    const Outcome r = run(m, 0.3);
    ASSERT_TRUE(r.result.ok) << r.result.failure;
    EXPECT_EQ(breaks(r.result), 1) << "axis " << axis << ": one break, never twice";
    const double t_b = 2 * std::numbers::pi / (3 * kOmega_radps);
    double t_event = -1;
    for (const auto& e : r.result.events)
      if (e.element == "clip") t_event = e.t_s;
    EXPECT_NEAR(t_event, t_b, 1e-7) << "axis " << axis;
    const double d_b = sign * kG / (kOmega_radps * kOmega_radps) * 1.5;
    const double v_b = sign * kG / kOmega_radps * std::sin(2 * std::numbers::pi / 3);
    for (const auto& s : r.samples) {
      if (s.t < t_b + 1e-3) continue;
      const double tau = s.t - t_b;
      EXPECT_NEAR(s.y[axis], d_b + v_b * tau + 0.5 * sign * kG * tau * tau, 1e-7) << "axis " << axis << " t " << s.t;
      EXPECT_EQ(s.sd_force_F[0].norm(), 0.0) << "a broken spring with nothing left exerts no force";
    }
  }
}

// A block resting on a bearing (preload = its weight) whose clip breaks under a suddenly applied
// lateral load a m: below mu g it sticks and the friction force balances the load; above it
// slides with the Coulomb acceleration a - mu g.
TEST(BreakableSpring, BearingHoldsBelowCoulombAndSlidesAboveIt) {
  const double mu = 0.3;
  for (double a_over_g : {0.2, 0.5}) {
    const double a = a_over_g * kG;
    const model::Model m = block_on_spring(Vec3(0, -a, -kG), Vec3(0, 1.2 * kMass_kg * a, 0),
                                           model::SpringDamper::Broken::Bearing, Vec3(0, 0, -kMass_kg * kG), mu);
    const Outcome r = run(m, 1.0, 1e-8);
    ASSERT_TRUE(r.result.ok) << "a/g " << a_over_g << ": " << r.result.failure;
    ASSERT_EQ(breaks(r.result), 1) << "the dynamic overshoot (2 m a) passes the 1.2 m a strength";
    const test::Sample& s1 = r.samples[r.samples.size() - 11];
    const test::Sample& s2 = r.samples.back();
    const int vy = m.bodies[1].v_offset + 1;
    const double accel = (s2.y[vy] - s1.y[vy]) / (s2.t - s1.t);
    if (a_over_g < mu) {
      EXPECT_LT(std::abs(s2.y[vy]), 1e-4) << "sticks";
      EXPECT_NEAR(s2.sd_force_F[0].y(), -kMass_kg * a, 1e-3 * kMass_kg * a) << "friction balances the load";
      EXPECT_NEAR(s2.sd_force_F[0].z(), -kMass_kg * kG, 1e-3 * kMass_kg * kG) << "the bearing carries the weight";
    } else {
      EXPECT_NEAR(accel, -(a - mu * kG), 1e-3 * kG) << "slides at the Coulomb acceleration";
      EXPECT_NEAR(std::abs(s2.sd_force_F[0].y()), mu * kMass_kg * kG, 1e-3 * kMass_kg * kG);
    }
  }
}

// A spring already past its strength in the initial state starts broken (no event: nothing
// crossed), and the strength must not be negative.
TEST(BreakableSpring, StartsBrokenWhenTheInitialForceIsPastItsStrengthAndRejectsNegativeLimits) {
  const model::Model m = block_on_spring(Vec3(0, 0, -kG), Vec3(0, 0, 1.0), model::SpringDamper::Broken::Nothing,
                                         Vec3(0, 0, 5.0));
  const Outcome r = run(m, 0.1);
  ASSERT_TRUE(r.result.ok);
  EXPECT_EQ(breaks(r.result), 0);
  EXPECT_NEAR(r.samples.back().y[2], -0.5 * kG * 0.01, 1e-9) << "free fall from the start";
  EXPECT_THROW(block_on_spring(Vec3::Zero(), Vec3(0, -1, 0), model::SpringDamper::Broken::Nothing),
               std::invalid_argument);
}
