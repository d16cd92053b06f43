// Event-driven elements in prescribed motion: stopper breakpoints and damper windows are located
// at the analytic crossing times, and the forces follow their laws exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

constexpr double kA = 0.1, kF = 0.5, kGap = 0.03;  // stroke amplitude [m], frequency [Hz], gap [m]

// Ground (fixed) and a shaker moving s(t) = A sin(2 pi f t) along Y; a small free oscillator so
// that the state vector is not empty.
model::Model shaker_model() {
  model::Model m;
  m.gravity_W.setZero();
  model::Motion motion;
  motion.sines.push_back({1, kA, kF, 10, 0.0, model::SineMotion::Start::AtRest});
  m.motions.push_back(motion);
  m.bodies.push_back(test::ground_body("ground"));
  m.bodies.push_back(test::ground_body("shaker", 0));
  m.bodies.push_back(test::free_body("mass", 1.0, Vec3(1, 1, 1), Vec3(0, 0, 0)));
  model::SpringDamper sd;
  sd.name = "holder";
  sd.a = {0, Vec3::Zero()};
  sd.b = {2, Vec3::Zero()};
  sd.stiffness_N_per_m = Vec3(100, 100, 100);
  m.spring_dampers.push_back(sd);
  // Stopper: free gap +-30 mm, then 1 MN/m in extension and 2 MN/m in compression.
  model::MultilinearSpring st;
  st.name = "stopper";
  st.stroke.a = {0, Vec3::Zero()};
  st.stroke.b = {1, Vec3::Zero()};
  st.stroke.axis_F = Vec3::UnitY();
  st.stroke_m = {-kGap - 0.1, -kGap, kGap, kGap + 0.1};
  st.force_N = {-2e5, 0, 0, 1e5};
  m.multilinear_springs.push_back(st);
  // Windowed damper with a +-40 mm window, measured along Y like the stopper.
  model::WindowedDamper wd;
  wd.name = "yaw_damper";
  wd.stroke = st.stroke;
  wd.damping_Ns_per_m = 2e5;
  wd.window_lo_m = -0.04;
  wd.window_hi_m = 0.04;
  m.windowed_dampers.push_back(wd);
  model::compile(m);
  return m;
}

// Times in [0, t_end] where A sin(w t) = level.
std::vector<double> crossings(double level, double t_end) {
  const double w = 2 * kPi * kF, a = std::asin(level / kA);
  std::vector<double> t;
  for (int k = 0; k < 20; ++k)
    for (double base : {a, kPi - a}) {
      const double tk = (base + 2 * kPi * k) / w;
      if (tk > 1e-9 && tk <= t_end) t.push_back(tk);
    }
  std::sort(t.begin(), t.end());
  return t;
}

struct ShakerRun {
  std::vector<test::Sample> samples;
  std::vector<model::EventRecord> events;
};

ShakerRun run(solve::Scheme scheme, double cd_step = 0) {
  const model::Model m = shaker_model();
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.scheme = scheme;
  opt.cd_step_s = cd_step;
  solve::RunOptions ro;
  ro.t_end_s = 4.0;
  ro.output_dt_s = 0.005;
  const auto res = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
  EXPECT_TRUE(res.ok) << res.failure;
  return {rec.samples, rec.events};
}

std::vector<double> event_times(const ShakerRun& r, const std::string& element) {
  std::vector<double> t;
  for (const auto& e : r.events)
    if (e.element == element) t.push_back(e.t_s);
  return t;
}

std::vector<double> merged(std::vector<double> a, const std::vector<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  return a;
}

}  // namespace

TEST(Events, StopperBreakpointsAtAnalyticTimes) {
  for (auto scheme : {solve::Scheme::Imex, solve::Scheme::Erk, solve::Scheme::Dirk}) {
    const ShakerRun r = run(scheme);
    const auto expected = merged(crossings(kGap, 4.0), crossings(-kGap, 4.0));
    const auto got = event_times(r, "stopper");
    ASSERT_EQ(got.size(), expected.size()) << solve::scheme_name(scheme);
    for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-6);
  }
}

TEST(Events, CentralDifferenceLocatesTheSameEventsByInterpolation) {
  const double h = 1e-3;
  const ShakerRun r = run(solve::Scheme::CentralDifference, h);
  const auto expected = merged(crossings(kGap, 4.0), crossings(-kGap, 4.0));
  const auto got = event_times(r, "stopper");
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-6);  // s(t) is smooth: linear interpolation error ~ h^2 s''/8
}

TEST(Events, StopperForceFollowsMultilinearLawOnBothSides) {
  const ShakerRun r = run(solve::Scheme::Imex);
  int engaged_ext = 0, engaged_comp = 0;
  for (const auto& s : r.samples) {
    const double stroke = s.ml_stroke[0], f = s.ml_force[0];
    const double expected = stroke > kGap ? 1e6 * (stroke - kGap) : stroke < -kGap ? 2e6 * (stroke + kGap) : 0.0;
    EXPECT_NEAR(f, expected, 1e-6 * 1e5) << "t = " << s.t << " stroke " << stroke;
    engaged_ext += stroke > kGap + 0.01;
    engaged_comp += stroke < -kGap - 0.01;
  }
  EXPECT_GT(engaged_ext, 50);
  EXPECT_GT(engaged_comp, 50);
}

TEST(Events, WindowedDamperForceIsExactlyZeroOutsideTheWindow) {
  const ShakerRun r = run(solve::Scheme::Imex);
  const double w = 2 * kPi * kF;
  int outside = 0, inside = 0;
  for (const auto& s : r.samples) {
    const double stroke = s.wd_stroke[0];
    if (std::abs(stroke) > 0.04 + 1e-9) {
      EXPECT_EQ(s.wd_force[0], 0.0) << "t = " << s.t;
      ++outside;
    } else if (std::abs(stroke) < 0.04 - 1e-9) {
      // Inside: F = c ds/dt with ds/dt = A w cos(w t) (the sine is running).
      EXPECT_NEAR(s.wd_force[0], 2e5 * kA * w * std::cos(w * s.t), 1e-6) << "t = " << s.t;
      ++inside;
    }
  }
  EXPECT_GT(outside, 100);
  EXPECT_GT(inside, 100);
  const auto expected = merged(crossings(0.04, 4.0), crossings(-0.04, 4.0));
  const auto got = event_times(r, "yaw_damper");
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-6);
}

// A free mass at v0 along +Y into a stopper (free gap g, then stiffness k, no damping): contact
// from t1 = g / v0 for half a period pi / w (w = sqrt(k / m)), then back at -v0. Oracle: the
// closed form, with the breakpoint located as an event and with the adaptive step passing it
// (Model::locate_spring_breakpoints = false: no root, the segment follows the stroke). A window
// damper of zero damping on the same stroke (its roots come after the spring's) keeps its three
// events (out at +5 mm, back in, out at -5 mm) at the analytic times either way.
TEST(Events, StopperImpactFollowsTheClosedFormLocatedOrStepped) {
  constexpr double kM = 100, kK = 1e6, kV0 = 0.5, kG = 0.01;
  const double w = std::sqrt(kK / kM), t1 = kG / kV0, t2 = t1 + kPi / w;
  auto y_exact = [&](double t) {
    if (t <= t1) return kV0 * t;
    if (t <= t2) return kG + kV0 / w * std::sin(w * (t - t1));
    return kG - kV0 * (t - t2);
  };
  for (const auto scheme : {solve::Scheme::Imex, solve::Scheme::Erk}) {
    for (const bool located : {true, false}) {
      model::Model m;
      m.gravity_W.setZero();
      m.locate_spring_breakpoints = located;
      m.bodies.push_back(test::ground_body("ground"));
      model::Body b = test::free_body("mass", kM, Vec3(1, 1, 1), Vec3::Zero());
      b.velocity0_W = Vec3(0, kV0, 0);
      m.bodies.push_back(b);
      model::MultilinearSpring st;
      st.name = "stopper";
      st.stroke.a = {0, Vec3::Zero()};
      st.stroke.b = {1, Vec3::Zero()};
      st.stroke.axis_F = Vec3::UnitY();
      st.stroke_m = {-1.0, kG, kG + 0.1};
      st.force_N = {0.0, 0.0, kK * 0.1};
      m.multilinear_springs.push_back(st);
      model::WindowedDamper wd;
      wd.name = "window";
      wd.stroke = st.stroke;
      wd.window_lo_m = -0.005;
      wd.window_hi_m = 0.005;
      m.windowed_dampers.push_back(wd);
      model::compile(m);
      EXPECT_EQ(m.n_roots, located ? 3 : 2);
      test::RecordingObserver rec(m);
      solve::SolverOptions opt;
      opt.scheme = scheme;
      opt.rtol = 1e-8;
      opt.atol_position_m = 1e-10;
      opt.atol_velocity_mps = 1e-8;
      solve::RunOptions ro;
      ro.t_end_s = 0.1;
      ro.output_dt_s = 1e-3;
      const auto res = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
      const std::string what = solve::scheme_name(scheme) + (located ? ", located" : ", stepped");
      ASSERT_TRUE(res.ok) << what << ": " << res.failure;
      const int qy = m.bodies[1].q_offset + 1, vy = m.bodies[1].v_offset + 1;
      double worst = 0;
      for (const auto& smp : rec.samples) worst = std::max(worst, std::abs(smp.y[qy] - y_exact(smp.t)));
      EXPECT_LT(worst, 1e-7) << what;
      EXPECT_NEAR(rec.samples.back().y[vy], -kV0, 1e-6) << what;  // no energy gained or lost
      std::vector<double> stopper, window;
      for (const auto& e : rec.events) (e.element == "stopper" ? stopper : window).push_back(e.t_s);
      EXPECT_EQ(stopper.size(), located ? 2u : 0u) << what;
      ASSERT_EQ(window.size(), 3u) << what;
      EXPECT_NEAR(window[0], 0.005 / kV0, 1e-6) << what;
      EXPECT_NEAR(window[1], t2 + (kG - 0.005) / kV0, 1e-6) << what;
      EXPECT_NEAR(window[2], t2 + (kG + 0.005) / kV0, 1e-6) << what;
      std::printf("  %s: largest position error %.2e m, %ld steps\n", what.c_str(), worst, res.stats.steps);
    }
  }
}

TEST(Events, DerailmentCriteriaAtAnalyticTimesAndOptionalStop) {
  // A "wheel" on the shaker moves laterally A sin(w t) relative to a fixed "rail": the 70 mm
  // lateral criterion is reached first at asin(0.07/A)/w; the drop criterion never.
  model::Model m = shaker_model();
  model::DerailmentMonitor d;
  d.name = "wheel";
  d.wheel = {1, Vec3(0, 0.75, -0.43)};
  d.rail = {0, Vec3(0, 0.75, -0.43)};
  m.derailment_monitors.push_back(d);
  model::compile(m);
  for (bool stop : {false, true}) {
    solve::RunOptions ro;
    ro.t_end_s = 4.0;
    ro.stop_at_derailment = stop;
    test::RecordingObserver rec(m);
    const auto res = solve::simulate(m, solve::SolverOptions{}, ro, model::reference_state(m), &rec);
    ASSERT_TRUE(res.ok) << res.failure;
    ASSERT_TRUE(res.derailed());
    const double w = 2 * kPi * kF, t_first = std::asin(0.07 / kA) / w;
    EXPECT_EQ(res.derailments.front().wheel, "wheel");
    EXPECT_EQ(res.derailments.front().criterion, "lateral_70mm");
    EXPECT_NEAR(res.derailments.front().t_s, t_first, 1e-6);
    if (stop) {
      EXPECT_NEAR(res.t_reached_s, t_first, 1e-6);
    } else {
      EXPECT_NEAR(res.t_reached_s, 4.0, 1e-12);
      EXPECT_EQ(res.derailments.size(), 1u);  // only the first crossing of the criterion is kept
    }
  }
}

TEST(Motion, TaperedSineIsConsistentAndStartsAndEndsAtRest) {
  // d, v, a of the tapered sine: zero at both ends, v = d' and a = v' (central differences), and
  // full amplitude between the ramps.
  model::Motion mo;
  mo.sines.push_back({1, 0.5, 0.5, 5, 1.0, model::SineMotion::Start::Tapered});
  auto at = [&](double t) { return model::evaluate_motion(mo, t, t); };
  for (double t : {1.0, 11.0}) {
    EXPECT_NEAR(at(t).d.y(), 0.0, 1e-12);
    EXPECT_NEAR(at(t).v.y(), 0.0, 1e-12);
    EXPECT_NEAR(at(t).a.y(), 0.0, 1e-9);
  }
  const double h = 1e-5;
  for (double t = 1.01; t < 11.0; t += 0.137) {
    EXPECT_NEAR((at(t + h).d.y() - at(t - h).d.y()) / (2 * h), at(t).v.y(), 1e-6) << t;
    EXPECT_NEAR((at(t + h).v.y() - at(t - h).v.y()) / (2 * h), at(t).a.y(), 1e-5) << t;
  }
  EXPECT_NEAR(at(1.0 + 2.5).d.y(), 0.5 * std::sin(2 * kPi * 0.5 * 2.5), 1e-12);  // middle: full sine
}
