// Part contact on the real cross-section: a derailed wheel pushed sideways is stopped by the side
// of the rail head (force balance, position within the penalty penetration), and the flagship
// single car stays on the structure after it derails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "quakerail/io/case_file.hpp"
#include "quakerail/railway/part_setup.hpp"
#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

std::string base_case() { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/single_car_sine_0p5Hz_520mm.yaml"; }

}  // namespace

TEST(PartContactRailway, DerailedWheelPushedSidewaysIsStoppedByTheSideOfTheRailHead) {
  // The left wheel (S1002, 0.43 m) fallen inside its rail: its bottom 0.1 m below the rail top, a
  // lateral push of 20 kN towards the rail (+Y). Its front face (the field side, +Y) must come to
  // rest against the gauge side of the head, carrying the push.
  const railway::TrackParameters track;
  railway::ContactParameters cp;
  const auto setup = railway::build_contact_setup(cp, track, 0.43);
  railway::VehicleParameters vehicle;
  const auto parts = railway::build_part_setup({}, {}, *setup, track, vehicle);
  const auto& wheel = parts->wheel[0];
  const auto& rail = parts->rail[0];
  // The wheel's outermost face point and the head's gauge side, in the rail frame (track axes).
  double face_y = -1e9;
  for (size_t i = 0; i < wheel->points.size(); ++i) face_y = std::max(face_y, wheel->points[i].y());
  double gauge_side = 1e9;  // innermost head point between 20 and 45 mm below the top
  for (const Vec2& v : rail->spec.section.vertices)
    if (v.y() < -0.020 && v.y() > -0.045) gauge_side = std::min(gauge_side, v.x());
  const double push = 20e3, mass = 950;

  model::Model m;
  m.gravity_W = Vec3(0, push / mass, 0);  // the push, as a uniform field along +Y
  m.bodies.push_back(test::ground_body("rail"));
  const double wheel_z = -0.1 + 0.43;     // wheel frame (axle) height in the rail frame
  // Held by its axle and the other wheel, a derailed wheel does not tumble: rotary inertia of a
  // whole train's worth keeps it upright here, so the test sees the push and the rail alone.
  m.bodies.push_back(test::free_body("wheel", mass, Vec3(1e9, 1e9, 1e9), Vec3(0, gauge_side - face_y - 0.002, wheel_z)));
  model::PartContact c;
  c.name = "wheel/rail";
  c.vehicle = {1, Mat3::Identity(), Vec3::Zero()};
  c.track = {0, Mat3::Identity(), Vec3::Zero()};
  c.vehicle_part = wheel;
  c.track_part = rail;
  c.law = parts->steel_steel;
  m.part_contacts.push_back(c);
  model::compile(m);
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.rtol = 1e-6;
  opt.max_step_s = 1e-3;  // a free body in empty space would otherwise step past the 72 mm head
  solve::RunOptions ro;
  ro.t_end_s = 0.6;
  ro.output_dt_s = 0.05;
  const solve::RunResult r = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto& y = rec.samples.back().y;
  const model::Workspace& ws = rec.at_last_sample();
  const contact::PartPairResult& res = ws.pc_result[0];
  const double wheel_y = y[m.bodies[1].q_offset + 1];
  const double overlap = wheel_y + face_y - gauge_side;  // > 0: the face is past the gauge side
  std::printf("  wheel face at the rail: overlap %.3f mm, contact force Fy %.1f N (push %.0f N), %d points, "
              "penetration %.3f mm\n", 1e3 * overlap, res.wrench.force.y(), push, res.points_in_contact, 1e3 * res.penetration);
  EXPECT_NEAR(-res.wrench.force.y(), push, 1e-3 * push) << "the rail carries the push";
  EXPECT_LT(std::abs(res.wrench.force.z()), 0.05 * push) << "against the side of the head, not its top";
  EXPECT_GT(overlap, -1e-3) << "it reached the head";
  EXPECT_LT(res.penetration, 2e-3) << "and stopped there, within the stated 2 mm penetration";
  EXPECT_LT(std::abs(y[m.bodies[1].v_offset + 1]), 1e-3) << "at rest";
}

TEST(PartContactRailway, FlagshipCarStaysOnTheStructureAfterItDerails) {
  const io::Case c = io::load_case(base_case());
  const model::Model& m = c.model;
  // The lowest CG of any vehicle body relative to the section, at every output sample.
  struct Lowest : solve::Observer {
    const model::Model& m;
    model::Workspace ws;
    int section;
    double z = 1e9;
    std::string body;
    Lowest(const model::Model& model) : m(model), ws(model), section(model.body_index("car1.section")) {}
    void sample(double t, const double* y, const model::Modes& modes) override {
      model::compute_kinematics(m, modes, t, y, ws);
      for (size_t b = 0; b < m.bodies.size(); ++b) {
        if (m.bodies[b].kind == model::BodyKind::Prescribed || m.bodies[b].name.find(".rail") != std::string::npos) continue;
        const double zb = (ws.R_WB[section].transpose() * (ws.p_W[b] - ws.p_W[section])).z();
        if (zb < z) z = zb, body = m.bodies[b].name;
      }
    }
  } lowest(m);
  std::vector<double> y = model::reference_state(m);
  ASSERT_TRUE(solve::solve_static_equilibrium(m, 0.0, y).converged);
  const solve::RunResult r = solve::simulate(m, c.solver, c.run, y, &lowest);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_TRUE(r.derailed());
  const double deck_top = -railway::TrackParameters{}.deck_top_below_slab_top_m;  // section frame
  std::printf("  flagship: derailed at %.3f s, ran to %.3f s (left_structure %d); lowest vehicle CG %.3f m above the "
              "slab top (%s), deck top at %.3f m\n",
              r.derailments.front().t_s, r.t_reached_s, r.left_structure ? 1 : 0, lowest.z, lowest.body.c_str(), deck_top);
  EXPECT_GT(lowest.z, deck_top) << "nothing went below the deck";
  EXPECT_TRUE(r.left_structure || std::abs(r.t_reached_s - c.run.t_end_s) < 1e-9) << "ran to the end or left the structure";
}

TEST(PartContactRailway, WheelsDroppedBesideTheRailsLandOnTheSlabAtTheirRadius) {
  // The flagship car, no excitation within the run, settled on its rails and then moved 0.3 m to
  // the left: the right wheels hang between the rails, the left ones outside the left rail, all
  // over the slab (half width 1.17 m). Released, the car falls the rail top's height above the
  // slab and must rest on the slab on its flange tips (a wheel on a flat floor stands on its
  // largest radius): each axle the profile's largest radius above the slab top (within the
  // strips' penetration, 2 mm stated), the slab carrying the car's weight, the rails nothing.
  const io::Case c = io::load_case(base_case(), {"excitation.sine.start_s=100", "time.end_s=4", "derailment.stop_at_first=false"});
  const model::Model& m = c.model;
  std::vector<double> y = model::reference_state(m);
  ASSERT_TRUE(solve::solve_static_equilibrium(m, 0.0, y).converged);
  double vehicle_mass = 0;
  for (const model::Body& b : m.bodies) {
    const bool vehicle = b.kind != model::BodyKind::Prescribed && b.name.find(".rail") == std::string::npos;
    if (!vehicle) continue;
    vehicle_mass += b.mass_kg;
    y[b.q_offset + 1] += 0.3;
  }
  test::RecordingObserver rec(m);
  const solve::RunResult r = solve::simulate(m, c.solver, c.run, y, &rec);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto& yf = rec.samples.back().y;
  model::Workspace ws(m);
  std::vector<double> yd(m.n_state());
  const model::Modes modes = model::modes_from_state(m, c.run.t_end_s, yf.data(), ws);
  model::rhs(m, modes, model::Part::All, c.run.t_end_s, yf.data(), yd.data(), ws);
  const railway::TrackParameters track;
  const auto setup = railway::build_contact_setup(railway::ContactParameters{}, track, railway::VehicleParameters{}.geometry.wheel_radius_m);
  double r_max = 0;  // the wheel profile's largest radius (flange tip)
  const contact::ProfileCurve& gen = setup->wheel[0].curve_S;
  for (int i = 0; i <= 2000; ++i) r_max = std::max(r_max, -gen.point(gen.length() * i / 2000).y());
  const double slab_top = track.slab_top_z_m();
  // Vertical loads: the slab targets of the wheel strips and the slab part, against the rails.
  double on_slab = 0, on_rails = 0;
  for (size_t k = 0; k < m.wheel_contacts.size(); ++k)
    for (size_t t = 0; t < m.wheel_contacts[k].targets.size(); ++t) {
      const double fz = ws.wc_result[k].wrench[t].force.z();
      (t == 0 ? on_rails : on_slab) += fz;
    }
  for (size_t k = 0; k < m.part_contacts.size(); ++k) {
    const std::string& n = m.part_contacts[k].name;
    (n.find(".rail") != std::string::npos ? on_rails : on_slab) += ws.pc_result[k].wrench.force.z();
  }
  const double weight = vehicle_mass * 9.80665;
  std::printf("  dropped car: slab carries %.1f kN, rails %.1f kN, weight %.1f kN\n", 1e-3 * on_slab, 1e-3 * on_rails,
              1e-3 * weight);
  EXPECT_NEAR(on_slab, weight, 0.01 * weight) << "the slab carries the car";
  EXPECT_LT(std::abs(on_rails), 1e-3 * weight) << "the rails carry nothing";
  for (int k = 0; k < 4; ++k) {
    const model::Body& w = m.bodies[m.body_index("car1.wheelset" + std::to_string(k + 1))];
    const double height = yf[w.q_offset + 2] - slab_top;
    std::printf("  wheelset %d: axle %.2f mm above the slab top (flange-tip radius %.2f mm), y %.3f m\n", k + 1,
                1e3 * height, 1e3 * r_max, yf[w.q_offset + 1]);
    EXPECT_LT(height, r_max) << "wheelset " << k + 1 << " rests on the slab";
    EXPECT_GT(height, r_max - 2e-3) << "wheelset " << k + 1 << " within the stated penetration";
  }
}
