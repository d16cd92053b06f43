// Trains from case files: three cars whose inter-car members are given zero stiffness and damping
// behave exactly like the single car; the bundled three-car cases load.
#include <gtest/gtest.h>

#include <cmath>

#include "quakerail/io/case_file.hpp"

using namespace quakerail;

namespace {

// Carbody lateral position and roll of every car at every output sample.
struct CarbodyRecorder : solve::Observer {
  std::vector<int> carbodies;
  const model::Model* m = nullptr;
  std::vector<std::vector<double>> rows;
  void sample(double, const double* y, const model::Modes&) override {
    std::vector<double> r;
    for (int b : carbodies) {
      r.push_back(y[m->bodies[b].q_offset + 1]);
      r.push_back(y[m->bodies[b].q_offset + 3]);
    }
    rows.push_back(r);
  }
};

CarbodyRecorder run(const io::Case& c) {
  CarbodyRecorder rec;
  rec.m = &c.model;
  for (size_t b = 0; b < c.model.bodies.size(); ++b)
    if (c.model.bodies[b].name.find(".carbody") != std::string::npos) rec.carbodies.push_back(static_cast<int>(b));
  std::vector<double> y = model::reference_state(c.model);
  const auto eq = solve::solve_static_equilibrium(c.model, 0.0, y);
  EXPECT_TRUE(eq.converged) << eq.message;
  const auto res = solve::simulate(c.model, c.solver, c.run, y, &rec);
  EXPECT_TRUE(res.ok) << res.failure;
  return rec;
}

const std::string kCase = std::string(QUAKERAIL_SOURCE_DIR) + "/cases/three_car_in_phase_1Hz.yaml";
const std::vector<std::string> kShort = {"time.end_s=0.4", "time.output_dt_s=0.02", "excitation.sine.amplitude_mm=60",
                                         "solver.rtol=1e-6", "solver.atol_position_m=1e-8", "solver.atol_velocity_mps=1e-6"};

}  // namespace

TEST(Train, CarsWithoutInterCarMembersBehaveLikeTheSingleCar) {
  std::vector<std::string> train = kShort;
  for (const char* s : {"train.coupler.compression_stiffness_N_per_m=0", "train.coupler.extension_stiffness_N_per_m=0",
                        "train.yaw_damper.damping_Ns_per_m=0", "train.yaw_damper.stopper_stiffness_N_per_m=0"})
    train.push_back(s);
  std::vector<std::string> single = kShort;
  single.push_back("train.cars=1");
  const CarbodyRecorder three = run(io::load_case(kCase, train));
  const CarbodyRecorder one = run(io::load_case(kCase, single));
  ASSERT_EQ(three.carbodies.size(), 3u);
  ASSERT_EQ(three.rows.size(), one.rows.size());
  double peak = 0;
  for (size_t i = 0; i < one.rows.size(); ++i) {
    peak = std::max(peak, std::abs(one.rows[i][0]));
    for (int car = 0; car < 3; ++car) {
      EXPECT_NEAR(three.rows[i][2 * car], one.rows[i][0], 1e-5) << "car " << car + 1 << " lateral, sample " << i;
      EXPECT_NEAR(three.rows[i][2 * car + 1], one.rows[i][1], 1e-5) << "car " << car + 1 << " roll, sample " << i;
    }
  }
  EXPECT_GT(peak, 1e-3);  // the cars did move
}

TEST(Train, BundledThreeCarCasesLoad) {
  for (const char* name : {"three_car_car1_only_0p5Hz_520mm", "three_car_in_phase_1Hz", "three_car_car2_only_1Hz"}) {
    const io::Case c = io::load_case(std::string(QUAKERAIL_SOURCE_DIR) + "/cases/" + name + ".yaml");
    EXPECT_EQ(c.model.couplers.size(), 2u) << name;
    EXPECT_EQ(c.model.windowed_dampers.size(), 4u) << name;
    EXPECT_EQ(c.model.wheel_contacts.size(), 24u) << name;
  }
}

// A 5-mm shake of car 1 only: the couplers of the resting cars sit at their buffer kink (zero
// stroke), where ARKODE's default limit of 7 error-test failures per step ended the run at
// t = 3.99 s (cases/studies/fig13_three_car.yaml). The run must reach its end, and so small an
// input must not derail any wheel.
TEST(Train, SmallPartialExcitationWithCouplersAtTheirKinkRunsToTheEnd) {
  const io::Case c = io::load_case(kCase, {"excitation.sine.start=tapered", "train.excited_cars=[1]",
                                           "excitation.sine.frequency_hz=2", "excitation.sine.amplitude_mm=5",
                                           "time.end_s=7.5"});
  std::vector<double> y = model::reference_state(c.model);
  ASSERT_TRUE(solve::solve_static_equilibrium(c.model, 0.0, y).converged);
  const auto res = solve::simulate(c.model, c.solver, c.run, y, nullptr);
  EXPECT_TRUE(res.ok) << res.failure;
  EXPECT_NEAR(res.t_reached_s, 7.5, 1e-9);
  EXPECT_FALSE(res.derailed());
}

// When one buffer of a coupler switches segment, the other's stroke can jump past its own
// breakpoint without a root crossing (the strokes depend on both segments). The solver must then
// move it too: at every output sample each buffer's segment holds its stroke (within the 1-nm
// switch hysteresis). Before the fix, joint1's buffer_2 stayed on its compression branch in
// extension from t = 1.0835 s on, and the derailment came 8.3 ms earlier than with the central
// difference.
TEST(Train, CouplerBufferSegmentsStayConsistentWithTheirStrokes) {
  const io::Case c = io::load_case(std::string(QUAKERAIL_SOURCE_DIR) + "/cases/three_car_car1_only_0p5Hz_520mm.yaml",
                                   {"time.end_s=2.3", "time.output_dt_s=0.005"});
  struct Checker : solve::Observer {
    const model::Model* m = nullptr;
    model::Workspace* ws = nullptr;
    int samples = 0, inconsistent = 0;
    void sample(double t, const double* y, const model::Modes& modes) override {
      model::compute_kinematics(*m, modes, t, y, *ws);
      for (size_t k = 0; k < m->couplers.size(); ++k) {
        const auto st = model::solve_coupler(*m, modes, static_cast<int>(k), *ws);
        for (int side = 0; side < 2; ++side) {
          const auto& pts = side == 0 ? m->couplers[k].buffer_1.stroke_m : m->couplers[k].buffer_2.stroke_m;
          const double s = side == 0 ? st.stroke_1_m : st.stroke_2_m;
          const int seg = modes.cp_segment[2 * k + side];
          if (s < pts[seg] - 1e-8 || s > pts[seg + 1] + 1e-8) ++inconsistent;
        }
      }
      ++samples;
    }
  } check;
  model::Workspace ws(c.model);
  check.m = &c.model;
  check.ws = &ws;
  std::vector<double> y = model::reference_state(c.model);
  ASSERT_TRUE(solve::solve_static_equilibrium(c.model, 0.0, y).converged);
  const auto res = solve::simulate(c.model, c.solver, c.run, y, &check);
  ASSERT_TRUE(res.ok) << res.failure;
  int buffer_events = 0;
  for (const auto& ev : res.events) buffer_events += ev.element.find(".buffer_") != std::string::npos;
  // Both joints' buffers leave and re-enter extension (Shinkansen-class car: joint2 at 1.07 and
  // 2.11 s, joint1 at 2.01 s, back at 2.16 / 2.19 s; the CRH6-type car did so within 1.2 s).
  EXPECT_GE(buffer_events, 8);
  EXPECT_GT(check.samples, 200);
  EXPECT_EQ(check.inconsistent, 0);
}
