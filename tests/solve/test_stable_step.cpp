// The central difference's stable-step estimate on the real vehicles. It is evaluated from the
// implicit part's coloured Jacobian (reduced wheel evaluations) plus the explicit part's, and
// must give the stable step of the whole right-hand side. Oracles: the estimate as it was made
// before (the same power iteration on one coloured Jacobian of the whole RHS, Part::All), and
// the dense eigenvalues of that Jacobian's K = -Dq G and C = -Dv: h = 2/w (sqrt(1 + xi^2) - xi).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "quakerail/io/case_file.hpp"
#include "quakerail/model/dynamics.hpp"
#include "quakerail/solve/jacobian.hpp"
#include "quakerail/solve/simulation.hpp"

using namespace quakerail;

namespace {

std::string case_path(const std::string& name) { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/" + name; }

// The blocks of d f / dy at (0, y) of the whole RHS, dense: G (q rows, v columns), Dq and Dv
// (v rows, q and v columns).
struct Blocks {
  Eigen::MatrixXd G, Dq, Dv;
};
Blocks whole_rhs_blocks(const model::Model& m, const std::vector<double>& y) {
  solve::OdeSystem sys(m);
  solve::ColouredJacobian jac(m, model::Part::All);
  const auto& p = jac.pattern();
  std::vector<double> f0(m.n_state()), values(p.nnz());
  sys.rhs(model::Part::All, 0.0, y.data(), f0.data());
  EXPECT_TRUE(jac.evaluate(sys, 0.0, y.data(), f0.data(), values.data()));
  const int nq = m.nq, nv = m.nv;
  Blocks b{Eigen::MatrixXd::Zero(nq, nv), Eigen::MatrixXd::Zero(nv, nq), Eigen::MatrixXd::Zero(nv, nv)};
  for (int r = 0; r < nq + nv; ++r)
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) {
      const long c = p.col[k];
      if (r < nq && c >= nq && c < nq + nv) b.G(r, c - nq) = values[k];
      if (r >= nq && c < nq) b.Dq(r - nq, c) = values[k];
      if (r >= nq && c >= nq && c < nq + nv) b.Dv(r - nq, c - nq) = values[k];
    }
  return b;
}

double stable_step(double w2, double c) {
  const double w = std::sqrt(w2), xi = c / (2 * w);
  return 2.0 / w * (std::sqrt(1.0 + xi * xi) - xi);
}

// Power iteration as the central difference does it (same start, same stopping rule).
double power_iteration(const Eigen::MatrixXd& A) {
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.cols(), 1.0, 2.0);
  x /= x.norm();
  double lambda = 0;
  int settled = 0;
  for (int it = 0; it < 500 && settled < 3; ++it) {
    const Eigen::VectorXd z = A * x;
    const double nz = z.norm();
    if (nz == 0) return 0;
    settled = std::abs(nz - lambda) < 1e-7 * nz ? settled + 1 : 0;
    lambda = nz;
    x = z / nz;
  }
  return lambda;
}

struct Estimates {
  double split;  // central_difference_stable_step: implicit + explicit part
  double whole;  // the same power iteration on the whole RHS's Jacobian (the former estimate)
  double dense;  // dense eigenvalues of the whole RHS's Jacobian
};

Estimates estimates(const model::Model& m, const std::vector<double>& y) {
  solve::OdeSystem sys(m);
  Estimates e;
  e.split = solve::central_difference_stable_step(sys, 0.0, y.data());
  const Blocks b = whole_rhs_blocks(m, y);
  const Eigen::MatrixXd K = -b.Dq * b.G, C = -b.Dv;
  e.whole = stable_step(power_iteration(K), power_iteration(C));
  e.dense = stable_step(K.eigenvalues().cwiseAbs().maxCoeff(), C.eigenvalues().cwiseAbs().maxCoeff());
  std::printf("  stable step %.9e s from the parts, %.9e s whole RHS (%.1e), %.9e s dense (%.1e)\n", e.split, e.whole,
              std::abs(e.split - e.whole) / e.whole, e.dense, std::abs(e.split - e.dense) / e.dense);
  return e;
}

// The settled state with the first car's wheelsets shifted 3.2-4 mm laterally (alternately
// left and right: wheels on their flanges) and small velocities everywhere.
std::vector<double> flange_state(const model::Model& m, std::vector<double> y) {
  const double shift[4] = {0.004, 0.0036, -0.0032, -0.0038};
  for (int w = 1; w <= 4; ++w) {
    const int b = m.body_index("car1.wheelset" + std::to_string(w));
    EXPECT_GE(b, 0);
    if (b >= 0) y[m.bodies[b].q_offset + 1] += shift[w - 1];
  }
  for (int i = m.nq; i < m.nq + m.nv; ++i) y[i] += 0.01 * std::sin(1.3 * i + 0.2);
  return y;
}

io::Case settled_case(const std::string& file, std::vector<double>& y, std::vector<std::string> overrides = {}) {
  overrides.push_back("excitation.sine.amplitude_mm=0");
  io::Case c = io::load_case(case_path(file), overrides);
  y = model::reference_state(c.model);
  EXPECT_TRUE(solve::solve_static_equilibrium(c.model, 0.0, y).converged);
  return c;
}

void expect_estimate_from_the_parts_matches(const std::string& file) {
  std::vector<double> y;
  const io::Case c = settled_case(file, y);
  std::printf("  %d states (nq %d, nv %d)\n", c.model.n_state(), c.model.nq, c.model.nv);

  // Tolerances. At rest the estimates agree to 1e-6. In flange contact the dominant eigenvalue
  // is sensitive: the Jacobian entries of the parts (reduced wheel evaluations) agree with the
  // whole RHS's to 1e-8 of their row's largest entry, yet the stable step moves by 1e-6 to 7e-6
  // with them, and by as much with nothing but the evaluation history of the contact (its
  // warm-started foot points: measured by evaluating another state first): 3e-5. The power
  // iteration stops after three changes below 1e-7; with the two largest eigenvalues within a
  // few per cent that is a few 1e-4 from the dense eigenvalues.
  const Estimates rest = estimates(c.model, y);
  EXPECT_NEAR(rest.split, rest.whole, 1e-6 * rest.whole);
  EXPECT_NEAR(rest.split, rest.dense, 1e-3 * rest.dense);

  const std::vector<double> y_flange = flange_state(c.model, y);
  const Estimates flange = estimates(c.model, y_flange);
  EXPECT_NEAR(flange.split, flange.whole, 3e-5 * flange.whole);
  EXPECT_NEAR(flange.split, flange.dense, 1e-3 * flange.dense);
  EXPECT_LT(flange.dense, 0.8 * rest.dense);  // the flange contact stiffens the system

  // Another split, the same RHS: the kinematics, and the wheels of the first car's first
  // wheelset and every spring-damper on it, in the explicit part; gravity and gyroscopic
  // terms in the implicit part. Those wheels are then evaluated for every explicit group.
  model::Model moved = c.model;
  moved.split.kinematics_implicit = false;
  moved.split.gravity_implicit = moved.split.gyroscopic_implicit = true;
  const int ws = moved.body_index("car1.wheelset1");
  int n_wheels = 0, n_springs = 0;
  for (auto& w : moved.wheel_contacts)
    if (w.wheelset == ws) w.implicit = false, ++n_wheels;
  for (auto& e : moved.spring_dampers)
    if (e.a.body == ws || e.b.body == ws) e.implicit = false, ++n_springs;
  EXPECT_EQ(n_wheels, 2);
  EXPECT_GE(n_springs, 1);
  const Estimates other = estimates(moved, y_flange);
  EXPECT_NEAR(other.split, other.whole, 3e-5 * other.whole);
  EXPECT_NEAR(other.split, flange.split, 3e-5 * flange.split);
  EXPECT_NEAR(other.whole, flange.whole, 1e-12 * flange.whole);  // Part::All ignores the split
}

}  // namespace

// The estimate leaves the bristle columns out of its Jacobians (internal_columns = false: 48
// instead of 78 column groups on the single car, 60 instead of 100 on three cars): the q and v
// columns are the same.
TEST(StableStep, CentralDifferenceJacobianWithoutInternalColumnsKeepsTheQAndVColumns) {
  std::vector<double> y;
  const io::Case c = settled_case("single_car_sine_0p5Hz_520mm.yaml", y);
  const model::Model& m = c.model;
  y = flange_state(m, y);
  solve::OdeSystem sys(m);
  solve::ColouredJacobian all(m, model::Part::Implicit), qv(m, model::Part::Implicit, true, false);
  EXPECT_LT(qv.n_colours(), all.n_colours());
  EXPECT_LT(qv.wheel_evaluations(), all.wheel_evaluations());
  ASSERT_EQ(qv.pattern().col, all.pattern().col);
  std::vector<double> f0(m.n_state()), a(all.pattern().nnz()), b(a.size(), 0.0);
  sys.rhs(model::Part::Implicit, 0.0, y.data(), f0.data());
  ASSERT_TRUE(all.evaluate(sys, 0.0, y.data(), f0.data(), a.data()));
  ASSERT_TRUE(qv.evaluate(sys, 0.0, y.data(), f0.data(), b.data()));
  const auto& p = all.pattern();
  double worst = 0;
  long internal = 0, unwritten = 0;
  for (int r = 0; r < p.n; ++r) {
    double row_max = 1e-300;
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) row_max = std::max(row_max, std::abs(a[k]));
    for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) {
      if (p.col[k] < m.nq + m.nv) worst = std::max(worst, std::abs(a[k] - b[k]) / row_max);
      else ++internal, unwritten += b[k] == 0.0;
    }
  }
  std::printf("  %d -> %d column groups, %ld -> %ld wheel evaluations; q, v columns within %.1e of the row's largest entry\n",
              all.n_colours(), qv.n_colours(), all.wheel_evaluations(), qv.wheel_evaluations(), worst);
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(internal, 0);
  EXPECT_EQ(unwritten, internal);  // the internal-state columns are left as they were
}

TEST(StableStep, CentralDifferenceEstimateFromThePartsMatchesTheWholeJacobianOnTheSingleCar) {
  expect_estimate_from_the_parts_matches("single_car_sine_0p5Hz_520mm.yaml");
}

TEST(StableStep, CentralDifferenceEstimateFromThePartsMatchesTheWholeJacobianOnThreeCars) {
  expect_estimate_from_the_parts_matches("three_car_in_phase_1Hz.yaml");
}

// The estimates during a run allocate nothing: 0.5 s of the car at rest is about 3600 steps, so
// the stable step is estimated again at least once (every 2000 steps).
TEST(StableStep, CentralDifferenceStepsAndEstimatesDoNotAllocate) {
  std::vector<double> y;
  const io::Case c = settled_case("single_car_sine_0p5Hz_520mm.yaml", y, {"solver.scheme=cd"});
  solve::OdeSystem sys(c.model);
  sys.modes() = model::modes_from_state(c.model, 0.0, y.data(), sys.workspace());
  auto cd = solve::make_integrator(sys, c.solver, 0.0, y.data());
  solve::Advance first = cd->advance(0.01, 1.0, y.data());  // its root_dirs get their capacity
  ASSERT_EQ(first.status, solve::Advance::Status::Reached);
  const long estimates_before = cd->stats().stable_step_estimates;
  const std::size_t before = quakerail::testing::allocation_count();
  const solve::Advance a = cd->advance(0.5, 1.0, y.data());
  const std::size_t allocations = quakerail::testing::allocation_count() - before;
  ASSERT_EQ(a.status, solve::Advance::Status::Reached);
  EXPECT_GT(cd->stats().stable_step_estimates, estimates_before);
  // One allocation is the root directions of the returned Advance (a new object per call).
  EXPECT_LE(allocations, 1u) << cd->stats().steps << " steps";
}
