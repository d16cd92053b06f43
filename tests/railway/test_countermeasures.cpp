// Countermeasures (issue 16), on the geometry of the bundled device cases: each device, pushed
// quasi-statically against what it acts on, stops at the lateral offset its geometry gives (an
// independent bisection on the exact signed distance) within the penalty penetration, its force
// balancing the push; and on the derailing input, no device lets the car go farther than none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "quakerail/io/case_file.hpp"
#include "quakerail/io/post_derailment.hpp"
#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

std::string device_case(const std::string& name) {
  return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/countermeasures/" + name + ".yaml";
}

const model::PartContact& find_pair(const model::Model& m, const std::string& name) {
  for (const auto& c : m.part_contacts)
    if (c.name == name) return c;
  throw std::runtime_error("no part pair " + name);
}

struct Push {
  double geometric_m = 0;  // lateral offset (along -Y) at which the parts first touch (bisection)
  double stopped_m = 0;    // where the pushed body came to rest
  double force_y_N = 0;    // contact force on it along Y
  double penetration_m = 0;
};

// The vehicle body of pair `c` (at its reference pose, lowered by `drop`) pushed along -Y with
// `push_N` against the track part, held still in the track body's reference pose. Rotations are
// locked (the rest of the car holds it upright), gravity is off: the push alone meets the device.
Push push_sideways(const model::Model& car, const model::PartContact& c, double drop, double push_N) {
  model::Workspace ref(car);
  const std::vector<double> y_ref = model::reference_state(car);
  model::compute_kinematics(car, model::Modes{}, 0.0, y_ref.data(), ref);
  const Mat3 R_T = ref.R_WB[c.track.body] * c.track.R_B;
  const Vec3 p_T = ref.p_W[c.track.body] + ref.R_WB[c.track.body] * c.track.p_B;
  const Mat3 R_B = ref.R_WB[c.vehicle.body];
  const Vec3 p_B0 = ref.p_W[c.vehicle.body] - Vec3(0, 0, drop);
  // Pose of the vehicle part in the track part for the body moved by s along -Y.
  auto pose = [&](double s) {
    const Vec3 p_B = p_B0 - Vec3(0, s, 0);
    return contact::Pose{R_T.transpose() * R_B * c.vehicle.R_B, R_T.transpose() * (p_B + R_B * c.vehicle.p_B - p_T)};
  };
  auto clearance = [&](double s) { return contact::part_clearance(*c.vehicle_part, *c.track_part, pose(s)); };
  Push out;
  double lo = -0.05, hi = lo;
  EXPECT_GT(clearance(lo), 0.0) << c.name << ": the parts must be apart at the start";
  while (clearance(hi) > 0 && hi < 1.0) hi += 0.01;
  EXPECT_LT(clearance(hi), 0.0) << c.name << ": the parts never meet";
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (clearance(mid) > 0 ? lo : hi) = mid;
  }
  out.geometric_m = 0.5 * (lo + hi);

  const double mass = car.bodies[c.vehicle.body].mass_kg;
  model::Model m;
  m.gravity_W = Vec3(0, -push_N / mass, 0);
  m.bodies.push_back(test::ground_body("track"));
  const double start = out.geometric_m - 2e-3;
  m.bodies.push_back(test::free_body("pushed", mass, Vec3(1e9, 1e9, 1e9), p_B0 - Vec3(0, start, 0)));
  m.bodies[1].angles0 = Vec3::Zero();
  EXPECT_LT((R_B - Mat3::Identity()).norm(), 1e-12) << "the reference pose of the pushed body has no rotation";
  model::PartContact pc = c;
  pc.vehicle.body = 1;
  pc.track = {0, R_T, p_T};
  m.part_contacts = {pc};
  model::compile(m);
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.rtol = 1e-6;
  opt.max_step_s = 1e-3;
  solve::RunOptions ro;
  ro.t_end_s = 1.0;
  ro.output_dt_s = 0.05;
  const solve::RunResult r = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
  EXPECT_TRUE(r.ok) << r.failure;
  const auto& y = rec.samples.back().y;
  model::Workspace ws(m);
  std::vector<double> yd(m.n_state());
  model::rhs(m, model::Modes{}, model::Part::All, ro.t_end_s, y.data(), yd.data(), ws);
  out.stopped_m = p_B0.y() - y[m.bodies[1].q_offset + 1];
  out.force_y_N = (R_T * ws.pc_result[0].wrench.force).y();
  out.penetration_m = ws.pc_result[0].penetration;
  EXPECT_LT(std::abs(y[m.bodies[1].v_offset + 1]), 1e-3) << c.name << ": at rest";
  return out;
}

}  // namespace

TEST(Countermeasures, EachDeviceStopsAPushedWheelsetWhereItsGeometrySays) {
  struct Device {
    const char* file;
    const char* pair;
    double drop_m;  // how far the body has fallen (0: running on the rails)
    const char* what;
  };
  // Derailed: the wheels fallen to the slab, the axle 0.176 m lower (tests/railway/
  // test_part_contact_railway.cpp, the car dropped beside its rails).
  const std::vector<Device> devices = {
      {"guard", "car1.wheelset1.left.wheel/car1.guard_left", 0.0, "the guard holds the left wheel's back face"},
      {"l_guide", "car1.wheelset1.l_guide/car1.rail1.left", 0.176, "the guide catches the left rail's head"},
      {"stopper", "car1.bogie1.stopper_front/car1.rail1.right", 0.176, "the stopper meets the right rail's gauge side"},
  };
  const double push = 30e3;
  for (const Device& d : devices) {
    const io::Case c = io::load_case(device_case(d.file));
    const Push p = push_sideways(c.model, find_pair(c.model, d.pair), d.drop_m, push);
    std::printf("  %-8s %s: touches after %.1f mm, stops after %.2f mm (penetration %.3f mm), force %.0f N (push %.0f N)\n",
                d.file, d.what, 1e3 * p.geometric_m, 1e3 * p.stopped_m, 1e3 * p.penetration_m, p.force_y_N, push);
    EXPECT_NEAR(p.force_y_N, push, 1e-3 * push) << d.file << ": the device carries the push";
    EXPECT_GT(p.stopped_m, p.geometric_m - 1e-6) << d.file << ": it reached the device";
    // The penetration is along the face normal; the rail's faces lean (1:40 cant, head flanks),
    // so the lateral overtravel may exceed it by the secant of that angle.
    EXPECT_LT(p.stopped_m - p.geometric_m, 1.5 * p.penetration_m + 1e-5) << d.file << ": and stopped within the penetration";
    EXPECT_LT(p.penetration_m, 2e-3) << d.file << ": penetration within the stated 2 mm";
  }
}

TEST(Countermeasures, NoDeviceLetsTheDerailedCarGoFartherThanNone) {
  // The derailing input of the device cases over its first 1.5 s (three of the five periods;
  // without a device the wheelsets are farthest off at 1.08 s).
  std::vector<std::pair<std::string, double>> deviation;
  for (const char* d : {"none", "guard", "l_guide", "stopper"}) {
    const io::Case c = io::load_case(device_case(d), {"time.end_s=1.5"});
    io::PostDerailmentObserver post(c.model, c.case_parts, "");
    std::vector<double> y = model::reference_state(c.model);
    ASSERT_TRUE(solve::solve_static_equilibrium(c.model, 0.0, y).converged);
    const solve::RunResult r = solve::simulate(c.model, c.solver, c.run, y, &post);
    ASSERT_TRUE(r.ok) << d << ": " << r.failure;
    const nlohmann::json j = post.summary(r).at(0);
    const double dev = j["derailed"].get<bool>() ? j["max_lateral_deviation_m"].get<double>() : 0.0;
    std::printf("  %-8s derailed %d, max_lateral_deviation_m %.3f\n", d, j["derailed"].get<bool>() ? 1 : 0, dev);
    deviation.emplace_back(d, dev);
  }
  const double none = deviation[0].second;
  EXPECT_GT(none, 0.2) << "the input throws the car sideways";
  for (size_t i = 1; i < deviation.size(); ++i)
    EXPECT_LT(deviation[i].second, none) << deviation[i].first << " keeps the car closer than no device";
  // The geometry's order: guard (60 mm flangeway) < L-guide (0.11 m to the head) < stopper (0.17 m).
  EXPECT_LT(deviation[1].second, deviation[2].second);
  EXPECT_LT(deviation[2].second, deviation[3].second);
}
