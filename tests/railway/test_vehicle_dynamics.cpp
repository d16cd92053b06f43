// The parked car as a multibody system, with stiff springs standing in for wheel-rail contact:
// static wheel loads, left-right symmetry, carbody natural frequencies, stopper engagement.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>

#include "railway_test_support.hpp"

using namespace quakerail;

namespace {

constexpr double kG = 9.80665;

std::vector<double> equilibrium(const model::Model& m) {
  std::vector<double> y = model::reference_state(m);
  const auto eq = solve::solve_static_equilibrium(m, 0.0, y);
  EXPECT_TRUE(eq.converged) << eq.message;
  return y;
}

// Element outputs at a state (one RHS evaluation).
model::Workspace evaluate(const model::Model& m, const std::vector<double>& y) {
  model::Workspace ws(m);
  const model::Modes modes = model::modes_from_state(m, 0.0, y.data(), ws);
  std::vector<double> ydot(m.n_state());
  model::rhs(m, modes, model::Part::All, 0.0, y.data(), ydot.data(), ws);
  return ws;
}

}  // namespace

TEST(VehicleStatics, WheelLoadsCarryTheVehicleWeight) {
  const railway::VehicleParameters v;
  const railway::TrackParameters t;
  const test::ParkedCar p = test::parked_car(v, t);
  const model::Model& m = p.model;
  const std::vector<double> y = equilibrium(m);
  const model::Workspace ws = evaluate(m, y);

  // Wheel loads: vertical force of the stand-in contact on each wheel.
  const double weight_N = v.total_mass_kg() * kG;
  double sum_N = 0, q[8];
  for (int w = 0; w < 8; ++w) {
    q[w] = test::force_on_b_W(m, ws, p.first_contact + w).z();
    sum_N += q[w];
  }
  std::cout << "[ wheel loads ] vehicle weight " << weight_N / 1e3 << " kN, sum of wheel loads " << sum_N / 1e3
            << " kN (relative difference " << sum_N / weight_N - 1 << "); axle 1 left " << q[0] / 1e3 << " kN, right "
            << q[1] / 1e3 << " kN\n";
  EXPECT_NEAR(sum_N / weight_N, 1.0, 1e-3);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(q[2 * k] / q[2 * k + 1], 1.0, 1e-9) << "left = right, axle " << k + 1;
    EXPECT_NEAR(q[2 * k] / (weight_N / 8), 1.0, 1e-3) << "axle " << k + 1;
  }
  // The fasteners carry vehicle and rails.
  double fastener_N = 0;
  for (size_t k = 0; k < m.spring_dampers.size(); ++k)
    if (m.spring_dampers[k].name.find(".fastener") != std::string::npos)
      fastener_N += test::force_on_b_W(m, ws, static_cast<int>(k)).z();
  const double rails_N = 8 * t.rail_mass_per_length_kg_per_m * t.rail_piece_length_m * kG;
  EXPECT_NEAR(fastener_N / (weight_N + rails_N), 1.0, 1e-3);

  // Settled pose near the nominal one: the preloads carry the weights.
  const auto& cb = m.bodies[p.car.carbody];
  const double sag_m = cb.position0_W.z() - y[cb.q_offset + 2];
  std::cout << "[ settled pose ] carbody sag " << sag_m * 1e3 << " mm\n";
  EXPECT_LT(std::abs(sag_m), 5e-3);
  EXPECT_NEAR(y[cb.q_offset + 1], 0.0, 1e-12);
  EXPECT_NEAR(y[cb.q_offset + 3], 0.0, 1e-12);
  for (int b : p.car.bogies) EXPECT_LT(std::abs(m.bodies[b].position0_W.z() - y[m.bodies[b].q_offset + 2]), 5e-3);
  // The fastener preloads balance rail weight and wheel load in force and moment: the rails stay
  // at their nominal pose (height, cant).
  for (const auto& pair : p.car.rails)
    for (int r : pair) {
      const model::Body& b = m.bodies[r];
      EXPECT_NEAR(y[b.q_offset + 2], b.position0_W.z(), 1e-6) << b.name;
      EXPECT_NEAR(y[b.q_offset + 3], b.angles0.x(), 1e-6) << b.name;
    }
}

namespace {

// An undamped mode of the linearised car: frequency, shape over q, and the share of its
// kinetic energy in each body.
struct Mode {
  double frequency_hz;
  Eigen::VectorXd shape;     // over q
  std::vector<double> body_energy_share;
};

// Modes of the undamped linearisation at equilibrium: dq/dt = T v, dv/dt = F(q) at v = 0 give
// d2q/dt2 = T dF/dq q = B q, so omega^2 = -eig(B). Kinetic energy share from the body masses
// and principal inertias (small-angle shapes).
std::vector<Mode> undamped_modes(const model::Model& m, const std::vector<double>& y) {
  const Eigen::MatrixXd J = test::jacobian(m, 0.0, y);
  const Eigen::MatrixXd B = J.block(0, m.nq, m.nq, m.nv) * J.block(m.nq, 0, m.nv, m.nq);
  Eigen::EigenSolver<Eigen::MatrixXd> es(B);
  std::vector<Mode> modes;
  for (int i = 0; i < m.nq; ++i) {
    const double w2 = -es.eigenvalues()[i].real();
    Mode md{w2 > 0 ? std::sqrt(w2) / (2 * kPi) : 0.0, es.eigenvectors().col(i).real(), {}};
    double total = 0;
    for (const auto& b : m.bodies) {
      double e = 0;
      if (b.q_offset >= 0)
        for (int k = 0; k < b.ndof; ++k) {
          const int axis = b.kind == model::BodyKind::Wheelset5 && k == 4 ? 2 : k - 3;
          const double inertia = k < 3 ? b.mass_kg : b.inertia_B(axis, axis);
          e += inertia * std::pow(md.shape[b.q_offset + k], 2);
        }
      md.body_energy_share.push_back(e);
      total += e;
    }
    for (double& e : md.body_energy_share) e /= total;
    modes.push_back(md);
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.frequency_hz < b.frequency_hz; });
  return modes;
}

// Damping ratio of the damped mode (eigenvalue of the full Jacobian) whose position part is
// most alike the undamped shape (largest modal assurance criterion).
double damping_ratio_of(const Eigen::MatrixXd& J, int nq, const Eigen::VectorXd& shape) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(J);
  double best = -1, zeta = 0;
  for (int i = 0; i < J.rows(); ++i) {
    const auto l = es.eigenvalues()[i];
    if (l.imag() <= 0) continue;
    const Eigen::VectorXcd q = es.eigenvectors().col(i).head(nq);
    const double mac = std::norm(q.dot(shape.cast<std::complex<double>>())) / (q.squaredNorm() * shape.squaredNorm());
    if (mac > best) {
      best = mac;
      zeta = -l.real() / std::abs(l);
    }
  }
  return zeta;
}

// The carbody modes below 3 Hz of a parked car, named by their dominant carbody motion.
struct CarbodyMode {
  std::string name;          // lower sway, upper sway, bounce, pitch, yaw
  double frequency_hz;
  double damping_ratio;
  double roll_centre_m;      // sway modes: height of the roll centre above rail top [m]
};

std::vector<CarbodyMode> carbody_modes(const railway::VehicleParameters& v) {
  const test::ParkedCar p = test::parked_car(v);
  const model::Model& m = p.model;
  const std::vector<double> y = equilibrium(m);
  const Eigen::MatrixXd J = test::jacobian(m, 0.0, y);
  const model::Body& cb = m.bodies[p.car.carbody];
  const int iy = cb.q_offset + 1, iz = cb.q_offset + 2, iroll = cb.q_offset + 3, ipitch = cb.q_offset + 4,
            iyaw = cb.q_offset + 5;
  std::vector<CarbodyMode> out;
  for (const Mode& md : undamped_modes(m, y)) {
    if (md.frequency_hz < 0.05 || md.frequency_hz > 3.0 || md.body_energy_share[p.car.carbody] < 0.5) continue;
    const auto& s = md.shape;
    const double lateral = cb.mass_kg * s[iy] * s[iy] + cb.inertia_B(0, 0) * s[iroll] * s[iroll];
    const double bounce = cb.mass_kg * s[iz] * s[iz], pitch = cb.inertia_B(1, 1) * s[ipitch] * s[ipitch];
    const double yaw = cb.inertia_B(2, 2) * s[iyaw] * s[iyaw];
    CarbodyMode c{"", md.frequency_hz, damping_ratio_of(J, m.nq, md.shape), 0.0};
    if (lateral > bounce + pitch + yaw) {
      // A point h above the CG moves y - h roll laterally: the roll centre is at h = y / roll.
      c.roll_centre_m = cb.position0_W.z() + s[iy] / s[iroll];
      c.name = c.roll_centre_m < cb.position0_W.z() ? "lower sway" : "upper sway";
    } else {
      c.name = yaw > bounce + pitch ? "yaw" : bounce > pitch ? "bounce" : "pitch";
    }
    std::cout << "[ carbody mode ] " << c.name << ": " << c.frequency_hz << " Hz, damping ratio " << c.damping_ratio;
    if (c.name.find("sway") != std::string::npos) std::cout << ", roll centre " << c.roll_centre_m << " m above rail top";
    std::cout << "\n";
    out.push_back(c);
  }
  return out;
}

std::vector<CarbodyMode> sway_modes(const std::vector<CarbodyMode>& modes) {
  std::vector<CarbodyMode> s;
  for (const auto& c : modes)
    if (c.name.find("sway") != std::string::npos) s.push_back(c);
  return s;
}

}  // namespace

TEST(VehicleModes, CarbodyLateralAndRollModesLieInTheAirSpringBand) {
  const railway::VehicleParameters v;
  const auto modes = carbody_modes(v);
  const auto sway = sway_modes(modes);
  ASSERT_EQ(sway.size(), 2u) << "one lower-sway and one upper-sway mode";
  EXPECT_EQ(sway[0].name, "lower sway");
  EXPECT_EQ(sway[1].name, "upper sway");
  EXPECT_LT(sway[0].roll_centre_m, v.geometry.carbody_cg_height_m);
  EXPECT_GT(sway[1].roll_centre_m, v.geometry.carbody_cg_height_m);
  for (const auto& c : sway) {
    EXPECT_GE(c.frequency_hz, 0.5) << c.name;
    EXPECT_LE(c.frequency_hz, 1.5) << c.name;
    EXPECT_GT(c.damping_ratio, 0.0) << c.name;
  }
  // Bounce: the air springs in series with the primary springs, sqrt(k / m) / 2 pi.
  const double k_air = 4 * v.secondary.stiffness_N_per_m.z(), k_primary = 8 * v.primary.stiffness_N_per_m.z();
  const double f_bounce = std::sqrt(k_air * k_primary / (k_air + k_primary) / v.carbody.mass_kg) / (2 * kPi);
  bool found = false;
  for (const auto& c : modes)
    if (c.name == "bounce") {
      EXPECT_NEAR(c.frequency_hz / f_bounce, 1.0, 0.02);
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(VehicleModes, WithoutAntiRollBarTheLowerSwayDropsBelowTheBand) {
  // Why the default has an (assumed) anti-roll bar: the published air springs alone give a soft
  // lower sway.
  railway::VehicleParameters v;
  v.secondary.anti_roll_Nm_per_rad = 0;
  const auto sway = sway_modes(carbody_modes(v));
  ASSERT_EQ(sway.size(), 2u);
  EXPECT_LT(sway[0].frequency_hz, 0.5);
  EXPECT_GT(sway[1].frequency_hz, 0.5);
}

TEST(VehicleSymmetry, VerticalExcitationGivesNoLateralMotionOrRoll) {
  // Section moved vertically, 5 mm at 2 Hz for 2 cycles.
  model::Motion motion;
  motion.sines.push_back({2, 5e-3, 2.0, 2, 0.0, model::SineMotion::Start::AtRest});
  const test::ParkedCar p = test::parked_car({}, {}, {motion});
  const model::Model& m = p.model;
  test::Recorder rec(m);
  solve::RunOptions ro;
  ro.t_end_s = 1.5;
  ro.output_dt_s = 0.005;
  solve::SolverOptions so;
  so.rtol = 1e-8;  // the implicit solves' residuals are the only source of asymmetry
  const auto res = solve::simulate(m, so, ro, equilibrium(m), &rec);
  ASSERT_TRUE(res.ok) << res.failure;
  const std::vector<double> y0 = rec.samples.front().y;

  // Largest vertical response of any body, and largest antisymmetric motion.
  double vertical_m = 0, centred_m = 0, mirrored_m = 0;
  for (const auto& s : rec.samples) {
    for (const auto& b : m.bodies)
      if (b.q_offset >= 0) vertical_m = std::max(vertical_m, std::abs(s.y[b.q_offset + 2] - y0[b.q_offset + 2]));
    // Carbody, bogies and wheelsets: lateral, roll, yaw (angles times 1 m) stay zero.
    std::vector<int> centred = {p.car.carbody, p.car.bogies[0], p.car.bogies[1]};
    centred.insert(centred.end(), p.car.wheelsets.begin(), p.car.wheelsets.end());
    for (int i : centred) {
      const model::Body& b = m.bodies[i];
      const int yaw = b.kind == model::BodyKind::Wheelset5 ? 4 : 5;
      for (int k : {1, 3, yaw}) centred_m = std::max(centred_m, std::abs(s.y[b.q_offset + k] - y0[b.q_offset + k]));
    }
    // Rail pieces: the right one mirrors the left (y and roll opposite, z equal).
    for (const auto& pair : p.car.rails) {
      const int l = m.bodies[pair[0]].q_offset, r = m.bodies[pair[1]].q_offset;
      mirrored_m = std::max({mirrored_m, std::abs(s.y[l + 1] + s.y[r + 1]), std::abs(s.y[l + 2] - s.y[r + 2]),
                             std::abs(s.y[l + 3] + s.y[r + 3])});
    }
  }
  std::cout << "[ symmetry ] largest vertical response " << vertical_m * 1e3 << " mm; largest lateral/roll/yaw of "
            << "carbody, bogies, wheelsets " << centred_m << " m; largest left-right rail mismatch " << mirrored_m << " m\n";
  EXPECT_GT(vertical_m, 1e-3);
  EXPECT_LE(centred_m, 1e-9 * vertical_m);
  EXPECT_LE(mirrored_m, 1e-9 * vertical_m);
}

TEST(VehicleStoppers, LateralPushEngagesTheCarbodyBogieStoppers) {
  // A prescribed pusher drags the carbody CG sideways through a soft spring, slowly (half a
  // 0.1 Hz sine, 300 mm): far below the sway modes, so the push is quasi-static.
  model::Motion push;
  push.sines.push_back({1, 0.3, 0.1, 0.5, 0.0, model::SineMotion::Start::AtRest});
  // The spring law alone: stopper damping (tested with the model element) switched off.
  railway::VehicleParameters v;
  v.stoppers.carbody_bogie_lateral.damping_Ns_per_m = 0;
  test::ParkedCar p;
  p.model.motions = {model::Motion{}, push};
  p.car = railway::add_car(p.model, v, {}, "car1.", 0.0, 0);
  p.first_contact = test::add_stand_in_contact(p.model, p.car, v, {});
  model::Body pusher;
  pusher.name = "pusher";
  pusher.kind = model::BodyKind::Prescribed;
  pusher.motion = 1;
  pusher.position0_W = p.model.bodies[p.car.carbody].position0_W;
  p.model.bodies.push_back(pusher);
  model::SpringDamper rope;
  rope.name = "push_spring";
  rope.a = {static_cast<int>(p.model.bodies.size()) - 1, Vec3::Zero()};
  rope.b = {p.car.carbody, Vec3::Zero()};
  rope.frame_body = p.car.section;
  rope.stiffness_N_per_m = Vec3(0, 0.5e6, 0);
  p.model.spring_dampers.push_back(rope);
  model::compile(p.model);
  const model::Model& m = p.model;

  test::Recorder rec(m);
  solve::RunOptions ro;
  ro.t_end_s = 5.0;
  ro.output_dt_s = 0.01;
  const auto res = solve::simulate(m, solve::SolverOptions{}, ro, equilibrium(m), &rec);
  ASSERT_TRUE(res.ok) << res.failure;

  // Both lateral stoppers engage: an event at every breakpoint of the table passed, on the way
  // in and on the way back. Oracle: the parameter table, interpolated here, mirrored, extended
  // beyond its last point with the last slope.
  const railway::StopperLaw& law = v.stoppers.carbody_bogie_lateral;
  const auto law_force = [&law](double s) {
    const double a = std::abs(s);
    const auto& x = law.stroke_m;
    const auto& f = law.force_N;
    if (a <= x.front()) return 0.0;
    size_t i = 1;
    while (i + 1 < x.size() && a > x[i]) ++i;
    return std::copysign(f[i - 1] + (f[i] - f[i - 1]) * (a - x[i - 1]) / (x[i] - x[i - 1]), s);
  };
  const double gap = law.stroke_m.front();
  for (const char* name : {"car1.carbody_bogie1.lateral_stopper", "car1.carbody_bogie2.lateral_stopper"}) {
    int events = 0;
    for (const auto& e : res.events) events += e.element == name;
    const int i = test::multilinear_index(m, name);
    double stroke_max = 0, force_at_max = 0;
    for (const auto& s : rec.samples) {
      const double stroke = s.ml_stroke[i], f = s.ml_force[i];
      // Zero force inside the gap, the table beyond it.
      EXPECT_NEAR(f, law_force(stroke), 1e-3) << s.t;
      if (stroke > stroke_max) {
        stroke_max = stroke;
        force_at_max = f;
      }
    }
    int passed = 0;  // breakpoints on the positive side below the largest stroke (the table's
                     // last point is an end point of the law, not a breakpoint)
    for (size_t j = 0; j + 1 < law.stroke_m.size(); ++j) passed += law.stroke_m[j] < stroke_max;
    EXPECT_EQ(events, 2 * passed) << name;
    std::cout << "[ stopper ] " << name << ": largest stroke " << stroke_max * 1e3 << " mm, force "
              << force_at_max / 1e3 << " kN\n";
    EXPECT_GT(stroke_max, gap + 1e-3);
    EXPECT_GT(force_at_max, 1e3);
  }
}
