// The reference car on a responding viaduct (issue 19): a very stiff linear viaduct gives the
// prescribed-section run; with the interaction off the deck moves as the SDOF alone (an
// independent RK4 integration of the oscillator under the same ground acceleration); the case
// keys are checked with file:line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "quakerail/common/error.hpp"
#include "quakerail/io/case_file.hpp"
#include "quakerail/model/dynamics.hpp"
#include "quakerail/solve/simulation.hpp"
#include "allocation_counter.hpp"

using namespace quakerail;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string case_path(const std::string& name) { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/" + name; }

// Wheel/rail relative lateral displacement of every monitor and the deck's u at each sample.
struct Recorder : solve::Observer {
  explicit Recorder(const model::Model& mm) : m(mm), ws(mm), ydot(mm.n_state()) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    model::rhs(m, modes, model::Part::All, t, y, ydot.data(), ws);
    times.push_back(t);
    std::vector<double> d;
    for (const auto& mon : m.derailment_monitors) d.push_back(model::wheel_rail_displacement(mon, ws).x());
    dy.push_back(d);
    u.push_back(m.deck_sdofs.empty() ? 0.0 : y[m.bodies[m.deck_sdofs[0].body].q_offset]);
  }
  const model::Model& m;
  model::Workspace ws;
  std::vector<double> ydot, times, u;
  std::vector<std::vector<double>> dy;
};

struct CaseRun {
  io::Case c;
  solve::RunResult r;
  std::vector<double> t, u;
  std::vector<std::vector<double>> dy;
};

CaseRun run_case(const std::string& file, const std::vector<std::string>& overrides) {
  CaseRun run;
  run.c = io::load_case(file, overrides);
  std::vector<double> y = model::reference_state(run.c.model);
  const auto eq = solve::solve_static_equilibrium(run.c.model, 0.0, y);
  EXPECT_TRUE(eq.converged) << eq.message;
  Recorder rec(run.c.model);
  run.r = solve::simulate(run.c.model, run.c.solver, run.c.run, y, &rec);
  EXPECT_TRUE(run.r.ok) << run.r.failure;
  run.t = rec.times;
  run.u = rec.u;
  run.dy = rec.dy;
  return run;
}

TEST(ViaductResponse, VeryStiffLinearViaductGivesThePrescribedSectionRun) {
  // cases/single_car_sine_2Hz.yaml derails at about 0.48 s. A 10 ms viaduct (k = 2e11 N/m for
  // 500 t) moves less than 0.01 mm relative to its ground under the car's forces.
  const std::vector<std::string> base = {"time.end_s=0.7", "derailment.stop_at_first=true"};
  std::vector<std::string> stiff = base;
  stiff.push_back("viaduct_response.lateral.period_s=0.01");
  const CaseRun a = run_case(case_path("single_car_sine_2Hz.yaml"), base);
  const CaseRun b = run_case(case_path("single_car_sine_2Hz.yaml"), stiff);
  ASSERT_EQ(b.c.model.deck_sdofs.size(), 1u);
  ASSERT_TRUE(a.r.derailed());
  ASSERT_TRUE(b.r.derailed());
  const auto& da = a.r.derailments.front();
  const auto& db = b.r.derailments.front();
  double worst = 0, peak = 0, u_max = 0;
  for (size_t i = 0; i < std::min(a.t.size(), b.t.size()); ++i) {
    if (a.t[i] > std::min(da.t_s, db.t_s)) break;
    for (size_t w = 0; w < a.dy[i].size(); ++w) {
      worst = std::max(worst, std::abs(a.dy[i][w] - b.dy[i][w]));
      peak = std::max(peak, std::abs(a.dy[i][w]));
    }
    u_max = std::max(u_max, std::abs(b.u[i]));
  }
  std::printf("  prescribed: derails at %.4f s (%s, %s); stiff viaduct: %.4f s (%s, %s); |dy_rel| differs by <= %.3f mm "
              "(peak %.1f mm); deck |u| <= %.2e m\n",
              da.t_s, da.wheel.c_str(), da.criterion.c_str(), db.t_s, db.wheel.c_str(), db.criterion.c_str(), worst * 1e3,
              peak * 1e3, u_max);
  std::printf("  cost: prescribed %ld steps, %ld explicit RHS, %.3f s wall; stiff viaduct %ld steps, %ld explicit RHS, %.3f s wall\n",
              a.r.stats.steps, a.r.stats.rhs_explicit, a.r.stats.wall_time_s, b.r.stats.steps, b.r.stats.rhs_explicit,
              b.r.stats.wall_time_s);
  // The four right wheels cross the criterion within microseconds of each other, so which one
  // is first is rounding; the side and the criterion are not.
  auto side = [](const std::string& wheel) { return wheel.substr(wheel.rfind('.') + 1); };
  EXPECT_EQ(side(da.wheel), side(db.wheel));
  EXPECT_EQ(da.criterion, db.criterion);
  EXPECT_NEAR(db.t_s, da.t_s, 0.005);
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(u_max, 1e-4);
}

// u'' = -2 zeta wn u' - wn^2 u - a_g(t) by classical RK4 with step h, sampled at `times`.
std::vector<double> sdof_rk4(double T, double zeta, const model::Motion& ground, const std::vector<double>& times, double h) {
  const double wn = 2 * kPi / T;
  auto acc = [&](double t, double u, double v) {
    return -2 * zeta * wn * v - wn * wn * u - model::evaluate_motion(ground, t, t).a.y();
  };
  std::vector<double> out;
  double t = 0, u = 0, v = 0;
  for (double target : times) {
    while (t < target - 1e-12) {
      const double dt = std::min(h, target - t);
      const double k1u = v, k1v = acc(t, u, v);
      const double k2u = v + 0.5 * dt * k1v, k2v = acc(t + 0.5 * dt, u + 0.5 * dt * k1u, v + 0.5 * dt * k1v);
      const double k3u = v + 0.5 * dt * k2v, k3v = acc(t + 0.5 * dt, u + 0.5 * dt * k2u, v + 0.5 * dt * k2v);
      const double k4u = v + dt * k3v, k4v = acc(t + dt, u + dt * k3u, v + dt * k3v);
      u += dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
      v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t += dt;
    }
    out.push_back(u);
  }
  return out;
}

TEST(ViaductResponse, WithoutInteractionTheDeckMovesAsTheSdofAlone) {
  // 10 mm at 2 Hz (no derailment), a 0.5 s viaduct with 5 % damping: the deck's u against an
  // independent RK4 integration of the oscillator; with the interaction on, the car's forces
  // change it.
  const std::vector<std::string> base = {"time.end_s=2.0", "excitation.sine.amplitude_mm=10",
                                         "viaduct_response.lateral.period_s=0.5",
                                         "viaduct_response.lateral.damping_ratio=0.05"};
  std::vector<std::string> off = base;
  off.push_back("viaduct_response.interaction=false");
  const CaseRun a = run_case(case_path("single_car_sine_2Hz.yaml"), off);
  const CaseRun b = run_case(case_path("single_car_sine_2Hz.yaml"), base);
  ASSERT_EQ(a.c.model.motions.size(), 1u);
  const std::vector<double> ref = sdof_rk4(0.5, 0.05, a.c.model.motions[0], a.t, 1e-4);
  double worst = 0, peak = 0, diff_on = 0;
  for (size_t i = 0; i < a.t.size(); ++i) {
    worst = std::max(worst, std::abs(a.u[i] - ref[i]));
    peak = std::max(peak, std::abs(ref[i]));
    if (i < b.u.size()) diff_on = std::max(diff_on, std::abs(b.u[i] - ref[i]));
  }
  std::printf("  interaction off: |u - u_SDOF| <= %.3e m (peak %.3e m); interaction on differs by %.3e m\n", worst, peak,
              diff_on);
  EXPECT_GT(peak, 1e-3);
  EXPECT_LT(worst, 1e-4 * peak);
  EXPECT_GT(diff_on, 1e-3 * peak);
}

TEST(ViaductResponse, RightHandSideAndEventsDoNotAllocate) {
  const io::Case c = io::load_case(case_path("single_car_viaduct_elcentro.yaml"));
  const model::Model& m = c.model;
  ASSERT_EQ(m.deck_sdofs.size(), 1u);
  std::vector<double> y = model::reference_state(m), ydot(m.n_state()), g(m.n_roots);
  y[m.bodies[m.deck_sdofs[0].body].q_offset] = 0.05;  // on a yield branch after the first event
  model::Workspace ws(m);
  model::Modes modes = model::modes_from_state(m, 1.0, y.data(), ws);
  modes.hy_state[0] = model::next_hysteretic_state(m.deck_sdofs[0].law, modes.hy_state[0], model::HystereticEvent::Upper, 0.05);
  for (auto part : {model::Part::All, model::Part::Implicit, model::Part::Explicit}) model::rhs(m, modes, part, 1.0, y.data(), ydot.data(), ws);
  model::root_functions(m, modes, 1.0, y.data(), g.data(), ws);
  const std::size_t before = quakerail::testing::allocation_count();
  for (int i = 0; i < 10; ++i) {
    for (auto part : {model::Part::All, model::Part::Implicit, model::Part::Explicit})
      model::rhs(m, modes, part, 1.0 + 1e-3 * i, y.data(), ydot.data(), ws);
    model::root_functions(m, modes, 1.0 + 1e-3 * i, y.data(), g.data(), ws);
  }
  EXPECT_EQ(quakerail::testing::allocation_count() - before, 0u);
}

TEST(ViaductResponse, BadKeysNameFileLineKeyRangeAndUnit) {
  const std::string text = R"(case: {name: bad}
time: {end_s: 1.0}
vehicle: {}
viaduct_response:
  lateral:
    period_s: -0.5
    damping_ratio: 1.5
    law: takeda
)";
  try {
    io::load_case_text(text, "bad.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string w = e.what();
    std::printf("%s\n", w.c_str());
    EXPECT_NE(w.find("bad.yaml:6"), std::string::npos);
    EXPECT_NE(w.find("viaduct_response.lateral.period_s"), std::string::npos);
    EXPECT_NE(w.find("> 0"), std::string::npos);
    EXPECT_NE(w.find(" s"), std::string::npos);
    EXPECT_NE(w.find("bad.yaml:7"), std::string::npos);
    EXPECT_NE(w.find("viaduct_response.lateral.damping_ratio"), std::string::npos);
    EXPECT_NE(w.find("bad.yaml:8"), std::string::npos);
    EXPECT_NE(w.find("clough"), std::string::npos);
  }
}

}  // namespace
