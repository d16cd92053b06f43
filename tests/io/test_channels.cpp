// Output channels (issue 18, item 4) against independent oracles: the static wheel load Q of a
// car at rest from the parameter table's mass distribution (Y ~ 0, dQ/Q ~ 0), the wheel lift of
// a wheelset raised by a known height, the section acceleration against -A w^2 sin(w t), and
// the floor velocity and acceleration against finite differences of the output displacement.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "quakerail/io/case_file.hpp"
#include "quakerail/io/channels.hpp"
#include "quakerail/railway/parameters.hpp"
#include "quakerail/solve/simulation.hpp"

using namespace quakerail;

namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;

std::string flagship() { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/single_car_sine_0p5Hz_520mm.yaml"; }

// Channel values by name at one state.
std::map<std::string, double> channel_values(const io::Case& c, double t, const std::vector<double>& y) {
  io::ChannelEvaluator eval(c.model, c.sites, io::all_channels(c.model, c.sites));
  model::Workspace ws(c.model);
  const model::Modes modes = model::modes_from_state(c.model, t, y.data(), ws);
  eval.evaluate(t, y.data(), modes);
  std::map<std::string, double> out;
  for (size_t i = 0; i < eval.channels().size(); ++i) out[eval.channels()[i].name] = eval.values()[i];
  return out;
}

const char* kWheels[8] = {"car1.wheelset1.left", "car1.wheelset1.right", "car1.wheelset2.left", "car1.wheelset2.right",
                          "car1.wheelset3.left", "car1.wheelset3.right", "car1.wheelset4.left", "car1.wheelset4.right"};

struct Settled {
  io::Case c;
  std::vector<double> y;
};
const Settled& settled_car() {
  static const Settled s = [] {
    Settled out{io::load_case(flagship(), {"excitation.sine.amplitude_mm=0"}), {}};
    out.y = model::reference_state(out.c.model);
    const auto eq = solve::solve_static_equilibrium(out.c.model, 0.0, out.y);
    EXPECT_TRUE(eq.converged) << eq.message;
    return out;
  }();
  return s;
}

TEST(Channels, GroupsAndUnits) {
  const io::Case& c = settled_car().c;
  const auto all = io::all_channels(c.model, c.sites);
  int yq = 0, floor = 0;
  for (const auto& ch : all) {
    EXPECT_FALSE(ch.unit.empty()) << ch.name;
    yq += ch.name.size() > 4 && ch.name.substr(ch.name.size() - 4) == ".Y_Q";
    floor += ch.group == io::ChannelGroup::Floor;
  }
  EXPECT_EQ(yq, 8);
  EXPECT_EQ(floor, 2 * 6);  // two floor points: dy dz vy vz ay az
  const auto safety = io::select_channels(all, {io::ChannelGroup::Safety});
  for (const auto& ch : safety) EXPECT_EQ(ch.group, io::ChannelGroup::Safety);
  EXPECT_EQ(safety.size(), 8u * 5);  // dy_rel, dz_rel, Y_Q, dQ_Q, lift per wheel
}

// A car at rest on straight track: every wheel carries its share of the weight, from the
// parameter table (not the built model): g (m_carbody/8 + m_bogie/4 + m_wheelset/2).
TEST(Channels, StaticCarWheelLoads) {
  const Settled& s = settled_car();
  const auto v = channel_values(s.c, 0.0, s.y);
  const railway::VehicleParameters p;
  const double q_hand = kG * (p.carbody.mass_kg / 8 + p.bogie.mass_kg / 4 + p.wheelset.mass_kg / 2);
  double q_sum = 0;
  for (int w = 0; w < 8; ++w) {
    const std::string n = kWheels[w];
    const double q = v.at(n + ".Q_N");
    q_sum += q;
    EXPECT_NEAR(q, q_hand, 2e-3 * q_hand) << n;
    EXPECT_NEAR(v.at(n + ".dQ_Q"), (q_hand - q) / q_hand, 1e-12) << n;
    EXPECT_NEAR(v.at(n + ".dQ_Q"), 0.0, 2e-3) << n;
    // Y: no lateral load, the wheels only push apart on their coned treads (Y/Q about the
    // tangent of the contact angle, same on both wheels of an axle).
    EXPECT_LT(std::fabs(v.at(n + ".Y_Q")), 0.06) << n;
    EXPECT_NEAR(v.at(n + ".Y_Q"), v.at(n + ".Y_N") / q, 1e-12) << n;
    EXPECT_EQ(v.at(n + ".lift_m"), 0.0) << n;
  }
  for (int a = 0; a < 4; ++a)
    EXPECT_NEAR(v.at(std::string(kWheels[2 * a]) + ".Y_N"), v.at(std::string(kWheels[2 * a + 1]) + ".Y_N"), 1.0) << "axle " << a + 1;
  EXPECT_NEAR(q_sum, kG * p.total_mass_kg(), 1e-3 * kG * p.total_mass_kg());
  // At rest nothing accelerates.
  for (const char* f : {"car1.floor.bogie1", "car1.floor.bogie2"})
    for (const char* k : {".ay_mps2", ".az_mps2", ".vy_mps", ".vz_mps"}) EXPECT_NEAR(v.at(std::string(f) + k), 0.0, 1e-6) << f << k;
}

// Wheelset 1 raised by 3 mm, then by 4 mm: its wheels lift by the raise less at most the
// contact penetration at rest (the crown is not exactly the deepest point), one more millimetre
// lifts them one more millimetre; they carry nothing (dQ/Q = 1, Y/Q undefined).
TEST(Channels, WheelLiftOfARaisedWheelset) {
  const Settled& s = settled_car();
  const model::Model& m = s.c.model;
  model::Workspace ws(m);
  const model::Modes modes = model::modes_from_state(m, 0.0, s.y.data(), ws);
  std::vector<double> ydot(m.n_state());
  model::rhs(m, modes, model::Part::All, 0.0, s.y.data(), ydot.data(), ws);
  auto raised = [&](double dz) {
    std::vector<double> y = s.y;
    y[m.bodies[m.body_index("car1.wheelset1")].q_offset + 2] += dz;
    return channel_values(s.c, 0.0, y);
  };
  const auto v3 = raised(3e-3), v4 = raised(4e-3);
  for (int w = 0; w < 2; ++w) {
    const std::string n = kWheels[w];
    double pen = 0;
    for (const auto& z : ws.wc_result[w].zone) pen = std::max(pen, z.penetration);
    ASSERT_EQ(m.wheel_contacts[w].name, n);
    EXPECT_GT(pen, 0.0);
    EXPECT_GE(v3.at(n + ".lift_m"), 3e-3 - pen) << n;
    EXPECT_LE(v3.at(n + ".lift_m"), 3e-3) << n;
    EXPECT_NEAR(v4.at(n + ".lift_m") - v3.at(n + ".lift_m"), 1e-3, 1e-6) << n;
    EXPECT_EQ(v3.at(n + ".Q_N"), 0.0);
    EXPECT_EQ(v3.at(n + ".dQ_Q"), 1.0);
    EXPECT_TRUE(std::isnan(v3.at(n + ".Y_Q")));
  }
  EXPECT_EQ(v3.at(std::string(kWheels[2]) + ".lift_m"), 0.0);
}

// Records every channel at every output time.
class Recorder : public solve::Observer {
 public:
  explicit Recorder(const io::Case& c) : eval_(c.model, c.sites, io::all_channels(c.model, c.sites)) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    eval_.evaluate(t, y, modes);
    ts.push_back(t);
    rows.push_back(eval_.values());
  }
  int column(const std::string& name) const {
    for (size_t i = 0; i < eval_.channels().size(); ++i)
      if (eval_.channels()[i].name == name) return static_cast<int>(i);
    ADD_FAILURE() << "no channel " << name;
    return 0;
  }
  std::vector<double> ts;
  std::vector<std::vector<double>> rows;

 private:
  io::ChannelEvaluator eval_;
};

// A 2 Hz, 20 mm lateral sine under the car: the section's acceleration is -A w^2 sin(w t)
// (co-moving start), and the floor's velocity and acceleration are the first and second central
// differences of its output displacement.
TEST(Channels, AccelerationsAreSecondDerivativesOfPositions) {
  const double A = 0.020, f = 2.0, w = 2 * kPi * f, dt = 2e-3;
  io::Case c = io::load_case(flagship(), {"excitation.sine.amplitude_mm=20", "excitation.sine.frequency_hz=2",
                                          "time.end_s=0.6", "time.output_dt_s=0.002", "solver.rtol=1e-7",
                                          "solver.atol_position_m=1e-9", "solver.atol_velocity_mps=1e-7"});
  const Settled& s = settled_car();
  Recorder rec(c);
  const auto r = solve::simulate(c.model, c.solver, c.run, s.y, &rec);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_GT(rec.ts.size(), 250u);
  const int sd = rec.column("car1.section.dy_m"), sv = rec.column("car1.section.vy_mps"), sa = rec.column("car1.section.ay_mps2");
  for (size_t i = 0; i < rec.ts.size(); ++i) {
    const double t = rec.ts[i];
    EXPECT_NEAR(rec.rows[i][sa], -A * w * w * std::sin(w * t), 1e-9 * A * w * w) << t;
  }
  // Finite differences (h = 2 ms): truncation (w h)^2 / 12 ~ 5e-5 of the value.
  double peak_floor = 0, err_v = 0, err_a = 0, err_sec = 0;
  for (const char* axis : {"y", "z"}) {
    const std::string base = std::string("car1.floor.bogie1.");
    const int d = rec.column(base + "d" + axis + "_m"), v = rec.column(base + "v" + axis + "_mps"), a = rec.column(base + "a" + axis + "_mps2");
    for (size_t i = 1; i + 1 < rec.ts.size(); ++i) {
      const double d2 = (rec.rows[i + 1][d] - 2 * rec.rows[i][d] + rec.rows[i - 1][d]) / (dt * dt);
      const double d1 = (rec.rows[i + 1][d] - rec.rows[i - 1][d]) / (2 * dt);
      peak_floor = std::max(peak_floor, std::fabs(rec.rows[i][a]));
      err_a = std::max(err_a, std::fabs(d2 - rec.rows[i][a]));
      err_v = std::max(err_v, std::fabs(d1 - rec.rows[i][v]));
    }
  }
  for (size_t i = 1; i + 1 < rec.ts.size(); ++i) {
    const double d2 = (rec.rows[i + 1][sd] - 2 * rec.rows[i][sd] + rec.rows[i - 1][sd]) / (dt * dt);
    err_sec = std::max(err_sec, std::fabs(d2 - rec.rows[i][sa]) + std::fabs((rec.rows[i + 1][sd] - rec.rows[i - 1][sd]) / (2 * dt) - rec.rows[i][sv]));
  }
  std::printf("  floor peak |a| %.3f m/s^2, max |d2x - a| %.2e m/s^2, max |dx - v| %.2e m/s; section %.2e\n", peak_floor,
              err_a, err_v, err_sec);
  EXPECT_GT(peak_floor, 0.05);
  EXPECT_LT(err_a, 0.02 * peak_floor);
  EXPECT_LT(err_v, 1e-4);
  EXPECT_LT(err_sec, 1e-3);
}

}  // namespace
