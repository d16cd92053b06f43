// The modelled structure's bounds end a run when a body's CG leaves them (left_structure):
// located at the analytic crossing times of free flight, and never for a body that stays inside.
#include <gtest/gtest.h>

#include <cmath>

#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

// A free body above a resting section with bounds y in (-2, 3) m, z > -1 m.
model::Model body_over_section(const Vec3& v0, const Vec3& gravity) {
  model::Model m;
  m.gravity_W = gravity;
  m.bodies.push_back(test::ground_body("section"));
  m.bodies.push_back(test::free_body("block", 100, Vec3(1, 1, 1), Vec3(0, 0, 0.5)));
  m.bodies[1].velocity0_W = v0;
  model::StructureEnvelope e;
  e.name = "structure";
  e.section_body = 0;
  e.y_min_m = -2.0;
  e.y_max_m = 3.0;
  e.z_min_m = -1.0;
  e.bodies = {1};
  m.structure_envelopes.push_back(e);
  model::compile(m);
  return m;
}

solve::RunResult run(const model::Model& m, double t_end, solve::Scheme scheme = solve::Scheme::Imex) {
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.scheme = scheme;
  opt.cd_step_s = 1e-4;
  opt.rtol = 1e-10;
  opt.atol_position_m = 1e-12;
  opt.atol_velocity_mps = 1e-12;
  solve::RunOptions ro;
  ro.t_end_s = t_end;
  ro.output_dt_s = 0.1;
  return solve::simulate(m, opt, ro, model::reference_state(m), &rec);
}

}  // namespace

TEST(StructureEnvelope, BodyThrownSidewaysEndsTheRunAtTheEdge) {
  const model::Model m = body_over_section(Vec3(0, 2.0, 0), Vec3::Zero());
  const solve::RunResult cd = run(m, 5.0, solve::Scheme::CentralDifference);
  EXPECT_TRUE(cd.left_structure);
  ASSERT_FALSE(cd.events.empty());
  EXPECT_NEAR(cd.events.back().t_s, 1.5, 1e-8) << "the central difference locates it too (linear motion: exact)";
  EXPECT_NEAR(cd.t_reached_s, 1.5, 1e-4) << "and stops within its step";
  const solve::RunResult r = run(m, 5.0);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_TRUE(r.left_structure);
  EXPECT_NEAR(r.t_reached_s, 3.0 / 2.0, 1e-8);  // y = 2 t reaches 3 m
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().element, "block");
  EXPECT_NE(r.events.back().what.find("y_max"), std::string::npos) << r.events.back().what;
  EXPECT_NE(r.events.back().what.find("3.000"), std::string::npos) << "names the position: " << r.events.back().what;
}

TEST(StructureEnvelope, FallingBodyEndsTheRunBelowTheDeck) {
  const double g = 9.80665;
  const model::Model m = body_over_section(Vec3::Zero(), Vec3(0, 0, -g));
  const solve::RunResult r = run(m, 5.0);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_TRUE(r.left_structure);
  EXPECT_NEAR(r.t_reached_s, std::sqrt(2 * 1.5 / g), 1e-8);  // from z = 0.5 m to -1 m
  EXPECT_NE(r.events.back().what.find("below the deck"), std::string::npos) << r.events.back().what;
}

TEST(StructureEnvelope, BodyThatStaysInsideRunsToTheEnd) {
  const model::Model m = body_over_section(Vec3(0, -0.5, 0), Vec3::Zero());  // y = -0.5 t > -2 m
  const solve::RunResult r = run(m, 3.5);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_FALSE(r.left_structure);
  EXPECT_NEAR(r.t_reached_s, 3.5, 1e-12);
}

TEST(StructureEnvelope, BodyStartingOutsideIsRejected) {
  model::Model m;
  m.bodies.push_back(test::ground_body("section"));
  m.bodies.push_back(test::free_body("block", 100, Vec3(1, 1, 1), Vec3(0, 4.0, 0.5)));
  m.structure_envelopes.push_back({"structure", 0, -2.0, 3.0, -1.0, {1}});
  EXPECT_THROW(model::compile(m), std::invalid_argument);
}
