// Test helper: keeps every sample (time, state, element outputs) and event of a run in memory.
#pragma once

#include <vector>

#include "quakerail/solve/simulation.hpp"

namespace quakerail::test {

struct Sample {
  double t;
  std::vector<double> y;
  std::vector<double> ml_force, ml_stroke, wd_force, wd_stroke;
  std::vector<Vec3> sd_force_F;
  std::vector<model::CouplerState> couplers;
};

class RecordingObserver : public solve::Observer {
 public:
  explicit RecordingObserver(const model::Model& m) : model_(m), ws_(m), ydot_(m.n_state()) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    // Element outputs at the sample: one RHS evaluation in the observer's own workspace.
    model::rhs(model_, modes, model::Part::All, t, y, ydot_.data(), ws_);
    samples.push_back({t, std::vector<double>(y, y + model_.n_state()), ws_.ml_force, ws_.ml_stroke,
                       ws_.wd_force, ws_.wd_stroke, ws_.sd_force_F, ws_.cp_state});
    last_modes = modes;
  }
  void event(const model::EventRecord& ev) override { events.push_back(ev); }
  /// Every intermediate result (element and contact forces) of an RHS evaluation at the last
  /// sample, in the observer's workspace.
  const model::Workspace& at_last_sample() {
    const Sample& s = samples.back();
    model::rhs(model_, last_modes, model::Part::All, s.t, s.y.data(), ydot_.data(), ws_);
    return ws_;
  }
  std::vector<Sample> samples;
  std::vector<model::EventRecord> events;
  model::Modes last_modes;  // the modes at the last sample

 private:
  const model::Model& model_;
  model::Workspace ws_;
  std::vector<double> ydot_;
};

// A free body with a diagonal inertia at a given position.
inline model::Body free_body(const std::string& name, double mass, const Vec3& inertia_diag,
                             const Vec3& p) {
  model::Body b;
  b.name = name;
  b.kind = model::BodyKind::Free6;
  b.mass_kg = mass;
  b.inertia_B = inertia_diag.asDiagonal();
  b.position0_W = p;
  return b;
}

// A spring-damper "hanger" from a point of body `from` (in its axes, which are also the spring's
// frame) to the centre of mass of body `to`.
inline model::SpringDamper hanger_spring(int from, const Vec3& point_B, int to, const Vec3& stiffness_N_per_m,
                                         const Vec3& damping_Ns_per_m = Vec3::Zero()) {
  model::SpringDamper s;
  s.name = "hanger";
  s.a = {from, point_B};
  s.b = {to, Vec3::Zero()};
  s.frame_body = from;
  s.stiffness_N_per_m = stiffness_N_per_m;
  s.damping_Ns_per_m = damping_Ns_per_m;
  return s;
}

inline model::Body ground_body(const std::string& name, int motion = -1) {
  model::Body b;
  b.name = name;
  b.kind = model::BodyKind::Prescribed;
  b.motion = motion;
  return b;
}

}  // namespace quakerail::test
