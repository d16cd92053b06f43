// Partial Jacobian refresh on a train (solver.jacobian_partial_refresh): the columns of the cars
// that changed are rewritten and equal a fresh full Jacobian there, the rest keep their values
// and equal it too when their cars did not move; a run with it follows the run without.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "quakerail/io/case_file.hpp"
#include "quakerail/solve/jacobian.hpp"

using namespace quakerail;

namespace {

const std::string kCase = std::string(QUAKERAIL_SOURCE_DIR) + "/cases/three_car_car1_only_0p5Hz_520mm.yaml";

}  // namespace

TEST(PartialJacobian, CarsAreBlocksWithTheirTrack) {
  const io::Case c = io::load_case(kCase);
  const model::Model& m = c.model;
  for (const auto& b : m.bodies) {
    const int car = std::stoi(b.name.substr(3, b.name.find('.') - 3));
    EXPECT_EQ(b.block, car - 1) << b.name;
  }
  EXPECT_EQ(solve::ColouredJacobian(m, model::Part::Implicit).n_blocks(), 3);
}

TEST(PartialJacobian, RefreshedCarEqualsAFreshJacobianAndCostsLess) {
  const io::Case c = io::load_case(kCase);
  const model::Model& m = c.model;
  std::vector<double> y0 = model::reference_state(m);
  ASSERT_TRUE(solve::solve_static_equilibrium(m, 0.0, y0).converged);
  solve::OdeSystem sys(m);
  solve::ColouredJacobian J(m, model::Part::Implicit);
  const int n = m.n_state();
  const long nnz = J.pattern().nnz();
  std::vector<double> f(n), before(nnz), fresh(nnz);
  ASSERT_TRUE(sys.rhs(model::Part::Implicit, 0.0, y0.data(), f.data()));
  ASSERT_TRUE(J.evaluate(sys, 0.0, y0.data(), f.data(), before.data()));

  // Car 1 moves: its carbody and leading wheelset shift and roll (wheels and springs at other
  // working points), cars 2 and 3 stay where they were.
  std::vector<double> y1 = y0;
  const auto& carbody = m.bodies[m.body_index("car1.carbody")];
  const auto& wheelset = m.bodies[m.body_index("car1.wheelset1")];
  y1[carbody.q_offset + 1] += 0.02;
  y1[carbody.q_offset + 3] += 0.01;
  y1[carbody.v_offset + 1] += 0.1;
  y1[wheelset.q_offset + 1] += 0.004;
  y1[wheelset.v_offset + 1] += 0.05;
  ASSERT_TRUE(sys.rhs(model::Part::Implicit, 0.0, y1.data(), f.data()));
  const long fresh_start = sys.rhs_count(model::Part::Implicit);
  ASSERT_TRUE(J.evaluate(sys, 0.0, y1.data(), f.data(), fresh.data()));
  const long full_evals = sys.rhs_count(model::Part::Implicit) - fresh_start;

  std::vector<double> partial = before;
  const long start = sys.rhs_count(model::Part::Implicit);
  ASSERT_TRUE(J.evaluate_blocks(sys, 0.0, y1.data(), f.data(), partial.data(), {1, 0, 0}));
  const long partial_evals = sys.rhs_count(model::Part::Implicit) - start;

  // Every entry against the fresh Jacobian, relative to its row's largest entry (the finite
  // differences themselves carry ~1e-8 of it).
  const auto& p = J.pattern();
  long changed = 0;
  double worst = 0;
  for (int r = 0; r < n; ++r) {
    double row_max = 0;
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) row_max = std::max(row_max, std::abs(fresh[k]));
    if (row_max == 0) continue;
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) {
      worst = std::max(worst, std::abs(partial[k] - fresh[k]) / row_max);
      changed += std::abs(before[k] - fresh[k]) > 1e-4 * row_max;
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(changed, 50);  // the move did change car 1's Jacobian
  // What it cost: the wheel-contact evaluations (the bulk of an RHS) of the partial plan.
  EXPECT_LT(J.last_wheel_evaluations(), 0.5 * J.wheel_evaluations());
  EXPECT_LE(partial_evals, full_evals);
}

// Largest difference between the Jacobians of the reduced and of the whole-model evaluations,
// relative to each row's largest entry (the finite differences themselves carry ~1e-8 of it), at
// state y with the model's modes set by `modes`. Also the count of nonzero entries.
static std::pair<double, long> reduced_against_whole(const model::Model& m, const std::vector<double>& y,
                                                     const std::function<void(model::Modes&)>& modes) {
  solve::OdeSystem sys(m);
  modes(sys.modes());
  solve::ColouredJacobian reduced(m, model::Part::Implicit, /*reduce_wheels=*/true);
  solve::ColouredJacobian whole(m, model::Part::Implicit, /*reduce_wheels=*/false);
  const auto& p = reduced.pattern();
  EXPECT_EQ(p.col, whole.pattern().col);
  std::vector<double> f(m.n_state()), a(p.nnz()), b(p.nnz());
  EXPECT_TRUE(sys.rhs(model::Part::Implicit, 0.0, y.data(), f.data()));
  EXPECT_TRUE(reduced.evaluate(sys, 0.0, y.data(), f.data(), a.data()));
  EXPECT_TRUE(whole.evaluate(sys, 0.0, y.data(), f.data(), b.data()));
  EXPECT_LT(reduced.wheel_evaluations(), 0.5 * whole.wheel_evaluations());
  double worst = 0;
  long nonzero = 0;
  for (int r = 0; r < p.n; ++r) {
    double row_max = 0;
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) row_max = std::max(row_max, std::abs(b[k]));
    if (row_max == 0) continue;
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) {
      worst = std::max(worst, std::abs(a[k] - b[k]) / row_max);
      nonzero += b[k] != 0.0;
    }
  }
  return {worst, nonzero};
}

TEST(PartialJacobian, ReducedEvaluationsEqualTheWholeModelsDifferences) {
  // Column groups evaluated with element and body masks (only the perturbed car's bodies and what
  // their elements read) against every group evaluating the whole three-car model, at a state
  // where the wheels of car 1 are in contact at other working points.
  const io::Case c = io::load_case(kCase);
  const model::Model& m = c.model;
  std::vector<double> y = model::reference_state(m);
  ASSERT_TRUE(solve::solve_static_equilibrium(m, 0.0, y).converged);
  const auto& carbody = m.bodies[m.body_index("car1.carbody")];
  const auto& wheelset = m.bodies[m.body_index("car1.wheelset1")];
  y[carbody.q_offset + 1] += 0.02;
  y[carbody.v_offset + 1] += 0.1;
  y[wheelset.q_offset + 1] += 0.004;
  for (int i = m.nq + m.nv; i < m.n_state(); ++i) y[i] = 1e-6 * std::sin(1.3 * i);  // bristles deflected
  const auto [worst, nonzero] = reduced_against_whole(m, y, [](model::Modes&) {});
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(nonzero, m.n_state() * 4);
}

TEST(PartialJacobian, ReducedEvaluationsKeepTheBearingsOfBrokenFasteners) {
  // Breakable fasteners, every one of car 1 broken and bearing on its pad with its bristles
  // deflected: the bearing's bristle columns belong to the rail, and a reduced evaluation that
  // perturbs only them must still evaluate the bearing (its friction force and bristle rate).
  const io::Case c = io::load_case(kCase, {"track.fastener_strength_N=[0, 200000, 120000]"});
  const model::Model& m = c.model;
  std::vector<double> y = model::reference_state(m);
  ASSERT_TRUE(solve::solve_static_equilibrium(m, 0.0, y).converged);
  long bearings = 0;
  for (const auto& e : m.spring_dampers)
    if (e.z_offset >= 0 && e.name.rfind("car1.", 0) == 0) {
      y[e.z_offset] = 2e-6;
      y[e.z_offset + 1] = -1e-6;
      ++bearings;
    }
  ASSERT_GT(bearings, 10);
  const auto [worst, nonzero] = reduced_against_whole(m, y, [&](model::Modes& modes) {
    for (size_t k = 0; k < m.spring_dampers.size(); ++k)
      if (m.spring_dampers[k].z_offset >= 0 && m.spring_dampers[k].name.rfind("car1.", 0) == 0) modes.sd_broken[k] = 1;
  });
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(nonzero, m.n_state() * 4);
}
