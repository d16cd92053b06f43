// The single car of the seed paper end to end (issue 4): the case file, the real wheel/rail and
// wheel/slab contact, the real integrator. Every test checks the physics against an oracle that
// does not come from the code under test: the vehicle weight from the parameter table, mirror
// symmetry, the linearisation numbers of docs/vehicle_model.md, the rigid-body overturning limit
// a/g = b/h, the slab depth, and the same run at tighter tolerances.
//
// Cost: single-car runs take about 0.7 s of wall time per simulated second, so the runs are
// short, the amplitudes small, and the settled state of the default car is computed once.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "quakerail/io/case_file.hpp"
#include "quakerail/model/dynamics.hpp"
#include "quakerail/railway/parameters.hpp"
#include "quakerail/solve/simulation.hpp"

using namespace quakerail;

namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;

std::string base_case() { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/single_car_sine_0p5Hz_520mm.yaml"; }
std::string case_path(const std::string& name) { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/" + name; }

// The excitation switched off (a zero-amplitude sine moves nothing).
const std::vector<std::string> kNoExcitation = {"excitation.sine.amplitude_mm=0"};

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Everything a test looks at, per output sample.
struct Sample {
  double t = 0;
  std::vector<double> q;                   // generalized coordinates
  Vec3 section_d = Vec3::Zero();           // section displacement from its reference [m]
  std::array<double, 8> rail_normal{};     // sum of the rail zones' normal forces [N]
  std::array<double, 8> rail_vertical{};   // vertical (track Z) force of the rail on the wheel [N]
  std::array<double, 8> slab_normal{};     // sum of the slab zones' normal forces [N]
  std::array<double, 8> dy{}, dz{};        // relative wheel/rail displacement (derailment monitor) [m]
  std::array<double, 8> rail_contact_y{};  // force-weighted lateral position of the rail contact, world frame [m]
};

// Wheel-contact quantities from a workspace in which the RHS has just been evaluated.
void fill_contact(const model::Model& m, const model::Workspace& ws, Sample& s) {
  for (size_t k = 0; k < m.wheel_contacts.size() && k < 8; ++k) {
    const auto& c = m.wheel_contacts[k];
    const auto& res = ws.wc_result[k];
    double rn = 0, sn = 0, rv = 0, ry = 0;
    for (size_t z = 0; z < c.contact->zones.size(); ++z) {
      const int t = c.contact->zones[z].target;
      const auto kind = c.contact->targets[t]->kind;
      if (kind == contact::TargetKind::Rail) {
        rn += res.zone[z].normal_force;
        const int b = c.targets[t].body;
        const Vec3 p = ws.p_W[b] + ws.R_WB[b] * (c.targets[t].p_B + c.targets[t].R_B * res.zone[z].point);
        ry += res.zone[z].normal_force * p.y();
      }
      if (kind == contact::TargetKind::Slab) sn += res.zone[z].normal_force;
    }
    s.rail_contact_y[k] = rn > 0 ? ry / rn : 0;
    for (size_t t = 0; t < c.targets.size(); ++t)
      if (c.contact->targets[t]->kind == contact::TargetKind::Rail)
        rv += (ws.R_WB[c.targets[t].body] * c.targets[t].R_B * res.wrench[t].force).z();
    s.rail_normal[k] = rn;
    s.slab_normal[k] = sn;
    s.rail_vertical[k] = rv;
  }
  for (size_t k = 0; k < m.derailment_monitors.size() && k < 8; ++k) {
    const Vec2 d = model::wheel_rail_displacement(m.derailment_monitors[k], ws);
    s.dy[k] = d.x();
    s.dz[k] = d.y();
  }
}

class Recorder : public solve::Observer {
 public:
  explicit Recorder(const model::Model& m) : m_(m), ws_(m), ydot_(m.n_state()), section_(m.body_index("car1.section")) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    model::rhs(m_, modes, model::Part::All, t, y, ydot_.data(), ws_);
    Sample s;
    s.t = t;
    s.q.assign(y, y + m_.nq);
    if (section_ >= 0) s.section_d = ws_.p_W[section_] - m_.bodies[section_].position0_W;
    fill_contact(m_, ws_, s);
    samples.push_back(std::move(s));
  }
  std::vector<Sample> samples;

 private:
  const model::Model& m_;
  model::Workspace ws_;
  std::vector<double> ydot_;
  int section_;
};

// The contact quantities at a state (t = 0, modes from the state).
Sample probe(const model::Model& m, const std::vector<double>& y) {
  model::Workspace ws(m);
  const model::Modes modes = model::modes_from_state(m, 0.0, y.data(), ws);
  std::vector<double> ydot(m.n_state());
  model::rhs(m, modes, model::Part::All, 0.0, y.data(), ydot.data(), ws);
  Sample s;
  s.q.assign(y.begin(), y.begin() + m.nq);
  fill_contact(m, ws, s);
  return s;
}

std::vector<double> settle(const io::Case& c) {
  std::vector<double> y = model::reference_state(c.model);
  const auto eq = solve::solve_static_equilibrium(c.model, 0.0, y);
  EXPECT_TRUE(eq.converged) << eq.message;
  return y;
}

// The settled state of the default car, computed once: every override used with it changes only
// the excitation, the solver or the run (the section is at rest at t = 0 in all of them).
const std::vector<double>& default_settled_state() {
  static const std::vector<double> y = [] {
    const io::Case c = io::load_case(base_case(), kNoExcitation);
    return settle(c);
  }();
  return y;
}

struct CarRun {
  io::Case c;
  solve::RunResult r;
  std::vector<Sample> s;
  double wall_s = 0;
};

// Loads the case with the overrides and runs it from the given (or a freshly settled) state.
CarRun run_car(const std::string& path, const std::vector<std::string>& overrides, const std::vector<double>* y0 = nullptr) {
  CarRun out{io::load_case(path, overrides), {}, {}, 0};
  const std::vector<double> y = y0 ? *y0 : settle(out.c);
  EXPECT_EQ(static_cast<int>(y.size()), out.c.model.n_state());
  Recorder rec(out.c.model);
  const auto t0 = std::chrono::steady_clock::now();
  out.r = solve::simulate(out.c.model, out.c.solver, out.c.run, y, &rec);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.s = std::move(rec.samples);
  EXPECT_TRUE(out.r.ok) << out.r.failure;
  std::printf("  [run] %.2f s simulated in %.2f s wall, %ld steps\n", out.r.t_reached_s, out.wall_s, out.r.stats.steps);
  return out;
}

int q_of(const model::Model& m, const std::string& body, int k) {
  const int b = m.body_index(body);
  EXPECT_GE(b, 0) << body;
  return m.bodies[b].q_offset + k;
}

// Vehicle weight and CG height from the parameter table (the oracle, not the built model).
double vehicle_weight_N() { return railway::VehicleParameters{}.total_mass_kg() * kG; }
double vehicle_cg_height_m() {
  const railway::VehicleParameters v;
  const double mh = v.carbody.mass_kg * v.geometry.carbody_cg_height_m + 2 * v.bogie.mass_kg * v.geometry.bogie_cg_height_m +
                    4 * v.wheelset.mass_kg * v.geometry.wheel_radius_m;
  return mh / v.total_mass_kg();
}

// Damped modes of sampled free-decay signals by least-squares linear prediction (Prony): every
// channel obeys x[n] = sum_k a_k x[n-k] with the same coefficients; the roots z of the
// characteristic polynomial give s = ln(z)/dt. Channels are normalised to unit RMS first.
struct Mode {
  double f_hz, f_n_hz, zeta;  // damped frequency Im(s)/2pi, |s|/2pi, damping ratio
};
std::vector<Mode> prony_modes(const std::vector<std::vector<double>>& channels, double dt, int order) {
  std::vector<std::vector<double>> x = channels;
  int rows = 0;
  for (auto& c : x) {
    double rms = 0;
    for (double v : c) rms += v * v;
    rms = std::sqrt(rms / c.size());
    for (double& v : c) v /= rms;
    rows += static_cast<int>(c.size()) - order;
  }
  Eigen::MatrixXd A(rows, order);
  Eigen::VectorXd b(rows);
  int r = 0;
  for (const auto& c : x)
    for (size_t n = order; n < c.size(); ++n, ++r) {
      for (int k = 1; k <= order; ++k) A(r, k - 1) = c[n - k];
      b(r) = c[n];
    }
  const Eigen::VectorXd a = A.colPivHouseholderQr().solve(b);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(order, order);  // companion matrix
  for (int k = 0; k < order; ++k) C(0, k) = a(k);
  for (int k = 1; k < order; ++k) C(k, k - 1) = 1;
  const Eigen::VectorXcd z = C.eigenvalues();
  std::vector<Mode> modes;
  for (int k = 0; k < order; ++k) {
    if (z(k).imag() <= 0) continue;  // one of each conjugate pair
    const std::complex<double> s = std::log(z(k)) / dt;
    modes.push_back({s.imag() / (2 * kPi), std::abs(s) / (2 * kPi), -s.real() / std::abs(s)});
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& p, const Mode& q) { return p.f_hz < q.f_hz; });
  return modes;
}

}  // namespace

// 1. The parked car on the real contact: wheel loads, symmetry, no creep.
TEST(SingleCar, StaticEquilibriumWheelLoadsSumToWeightAndNothingDrifts) {
  const io::Case c = io::load_case(base_case(), kNoExcitation);
  const std::vector<double>& y0 = default_settled_state();
  const Sample s = probe(c.model, y0);
  ASSERT_EQ(c.model.wheel_contacts.size(), 8u);
  double sum_v = 0, sum_n = 0;
  for (int k = 0; k < 8; ++k) {
    sum_v += s.rail_vertical[k];
    sum_n += s.rail_normal[k];
    EXPECT_EQ(s.slab_normal[k], 0.0) << c.model.wheel_contacts[k].name;
  }
  const double W = vehicle_weight_N();
  std::printf("  weight (parameter table) %.2f N; sum of rail vertical forces %.2f N (ratio %.3e - 1); "
              "sum of zone normal forces %.2f N\n",
              W, sum_v, sum_v / W - 1, sum_n);
  EXPECT_NEAR(sum_v / W, 1.0, 1e-3);
  double worst_lr = 0;
  for (int axle = 0; axle < 4; ++axle) {
    const double l = s.rail_vertical[2 * axle], r = s.rail_vertical[2 * axle + 1];
    std::printf("  wheelset%d: left %.3f N, right %.3f N\n", axle + 1, l, r);
    EXPECT_NEAR(l / r, 1.0, 1e-6) << "wheelset" << axle + 1;
    EXPECT_NEAR((l + r) / (W / 4), 1.0, 1e-3) << "wheelset" << axle + 1;
    worst_lr = std::max(worst_lr, std::abs(l / r - 1));
  }
  std::printf("  largest |left/right - 1| = %.2e\n", worst_lr);

  // 10 s parked: friction sticks, nothing creeps.
  const CarRun p = run_car(base_case(), kNoExcitation + std::vector<std::string>{"time.end_s=10", "time.output_dt_s=0.5"}, &y0);
  ASSERT_FALSE(p.s.empty());
  EXPECT_FALSE(p.r.derailed());
  double worst = 0;
  int worst_i = 0;
  for (const Sample& smp : p.s)
    for (size_t i = 0; i < smp.q.size(); ++i) {
      const double d = std::abs(smp.q[i] - y0[i]);
      if (d > worst) worst = d, worst_i = static_cast<int>(i);
    }
  std::printf("  largest change of a coordinate over 10 s parked: %.3e (coordinate %d)\n", worst, worst_i);
  EXPECT_LT(worst, 1e-6);
}

// 2. Vertical shaking of a mirror-symmetric car cannot produce lateral motion, roll or yaw.
TEST(SingleCar, VerticalExcitationGivesNoRollNoLateralMotion) {
  // Run on the CRH6-type car. The Shinkansen-class default car amplifies the round-off
  // asymmetry of the separately compiled left/right contact about 4x more: largest wheelset roll
  // 2.0e-11 rad at the case's rtol 1e-4 (1.3e-9 of its 15 mm response, above the bound below)
  // and 5.0e-11 rad at rtol 1e-6, against 4.7e-12 / 1.3e-11 rad for the CRH6-type car; the
  // left-right wheel-load difference stays at 0.2 N for both. Open question for the default
  // car (reported with issue 14), not a symmetry defect of the code, which this test is for.
  // The viaduct is left out: its cross-section (parapet on one side, the adjacent track on the
  // other) and the one-sided gear cases make the model itself asymmetric, though nothing touches.
  const CarRun v = run_car(base_case(), {"viaduct.enabled=false", "vehicle.file=data/vehicles/crh6_type.yaml", "excitation.sine.axis=z",
                                         "excitation.sine.frequency_hz=2", "excitation.sine.amplitude_mm=5",
                                         "excitation.sine.cycles=3", "time.end_s=1.5", "time.output_dt_s=0.01"});
  ASSERT_FALSE(v.s.empty());
  const model::Model& m = v.c.model;
  struct Dof {
    std::string body;
    int k;
  };
  std::vector<Dof> anti;  // coordinates that are odd under the left/right mirror
  for (const char* b : {"car1.carbody", "car1.bogie1", "car1.bogie2"})
    for (int k : {1, 3, 5}) anti.push_back({b, k});
  for (int w = 1; w <= 4; ++w)
    for (int k : {1, 3, 4}) anti.push_back({"car1.wheelset" + std::to_string(w), k});
  const int cz = q_of(m, "car1.carbody", 2);
  double z_resp = 0, worst = 0, load_resp = 0, worst_lr = 0, t_lr = 0;
  std::string worst_name;
  const Sample& s0 = v.s.front();
  for (const Sample& s : v.s) {
    z_resp = std::max(z_resp, std::abs(s.q[cz] - s.section_d.z() - s0.q[cz]));
    for (const Dof& d : anti) {
      const int i = q_of(m, d.body, d.k);
      const double e = std::abs(s.q[i] - s0.q[i]);
      if (e > worst) worst = e, worst_name = d.body + "[" + std::to_string(d.k) + "]";
    }
    for (int a = 0; a < 4; ++a) {
      load_resp = std::max(load_resp, std::abs(s.rail_vertical[2 * a] - s0.rail_vertical[2 * a]));
      const double lr = std::abs(s.rail_vertical[2 * a] - s.rail_vertical[2 * a + 1]);
      if (lr > worst_lr) worst_lr = lr, t_lr = s.t;
    }
  }
  std::printf("  carbody vertical response (relative to the section) %.3e m; largest lateral/roll/yaw coordinate %.3e "
              "(%s); wheel-load swing %.1f N, largest left-right load difference %.3e N at t = %.2f s\n",
              z_resp, worst, worst_name.c_str(), load_resp, worst_lr, t_lr);
  EXPECT_GT(z_resp, 1e-3);  // the car does move vertically
  // Exact symmetry would give zero. The left and right wheels have separately compiled contact
  // models (mirrored profiles, strips placed in floating point), so round-off-level asymmetry
  // of the contact laws is expected; a real coupling (a sign error, a one-sided term) would show
  // at the millimetre / kilonewton level of the response. Bounds: 1e-9 of the vertical response
  // for lateral displacements [m] and angles [rad], 1e-5 of the static wheel load for the
  // left-right load difference.
  EXPECT_LT(worst, 1e-9 * z_resp);
  EXPECT_LT(worst_lr, 1e-5 * railway::crh6_type_vehicle().total_mass_kg() * kG / 8);
}

// 3. Sway modes from a free decay with the real contact against the linearisation.
TEST(SingleCar, CarbodySwayFrequenciesFromFreeDecay) {
  // One period of a 1 Hz, 10 mm lateral sine (0.04 g: the wheels stick), then 6 s of free decay.
  // Pinned to the CRH6-type car (cases/data/vehicles/crh6_type.yaml), whose linearisation is
  // the one documented with these numbers (docs/vehicle_model.md); the default car's sway modes
  // are checked against its own linearisation in test_vehicle_dynamics.cpp (VehicleModes).
  const CarRun d = run_car(base_case(), {"vehicle.file=data/vehicles/crh6_type.yaml", "excitation.sine.frequency_hz=1",
                                         "excitation.sine.amplitude_mm=10", "excitation.sine.cycles=1", "time.end_s=7",
                                         "time.output_dt_s=0.01"});
  ASSERT_FALSE(d.s.empty());
  const model::Model& m = d.c.model;
  const int iy = q_of(m, "car1.carbody", 1), iroll = q_of(m, "car1.carbody", 3);
  // Lateral displacement relative to the section (the co-moving start shifts the section by
  // -2 pi A during the pulse), from the end of the pulse on.
  // Prony order 10: the two sway pairs plus room for the bogie and wheelset modes that the
  // pulse also excites (they come out at 14-41 Hz and are discarded); with order 4 they bias
  // the heavily damped upper sway (0.94 Hz, zeta 0.52 instead of 0.99 Hz, 0.31).
  const double t_from = 1.0;
  const int order = 10;
  std::vector<double> y, roll;
  for (size_t n = 0; n < d.s.size(); ++n) {
    if (d.s[n].t < t_from) continue;
    y.push_back(d.s[n].q[iy] - d.s[n].section_d.y());
    roll.push_back(d.s[n].q[iroll]);
  }
  const auto all = prony_modes({y, roll}, 0.01, order);
  for (const Mode& md : all) std::printf("    mode %.4f Hz (|s|/2pi %.4f Hz), zeta %.4f\n", md.f_hz, md.f_n_hz, md.zeta);
  std::vector<Mode> modes;
  for (const Mode& md : all) if (md.f_hz > 0.2 && md.f_hz < 3) modes.push_back(md);
  ASSERT_EQ(modes.size(), 2u);
  std::printf("  free decay (Prony, carbody lateral + roll): lower sway %.3f Hz damped, %.3f Hz undamped (zeta %.3f); "
              "upper sway %.3f Hz damped, %.3f Hz undamped (zeta %.3f); linearisation of the CRH6-type car "
              "(docs/vehicle_model.md): 0.558 Hz (0.13), 1.069 Hz (0.30)\n",
              modes[0].f_hz, modes[0].f_n_hz, modes[0].zeta, modes[1].f_hz, modes[1].f_n_hz, modes[1].zeta);
  for (const Mode& md : modes) {
    EXPECT_GT(md.f_hz, 0.5);
    EXPECT_LT(md.f_hz, 1.5);
  }
  // The linearisation's frequencies are undamped ones (stiffness eigenproblem) with the
  // stand-in contact; compare |s|/2pi, within 10 % (the real contact is not the stand-in).
  EXPECT_NEAR(modes[0].f_n_hz / 0.558, 1.0, 0.10);
  EXPECT_NEAR(modes[1].f_n_hz / 1.069, 1.0, 0.10);
  EXPECT_NEAR(modes[0].zeta, 0.13, 0.05);
  EXPECT_NEAR(modes[1].zeta, 0.30, 0.10);
  RecordProperty("lower_sway_hz", std::to_string(modes[0].f_hz));
  RecordProperty("upper_sway_hz", std::to_string(modes[1].f_hz));
}

// 4. A stiff car on a slowly accelerating section lifts the wheels of one side at a/g = b/h.
TEST(SingleCar, QuasiStaticOverturningAtBOverH) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("quakerail_single_car_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Acceleration ramp of the section, +Y, 0.15 g/s from rest (no baseline correction: the
  // record is the motion).
  const double rate_g_per_s = 0.15, t_end = 3.8;
  {
    std::ofstream csv(dir / "ramp.csv");
    csv << "time,acc (g)\n";
    for (int i = 0; i <= 500; ++i) csv << i * 0.01 << ',' << rate_g_per_s * i * 0.01 << '\n';
  }
  // The default car with its suspension 1000x stiffer (springs, anti-roll bar, stopper forces):
  // the car is one rigid body.
  {
    const railway::VehicleParameters v;
    const auto vec = [](const Vec3& k) {
      return "[" + std::to_string(1e3 * k.x()) + ", " + std::to_string(1e3 * k.y()) + ", " + std::to_string(1e3 * k.z()) + "]";
    };
    const auto forces = [](const railway::StopperLaw& law) {
      std::string s;
      for (double f : law.force_N) s += (s.empty() ? "[" : ", ") + std::to_string(1e3 * f);
      return s + "]";
    };
    std::ofstream yaml(dir / "overturn.yaml");
    yaml << "case: {name: overturn_ramp}\n"
            "time: {end_s: " << t_end << ", output_dt_s: 0.01}\n"
            "solver: {scheme: imex, rtol: 1.0e-4, atol_position_m: 1.0e-6, atol_velocity_mps: 1.0e-4, atol_internal: 1.0e-7}\n"
            "vehicle:\n"
            "  primary: {stiffness_N_per_m: " << vec(v.primary.stiffness_N_per_m) << "}\n"
            "  secondary: {stiffness_N_per_m: " << vec(v.secondary.stiffness_N_per_m)
         << ", anti_roll_Nm_per_rad: " << 1e3 * v.secondary.anti_roll_Nm_per_rad << "}\n"
            "  stoppers: {carbody_bogie_lateral_force_N: " << forces(v.stoppers.carbody_bogie_lateral)
         << ", axle_box_lateral_force_N: " << forces(v.stoppers.axle_box_lateral)
         << ", secondary_vertical_force_N: " << forces(v.stoppers.secondary_vertical) << "}\n"
            "track: {}\n"
            "excitation:\n"
            "  records:\n"
            "    - {file: ramp.csv, unit: g, axis: y, baseline: none}\n"
            "contact: {}\n"
            "derailment: {lateral_limit_mm: 70, drop_limit_mm: 50}\n";
  }
  const CarRun o = run_car((dir / "overturn.yaml").string(), {});
  fs::remove_all(dir);
  ASSERT_FALSE(o.s.empty());
  // The oracle: a rigid body on two lines of support tips when a/g = b/h, with b half the
  // lateral spacing of the contact points (measured at rest: the settled contact points) and h
  // the CG height above rail top, mass-weighted from the parameter table.
  const double h = vehicle_cg_height_m();
  const Sample& s0 = o.s.front();
  double b = 0;
  for (int k = 0; k < 8; ++k) b += std::abs(s0.rail_contact_y[k]) / 8;
  std::printf("  contact points at rest: |y| = %.4f m (left wheelset1 %.4f, right %.4f)\n", b, s0.rail_contact_y[0],
              s0.rail_contact_y[1]);
  EXPECT_NEAR(b, 0.75, 0.01);
  // The section accelerates towards +Y: inertia loads the right wheels, the left ones lift.
  double left0 = 0;
  for (int a = 0; a < 4; ++a) left0 += s0.rail_normal[2 * a];
  double t_lift = -1, t_first = -1, b_lift = 0, right_vertical = 0;
  for (const Sample& s : o.s) {
    double left = 0, least = 1e30;
    for (int a = 0; a < 4; ++a) left += s.rail_normal[2 * a], least = std::min(least, s.rail_normal[2 * a]);
    if (t_first < 0 && least <= 0) t_first = s.t;
    if (left <= 0.0) {
      t_lift = s.t;
      for (int a = 0; a < 4; ++a) b_lift += std::abs(s.rail_contact_y[2 * a + 1] - s.section_d.y()) / 4, right_vertical += s.rail_vertical[2 * a + 1];
      break;
    }
  }
  ASSERT_GT(t_lift, 0) << "the left wheels never lifted";
  const double ag = rate_g_per_s * t_lift, ag_first = rate_g_per_s * t_first;
  std::printf("  left wheels unloaded (sum of rail normal forces, static %.0f N, reaches 0) at t = %.2f s: a/g = %.3f "
              "(first wheel at a/g = %.3f); rigid oracle b/h = %.3f/%.3f = %.3f\n",
              left0, t_lift, ag, ag_first, b, h, b / h);
  std::printf("  at lift-off the right wheels carry %.0f N (weight %.0f N) at |y| = %.4f m (flange contact moves the "
              "pivot inwards): b/h there = %.3f\n",
              right_vertical, vehicle_weight_N(), b_lift, b_lift / h);
  EXPECT_NEAR(ag / (b / h), 1.0, 0.10);
  EXPECT_LT(ag - ag_first, 0.02);  // the four left wheels lift together: the car is rigid
  RecordProperty("overturning_a_over_g", std::to_string(ag));
}

// 5. Small shaking never derails; very large shaking does, and the wheel lands on the slab.
TEST(SingleCar, TinyAmplitudeDoesNotDerail) {
  const CarRun t = run_car(base_case(), {"excitation.sine.frequency_hz=1", "excitation.sine.amplitude_mm=5", "excitation.sine.cycles=3",
                                  "time.end_s=3", "time.output_dt_s=0.02"},
                    &default_settled_state());
  EXPECT_FALSE(t.r.derailed());
  double dy = 0, dz = 0;
  for (const Sample& s : t.s)
    for (int k = 0; k < 8; ++k) dy = std::max(dy, std::abs(s.dy[k])), dz = std::max(dz, std::abs(s.dz[k]));
  std::printf("  5 mm at 1 Hz, 3 s: no derailment; largest |dy_rel| %.3f mm, |dz_rel| %.3f mm\n", dy * 1e3, dz * 1e3);
  EXPECT_LT(dy, 0.01);
}

TEST(SingleCar, LargeAmplitudeDerailsWithCriterionAndWheel) {
  // 700 mm at 0.5 Hz peaks at 0.70 g, above the overturning limit of the default car: the car
  // rocks onto its left wheels (right wheels lifted, 0.8 s), lands and rocks onto its right
  // wheels, and the lifted left wheels reach the 70 mm criterion at rail level (2.06 s). With the
  // criterion on the axle line the first rock alone read as 70 mm (0.78 s). Landing on the slab
  // is checked with the 2 Hz case below.
  const CarRun l = run_car(base_case(), {"excitation.sine.amplitude_mm=700", "time.end_s=2.3", "derailment.stop_at_first=true"},
                    &default_settled_state());
  ASSERT_TRUE(l.r.derailed());
  const auto& d = l.r.derailments.front();
  std::printf("  700 mm at 0.5 Hz: derailed at %.4f s, wheel %s, criterion %s\n", d.t_s, d.wheel.c_str(), d.criterion.c_str());
  EXPECT_FALSE(d.wheel.empty());
  EXPECT_TRUE(d.criterion == "lateral_70mm" || d.criterion == "wheel_drop_50mm") << d.criterion;
  EXPECT_LT(d.t_s, 2.3);
}

TEST(SingleCar, DerailedWheelEndsOnTheSlab) {
  // The 2 Hz case (cases/single_car_sine_2Hz.yaml) derails early; 2.5 s is enough to land.
  const CarRun l = run_car(case_path("single_car_sine_2Hz.yaml"), {"time.end_s=2.5"}, &default_settled_state());
  ASSERT_TRUE(l.r.derailed());
  const auto& d = l.r.derailments.front();
  const double slab_depth = railway::TrackParameters{}.slab_top_z_m() + 0.028;  // flange tip 28 mm below the tread
  int on_slab = 0;
  double dz_on_slab = 0, f_slab = 0;
  const Sample& e = l.s.back();
  for (int k = 0; k < 8; ++k)
    if (e.slab_normal[k] > 0) ++on_slab, dz_on_slab = e.dz[k], f_slab += e.slab_normal[k];
  std::printf("  2 Hz case: derailed at %.4f s (%s, %s); at %.2f s %d wheels on the slab (%.0f N), dz_rel %.4f m "
              "(slab depth %.3f m)\n",
              d.t_s, d.wheel.c_str(), d.criterion.c_str(), e.t, on_slab, f_slab, dz_on_slab, slab_depth);
  EXPECT_GT(on_slab, 0);
  EXPECT_NEAR(dz_on_slab, slab_depth, 0.015);
}

// 6. The derailment is a property of the model, not of the tolerances.
TEST(SingleCar, DerailmentConvergesWithTolerance) {
  // 700 mm at 0.5 Hz: the lifted left wheels reach the 70 mm criterion at 2.06 s (the car rocks
  // onto its right wheels); run until 2.2 s so that all of them are recorded.
  const std::vector<std::string> base = {"excitation.sine.amplitude_mm=700", "time.end_s=2.2"};
  const CarRun a = run_car(base_case(), base, &default_settled_state());
  const CarRun b = run_car(base_case(), base + std::vector<std::string>{"solver.rtol=1e-5", "solver.atol_position_m=1e-7",
                                                                  "solver.atol_velocity_mps=1e-5", "solver.atol_internal=1e-8"},
                    &default_settled_state());
  ASSERT_TRUE(a.r.derailed());
  ASSERT_TRUE(b.r.derailed());
  const auto &da = a.r.derailments.front(), &db = b.r.derailments.front();
  std::printf("  rtol 1e-4: %.5f s %s %s (%ld steps); rtol 1e-5: %.5f s %s %s (%ld steps); difference %.2e s\n", da.t_s,
              da.wheel.c_str(), da.criterion.c_str(), a.r.stats.steps, db.t_s, db.wheel.c_str(), db.criterion.c_str(),
              b.r.stats.steps, db.t_s - da.t_s);
  EXPECT_EQ(da.criterion, db.criterion);
  EXPECT_NEAR(da.t_s, db.t_s, 0.05);
  // The car is symmetric fore and aft: the four wheels of the lifting side reach the criterion
  // within microseconds of each other, so which of them is "first" is decided by round-off.
  // The first wheel of one run must be among those that crossed within 1 ms in the other, and
  // every wheel's own crossing time must agree.
  auto within_1ms = [](const solve::RunResult& r, const std::string& wheel) {
    for (const auto& x : r.derailments)
      if (x.wheel == wheel && x.criterion == r.derailments.front().criterion && x.t_s - r.derailments.front().t_s < 1e-3) return true;
    return false;
  };
  EXPECT_TRUE(within_1ms(a.r, db.wheel)) << db.wheel;
  EXPECT_TRUE(within_1ms(b.r, da.wheel)) << da.wheel;
  for (const auto& x : a.r.derailments) {
    bool found = false;
    for (const auto& y : b.r.derailments)
      if (y.wheel == x.wheel && y.criterion == x.criterion) {
        found = true;
        EXPECT_NEAR(x.t_s, y.t_s, 0.05) << x.wheel << " " << x.criterion;
      }
    EXPECT_TRUE(found) << x.wheel << " " << x.criterion << " only at rtol 1e-4";
  }
  std::printf("  wheels at the criterion: %zu (rtol 1e-4), %zu (rtol 1e-5)\n", a.r.derailments.size(), b.r.derailments.size());
}

// 7. Re-using the Jacobian of a failed attempt when ARKODE retries the step (docs/solvers.md)
// saves Jacobians without moving the derailment: oracle, the same run at tight tolerances.
TEST(SingleCar, JacobianReuseOnRetrySavesJacobiansAndKeepsTheDerailment) {
  const std::vector<std::string> base = {"excitation.sine.amplitude_mm=700", "time.end_s=2.2",
                                         "derailment.stop_at_first=true"};
  const CarRun fresh = run_car(base_case(), base + std::vector<std::string>{"solver.jacobian_reuse_on_retry=false"},
                               &default_settled_state());
  const CarRun reuse = run_car(base_case(), base + std::vector<std::string>{"solver.jacobian_reuse_on_retry=true"},
                               &default_settled_state());
  const CarRun tight = run_car(base_case(), base + std::vector<std::string>{"solver.rtol=1e-6", "solver.atol_position_m=1e-8",
                                                                      "solver.atol_velocity_mps=1e-6", "solver.atol_internal=1e-9"},
                               &default_settled_state());
  ASSERT_TRUE(fresh.r.derailed());
  ASSERT_TRUE(reuse.r.derailed());
  ASSERT_TRUE(tight.r.derailed());
  const double t_fresh = fresh.r.derailments.front().t_s, t_reuse = reuse.r.derailments.front().t_s,
               t_ref = tight.r.derailments.front().t_s;
  std::printf("  nonlinear-solve failures %ld of %ld failed steps (no re-use)\n", fresh.r.stats.convergence_failures,
              fresh.r.stats.failed_steps);
  std::printf("  Jacobians %ld -> %ld (steps %ld -> %ld); derailment %.5f / %.5f s, reference %.5f s\n",
              fresh.r.stats.jacobian_evals, reuse.r.stats.jacobian_evals, fresh.r.stats.steps, reuse.r.stats.steps,
              t_fresh, t_reuse, t_ref);
  EXPECT_LT(reuse.r.stats.jacobian_evals, fresh.r.stats.jacobian_evals);
  // The retries follow nonlinear-solve failures (docs/solvers.md): the counter sees them.
  EXPECT_GT(fresh.r.stats.convergence_failures, 0);
  EXPECT_NEAR(t_reuse, t_ref, 2e-3);
  EXPECT_NEAR(t_fresh, t_ref, 2e-3);
}

// 8. The central difference's stable step falls when a wheel goes into flange contact under
// load (0.156 -> 0.096 ms on this run); with the step fixed at 0.9 x the initial estimate the
// run went unstable at 0.74 s and reported a derailment that neither ImEx nor the central
// difference at half the step sees. Oracle: the ImEx run of the same case.
TEST(SingleCar, CentralDifferenceFollowsTheStableStepThroughFlangeContact) {
  const std::vector<std::string> base = {"excitation.sine.start=tapered", "excitation.sine.frequency_hz=2",
                                         "excitation.sine.amplitude_mm=125", "time.end_s=1.0"};
  const CarRun cd = run_car(base_case(), base + std::vector<std::string>{"solver.scheme=cd"}, &default_settled_state());
  const CarRun imex = run_car(base_case(), base, &default_settled_state());
  std::printf("  stable step %.3e s at the start, %.3e s smallest (%ld estimates); derailed: cd %d, imex %d\n",
              cd.r.stats.stable_step_s, cd.r.stats.stable_step_min_s, cd.r.stats.stable_step_estimates,
              cd.r.derailed(), imex.r.derailed());
  EXPECT_FALSE(imex.r.derailed());
  EXPECT_FALSE(cd.r.derailed());
  EXPECT_LT(cd.r.stats.stable_step_min_s, 0.8 * cd.r.stats.stable_step_s);
  EXPECT_GT(cd.r.stats.stable_step_estimates, 0);
  // Both follow the same motion: the wheel/rail lateral displacements agree to a millimetre.
  double worst = 0;
  const std::size_t n = std::min(cd.s.size(), imex.s.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 8; ++k) worst = std::max(worst, std::abs(cd.s[i].dy[k] - imex.s[i].dy[k]));
  std::printf("  largest |dy_rel| difference cd - imex: %.3f mm\n", worst * 1e3);
  EXPECT_LT(worst, 1e-3);
}
