// Micro benchmarks of the multibody core on a chain of N bodies joined by spring-dampers:
// full RHS, implicit part, coloured finite-difference Jacobian, and KLU refactorisation of
// the Newton matrix I - gamma J on the fixed sparse pattern.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "klu_newton_matrix.hpp"
#include "quakerail/solve/jacobian.hpp"

using namespace quakerail;

namespace {

model::Model chain(int n) {
  model::Model m;
  model::Body ground;
  ground.name = "ground";
  ground.kind = model::BodyKind::Prescribed;
  m.bodies.push_back(ground);
  for (int i = 0; i < n; ++i) {
    model::Body b;
    b.name = "b" + std::to_string(i);
    b.mass_kg = 100;
    b.inertia_B = Vec3(10, 20, 30).asDiagonal();
    b.position0_W = Vec3(i + 1.0, 0, 0);
    m.bodies.push_back(b);
    model::SpringDamper sd;
    sd.name = "s" + std::to_string(i);
    sd.a = {i, Vec3(0.5, 0.1, 0.2)};
    sd.b = {i + 1, Vec3(-0.5, 0.1, 0.2)};
    sd.stiffness_N_per_m = Vec3(1e6, 1e6, 1e6);
    sd.damping_Ns_per_m = Vec3(1e3, 1e3, 1e3);
    m.spring_dampers.push_back(sd);
  }
  model::compile(m);
  return m;
}

// A generic (non-reference) state so no term is trivially zero.
std::vector<double> perturbed_state(const model::Model& m) {
  std::vector<double> y = model::reference_state(m);
  for (size_t i = 0; i < y.size(); ++i) y[i] += 1e-3 * std::sin(0.7 * i);
  return y;
}

void BM_RhsAll(benchmark::State& state) {
  const model::Model m = chain(static_cast<int>(state.range(0)));
  solve::OdeSystem sys(m);
  const auto y = perturbed_state(m);
  std::vector<double> f(m.n_state());
  for (auto _ : state) {
    sys.rhs(model::Part::All, 0.0, y.data(), f.data());
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["states"] = m.n_state();
}

void BM_RhsImplicit(benchmark::State& state) {
  const model::Model m = chain(static_cast<int>(state.range(0)));
  solve::OdeSystem sys(m);
  const auto y = perturbed_state(m);
  std::vector<double> f(m.n_state());
  for (auto _ : state) {
    sys.rhs(model::Part::Implicit, 0.0, y.data(), f.data());
    benchmark::DoNotOptimize(f.data());
  }
}

void BM_JacobianColouredFD(benchmark::State& state) {
  const model::Model m = chain(static_cast<int>(state.range(0)));
  solve::OdeSystem sys(m);
  solve::ColouredJacobian jac(m, model::Part::Implicit);
  const auto y = perturbed_state(m);
  std::vector<double> f0(m.n_state()), values(jac.pattern().nnz());
  sys.rhs(model::Part::Implicit, 0.0, y.data(), f0.data());
  for (auto _ : state) {
    jac.evaluate(sys, 0.0, y.data(), f0.data(), values.data());
    benchmark::DoNotOptimize(values.data());
  }
  state.counters["nnz"] = static_cast<double>(jac.pattern().nnz());
  state.counters["colours"] = jac.n_colours();
}

// Newton matrix I - gamma J with a fresh Jacobian, then KLU numeric refactorisation.
void BM_JacobianPlusKluRefactor(benchmark::State& state) {
  const model::Model m = chain(static_cast<int>(state.range(0)));
  solve::OdeSystem sys(m);
  solve::ColouredJacobian jac(m, model::Part::Implicit);
  const auto y = perturbed_state(m);
  std::vector<double> f0(m.n_state()), J(jac.pattern().nnz());
  sys.rhs(model::Part::Implicit, 0.0, y.data(), f0.data());
  KluNewtonMatrix newton(jac.pattern(), false);
  const double gamma = 1e-3;
  jac.evaluate(sys, 0.0, y.data(), f0.data(), J.data());
  newton.refactor(J, gamma);  // first call: symbolic + numeric factorisation
  for (auto _ : state) {
    jac.evaluate(sys, 0.0, y.data(), f0.data(), J.data());
    newton.refactor(J, gamma);  // later calls: numeric refactorisation on the same pattern
  }
}

}  // namespace

BENCHMARK(BM_RhsAll)->Arg(10)->Arg(100);
BENCHMARK(BM_RhsImplicit)->Arg(100);
BENCHMARK(BM_JacobianColouredFD)->Arg(100);
BENCHMARK(BM_JacobianPlusKluRefactor)->Arg(100);
BENCHMARK_MAIN();
