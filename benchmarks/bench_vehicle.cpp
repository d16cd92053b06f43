// Micro benchmarks of the single-car and three-car railway models from the bundled cases: the full
// right-hand side, its implicit part, the coloured finite-difference Jacobian, and the Jacobian
// with the Newton matrix and its KLU refactorisation (as the ImEx integrator does it).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "klu_newton_matrix.hpp"
#include "quakerail/io/case_file.hpp"
#include "quakerail/solve/jacobian.hpp"

using namespace quakerail;

namespace {

struct Settled {
  io::Case c;
  std::vector<double> y;
};

// The case settled under gravity (built once per benchmark).
Settled settled(const std::string& name) {
  Settled s{io::load_case(std::string(QUAKERAIL_SOURCE_DIR) + "/cases/" + name + ".yaml"), {}};
  s.y = model::reference_state(s.c.model);
  solve::solve_static_equilibrium(s.c.model, 0.0, s.y);
  return s;
}

void BM_VehicleRhs(benchmark::State& state, const std::string& name, model::Part part) {
  const Settled s = settled(name);
  solve::OdeSystem sys(s.c.model);
  std::vector<double> f(s.c.model.n_state());
  for (auto _ : state) {
    sys.rhs(part, 0.1, s.y.data(), f.data());
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["states"] = s.c.model.n_state();
  state.counters["wheels"] = static_cast<double>(s.c.model.wheel_contacts.size());
}

void BM_VehicleJacobian(benchmark::State& state, const std::string& name, bool reduce_wheels) {
  const Settled s = settled(name);
  solve::OdeSystem sys(s.c.model);
  solve::ColouredJacobian jac(s.c.model, model::Part::Implicit, reduce_wheels);
  std::vector<double> f0(s.c.model.n_state()), values(jac.pattern().nnz());
  sys.rhs(model::Part::Implicit, 0.1, s.y.data(), f0.data());
  for (auto _ : state) {
    jac.evaluate(sys, 0.1, s.y.data(), f0.data(), values.data());
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["colour_groups"] = jac.n_colours();
  state.counters["nnz"] = static_cast<double>(jac.pattern().nnz());
  state.counters["wheel_evals"] = static_cast<double>(jac.wheel_evaluations());
  if (reduce_wheels) {
    // Largest difference to the Jacobian that evaluates every wheel for every group, relative
    // to the largest entry of its row.
    solve::ColouredJacobian full(s.c.model, model::Part::Implicit, false);
    std::vector<double> ref(values.size());
    full.evaluate(sys, 0.1, s.y.data(), f0.data(), ref.data());
    jac.evaluate(sys, 0.1, s.y.data(), f0.data(), values.data());
    const auto& p = jac.pattern();
    double worst = 0;
    for (int r = 0; r < p.n; ++r) {
      double row_max = 1e-300;
      for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k) row_max = std::max(row_max, std::abs(ref[k]));
      for (long k = p.row_ptr[r]; k < p.row_ptr[r + 1]; ++k)
        worst = std::max(worst, std::abs(values[k] - ref[k]) / row_max);
    }
    state.counters["max_rel_diff_vs_full"] = worst;
  }
}

// Fresh Jacobian (reduced models), Newton matrix I - gamma J on the fixed pattern, KLU numeric
// refactorisation with the integrator's AMD ordering.
void BM_VehicleJacobianPlusKlu(benchmark::State& state, const std::string& name) {
  const Settled s = settled(name);
  solve::OdeSystem sys(s.c.model);
  solve::ColouredJacobian jac(s.c.model, model::Part::Implicit);
  std::vector<double> f0(s.c.model.n_state()), J(jac.pattern().nnz());
  sys.rhs(model::Part::Implicit, 0.1, s.y.data(), f0.data());
  KluNewtonMatrix newton(jac.pattern(), true);
  const double gamma = 2e-3;  // h * diagonal coefficient at a typical 8 ms step
  jac.evaluate(sys, 0.1, s.y.data(), f0.data(), J.data());
  newton.refactor(J, gamma);  // first call: symbolic + numeric factorisation
  for (auto _ : state) {
    jac.evaluate(sys, 0.1, s.y.data(), f0.data(), J.data());
    newton.refactor(J, gamma);  // later calls: numeric refactorisation on the same pattern
  }
  state.counters["states"] = s.c.model.n_state();
  state.counters["nnz"] = static_cast<double>(jac.pattern().nnz());
}

// Partial refresh (solver.jacobian_partial_refresh): only car 1 of three, as after a contact
// transition of the lead car.
void BM_VehicleJacobianCar1Only(benchmark::State& state, const std::string& name) {
  const Settled s = settled(name);
  solve::OdeSystem sys(s.c.model);
  solve::ColouredJacobian jac(s.c.model, model::Part::Implicit);
  std::vector<double> f0(s.c.model.n_state()), values(jac.pattern().nnz());
  sys.rhs(model::Part::Implicit, 0.1, s.y.data(), f0.data());
  jac.evaluate(sys, 0.1, s.y.data(), f0.data(), values.data());
  std::vector<char> refresh(jac.n_blocks(), 0);
  refresh[0] = 1;
  for (auto _ : state) {
    jac.evaluate_blocks(sys, 0.1, s.y.data(), f0.data(), values.data(), refresh);
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["wheel_evals"] = static_cast<double>(jac.last_wheel_evaluations());
  state.counters["wheel_evals_full"] = static_cast<double>(jac.wheel_evaluations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_VehicleRhs, single_car_all, "single_car_sine_0p5Hz_520mm", model::Part::All);
BENCHMARK_CAPTURE(BM_VehicleRhs, single_car_implicit, "single_car_sine_0p5Hz_520mm", model::Part::Implicit);
BENCHMARK_CAPTURE(BM_VehicleRhs, three_car_all, "three_car_in_phase_1Hz", model::Part::All);
BENCHMARK_CAPTURE(BM_VehicleRhs, three_car_implicit, "three_car_in_phase_1Hz", model::Part::Implicit);
BENCHMARK_CAPTURE(BM_VehicleJacobian, single_car_all_wheels, "single_car_sine_0p5Hz_520mm", false);
BENCHMARK_CAPTURE(BM_VehicleJacobian, single_car, "single_car_sine_0p5Hz_520mm", true);
BENCHMARK_CAPTURE(BM_VehicleJacobian, three_car_all_wheels, "three_car_in_phase_1Hz", false);
BENCHMARK_CAPTURE(BM_VehicleJacobian, three_car, "three_car_in_phase_1Hz", true);
BENCHMARK_CAPTURE(BM_VehicleJacobianCar1Only, three_car, "three_car_in_phase_1Hz");
BENCHMARK_CAPTURE(BM_VehicleRhs, single_car_elcentro_all, "single_car_elcentro", model::Part::All);
BENCHMARK_CAPTURE(BM_VehicleRhs, single_car_viaduct_all, "single_car_viaduct_elcentro", model::Part::All);
BENCHMARK_CAPTURE(BM_VehicleJacobianPlusKlu, single_car, "single_car_sine_0p5Hz_520mm");
BENCHMARK_CAPTURE(BM_VehicleJacobianPlusKlu, three_car, "three_car_in_phase_1Hz");
BENCHMARK_MAIN();
