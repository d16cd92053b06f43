// A wheelset on its two rails through the real contact model and the real integrators: static
// loads, approach, no creep when parked, stick/slip on an incline and the sliding distance.
#include <gtest/gtest.h>

#include <cmath>

#include "quakerail/railway/contact_setup.hpp"
#include "quakerail/solve/simulation.hpp"

using namespace quakerail;

namespace {

constexpr double kG = 9.80665;

struct WheelsetOnTrack {
  model::Model m;
  std::shared_ptr<const railway::ContactSetup> setup;
  railway::ContactParameters cp;
  double mass = 0;

  // A wheelset of `mass` on two fixed rails and a fixed slab; gravity tilted by `incline` about
  // the lateral axis (a track rising towards -X), so it pulls the wheelset towards +X.
  WheelsetOnTrack(double mass_kg, double incline, const Vec3& v0 = Vec3::Zero()) : mass(mass_kg) {
    railway::TrackParameters track;
    setup = railway::build_contact_setup(cp, track, 0.43);
    m.gravity_W = kG * Vec3(std::sin(incline), 0, -std::cos(incline));
    model::Body section;
    section.name = "section";
    section.kind = model::BodyKind::Prescribed;
    section.position0_W = Vec3(0, 0, track.slab_top_z_m());
    m.bodies.push_back(section);
    for (int side = 0; side < 2; ++side) {
      model::Body rail;
      rail.name = side == 0 ? "rail.left" : "rail.right";
      rail.kind = model::BodyKind::Prescribed;
      rail.position0_W = Vec3(0, (side == 0 ? 1 : -1) * track.rail_origin_y_m, 0);
      m.bodies.push_back(rail);
    }
    model::Body ws;
    ws.name = "wheelset";
    ws.kind = model::BodyKind::Wheelset5;
    ws.mass_kg = mass_kg;
    ws.inertia_B = Vec3(0.5 * mass_kg, 0.05 * mass_kg, 0.5 * mass_kg).asDiagonal();
    ws.position0_W = Vec3(0, 0, setup->touch_height_m - 0.05e-3);  // just in contact
    ws.velocity0_W = v0;
    m.bodies.push_back(ws);
    for (int side = 0; side < 2; ++side)
      railway::attach_wheel(m, {3, side, 1 + side, 0}, *setup, cp, side == 0 ? "left" : "right");
    model::compile(m);
  }

  // Vertical force of each wheel's rail contact on the wheelset at state y [N].
  std::array<double, 2> vertical_loads(const std::vector<double>& y) const {
    model::Workspace ws(m);
    model::Modes modes = model::modes_from_state(m, 0.0, y.data(), ws);
    std::vector<double> ydot(m.n_state());
    model::rhs(m, modes, model::Part::All, 0.0, y.data(), ydot.data(), ws);
    std::array<double, 2> f{};
    for (int k = 0; k < 2; ++k) {
      const auto& c = m.wheel_contacts[k];
      const Mat3 R_T = ws.R_WB[c.targets[0].body] * c.targets[0].R_B;
      f[k] = (R_T * ws.wc_result[k].wrench[0].force).z();
    }
    return f;
  }
};

std::vector<double> settled(const WheelsetOnTrack& w) {
  std::vector<double> y = model::reference_state(w.m);
  const auto eq = solve::solve_static_equilibrium(w.m, 0.0, y);
  EXPECT_TRUE(eq.converged) << eq.message;
  return y;
}

}  // namespace

TEST(WheelRailContact, StaticLoadsSumToWeightLeftEqualsRightApproachAsCalibrated) {
  // 70 kN per wheel: the load at which the normal law is calibrated to a 0.10 mm approach.
  const double mass = 2 * 70e3 / kG;
  WheelsetOnTrack w(mass, 0.0);
  const std::vector<double> y = settled(w);
  const auto f = w.vertical_loads(y);
  EXPECT_NEAR((f[0] + f[1]) / (mass * kG), 1.0, 1e-6);
  EXPECT_NEAR(f[0] / f[1], 1.0, 1e-6);
  // Approach: the largest strip penetration of the tread zone.
  model::Workspace ws(w.m);
  model::Modes modes = model::modes_from_state(w.m, 0.0, y.data(), ws);
  std::vector<double> ydot(w.m.n_state());
  model::rhs(w.m, modes, model::Part::All, 0.0, y.data(), ydot.data(), ws);
  const double approach = ws.wc_result[0].zone[0].penetration;
  EXPECT_NEAR(approach, 0.10e-3, 0.02e-3) << "approach " << approach * 1e3 << " mm";
  EXPECT_NEAR(y[w.m.bodies[3].q_offset + 1], 0.0, 1e-9);  // centred laterally by symmetry
}

TEST(WheelRailContact, ParkedWheelsetDoesNotCreep) {
  WheelsetOnTrack w(1935.0, 0.0);
  const std::vector<double> y0 = settled(w);
  solve::RunOptions ro;
  ro.t_end_s = 10.0;
  ro.output_dt_s = 0.5;
  std::vector<double> y_end;
  struct Last : solve::Observer {
    std::vector<double>* y;
    int n;
    void sample(double, const double* s, const model::Modes&) override { y->assign(s, s + n); }
  } last;
  last.y = &y_end;
  last.n = w.m.n_state();
  const auto res = solve::simulate(w.m, solve::SolverOptions{}, ro, y0, &last);
  ASSERT_TRUE(res.ok) << res.failure;
  const int q = w.m.bodies[3].q_offset;
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(y_end[q + k], y0[q + k], 1e-8) << "coordinate " << k;
}

TEST(WheelRailContact, InclineSticksBelowMuAndSlidesAboveAtTheCoulombAcceleration) {
  const double mu = 0.3;
  for (double tan_theta : {0.25, 0.4}) {
    const double theta = std::atan(tan_theta);
    WheelsetOnTrack w(1935.0, 0.0);
    // Settle on level track, then tilt gravity (the contact state is already loaded).
    std::vector<double> y0 = settled(w);
    w.m.gravity_W = kG * Vec3(std::sin(theta), 0, -std::cos(theta));
    struct Track : solve::Observer {
      int ix;
      std::vector<std::pair<double, double>> x;
      void sample(double t, const double* s, const model::Modes&) override { x.push_back({t, s[ix]}); }
    } track;
    track.ix = w.m.bodies[3].q_offset;
    solve::RunOptions ro;
    ro.t_end_s = tan_theta < mu ? 10.0 : 2.0;
    ro.output_dt_s = 0.05;
    // Positions to 1e-9 m, so that the integration error stays well below the 1e-8 m drift bound.
    solve::SolverOptions so;
    so.atol_position_m = 1e-9;
    so.atol_velocity_mps = 1e-7;
    const auto res = solve::simulate(w.m, so, ro, y0, &track);
    ASSERT_TRUE(res.ok) << res.failure;
    const double x0 = track.x.front().second;
    if (tan_theta < mu) {
      for (const auto& [t, x] : track.x) EXPECT_NEAR(x - x0, 0.0, 1e-4) << "t = " << t;  // bristle deflection only
      EXPECT_NEAR(track.x.back().second - track.x[track.x.size() / 2].second, 0.0, 1e-8);  // no drift
    } else {
      // x(t) = x0 + a t^2 / 2 once sliding: a from two samples.
      const double a = kG * (std::sin(theta) - mu * std::cos(theta));
      const auto& p1 = track.x[20];
      const auto& p2 = track.x.back();
      const double a_fit = 2 * (p2.second - p1.second) / (p2.first * p2.first - p1.first * p1.first);
      EXPECT_NEAR(a_fit / a, 1.0, 0.02) << "measured " << a_fit << " m/s^2, Coulomb " << a;
    }
  }
}

TEST(WheelRailContact, SlidingWheelsetStopsAfterCoulombDistance) {
  const double mu = 0.3, v0 = 1.0;
  WheelsetOnTrack w(1935.0, 0.0);
  std::vector<double> y0 = settled(w);
  y0[w.m.bodies[3].v_offset] = v0;
  struct Track : solve::Observer {
    int ix;
    std::vector<double> x;
    void sample(double, const double* s, const model::Modes&) override { x.push_back(s[ix]); }
  } track;
  track.ix = w.m.bodies[3].q_offset;
  solve::RunOptions ro;
  ro.t_end_s = 1.0;
  ro.output_dt_s = 0.01;
  const auto res = solve::simulate(w.m, solve::SolverOptions{}, ro, y0, &track);
  ASSERT_TRUE(res.ok) << res.failure;
  const double distance = track.x.back() - track.x.front();
  EXPECT_NEAR(distance / (v0 * v0 / (2 * mu * kG)), 1.0, 0.02) << "slid " << distance << " m";
  EXPECT_NEAR(track.x.back() - track.x[track.x.size() - 20], 0.0, 1e-6);  // stopped
}
