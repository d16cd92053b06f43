// The viaduct's equivalent SDOF (model::DeckSdof) through the real integrator, against closed
// forms: the linear oscillator's steady state under harmonic base motion and its free decay
// (Chopra, Dynamics of Structures, ch. 2-3), the backbone of a monotonic push, the area of the
// bilinear and Clough loops, and the static lateral load carried by the restoring force.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "quakerail/model/dynamics.hpp"
#include "quakerail/model/hysteresis.hpp"
#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A deck of mass m on an SDOF of period T, damping ratio zeta, with `motion` as its ground motion.
model::Model deck_model(double mass_kg, double period_s, double zeta, model::HystereticKind kind, double yield_force_N,
                        double alpha, int motion) {
  model::Model m;
  model::Body b;
  b.name = "deck";
  b.kind = model::BodyKind::Deck;
  b.mass_kg = mass_kg;
  b.inertia_B = Mat3::Identity();
  b.motion = motion;
  m.bodies.push_back(b);
  model::DeckSdof d;
  d.name = "deck.lateral";
  d.body = 0;
  const double omega = 2 * kPi / period_s;
  d.law = {kind, mass_kg * omega * omega, yield_force_N, alpha};
  d.damping_Ns_per_m = 2 * zeta * mass_kg * omega;
  m.deck_sdofs.push_back(d);
  return m;
}

model::Motion sine_motion(double amplitude_m, double frequency_hz, double cycles, model::SineMotion::Start start) {
  model::Motion mo;
  mo.name = "ground";
  model::SineMotion s;
  s.axis = 1;
  s.amplitude_m = amplitude_m;
  s.frequency_hz = frequency_hz;
  s.cycles = cycles;
  s.start = start;
  mo.sines.push_back(s);
  return mo;
}

std::vector<test::Sample> run(const model::Model& m, const std::vector<double>& y0, double t_end, double dt,
                              std::vector<model::EventRecord>* events = nullptr) {
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.rtol = 1e-9;
  opt.atol_position_m = 1e-12;
  opt.atol_velocity_mps = 1e-11;
  solve::RunOptions ro;
  ro.t_end_s = t_end;
  ro.output_dt_s = dt;
  const auto res = solve::simulate(m, opt, ro, y0, &rec);
  EXPECT_TRUE(res.ok) << res.failure;
  if (events) *events = rec.events;
  return rec.samples;
}

TEST(ViaductSdof, LinearHarmonicBaseMotionSteadyStateAmplitudeAndPhase) {
  // u'' + 2 zeta wn u' + wn^2 u = -a_g = A w^2 sin(w t) (co-moving sine: a_g = -A w^2 sin w t):
  // u = U sin(w t - phi), U = A w^2 / sqrt((wn^2 - w^2)^2 + (2 zeta wn w)^2),
  // tan phi = 2 zeta wn w / (wn^2 - w^2). The transient has decayed by e^-12 after 40 s.
  const double T = 1.0, zeta = 0.05, A = 0.05, f = 0.7, cycles = 42;
  model::Model m = deck_model(1e5, T, zeta, model::HystereticKind::Linear, 0, 0, 0);
  m.motions.push_back(sine_motion(A, f, cycles, model::SineMotion::Start::CoMoving));
  model::compile(m);
  const double w = 2 * kPi * f, wn = 2 * kPi / T;
  const double U = A * w * w / std::hypot(wn * wn - w * w, 2 * zeta * wn * w);
  const double phi = std::atan2(2 * zeta * wn * w, wn * wn - w * w);
  const double dt = 1.0 / (f * 200);
  const auto s = run(m, model::reference_state(m), cycles / f, dt);
  // Projection on sin and cos over the last 10 whole periods.
  double a = 0, b = 0;
  int n = 0;
  for (const auto& x : s) {
    if (x.t < (cycles - 10) / f - dt / 2 || x.t > cycles / f - dt / 2) continue;
    a += x.y[0] * std::sin(w * x.t);
    b += x.y[0] * std::cos(w * x.t);
    ++n;
  }
  a *= 2.0 / n;
  b *= 2.0 / n;
  const double U_run = std::hypot(a, b), phi_run = std::atan2(-b, a);
  std::printf("  steady state: U %.6e m (closed form %.6e, rel. error %.2e), phase %.6f rad (%.6f)\n", U_run, U,
              std::abs(U_run / U - 1), phi_run, phi);
  EXPECT_NEAR(U_run / U, 1.0, 1e-4);
  EXPECT_NEAR(phi_run, phi, 1e-4);
}

TEST(ViaductSdof, LinearFreeDecayDampedPeriodAndLogarithmicDecrement) {
  // Free vibration from u0: period T_d = T / sqrt(1 - zeta^2); successive peaks shrink by
  // exp(delta), delta = 2 pi zeta / sqrt(1 - zeta^2).
  const double T = 0.8, zeta = 0.03;
  model::Model m = deck_model(2e5, T, zeta, model::HystereticKind::Linear, 0, 0, -1);
  model::compile(m);
  std::vector<double> y0 = model::reference_state(m);
  y0[0] = 0.02;
  const double dt = T / 400;
  const auto s = run(m, y0, 10 * T, dt);
  // Peaks by a parabola through each local maximum and its neighbours.
  std::vector<double> t_peak, u_peak;
  for (size_t i = 1; i + 1 < s.size(); ++i) {
    const double u0 = s[i - 1].y[0], u1 = s[i].y[0], u2 = s[i + 1].y[0];
    if (!(u1 > u0 && u1 >= u2)) continue;
    const double den = u0 - 2 * u1 + u2;
    const double x = 0.5 * (u0 - u2) / den;
    t_peak.push_back(s[i].t + x * dt);
    u_peak.push_back(u1 - 0.25 * (u0 - u2) * x);
  }
  ASSERT_GE(t_peak.size(), 6u);
  const double Td = T / std::sqrt(1 - zeta * zeta), delta = 2 * kPi * zeta / std::sqrt(1 - zeta * zeta);
  const size_t n = t_peak.size() - 1;
  const double Td_run = (t_peak[n] - t_peak[0]) / n;
  const double delta_run = std::log(u_peak[0] / u_peak[n]) / n;
  std::printf("  free decay: T_d %.7f s (closed form %.7f), delta %.7f (%.7f)\n", Td_run, Td, delta_run, delta);
  EXPECT_NEAR(Td_run / Td, 1.0, 1e-5);
  EXPECT_NEAR(delta_run / delta, 1.0, 1e-4);
}

// Displacement-controlled push: a prescribed pusher (motion 0) on a stiff lateral spring K_s to
// a light deck whose own ground is fixed. Quasi-static: K_s (d - u) = R(u).
struct Push {
  model::Model m;
  double k = 0, fy = 0, uy = 0, ks = 0;
};
Push push_model(model::HystereticKind kind, double amplitude_over_uy, double frequency_hz, double cycles,
                model::SineMotion::Start start) {
  Push p;
  const double mass = 1000, T = 0.2, alpha = 0.1;
  p.k = mass * std::pow(2 * kPi / T, 2);
  p.fy = 0.3 * mass * 9.80665;
  p.uy = p.fy / p.k;
  p.ks = 20 * p.k;
  p.m = deck_model(mass, T, 0.02, kind, p.fy, alpha, -1);
  // The pusher must move u = A/(1 + k/K_s)-ish; its amplitude is scaled so that u reaches the target.
  p.m.motions.push_back(sine_motion(amplitude_over_uy * p.uy * 1.05, frequency_hz, cycles, start));
  p.m.bodies.push_back(test::ground_body("pusher", 0));
  model::SpringDamper e;
  e.name = "push";
  e.a = {1, Vec3::Zero()};
  e.b = {0, Vec3::Zero()};
  e.frame_body = 1;
  e.stiffness_N_per_m = Vec3(0, p.ks, 0);
  p.m.spring_dampers.push_back(e);
  model::compile(p.m);
  return p;
}

// Records u, R and the pusher's force on the deck at every sample.
struct ForceObserver : solve::Observer {
  explicit ForceObserver(const model::Model& mm) : m(mm), ws(mm), ydot(mm.n_state()) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    model::rhs(m, modes, model::Part::All, t, y, ydot.data(), ws);
    const model::DeckResponse r = model::deck_response(m, modes, 0, t, y, ydot.data());
    times.push_back(t);
    u.push_back(r.u_m);
    R.push_back(r.restoring_force_N);
    f_push.push_back(-ws.sd_force_F[0].y());
  }

  const model::Model& m;
  model::Workspace ws;
  std::vector<double> ydot, times, u, R, f_push;
};

ForceObserver run_push(const Push& p, double t_end, double dt) {
  ForceObserver obs(p.m);
  solve::SolverOptions opt;
  opt.rtol = 1e-9;
  opt.atol_position_m = 1e-12;
  opt.atol_velocity_mps = 1e-11;
  solve::RunOptions ro;
  ro.t_end_s = t_end;
  ro.output_dt_s = dt;
  const auto res = solve::simulate(p.m, opt, ro, model::reference_state(p.m), &obs);
  EXPECT_TRUE(res.ok) << res.failure;
  return obs;
}

const char* law_name(model::HystereticKind k) { return k == model::HystereticKind::Bilinear ? "bilinear" : "clough"; }

TEST(ViaductSdof, MonotonicPushFollowsTheBackbone) {
  for (const auto kind : {model::HystereticKind::Bilinear, model::HystereticKind::Clough}) {
    // One co-moving sine cycle, d = A (sin w t - w t), falls monotonically from rest to rest
    // (d' = A w (cos w t - 1) <= 0) over 5 s (the deck's period is 0.2 s): u to about -8 u_y.
    const Push p = push_model(kind, 8.0 / (2 * kPi), 0.2, 1.0, model::SineMotion::Start::CoMoving);
    const ForceObserver obs = run_push(p, 5.0, 0.01);
    double worst_backbone = 0, worst_balance = 0, u_min = 0;
    // Until 4.5 s (d' >= 0.19 of its peak; at rest at the end the deck's own vibration reverses it).
    for (size_t i = 1; i < obs.u.size() && obs.times[i] <= 4.5; ++i) {
      EXPECT_LE(obs.u[i], obs.u[i - 1]) << "the push is monotonic, t = " << obs.times[i];
      worst_backbone = std::max(worst_backbone, std::abs(obs.R[i] - model::backbone_force(p.m.deck_sdofs[0].law, obs.u[i])));
      worst_balance = std::max(worst_balance, std::abs(obs.f_push[i] - obs.R[i]));
      u_min = std::min(u_min, obs.u[i]);
    }
    std::printf("  %s push to %.2f u_y: |R - backbone| <= %.2e F_y, |K_s (d - u) - R| <= %.2e F_y\n", law_name(kind),
                u_min / p.uy, worst_backbone / p.fy, worst_balance / p.fy);
    EXPECT_LT(u_min, -7 * p.uy);
    EXPECT_LT(worst_backbone, 1e-6 * p.fy);
    // The backbone is what the integration used: the push balances R to within the damping
    // (c du/dt ~ 0.4 % F_y) and the vibration the kink at yield starts (~1.2 % F_y).
    EXPECT_LT(worst_balance, 0.025 * p.fy);
  }
}

// Area of the polygon through `v` (shoelace) [N m].
double polygon_area(const std::vector<std::array<double, 2>>& v) {
  double a = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * std::abs(a);
}

TEST(ViaductSdof, DissipatedEnergyEqualsTheLoopArea) {
  // Three cycles of +-5 u_y from rest; the last cycle (steady: both peaks were reached before)
  // integrates R du, against the area of the loop that each law's rules draw through the
  // cycle's extreme displacements u+ and u- (B = backbone):
  //  bilinear: parallelogram (u+, B(u+)), (u+ - 2 u_y, B(u+) - 2 F_y), (u-, B(u-)), (u- + 2 u_y, B(u-) + 2 F_y);
  //  Clough: (u+, B(u+)), (u+ - B(u+)/k, 0), (u-, B(u-)), (u- - B(u-)/k, 0).
  for (const auto kind : {model::HystereticKind::Bilinear, model::HystereticKind::Clough}) {
    const double f = 0.1, cycles = 3;
    const Push p = push_model(kind, 5.0, f, cycles, model::SineMotion::Start::AtRest);
    const ForceObserver obs = run_push(p, cycles / f, 0.002);
    const model::HystereticLaw& law = p.m.deck_sdofs[0].law;
    double work = 0, u_hi = -1, u_lo = 1;
    for (size_t i = 1; i < obs.times.size(); ++i) {
      if (obs.times[i - 1] < (cycles - 1) / f - 1e-9) continue;
      work += 0.5 * (obs.R[i] + obs.R[i - 1]) * (obs.u[i] - obs.u[i - 1]);
      u_hi = std::max(u_hi, obs.u[i]);
      u_lo = std::min(u_lo, obs.u[i]);
    }
    std::vector<std::array<double, 2>> v;
    const double fh = model::backbone_force(law, u_hi), fl = model::backbone_force(law, u_lo);
    if (kind == model::HystereticKind::Bilinear)
      v = {{u_hi, fh}, {u_hi - 2 * p.uy, fh - 2 * p.fy}, {u_lo, fl}, {u_lo + 2 * p.uy, fl + 2 * p.fy}};
    else
      v = {{u_hi, fh}, {u_hi - fh / p.k, 0}, {u_lo, fl}, {u_lo - fl / p.k, 0}};
    const double area = polygon_area(v);
    std::printf("  %s loop u+ %.3f u_y, u- %.3f u_y: dissipated %.4f J, loop area %.4f J (rel. %.2e)\n", law_name(kind),
                u_hi / p.uy, u_lo / p.uy, work, area, std::abs(work / area - 1));
    EXPECT_GT(u_hi, 4 * p.uy);
    EXPECT_LT(u_lo, -4 * p.uy);
    EXPECT_NEAR(work / area, 1.0, 2e-3);
  }
}

TEST(ViaductSdof, CloughRulesReloadTowardsThePreviousPeak) {
  // The state machine alone, by hand: k = 1, F_y = 1 (u_y = 1), alpha = 0.1.
  const model::HystereticLaw law{model::HystereticKind::Clough, 1.0, 1.0, 0.1};
  using E = model::HystereticEvent;
  model::HystereticState s = model::initial_hysteretic_state(law);
  EXPECT_DOUBLE_EQ(model::restoring_force(law, s, 0.5).force_N, 0.5);  // elastic up to yield
  EXPECT_DOUBLE_EQ(model::branch_ends(law, s).upper_m, 1.0);
  s = model::next_hysteretic_state(law, s, E::Upper, 1.0);  // yields
  EXPECT_DOUBLE_EQ(model::restoring_force(law, s, 3.0).force_N, 1.2);  // 1 + 0.1 (3 - 1)
  s = model::next_hysteretic_state(law, s, E::Reversal, 3.0);  // unloads with k from (3, 1.2)
  EXPECT_DOUBLE_EQ(model::restoring_force(law, s, 2.5).force_N, 0.7);
  EXPECT_DOUBLE_EQ(model::branch_ends(law, s).lower_m, 1.8);  // zero force at 3 - 1.2
  s = model::next_hysteretic_state(law, s, E::Lower, 1.8);  // reloads towards (-1, -1): slope 1/2.8
  EXPECT_NEAR(model::restoring_force(law, s, 0.4).force_N, -1.4 / 2.8, 1e-15);
  EXPECT_DOUBLE_EQ(model::branch_ends(law, s).lower_m, -1.0);
  s = model::next_hysteretic_state(law, s, E::Lower, -1.0);  // on the backbone
  EXPECT_DOUBLE_EQ(model::restoring_force(law, s, -2.0).force_N, -1.1);
  s = model::next_hysteretic_state(law, s, E::Reversal, -2.0);  // unloads to zero at -0.9
  EXPECT_DOUBLE_EQ(model::branch_ends(law, s).upper_m, -0.9);
  s = model::next_hysteretic_state(law, s, E::Upper, -0.9);  // reloads towards the peak (3, 1.2)
  EXPECT_NEAR(model::restoring_force(law, s, 1.05).force_N, 1.2 * 1.95 / 3.9, 1e-15);
  // A reversal on the reloading line unloads with k and returns to the same line.
  s = model::next_hysteretic_state(law, s, E::Reversal, 1.05);
  EXPECT_NEAR(model::restoring_force(law, s, 0.8).force_N, 0.6 - 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(model::branch_ends(law, s).upper_m, 1.05);
  s = model::next_hysteretic_state(law, s, E::Upper, 1.05);
  EXPECT_EQ(s.branch, model::HystereticBranch::ReloadPos);
  EXPECT_NEAR(model::restoring_force(law, s, 2.0).force_N, 1.2 * 2.9 / 3.9, 1e-15);
  EXPECT_DOUBLE_EQ(model::branch_ends(law, s).upper_m, 3.0);
}

TEST(ViaductSdof, RestoringForceCarriesTheLateralLoadInEquilibrium) {
  // Gravity tilted by g_y: a body (mass M) hung on the deck by a stiff spring at its CG. In
  // equilibrium the deck's restoring force carries both weights' lateral parts, k u = (m + M) g_y;
  // with the interaction off only the deck's own, k u = m g_y.
  for (const bool interaction : {true, false}) {
    model::Model m = deck_model(5e4, 0.5, 0.05, model::HystereticKind::Linear, 0, 0, -1);
    m.deck_sdofs[0].interaction = interaction;
    m.gravity_W = Vec3(0, 0.8, -9.80665);
    const double M = 1.2e4;
    m.bodies.push_back(test::free_body("mass", M, Vec3(1e3, 1e3, 1e3), Vec3(0, 0, 1)));
    m.spring_dampers.push_back(test::hanger_spring(0, Vec3(0, 0, 1), 1, Vec3(1e8, 1e8, 1e8)));
    model::compile(m);
    std::vector<double> y = model::reference_state(m);
    const auto eq = solve::solve_static_equilibrium(m, 0.0, y);
    ASSERT_TRUE(eq.converged) << eq.message;
    const double k = m.deck_sdofs[0].law.stiffness_N_per_m;
    const double expected = (interaction ? 5e4 + M : 5e4) * 0.8;
    std::printf("  interaction %d: k u = %.6f N, expected %.6f N\n", interaction, k * y[0], expected);
    EXPECT_NEAR(k * y[0] / expected, 1.0, 1e-9);
  }
}

}  // namespace
