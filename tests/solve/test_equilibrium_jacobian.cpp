// Static equilibrium of a stack on springs; the implicit-part Jacobian against central
// differences; no heap allocation inside the RHS and the Jacobian.
#include <gtest/gtest.h>

#include <cmath>

#include "quakerail/solve/jacobian.hpp"
#include "quakerail/solve/simulation.hpp"
#include "allocation_counter.hpp"
#include "recording_observer.hpp"

using namespace quakerail;


namespace {

// Three bodies stacked on vertical springs above the ground, four at the corners of each level
// (on two diagonal springs alone a body would balance on the hinge line through them, which
// the elements' moment balance rightly makes unstable under load), and a multilinear bump stop,
// so the pattern has off-diagonal blocks of every kind.
model::Model stack_model() {
  model::Model m;
  m.bodies.push_back(test::ground_body("ground"));
  const double masses[3] = {3000, 2000, 40000};
  for (int i = 0; i < 3; ++i) {
    model::Body b = test::free_body("body" + std::to_string(i), masses[i], Vec3(1e3, 2e3, 3e3),
                                    Vec3(0.1 * i, 0, 1.0 + i));
    m.bodies.push_back(b);
  }
  for (int i = 0; i < 3; ++i) {
    for (int corner = 0; corner < 4; ++corner) {
      const double sx = corner & 1 ? 1.0 : -1.0, sy = corner & 2 ? 1.0 : -1.0;
      model::SpringDamper sd;
      sd.name = "spring" + std::to_string(i) + "." + std::to_string(corner);
      sd.a = {i, Vec3(0.3 * sx, 0.5 * sy, 0.5)};
      sd.b = {i + 1, Vec3(0.3 * sx, 0.5 * sy, -0.5)};
      sd.frame_body = i;
      sd.stiffness_N_per_m = Vec3(2e5, 3e5, 1e6);
      sd.damping_Ns_per_m = Vec3(1e3, 1e3, 2e4);
      m.spring_dampers.push_back(sd);
    }
  }
  model::MultilinearSpring bump;
  bump.name = "bump_stop";
  bump.stroke.a = {2, Vec3(0, 0, 0.5)};
  bump.stroke.b = {3, Vec3(0, 0, -0.5)};
  bump.stroke.frame_body = 2;
  bump.stroke.axis_F = Vec3::UnitZ();
  bump.stroke_m = {-0.2, -0.02, 0.02, 0.2};
  bump.force_N = {-9e5, 0, 0, 9e5};
  m.multilinear_springs.push_back(bump);
  model::compile(m);
  return m;
}

}  // namespace

TEST(Equilibrium, StackSpringForcesCarryTheWeight) {
  const model::Model m = stack_model();
  std::vector<double> y = model::reference_state(m);
  const auto eq = solve::solve_static_equilibrium(m, 0.0, y);
  ASSERT_TRUE(eq.converged) << eq.message;
  // Vertical force of each spring pair (in world axes) equals the weight above it.
  model::Workspace ws(m);
  model::Modes modes = model::modes_from_state(m, 0.0, y.data(), ws);
  std::vector<double> ydot(m.n_state());
  model::rhs(m, modes, model::Part::All, 0.0, y.data(), ydot.data(), ws);
  const double g = 9.80665;
  const double weight_above[3] = {45000 * g, 42000 * g, 40000 * g};
  for (int i = 0; i < 3; ++i) {
    double fz = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& sd = m.spring_dampers[4 * i + k];
      fz += -(ws.R_WB[sd.frame_body] * ws.sd_force_F[4 * i + k]).z();  // push on the upper body
    }
    if (i == 2) fz += -ws.ml_force[0] * (ws.R_WB[2] * Vec3::UnitZ()).z();
    EXPECT_NEAR(fz / weight_above[i], 1.0, 1e-9) << "level " << i;
  }
  // The 40 t top body sags past the 20 mm gap: the bump stop carries load.
  EXPECT_LT(ws.ml_force[0], -1e3);
  // Settled: nothing moves over a second of simulation.
  test::RecordingObserver rec(m);
  solve::RunOptions ro;
  ro.t_end_s = 1.0;
  const auto res = solve::simulate(m, solve::SolverOptions{}, ro, y, &rec);
  ASSERT_TRUE(res.ok);
  for (int i = 0; i < m.nq; ++i) EXPECT_NEAR(rec.samples.back().y[i], y[i], 1e-9);
}

TEST(Equilibrium, FreeDirectionsStayPut) {
  // One body hung from the ground by a single spring at its centre of mass: its three rotations
  // have no stiffness (zero columns of the Newton matrix) and must stay where they start under
  // the minimum-norm step; the spring carries the weight.
  model::Model m;
  m.bodies.push_back(test::ground_body("ground"));
  model::Body b = test::free_body("body", 1000.0, Vec3(100, 200, 300), Vec3(0, 0, 1.0));
  b.angles0 = Vec3(0.02, -0.01, 0.3);
  m.bodies.push_back(b);
  m.spring_dampers.push_back(test::hanger_spring(0, Vec3(0, 0, 1.0), 1, Vec3(1e5, 2e5, 1e6), Vec3(1e3, 1e3, 1e3)));
  model::compile(m);
  std::vector<double> y = model::reference_state(m);
  const std::vector<double> y0 = y;
  const auto eq = solve::solve_static_equilibrium(m, 0.0, y);
  ASSERT_TRUE(eq.converged) << eq.message;
  const model::Body& body = m.bodies[1];
  EXPECT_NEAR(y[body.q_offset + 2] - y0[body.q_offset + 2], -1000.0 * 9.80665 / 1e6, 1e-12);
  EXPECT_NEAR(y[body.q_offset + 0], y0[body.q_offset + 0], 1e-12);
  EXPECT_NEAR(y[body.q_offset + 1], y0[body.q_offset + 1], 1e-12);
  for (int k = 3; k < 6; ++k) EXPECT_EQ(y[body.q_offset + k], y0[body.q_offset + k]) << "rotation " << k - 3;
}

TEST(Jacobian, ColouredSparseJacobianMatchesDenseCentralDifferences) {
  model::Model m = stack_model();
  std::vector<double> y = model::reference_state(m);
  for (size_t i = 0; i < y.size(); ++i) y[i] += 0.01 * std::sin(1.7 * i + 0.3);  // generic state
  for (auto part : {model::Part::Implicit, model::Part::All}) {
    solve::OdeSystem sys(m);
    solve::ColouredJacobian jac(m, part);
    const auto& p = jac.pattern();
    std::vector<double> f0(m.n_state()), values(p.nnz());
    sys.rhs(part, 0.0, y.data(), f0.data());
    ASSERT_TRUE(jac.evaluate(sys, 0.0, y.data(), f0.data(), values.data()));
    // Dense reference: every column by central differences, every entry compared, including
    // the ones outside the pattern (which must be zero).
    std::vector<double> fp(m.n_state()), fm(m.n_state());
    for (int j = 0; j < m.n_state(); ++j) {
      std::vector<double> yp = y, ym = y;
      const double h = 1e-6;
      yp[j] += h;
      ym[j] -= h;
      sys.rhs(part, 0.0, yp.data(), fp.data());
      sys.rhs(part, 0.0, ym.data(), fm.data());
      for (int r = 0; r < m.n_state(); ++r) {
        const double ref = (fp[r] - fm[r]) / (2 * h);
        double got = 0;
        for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k)
          if (p.col[k] == j) got = values[k];
        EXPECT_NEAR(got, ref, 1e-5 * std::max(1.0, std::abs(ref))) << "row " << r << " col " << j;
      }
    }
  }
}

TEST(Jacobian, ChainNeedsThreeColoursPerColumnSlot) {
  // Bodies in a chain: rows of body i depend on bodies i-1, i, i+1, so a distance-2 colouring
  // needs exactly 3 colours, i.e. 3 x 12 column groups however long the chain.
  model::Model m;
  m.bodies.push_back(test::ground_body("ground"));
  for (int i = 0; i < 20; ++i) {
    m.bodies.push_back(test::free_body("b" + std::to_string(i), 10, Vec3(1, 1, 1), Vec3(i + 1.0, 0, 0)));
    model::SpringDamper sd;
    sd.a = {i, Vec3::Zero()};
    sd.b = {i + 1, Vec3::Zero()};
    sd.stiffness_N_per_m = Vec3(1e3, 1e3, 1e3);
    m.spring_dampers.push_back(sd);
  }
  model::compile(m);
  EXPECT_EQ(solve::ColouredJacobian(m, model::Part::Implicit).n_colours(), 36);
}

TEST(Allocation, RhsRootsAndJacobianDoNotAllocate) {
  const model::Model m = stack_model();
  std::vector<double> y = model::reference_state(m);
  solve::OdeSystem sys(m);
  solve::ColouredJacobian jac(m, model::Part::Implicit);
  std::vector<double> f(m.n_state()), g(m.n_roots), values(jac.pattern().nnz());
  const std::size_t before = quakerail::testing::allocation_count();
  for (auto part : {model::Part::All, model::Part::Implicit, model::Part::Explicit})
    sys.rhs(part, 0.1, y.data(), f.data());
  sys.roots(0.1, y.data(), g.data());
  jac.evaluate(sys, 0.1, y.data(), f.data(), values.data());
  EXPECT_EQ(quakerail::testing::allocation_count() - before, 0u);
}
