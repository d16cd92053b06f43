// The derailment criteria measure what the rule means: the wheel's lateral position relative to
// the rail at rail level (where the flange meets the head), not on the axle line 0.43 m higher,
// where wheelset roll alone adds r sin(roll). Oracle: rigid-body geometry of a wheelset rolled
// about one wheel's contact point, which the real contact evaluation gives at the settled state.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>

#include "quakerail/io/case_file.hpp"
#include "quakerail/model/dynamics.hpp"
#include "quakerail/model/rotation.hpp"
#include "quakerail/solve/simulation.hpp"

using namespace quakerail;

namespace {

std::string base_case() { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/single_car_sine_0p5Hz_520mm.yaml"; }

// World position of the force-weighted rail contact point of wheel contact k (RHS just evaluated).
Vec3 rail_contact_point_W(const model::Model& m, const model::Workspace& ws, int k) {
  const model::WheelContact& c = m.wheel_contacts[k];
  Vec3 sum = Vec3::Zero();
  double n = 0;
  for (size_t z = 0; z < c.contact->zones.size(); ++z) {
    const int t = c.contact->zones[z].target;
    if (c.contact->targets[t]->kind != contact::TargetKind::Rail) continue;
    const auto& zr = ws.wc_result[k].zone[z];
    const int b = c.targets[t].body;
    sum += zr.normal_force * (ws.p_W[b] + ws.R_WB[b] * (c.targets[t].p_B + c.targets[t].R_B * zr.point));
    n += zr.normal_force;
  }
  EXPECT_GT(n, 0.0) << c.name << " must touch its rail at rest";
  return sum / n;
}

int monitor_index(const model::Model& m, const std::string& name) {
  for (size_t k = 0; k < m.derailment_monitors.size(); ++k)
    if (m.derailment_monitors[k].name == name) return static_cast<int>(k);
  ADD_FAILURE() << "no monitor " << name;
  return 0;
}

}  // namespace

TEST(DerailmentCriteria, WheelRolledAboutItsContactPointShowsNoLateralDisplacementAtRailLevel) {
  const io::Case c = io::load_case(base_case(), {"excitation.sine.amplitude_mm=0"});
  const model::Model& m = c.model;
  std::vector<double> y = model::reference_state(m);
  ASSERT_TRUE(solve::solve_static_equilibrium(m, 0.0, y).converged);

  model::Workspace ws(m);
  std::vector<double> ydot(m.n_state());
  const model::Modes modes = model::modes_from_state(m, 0.0, y.data(), ws);
  model::rhs(m, modes, model::Part::All, 0.0, y.data(), ydot.data(), ws);
  const int left = monitor_index(m, "car1.wheelset1.left"), right = monitor_index(m, "car1.wheelset1.right");
  const Vec3 P = rail_contact_point_W(m, ws, left);       // rotation centre: the left contact point
  const Vec3 P_right = rail_contact_point_W(m, ws, right);
  const Vec2 d0_left = model::wheel_rail_displacement(m.derailment_monitors[left], ws);
  const Vec2 d0_right = model::wheel_rail_displacement(m.derailment_monitors[right], ws);

  // Roll wheelset 1 rigidly about the track-direction axis through P, lifting the right wheel.
  const model::Body& w = m.bodies[m.body_index("car1.wheelset1")];
  ASSERT_EQ(w.kind, model::BodyKind::Wheelset5);
  const double phi = -0.05;  // [rad]; negative roll turns +Y (left) down, -Y (right) up
  const Vec3 cg(y[w.q_offset], y[w.q_offset + 1], y[w.q_offset + 2]);
  const Vec3 cg_rolled = P + model::rot_x(phi) * (cg - P);
  for (int i = 0; i < 3; ++i) y[w.q_offset + i] = cg_rolled[i];
  ASSERT_NEAR(y[w.q_offset + 4], 0.0, 1e-6) << "settled wheelset has no yaw";
  y[w.q_offset + 3] += phi;
  model::compute_kinematics(m, modes, 0.0, y.data(), ws);
  const Vec2 d_left = model::wheel_rail_displacement(m.derailment_monitors[left], ws);
  const Vec2 d_right = model::wheel_rail_displacement(m.derailment_monitors[right], ws);

  // What a monitor on the axle line would read for the left wheel: r sin(phi) of pure geometry.
  const model::DerailmentMonitor& mon = m.derailment_monitors[left];
  const Vec3 axle_point_B(mon.wheel.p_B.x(), mon.wheel.p_B.y(), 0.0);
  const Vec3 axle_before = cg + axle_point_B;  // the settled wheelset does not roll
  const Vec3 axle_after = cg_rolled + model::rot_x(phi) * axle_point_B;
  std::printf("  roll %.3f rad about the left contact point: left dy %+.3f mm at rail level (axle line: %+.1f mm), "
              "right lift %.2f mm (geometry %.2f mm)\n",
              phi, 1e3 * (d_left.x() - d0_left.x()), 1e3 * (axle_after.y() - axle_before.y()),
              1e3 * (d_right.y() - d0_right.y()), 1e3 * (P_right - P).norm() * std::sin(-phi));
  EXPECT_NEAR(d_left.x() - d0_left.x(), 0.0, 0.5e-3) << "the wheel that stays on its rail has not moved sideways";
  EXPECT_NEAR(d_left.y() - d0_left.y(), 0.0, 0.5e-3) << "nor up";
  EXPECT_GT(std::abs(axle_after.y() - axle_before.y()), 15e-3) << "on the axle line the same roll reads as a shift";
  EXPECT_NEAR(d_right.y() - d0_right.y(), (P_right - P).norm() * std::sin(-phi), 2e-3) << "the other wheel lifts";
}

// The flagship case (seed paper Fig. 10 input): the car overturns after the shaking and leaves
// the modelled structure; the run ends there with left_structure, status ok, instead of the car
// falling through empty space. Until then every vehicle body's CG stays above the deck top.
TEST(DerailmentCriteria, OverturnedCarEndsTheRunWhenItLeavesTheStructure) {
  // Without the viaduct's parts (with them, the car comes to rest on the structure:
  // tests/railway/test_part_contact_railway.cpp) the overturned car falls past the deck top.
  const io::Case c = io::load_case(base_case(), {"viaduct.enabled=false"});
  const model::Model& m = c.model;
  ASSERT_EQ(m.structure_envelopes.size(), 1u);
  const model::StructureEnvelope& env = m.structure_envelopes.front();
  std::vector<double> y = model::reference_state(m);
  ASSERT_TRUE(solve::solve_static_equilibrium(m, 0.0, y).converged);

  struct Lowest : solve::Observer {
    const model::Model& m;
    const model::StructureEnvelope& env;
    model::Workspace ws;
    double z_min = 1e9;
    Lowest(const model::Model& model, const model::StructureEnvelope& e) : m(model), env(e), ws(model) {}
    void sample(double t, const double* y, const model::Modes& modes) override {
      model::compute_kinematics(m, modes, t, y, ws);
      for (int b : env.bodies)
        z_min = std::min(z_min, (ws.R_WB[env.section_body].transpose() * (ws.p_W[b] - ws.p_W[env.section_body])).z());
    }
  } lowest(m, env);
  const solve::RunResult r = solve::simulate(m, c.solver, c.run, y, &lowest);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_TRUE(r.left_structure);
  const model::EventRecord& last = r.events.back();
  std::printf("  ended at %.3f s: %s %s; lowest vehicle CG %.3f m below the slab top\n", r.t_reached_s,
              last.element.c_str(), last.what.c_str(), -lowest.z_min);
  EXPECT_TRUE(last.left_structure);
  EXPECT_LT(r.t_reached_s, c.run.t_end_s);
  EXPECT_TRUE(r.derailed());
  EXPECT_GE(lowest.z_min, env.z_min_m - 1e-6) << "no vehicle body below the deck while the run goes on";
}
