// Part contact in the multibody model against independent oracles: statics of a resting box,
// Coulomb's stick/slide threshold and sliding acceleration on an incline, the tipping of a block on
// a base accelerated sideways, restitution and penetration of an impact (1-DOF reference
// integration of the same law), and the conservation laws of an isolated pair of bodies.
#include <gtest/gtest.h>

#include <cmath>

#include "quakerail/model/rotation.hpp"
#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

constexpr double g = 9.80665;

// A box (vehicle part on body 1) over a slab-like prism on body 0 (top face z = 0).
struct BoxOnBase {
  model::Model m;
  std::shared_ptr<const contact::VehiclePart> box;
  std::shared_ptr<const contact::TrackPart> base;
};

BoxOnBase box_on_base(const Vec3& half, double mass, double spacing, const contact::PartLaw& law, int motion = -1) {
  BoxOnBase s;
  s.m.bodies.push_back(test::ground_body("base", motion));
  const Vec3 I = mass / 3.0 * Vec3(half.y() * half.y() + half.z() * half.z(), half.x() * half.x() + half.z() * half.z(),
                                   half.x() * half.x() + half.y() * half.y());
  s.m.bodies.push_back(test::free_body("block", mass, I, Vec3(0, 0, half.z())));
  s.box = std::make_shared<const contact::VehiclePart>(contact::box_part("block", "steel", Vec3::Zero(), half, spacing));
  contact::TrackPartSpec spec;
  spec.name = "base";
  spec.section = contact::rectangle_section(-5, 5, -0.5, 0);
  spec.from_m = -5;
  spec.to_m = 5;
  s.base = contact::compile_track_part(spec);
  model::PartContact c;
  c.name = "block/base";
  c.vehicle = {1, Mat3::Identity(), Vec3::Zero()};
  c.track = {0, Mat3::Identity(), Vec3::Zero()};
  c.vehicle_part = s.box;
  c.track_part = s.base;
  c.law = law;
  s.m.part_contacts.push_back(c);
  return s;
}

solve::RunResult run(const model::Model& m, double t_end, test::RecordingObserver& rec, double dt = 0.01,
                     double rtol = 1e-6) {
  solve::SolverOptions opt;
  opt.rtol = rtol;
  opt.atol_position_m = 1e-9;
  opt.atol_velocity_mps = 1e-7;
  solve::RunOptions ro;
  ro.t_end_s = t_end;
  ro.output_dt_s = dt;
  return solve::simulate(m, opt, ro, model::reference_state(m), &rec);
}

// Normal force of each sample point at a state (static: no approach rate).
std::vector<double> point_loads(const BoxOnBase& s, const std::vector<double>& y) {
  const model::Body& b = s.m.bodies[1];
  const double* q = y.data() + b.q_offset;
  const Mat3 R = model::rotation_from_cardan(q[3], q[4], q[5]);
  const Vec3 p(q[0], q[1], q[2]);
  std::vector<double> f(s.box->points.size(), 0.0);
  for (size_t i = 0; i < f.size(); ++i) {
    const contact::PartDistance d = contact::track_part_distance(*s.base, R * s.box->points[i] + p);
    const double facing = -(R * s.box->normal[i]).dot(d.normal);
    if (d.distance < 0 && facing > 0) f[i] = contact::part_point_force(s.m.part_contacts[0].law, s.box->area[i] * facing, -d.distance, 0);
  }
  return f;
}

}  // namespace

TEST(PartContactStatics, RestingBoxCarriesItsWeightEquallyOnItsCorners) {
  contact::PartLaw law;
  const Vec3 half(0.5, 0.3, 0.2);
  const double mass = 500;
  BoxOnBase s = box_on_base(half, mass, 0.1, law);
  s.m.gravity_W = Vec3(0, 0, -g);
  // Start at the static penetration of a uniformly loaded bottom face (area 0.6 m^2).
  const double delta = mass * g / (law.modulus_N_per_m3 * 0.6);
  s.m.bodies[1].position0_W.z() = half.z() - 0.5 * delta;
  model::compile(s.m);
  test::RecordingObserver rec(s.m);
  const solve::RunResult r = run(s.m, 0.5, rec);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto& y = rec.samples.back().y;
  const std::vector<double> f = point_loads(s, y);
  double total = 0;
  for (double x : f) total += x;
  EXPECT_NEAR(total, mass * g, 1e-6 * mass * g) << "support forces sum to the weight";
  EXPECT_NEAR(y[s.m.bodies[1].q_offset + 2], half.z() - delta, 1e-3 * delta) << "at the static penetration W / (k A)";
  // The four bottom corners carry equal loads (the box is centred).
  std::vector<double> corners;
  for (size_t i = 0; i < f.size(); ++i) {
    const Vec3& p = s.box->points[i];
    if (s.box->normal[i].z() < -0.5 && std::abs(std::abs(p.x()) - half.x()) < 1e-12 && std::abs(std::abs(p.y()) - half.y()) < 1e-12)
      corners.push_back(f[i]);
  }
  ASSERT_EQ(corners.size(), 4u);
  for (double c : corners) EXPECT_NEAR(c, corners[0], 1e-6 * corners[0]);
  EXPECT_GT(corners[0], 0.0);
}

TEST(PartContactFriction, BoxOnAnInclineSticksBelowMuAndSlidesAtTheCoulombRateAbove) {
  contact::PartLaw law;
  law.friction.mu = 0.5;  // steel on concrete (assumed, docs/reference_data.md)
  const Vec3 half(0.3, 0.3, 0.1);
  const double mass = 200;
  for (double theta : {std::atan(0.5) - 0.05, std::atan(0.5) + 0.1}) {
    BoxOnBase s = box_on_base(half, mass, 0.1, law);
    // The incline: gravity tilted by theta in the Y-Z plane of the base.
    s.m.gravity_W = Vec3(0, -g * std::sin(theta), -g * std::cos(theta));
    s.m.bodies[1].position0_W.z() = half.z() - mass * g * std::cos(theta) / (law.modulus_N_per_m3 * 0.36);
    model::compile(s.m);
    test::RecordingObserver rec(s.m);
    const solve::RunResult r = run(s.m, 1.5, rec, 0.05);
    ASSERT_TRUE(r.ok) << r.failure;
    const int iy = s.m.bodies[1].q_offset + 1;
    auto y_at = [&](double t) {
      for (const auto& smp : rec.samples)
        if (std::abs(smp.t - t) < 1e-9) return smp.y[iy];
      return 1e9;
    };
    if (std::tan(theta) < law.friction.mu) {
      // True stick: after the bristle has taken the load, nothing creeps.
      EXPECT_LT(std::abs(y_at(1.5) - y_at(0.5)), 1e-7) << "sticks below tan(theta) = mu";
      EXPECT_LT(std::abs(y_at(1.5)), 1e-4);
    } else {
      const double a = g * (std::sin(theta) - law.friction.mu * std::cos(theta));
      // Constant acceleration: second difference of y over 0.5 s steps.
      const double measured = (y_at(1.5) - 2 * y_at(1.0) + y_at(0.5)) / 0.25;
      EXPECT_NEAR(-measured, a, 2e-3 * a) << "slides at g (sin theta - mu cos theta)";
    }
  }
}

TEST(PartContactStatics, BlockOnABaseAcceleratedSidewaysTipsAtTheAccelerationItsGeometryPredicts) {
  // A block 0.4 m wide (Y) and 1.2 m tall: rigid-block statics tip it at a/g = b/h = 1/3; the
  // foundation lifts its heel first, at a/g = (e/h) with e the kern of the point distribution.
  contact::PartLaw law;
  law.friction.mu = 0.9;  // no sliding before tipping
  const Vec3 half(0.2, 0.2, 0.6);
  const double mass = 300;
  auto max_roll = [&](double a_peak) {
    // Base: a quarter-period ramp of a 0.2 Hz sine to a_peak, then back (quasi-static).
    model::Motion mo;
    const double f = 0.2, w = 2 * kPi * f;
    mo.sines.push_back({1, a_peak / (w * w), f, 0.5, 0.0, model::SineMotion::Start::CoMoving});
    BoxOnBase s = box_on_base(half, mass, 0.05, law, 0);
    s.m.motions.push_back(mo);
    s.m.gravity_W = Vec3(0, 0, -g);
    s.m.bodies[1].position0_W.z() = half.z() - mass * g / (law.modulus_N_per_m3 * 0.16);
    model::compile(s.m);
    test::RecordingObserver rec(s.m);
    const solve::RunResult r = run(s.m, 2.5, rec, 0.02);
    EXPECT_TRUE(r.ok) << r.failure;
    double roll = 0;
    for (const auto& smp : rec.samples) roll = std::max(roll, std::abs(smp.y[s.m.bodies[1].q_offset + 3]));
    return roll;
  };
  const double a_tip = g * 0.4 / 1.2;
  EXPECT_LT(max_roll(0.9 * a_tip), 0.01) << "stays upright below b/h";
  EXPECT_GT(max_roll(1.1 * a_tip), 0.3) << "overturns above b/h";
}

TEST(PartContactImpact, BodyThrownAtAWallReboundsWithTheRestitutionOfItsDampingAndBoundedPenetration) {
  contact::PartLaw law;
  law.damping_time_s = 2e-4;
  law.friction.mu = 0.0;
  const Vec3 half(0.5, 0.25, 0.5);  // its -Y face, 1 m x 1 m, hits the wall face y = -1 m
  const double mass = 1000, v_in = 1.0;
  BoxOnBase s = box_on_base(half, mass, 0.1, law);
  s.m.gravity_W = Vec3::Zero();
  contact::TrackPartSpec wall;
  wall.name = "parapet";
  wall.section = contact::rectangle_section(-1.3, -1.0, -1.0, 2.0);
  wall.from_m = -5;
  wall.to_m = 5;
  s.m.part_contacts[0].track_part = contact::compile_track_part(wall);
  s.m.bodies[1].position0_W = Vec3(0, -1.0 + half.y() + 0.05, 0.5);
  s.m.bodies[1].velocity0_W = Vec3(0, -v_in, 0);
  model::compile(s.m);
  test::RecordingObserver rec(s.m);
  const solve::RunResult r = run(s.m, 0.2, rec, 1e-4, 1e-8);
  ASSERT_TRUE(r.ok) << r.failure;
  const int iy = s.m.bodies[1].q_offset + 1, ivy = s.m.bodies[1].v_offset + 1;
  double depth = 0;
  for (const auto& smp : rec.samples) depth = std::max(depth, -1.0 - (smp.y[iy] - half.y()));
  const double v_out = rec.samples.back().y[ivy];

  // Oracle: the same law on one degree of freedom (the face's 11 x 6 grid adds up to K = k * 1 m^2),
  // integrated by RK4 at 1e-7 s.
  const double K = law.modulus_N_per_m3 * 1.0;
  double x = 0, v = v_in, x_max = 0;  // penetration and its rate
  auto acc = [&](double xx, double vv) {
    if (xx <= 0) return 0.0;
    return -contact::part_point_force(law, 1.0, xx, vv) / mass;
  };
  const double h = 1e-7;
  for (int i = 0; i < 2000000 && (x > 0 || v > 0); ++i) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    x_max = std::max(x_max, x);
  }
  const double e = -v / v_in;
  EXPECT_GT(e, 0.3);
  EXPECT_LT(e, 0.95);
  EXPECT_NEAR(v_out / v_in, e, 2e-3) << "restitution of the 1-DOF law";
  EXPECT_NEAR(depth, x_max, 2e-3 * x_max) << "largest penetration";
  EXPECT_LT(depth, v_in * std::sqrt(mass / K) * 1.001) << "never deeper than the undamped bound v sqrt(m/K)";
}

TEST(PartContactConservation, IsolatedPairConservesMomentumAndAngularMomentumWithFriction) {
  // Two free bodies in zero gravity: a slab (track part) and a spinning box thrown at it obliquely.
  contact::PartLaw law;
  law.friction.mu = 0.4;
  const Vec3 half(0.3, 0.2, 0.25);
  BoxOnBase s = box_on_base(half, 150, 0.05, law);
  model::Body slab = test::free_body("slab", 800, Vec3(300, 400, 600), Vec3(0.1, 0, -0.25));
  s.m.bodies[0] = slab;
  contact::TrackPartSpec spec;
  spec.name = "slab";
  spec.section = contact::rectangle_section(-1.0, 1.0, -0.25, 0.25);
  spec.from_m = -1.0;
  spec.to_m = 1.0;
  s.m.part_contacts[0].track_part = contact::compile_track_part(spec);
  s.m.part_contacts[0].track.p_B = Vec3::Zero();
  s.m.bodies[1].position0_W = Vec3(0, 0, 0.3);
  s.m.bodies[1].velocity0_W = Vec3(0.8, 0.3, -1.0);
  s.m.bodies[1].angular_velocity0_B = Vec3(1.0, -2.0, 3.0);
  s.m.bodies[1].angles0 = Vec3(0.1, 0.05, 0.0);
  s.m.gravity_W = Vec3::Zero();
  model::compile(s.m);
  test::RecordingObserver rec(s.m);
  const solve::RunResult r = run(s.m, 0.4, rec, 0.01, 1e-9);
  ASSERT_TRUE(r.ok) << r.failure;
  auto momenta = [&](const std::vector<double>& y, Vec3& P, Vec3& L) {
    P.setZero();
    L.setZero();
    for (const model::Body& b : s.m.bodies) {
      const double* q = y.data() + b.q_offset;
      const double* v = y.data() + b.v_offset;
      const Mat3 R = model::rotation_from_cardan(q[3], q[4], q[5]);
      const Vec3 p(q[0], q[1], q[2]), vel(v[0], v[1], v[2]), w(v[3], v[4], v[5]);
      P += b.mass_kg * vel;
      L += p.cross(b.mass_kg * vel) + R * (b.inertia_B * w);
    }
  };
  Vec3 P0, L0, P1, L1;
  momenta(rec.samples.front().y, P0, L0);
  double peak = 0;
  for (const auto& smp : rec.samples) {
    model::Workspace ws(s.m);
    std::vector<double> yd(s.m.n_state());
    model::Modes modes;
    model::rhs(s.m, modes, model::Part::All, smp.t, smp.y.data(), yd.data(), ws);
    peak = std::max(peak, ws.pc_result[0].normal_force);
  }
  EXPECT_GT(peak, 1e3) << "the bodies collided";
  momenta(rec.samples.back().y, P1, L1);
  EXPECT_LT((P1 - P0).norm(), 1e-9 * P0.norm());
  EXPECT_LT((L1 - L0).norm(), 1e-7 * L0.norm());
}

TEST(PartContactInput, PartsThatOverlapAtTheReferencePoseAreRefused) {
  contact::PartLaw law;
  BoxOnBase s = box_on_base(Vec3(0.3, 0.3, 0.1), 100, 0.1, law);
  s.m.bodies[1].position0_W.z() = 0.1 - 0.02;  // 20 mm into the base
  try {
    model::compile(s.m);
    FAIL() << "an overlap of 20 mm was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'block' and 'base' (pair 'block/base') overlap by 20.0"), std::string::npos) << what;
    EXPECT_NE(what.find("move one of them"), std::string::npos) << what;
  }
}
