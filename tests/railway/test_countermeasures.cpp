// Countermeasures (issue 16), on the geometry of the bundled device cases: each device, pushed
// quasi-statically against what it acts on, stops at the lateral offset its geometry gives (an
// independent bisection on the exact signed distance) within the penalty penetration, its force
// balancing the push; on the derailing input, no device lets the car go farther than none; a
// rail whose fasteners break under a wheel's lateral load rolls over unless the overturning
// prevention device holds it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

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
  const model::Workspace& ws = rec.at_last_sample();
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

namespace {

struct RailPush {
  int breaks = 0;           // clip-break events
  int clips_broken_twice = 0;
  double max_roll_rad = 0;  // largest roll of the rail from its reference (cant) angle
  double final_speed_mps = 0;
  Vec3 residual_N = Vec3::Zero();  // push + wheel load + element forces on the rail at the end
};

// One rail piece of the case (car1.rail1.left) on its own fasteners and brackets, as the builder
// made them, the section held still: the wheel's load Q at the crown (the rail's frame origin;
// the fasteners' preloads carry it with the rail's weight) and a lateral push Y outwards, both as
// a uniform field on the rail's mass so they act at the crown, from t = 0.
RailPush push_rail(const io::Case& c, double y_over_q, double t_end_s) {
  const model::Model& car = c.model;
  const int rail = car.body_index("car1.rail1.left"), section = car.body_index("car1.section");
  model::Model m;
  m.bodies.push_back(test::ground_body("section"));
  m.bodies[0].position0_W = car.bodies[section].position0_W;
  m.bodies.push_back(car.bodies[rail]);
  m.bodies[1].visual = {};
  auto remap = [&](int b) { return b == section ? 0 : 1; };
  double load_N = 0;
  for (model::SpringDamper e : car.spring_dampers) {
    if (e.a.body != rail && e.b.body != rail) continue;
    e.a.body = remap(e.a.body);
    e.b.body = remap(e.b.body);
    e.frame_body = remap(e.frame_body);
    load_N -= e.preload_N.z();
    m.spring_dampers.push_back(e);
  }
  for (model::MultilinearSpring e : car.multilinear_springs) {
    if (e.stroke.a.body != rail && e.stroke.b.body != rail) continue;
    e.stroke.a.body = remap(e.stroke.a.body);
    e.stroke.b.body = remap(e.stroke.b.body);
    e.stroke.frame_body = remap(e.stroke.frame_body);
    m.multilinear_springs.push_back(e);
  }
  const double mass = m.bodies[1].mass_kg;
  const double q_N = load_N - mass * 9.80665;  // the wheel load the preloads were made for
  m.gravity_W = Vec3(0, y_over_q * q_N / mass, -load_N / mass);
  model::compile(m);
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.rtol = 1e-6;
  opt.max_step_s = 1e-3;
  solve::RunOptions ro;
  ro.t_end_s = t_end_s;
  ro.output_dt_s = 1e-3;
  const solve::RunResult r = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
  EXPECT_TRUE(r.ok) << r.failure;
  RailPush out;
  std::map<std::string, int> broken;
  for (const auto& e : r.events)
    if (e.what.rfind("breaks", 0) == 0) {
      ++out.breaks;
      out.clips_broken_twice += ++broken[e.element] > 1;
    }
  const double roll0 = m.bodies[1].angles0.x();
  for (const auto& s : rec.samples) out.max_roll_rad = std::max(out.max_roll_rad, std::abs(s.y[3] - roll0));
  const auto& y = rec.samples.back().y;
  out.final_speed_mps = Vec3(y[m.bodies[1].v_offset], y[m.bodies[1].v_offset + 1], y[m.bodies[1].v_offset + 2]).norm();
  // Statics at the end: the forces of every element on the rail balance the push and the load.
  const model::Workspace& ws = rec.at_last_sample();
  out.residual_N = ws.force_W[1] + mass * m.gravity_W;
  return out;
}

}  // namespace

// The L-shaped guide and a climbing flange load the rail head sideways. A lateral wheel force
// of 0.8 Q at the crown exceeds what the rail's own weight and the wheel load can hold against
// tipping about the field edge of its foot (Y h > (Q + W) b/2 from about 0.42 Q here), so once
// its clips break, the rail rolls over; with the overturning prevention brackets (gap 2 mm at the
// web, 0.09 m above the foot) it stops within (gap + bracket deflection) / 0.09 m of roll and
// comes to rest with its forces balancing the push.
TEST(Countermeasures, RailOnBrokenFastenersRollsUnlessTheOverturningDeviceHoldsIt) {
  const std::vector<std::string> weak = {"track.fastener_strength_N=[0, 12000, 20000]"};
  std::vector<std::string> held = weak;
  held.push_back("track.overturning_device.count=2");
  const RailPush loose = push_rail(io::load_case(device_case("none"), weak), 0.8, 0.15);
  const RailPush braced = push_rail(io::load_case(device_case("none"), held), 0.8, 0.5);
  std::printf("  without the device: %d clips broke, largest roll %.3f rad\n", loose.breaks, loose.max_roll_rad);
  std::printf("  with the device:    %d clips broke, largest roll %.4f rad, at rest (%.1e m/s), force residual %.2f N\n",
              braced.breaks, braced.max_roll_rad, braced.final_speed_mps, braced.residual_N.norm());
  EXPECT_GT(loose.breaks, 0) << "the push breaks clips";
  EXPECT_EQ(loose.clips_broken_twice, 0) << "a clip breaks once";
  EXPECT_GT(loose.max_roll_rad, 0.2) << "the rail then rolls over";
  EXPECT_GT(braced.breaks, 0);
  EXPECT_EQ(braced.clips_broken_twice, 0);
  EXPECT_LT(braced.max_roll_rad, 0.06) << "the brackets keep it upright: (2 mm gap + ~1 mm) / 0.09 m, with overshoot";
  EXPECT_LT(braced.final_speed_mps, 1e-3);
  EXPECT_LT(braced.residual_N.norm(), 1e-3 * 0.8 * 64e3) << "element forces balance the push and the load";
}

// The two L-guide cases on fasteners that can break: every clip of the car is breakable (48: 4
// pieces x 2 rails x 3 fasteners x 2 foot edges) with a bearing, every rail piece has its slab
// pair, and only the second has the brackets (2 per piece).
TEST(Countermeasures, FastenerCasesBuildBreakableClipsAndTheDevice) {
  for (const char* name : {"l_guide_breakable_fasteners", "l_guide_overturning_device"}) {
    const io::Case c = io::load_case(device_case(name));
    int clips = 0, brackets = 0, rail_slab = 0;
    for (const auto& e : c.model.spring_dampers)
      clips += e.breakable() && e.broken == model::SpringDamper::Broken::Bearing && e.z_offset >= 0;
    for (const auto& e : c.model.multilinear_springs) brackets += e.name.find(".overturning_device") != std::string::npos;
    for (const auto& p : c.model.part_contacts) rail_slab += p.name.find("rail") == 5 && p.name.find("/car1.slab") != std::string::npos;
    EXPECT_EQ(clips, 48) << name;
    EXPECT_EQ(rail_slab, 8) << name;
    EXPECT_EQ(brackets, std::string(name) == "l_guide_overturning_device" ? 16 : 0) << name;
  }
}
