// Force elements against the conservation laws of an isolated system (no gravity, no contact,
// nothing prescribed): total linear and angular momentum for every element kind and every
// scheme, energy where nothing dissipates, and the energy a damped stopper takes out of an impact
// against the closed form of its damping law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "quakerail/model/dynamics.hpp"
#include "quakerail/model/rotation.hpp"
#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

// Attachment at the world point p_W of the reference pose (bodies start unrotated).
model::Attachment at(const model::Model& m, int body, const Vec3& p_W) {
  return {body, p_W - m.bodies[body].position0_W};
}

model::Stroke axis_stroke(const model::Model& m, int a, int b, const Vec3& pa_W, const Vec3& pb_W, int frame,
                          const Vec3& axis) {
  model::Stroke s;
  s.a = at(m, a, pa_W);
  s.b = at(m, b, pb_W);
  s.measure = model::StrokeMeasure::Axis;
  s.frame_body = frame;
  s.axis_F = axis;
  return s;
}

// Three free bodies joined by every element kind: preloaded anisotropic spring-dampers measured in
// the axes of one end's body and of a third body, axis and distance multilinear springs (one with
// engaged damping), a windowed damper and a coupler; spinning and drifting, so the relative
// rotations grow large. `dissipative` = false removes every damper (energy must then stay).
model::Model three_body_system(bool dissipative) {
  model::Model m;
  m.gravity_W.setZero();
  m.bodies.push_back(test::free_body("A", 100, Vec3(10, 20, 25), Vec3(0, 0, 0)));
  m.bodies.push_back(test::free_body("B", 60, Vec3(4, 9, 11), Vec3(-2.0, 0.1, 0.2)));
  m.bodies.push_back(test::free_body("C", 30, Vec3(2, 3, 4), Vec3(-1.0, 0.8, -0.3)));
  m.bodies[0].velocity0_W = Vec3(0.3, -0.2, 0.1);
  m.bodies[0].angular_velocity0_B = Vec3(0.4, -0.7, 1.1);
  m.bodies[1].velocity0_W = Vec3(-0.5, 0.6, 0.2);
  m.bodies[1].angular_velocity0_B = Vec3(-1.2, 0.5, 0.3);
  m.bodies[2].velocity0_W = Vec3(0.1, -0.4, 0.9);
  m.bodies[2].angular_velocity0_B = Vec3(0.6, 1.5, -0.8);
  const double c = dissipative ? 1.0 : 0.0;

  model::SpringDamper ab;  // points coincide at the reference pose, frame = body a
  ab.name = "ab";
  ab.a = at(m, 0, Vec3(-1.0, 0.05, 0.1));
  ab.b = at(m, 1, Vec3(-1.0, 0.05, 0.1));
  ab.frame_body = 0;
  ab.stiffness_N_per_m = Vec3(2e4, 5e3, 1e4);
  ab.damping_Ns_per_m = c * Vec3(50, 20, 80);
  ab.preload_N = Vec3(100, -200, 300);
  m.spring_dampers.push_back(ab);
  model::SpringDamper ac;  // measured in the axes of a third body
  ac.name = "ac";
  ac.a = at(m, 0, Vec3(-0.4, 0.5, -0.2));
  ac.b = at(m, 2, Vec3(-0.6, 0.7, -0.1));
  ac.frame_body = 1;
  ac.stiffness_N_per_m = Vec3(3e3, 8e3, 1.5e3);
  ac.damping_Ns_per_m = c * Vec3(30, 10, 40);
  ac.preload_N = Vec3(-50, 80, 20);
  m.spring_dampers.push_back(ac);

  model::MultilinearSpring stop;  // gap stopper along C's y axis, engaged from the start
  stop.name = "stop";
  stop.stroke = axis_stroke(m, 1, 2, Vec3(-1.5, 0.4, 0.0), Vec3(-1.2, 0.6, -0.2), 2, Vec3::UnitY());
  stop.stroke_m = {-1.0, -0.02, -0.01, 0.01, 0.02, 1.0};
  stop.force_N = {-3e4, -1e3, 0, 0, 1e3, 3e4};
  stop.damping_Ns_per_m = c * 200;
  m.multilinear_springs.push_back(stop);
  model::MultilinearSpring link;  // hinge-to-hinge distance spring
  link.name = "link";
  link.stroke.a = at(m, 0, Vec3(0.2, -0.3, 0.4));
  link.stroke.b = at(m, 2, Vec3(-0.8, 0.2, 0.5));
  link.stroke.measure = model::StrokeMeasure::Distance;
  link.stroke_m = {-1.0, 0.0, 1.0};
  link.force_N = {-4e3, 0.0, 6e3};
  m.multilinear_springs.push_back(link);

  if (dissipative) {
    model::WindowedDamper wd;
    wd.name = "wd";
    wd.stroke = axis_stroke(m, 0, 1, Vec3(-0.5, -0.5, 0.0), Vec3(-1.5, -0.5, 0.1), 0, Vec3(1, 1, 0));
    wd.damping_Ns_per_m = 150;
    wd.window_lo_m = -0.3;
    wd.window_hi_m = 0.3;
    m.windowed_dampers.push_back(wd);
  }

  model::Coupler cp;  // A's rear to B's front, bilinear buffers, 0.6 m bar
  cp.name = "coupler";
  cp.body_1 = 0;
  cp.body_2 = 1;
  cp.head_1_B = Vec3(-0.6, 0.1, -0.1);
  cp.head_2_B = Vec3(0.6, 0.0, -0.2);
  cp.axis_1_B = -Vec3::UnitX();
  cp.axis_2_B = Vec3::UnitX();
  cp.buffer_1 = {{-0.1, 0.0, 0.1}, {-0.1 * 2e4, 0.0, 0.1 * 6e4}};
  cp.buffer_2 = {{-0.1, 0.0, 0.1}, {-0.1 * 3e4, 0.0, 0.1 * 4e4}};
  m.couplers.push_back(cp);
  model::compile(m);
  return m;
}

struct Momenta {
  Vec3 P = Vec3::Zero(), L = Vec3::Zero();  // about the world origin
  double kinetic_J = 0;
};
Momenta momenta(const model::Model& m, const std::vector<double>& y) {
  Momenta r;
  for (const model::Body& b : m.bodies) {
    const double* q = y.data() + b.q_offset;
    const double* v = y.data() + b.v_offset;
    const Vec3 p(q[0], q[1], q[2]), vel(v[0], v[1], v[2]), w_B(v[3], v[4], v[5]);
    const Mat3 R = model::rotation_from_cardan(q[3], q[4], q[5]);
    r.P += b.mass_kg * vel;
    r.L += b.mass_kg * p.cross(vel) + R * (b.inertia_B * w_B);
    r.kinetic_J += 0.5 * b.mass_kg * vel.squaredNorm() + 0.5 * w_B.dot(b.inertia_B * w_B);
  }
  return r;
}

// Integral of a piecewise-linear law (extended with its end slopes) from 0 to s.
double law_energy(const std::vector<double>& xs, const std::vector<double>& fs, double s) {
  auto force = [&](double x) {
    size_t j = 0;
    while (j + 2 < xs.size() && x > xs[j + 1]) ++j;
    return fs[j] + (fs[j + 1] - fs[j]) * (x - xs[j]) / (xs[j + 1] - xs[j]);
  };
  std::vector<double> nodes = {0.0, s};
  for (double x : xs)
    if ((x > 0) != (x > s)) nodes.push_back(x);
  std::sort(nodes.begin(), nodes.end());
  double e = 0;
  for (size_t i = 0; i + 1 < nodes.size(); ++i) e += 0.5 * (force(nodes[i]) + force(nodes[i + 1])) * (nodes[i + 1] - nodes[i]);
  return s >= 0 ? e : -e;  // the sorted nodes ran from s up to 0
}

// Elastic energy stored in the elements at a sample (element outputs from the observer).
double elastic_energy(const model::Model& m, const test::Sample& s) {
  double e = 0;
  for (size_t k = 0; k < m.spring_dampers.size(); ++k) {
    const model::SpringDamper& sd = m.spring_dampers[k];
    // Stroke from the force (no damping here): f = P + K d.
    const Vec3 d = (s.sd_force_F[k] - sd.preload_N).cwiseQuotient(sd.stiffness_N_per_m);
    e += sd.preload_N.dot(d) + 0.5 * d.dot(sd.stiffness_N_per_m.cwiseProduct(d));
  }
  for (size_t k = 0; k < m.multilinear_springs.size(); ++k) {
    const model::MultilinearSpring& ml = m.multilinear_springs[k];
    e += law_energy(ml.stroke_m, ml.force_N, s.ml_stroke[k]);
  }
  for (size_t k = 0; k < m.couplers.size(); ++k) {
    const model::Coupler& cp = m.couplers[k];
    e += law_energy(cp.buffer_1.stroke_m, cp.buffer_1.force_N, s.couplers[k].stroke_1_m) +
         law_energy(cp.buffer_2.stroke_m, cp.buffer_2.force_N, s.couplers[k].stroke_2_m);
  }
  return e;
}

std::vector<test::Sample> run(const model::Model& m, solve::Scheme scheme, double t_end, double output_dt = 0.02) {
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.scheme = scheme;
  opt.rtol = 1e-10;
  opt.atol_position_m = 1e-12;
  opt.atol_velocity_mps = 1e-11;
  if (scheme == solve::Scheme::CentralDifference) opt.cd_step_s = 2e-6;
  solve::RunOptions ro;
  ro.t_end_s = t_end;
  ro.output_dt_s = output_dt;
  const auto res = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
  EXPECT_TRUE(res.ok) << res.failure;
  return rec.samples;
}

}  // namespace

// Before the element moment was applied, the preloaded anisotropic pair alone drifted by 3.5 % of
// the angular momentum in 2 s.
TEST(ElementBalance, IsolatedSystemConservesLinearAndAngularMomentumForEveryScheme) {
  const model::Model m = three_body_system(true);
  for (auto scheme : {solve::Scheme::Imex, solve::Scheme::Dirk, solve::Scheme::Erk, solve::Scheme::CentralDifference}) {
    const auto samples = run(m, scheme, 3.0);
    ASSERT_FALSE(samples.empty());
    const Momenta m0 = momenta(m, samples.front().y);
    double dP = 0, dL = 0, max_rel_angle = 0, max_stop = 0;
    for (const auto& s : samples) {
      const Momenta mt = momenta(m, s.y);
      dP = std::max(dP, (mt.P - m0.P).norm() / m0.P.norm());
      dL = std::max(dL, (mt.L - m0.L).norm() / m0.L.norm());
      const Mat3 Ra = model::rotation_from_cardan(s.y[3], s.y[4], s.y[5]);
      const Mat3 Rc = model::rotation_from_cardan(s.y[m.bodies[2].q_offset + 3], s.y[m.bodies[2].q_offset + 4],
                                                  s.y[m.bodies[2].q_offset + 5]);
      max_rel_angle = std::max(max_rel_angle, Eigen::AngleAxisd(Ra.transpose() * Rc).angle());
      max_stop = std::max(max_stop, std::abs(s.ml_force[0]));
    }
    std::printf("  %s: |dP|/|P| %.2e, |dL|/|L| %.2e, largest A-C relative rotation %.2f rad, stopper %.0f N\n",
                solve::scheme_name(scheme).c_str(), dP, dL, max_rel_angle, max_stop);
    EXPECT_LT(dP, 1e-6) << solve::scheme_name(scheme);
    EXPECT_LT(dL, 1e-6) << solve::scheme_name(scheme);
    EXPECT_GT(max_rel_angle, 1.0) << "the test must reach large relative rotations";
    EXPECT_GT(max_stop, 100.0) << "the stopper must engage";
  }
}

// Where nothing dissipates the element forces derive from a potential, moments included: a
// couple that is balanced but put on the wrong body would keep the momenta and break this.
TEST(ElementBalance, UndampedIsolatedSystemConservesEnergy) {
  const model::Model m = three_body_system(false);
  const auto samples = run(m, solve::Scheme::Imex, 3.0);
  ASSERT_FALSE(samples.empty());
  const double e0 = momenta(m, samples.front().y).kinetic_J + elastic_energy(m, samples.front());
  double de = 0, e_el_max = 0;
  for (const auto& s : samples) {
    const double el = elastic_energy(m, s);
    e_el_max = std::max(e_el_max, el);
    de = std::max(de, std::abs(momenta(m, s.y).kinetic_J + el - e0) / e0);
  }
  std::printf("  total energy %.3f J, largest elastic part %.3f J, largest relative drift %.2e\n", e0, e_el_max, de);
  EXPECT_GT(e_el_max, 0.05 * e0) << "the elements must store a fair share of the energy";
  EXPECT_LT(de, 1e-6);
}

// A body thrown at a gap stopper whose damping ramps in over the first engaged segment: inside it
// the law is m x'' = -k x - lambda x x' (x the penetration, lambda = c / ramp length), whose first
// integral m [v/lambda - k/lambda^2 ln(k + lambda v)] + x^2/2 = const gives the exit speed in closed
// form (Hunt & Crossley 1975, linear spring). No force jump at engagement.
TEST(ElementBalance, DampedStopperTakesTheEnergyItsLawPredicts) {
  const double mass = 100, k = 1e5, gap = 0.01, ramp = 0.05, c_full = 1.5e3, v_in = 1.0;
  const double lambda = c_full / ramp;
  model::Model m;
  m.gravity_W.setZero();
  m.bodies.push_back(test::ground_body("ground"));
  m.bodies.push_back(test::free_body("mass", mass, Vec3(1, 1, 1), Vec3(0, 0, 0.05)));
  m.bodies[1].velocity0_W = Vec3(0, 0, -v_in);
  model::MultilinearSpring e;
  e.name = "stopper";
  e.stroke = axis_stroke(m, 0, 1, Vec3(0, 0, 0.05), Vec3(0, 0, 0.05), 0, Vec3::UnitZ());
  e.stroke_m = {-gap - ramp - 1.0, -gap - ramp, -gap, 1.0};
  e.force_N = {-k * (ramp + 1.0), -k * ramp, 0.0, 0.0};
  e.damping_Ns_per_m = c_full;
  m.multilinear_springs.push_back(e);
  model::compile(m);

  // Oracle: F(v_in) = F(-v_out), F(v) = v/lambda - k/lambda^2 ln(k + lambda v), by bisection.
  auto F = [&](double v) { return v / lambda - k / (lambda * lambda) * std::log(k + lambda * v); };
  double lo = 0, hi = v_in;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (F(-mid) > F(v_in) ? hi : lo) = mid;
  }
  const double v_out_oracle = 0.5 * (lo + hi);
  const double e_lost_oracle = 0.5 * mass * (v_in * v_in - v_out_oracle * v_out_oracle);

  for (auto scheme : {solve::Scheme::Imex, solve::Scheme::CentralDifference}) {
    const auto samples = run(m, scheme, 0.2, 2e-4);
    ASSERT_FALSE(samples.empty());
    const int vz = m.bodies[1].v_offset + 2, qz = m.bodies[1].q_offset + 2;
    // No jump at engagement: the force vanishes with the penetration x, |F| <= (k + lambda v_in) x.
    double max_pen = 0, worst_force_ratio = 0;
    int engaged = 0;
    for (const auto& s : samples) {
      const double x = -gap - s.ml_stroke[0];
      max_pen = std::max(max_pen, x);
      if (x <= 0) continue;
      ++engaged;
      worst_force_ratio = std::max(worst_force_ratio, std::abs(s.ml_force[0]) / ((k + lambda * v_in) * x));
    }
    const double v_out = samples.back().y[vz];
    const double e_lost = 0.5 * mass * (v_in * v_in - v_out * v_out);
    std::printf("  %s: exit speed %.6f m/s (closed form %.6f), energy lost %.3f J (closed form %.3f J, %.1f %%), "
                "largest penetration %.2f mm\n",
                solve::scheme_name(scheme).c_str(), v_out, v_out_oracle, e_lost, e_lost_oracle,
                100 * e_lost_oracle / (0.5 * mass * v_in * v_in), 1e3 * max_pen);
    EXPECT_GT(samples.back().y[qz], 0.05) << "the mass must have rebounded";
    EXPECT_LT(max_pen, ramp) << "the closed form holds inside the ramp segment";
    EXPECT_GT(e_lost_oracle, 0.1 * 0.5 * mass * v_in * v_in) << "the damping must matter";
    EXPECT_NEAR(v_out / v_out_oracle, 1.0, 1e-4) << solve::scheme_name(scheme);
    EXPECT_GT(engaged, 20);
    EXPECT_LE(worst_force_ratio, 1.0) << "no force jump at engagement";
  }
}

// A broken spring's bearing (compression along its frame's z, bristle friction across it) between
// two spinning, sliding free bodies, measured in the axes of a third: friction takes energy out,
// but the total linear and angular momentum stay.
TEST(ElementBalance, BrokenSpringBearingConservesLinearAndAngularMomentum) {
  model::Model m;
  m.gravity_W.setZero();
  m.bodies.push_back(test::free_body("A", 100, Vec3(10, 20, 25), Vec3(0, 0, 0)));
  m.bodies.push_back(test::free_body("B", 60, Vec3(4, 9, 11), Vec3(0.3, 0.1, 0.5)));
  m.bodies.push_back(test::free_body("C", 30, Vec3(2, 3, 4), Vec3(-1.0, 0.8, -0.3)));
  m.bodies[0].angular_velocity0_B = Vec3(0.4, -0.7, 1.1);
  m.bodies[1].velocity0_W = Vec3(1.5, -0.8, 0.0);
  m.bodies[1].angular_velocity0_B = Vec3(-1.2, 0.5, 0.3);
  m.bodies[2].angular_velocity0_B = Vec3(0.6, 1.5, -0.8);
  model::SpringDamper s;
  s.name = "clip";
  s.a = at(m, 0, Vec3(0.2, 0.1, 0.3));
  s.b = at(m, 1, Vec3(0.2, 0.1, 0.3));
  s.frame_body = 2;
  s.stiffness_N_per_m = Vec3(1e4, 1e4, 2e4);
  s.damping_Ns_per_m = Vec3(0, 0, 30);
  s.preload_N = Vec3(0, 50, -300);  // past its 10 N lateral strength: broken from the start
  s.strength_N = Vec3(0, 10, 0);
  s.broken = model::SpringDamper::Broken::Bearing;
  s.bearing_friction.mu = 0.4;
  s.bearing_friction.stiffness = 1e5;
  s.bearing_friction.damping = 1e3;
  m.spring_dampers.push_back(s);
  model::compile(m);
  const auto samples = run(m, solve::Scheme::Imex, 2.0, 0.01);
  ASSERT_FALSE(samples.empty());
  const Momenta m0 = momenta(m, samples.front().y);
  double dP = 0, dL = 0, friction = 0;
  for (const auto& smp : samples) {
    const Momenta mt = momenta(m, smp.y);
    dP = std::max(dP, (mt.P - m0.P).norm() / m0.P.norm());
    dL = std::max(dL, (mt.L - m0.L).norm() / m0.L.norm());
    friction = std::max(friction, smp.sd_force_F[0].head<2>().norm());
  }
  std::printf("  bearing: |dP|/|P| %.2e, |dL|/|L| %.2e, largest friction %.1f N, kinetic energy %.1f -> %.1f J\n", dP,
              dL, friction, m0.kinetic_J, momenta(m, samples.back().y).kinetic_J);
  EXPECT_LT(dP, 1e-6);
  EXPECT_LT(dL, 1e-6);
  EXPECT_GT(friction, 10.0) << "the bearing must slide with friction";
  EXPECT_LT(momenta(m, samples.back().y).kinetic_J, m0.kinetic_J) << "friction dissipates";
}
