// Output channels: the list of a model's channels by group, and their values at an output time.
#include "quakerail/io/channels.hpp"

#include "quakerail/model/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace quakerail::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Y/Q is not defined while the wheel carries (almost) nothing: below this share of Q_static it is NaN.
constexpr double kYqMinLoadShare = 0.01;
// The lift ray starts this far below the rail top point, so it starts outside the wheel [m].
constexpr double kLiftRayBackoff_m = 0.02;

const char* const kGroupNames[kChannelGroupCount] = {"bodies", "section", "floor", "elements", "couplers", "wheels", "safety"};
const char* const kGroupDocs[kChannelGroupCount] = {
    "pose of every free body and wheelset (generalized coordinates)",
    "displacement, velocity and acceleration of every moving prescribed body (track sections), world axes; for a responding deck also the SDOF's relative displacement, velocity, acceleration, the ground acceleration, the restoring force and u/u_y",
    "carbody floor above each bogie centre: lateral and vertical displacement, velocity, acceleration, track axes",
    "force and stroke of every spring-damper, stopper and windowed damper",
    "coupler buffer forces, bar force and buffer strokes",
    "wheel/rail and wheel/slab contact forces per wheel, Y and Q",
    "derailment measures per wheel: relative displacement at rail level, Y/Q, dQ/Q, wheel lift"};

// Rail targets' force on wheel contact k, world axes [N].
Vec3 rail_force_W(const model::Model& m, const model::Workspace& ws, int k) {
  const auto& c = m.wheel_contacts[k];
  Vec3 f = Vec3::Zero();
  for (size_t t = 0; t < c.targets.size(); ++t)
    if (c.contact->targets[t]->kind == contact::TargetKind::Rail)
      f += ws.R_WB[c.targets[t].body] * c.targets[t].R_B * ws.wc_result[k].wrench[t].force;
  return f;
}

const Mat3& track_axes(const model::Workspace& ws, int frame_body) {
  static const Mat3 identity = Mat3::Identity();
  return frame_body >= 0 ? ws.R_WB[frame_body] : identity;
}

// Y (wheel on rail, lateral, positive towards the field side) and Q (wheel on rail, vertical,
// positive downwards), track axes [N].
Vec2 wheel_yq(const model::Model& m, const model::Workspace& ws, const WheelLoad& w) {
  const Vec3 f_T = track_axes(ws, w.frame_body).transpose() * rail_force_W(m, ws, w.contact);
  const double outward = w.side == 0 ? 1.0 : -1.0;
  return Vec2(-outward * f_T.y(), f_T.z());
}

// Vertical clearance between the rail top point and the wheel surface above it [m]: a ray up
// the track Z axis from just below the rail top against the wheel mesh; 0 while touching, NaN if
// no part of the wheel is above the rail top (derailed beside it).
double wheel_lift(const model::Model& m, const model::Workspace& ws, const WheelLoad& w) {
  const auto& c = m.wheel_contacts[w.contact];
  if (!c.contact->wheel_scene) return kNaN;
  for (size_t t = 0; t < c.targets.size(); ++t) {
    if (c.contact->targets[t]->kind != contact::TargetKind::Rail) continue;
    const model::BodyFrame& f = c.targets[t];
    const Vec3 p_top_W = ws.p_W[f.body] + ws.R_WB[f.body] * f.p_B;
    const Vec3 up_W = track_axes(ws, w.frame_body).col(2);
    const Mat3& R_WS = ws.R_WB[c.wheelset];
    const Vec3 p_wheel_W = ws.p_W[c.wheelset] + R_WS * c.wheel_origin_B;
    // Two rays just beside the point (a ray through a mesh edge can slip between triangles):
    // 0.25 mm along the track changes the height under the wheel by 4e-8 m.
    const Mat3& R_T = track_axes(ws, w.frame_body);
    double d = std::numeric_limits<double>::infinity();
    for (const double sx : {1.0, -1.0}) {
      const Vec3 side = sx * (0.25e-3 * R_T.col(0) + 0.0137e-3 * R_T.col(1));
      const Vec3 origin = R_WS.transpose() * (p_top_W + side - kLiftRayBackoff_m * up_W - p_wheel_W);
      d = std::min(d, contact::wheel_mesh_ray(*c.contact, origin, R_WS.transpose() * up_W, 1.0));
    }
    if (!std::isfinite(d)) return kNaN;
    return std::max(0.0, d - kLiftRayBackoff_m);
  }
  return kNaN;
}

// Displacement from the reference pose, velocity and acceleration of a body point, world axes.
Vec3 point_motion(const model::Model& m, const model::Workspace& ws, const std::vector<double>& ydot,
                  const OutputPoint& p, int what) {
  const model::Body& b = m.bodies[p.body];
  const Mat3& R = ws.R_WB[p.body];
  const Vec3& w = ws.w_B[p.body];
  if (what == 0) {
    const Mat3 R0 = model::rotation_from_cardan(b.angles0.x(), b.angles0.y(), b.angles0.z());
    return ws.p_W[p.body] + R * p.p_B - (b.position0_W + R0 * p.p_B);
  }
  if (what == 1) return ws.v_W[p.body] + R * w.cross(p.p_B);
  // a_P = a_CG + R (dw/dt x r + w x (w x r)); a free body's v block is [v_W; w_B].
  const double* a = ydot.data() + b.v_offset;
  const Vec3 a_cg(a[0], a[1], a[2]);
  Vec3 alpha_B = Vec3::Zero();
  if (b.ndof == 6) alpha_B = Vec3(a[3], a[4], a[5]);
  return a_cg + R * (alpha_B.cross(p.p_B) + w.cross(w.cross(p.p_B)));
}

}  // namespace

const char* group_name(ChannelGroup g) { return kGroupNames[static_cast<int>(g)]; }
const char* group_description(ChannelGroup g) { return kGroupDocs[static_cast<int>(g)]; }
const std::vector<std::string>& group_names() {
  static const std::vector<std::string> names(kGroupNames, kGroupNames + kChannelGroupCount);
  return names;
}

ChannelSites railway_channel_sites(const model::Model& m, double floor_height_m) {
  ChannelSites s;
  const double g = m.gravity_W.norm();
  for (int car = 1;; ++car) {
    const std::string prefix = "car" + std::to_string(car) + ".";
    const int cb = m.body_index(prefix + "carbody"), section = m.body_index(prefix + "section");
    if (cb < 0) break;
    // Floor above each bogie centre; the track frame's rail top is world z = 0 at the reference.
    for (int j = 1; j <= 2; ++j) {
      const int bg = m.body_index(prefix + "bogie" + std::to_string(j));
      if (bg < 0) continue;
      const Vec3 p_W(m.bodies[bg].position0_W.x(), 0.0, floor_height_m);
      const Mat3 R0 = model::rotation_from_cardan(m.bodies[cb].angles0.x(), m.bodies[cb].angles0.y(), m.bodies[cb].angles0.z());
      s.floor_points.push_back({prefix + "floor.bogie" + std::to_string(j), cb,
                                R0.transpose() * (p_W - m.bodies[cb].position0_W), section});
    }
    // Static wheel loads from the mass distribution.
    const int bg1 = m.body_index(prefix + "bogie1");
    const int ws1 = m.body_index(prefix + "wheelset1");
    if (bg1 < 0 || ws1 < 0) continue;
    const double q_static =
        g * (m.bodies[cb].mass_kg / 8 + m.bodies[bg1].mass_kg / 4 + m.bodies[ws1].mass_kg / 2);
    for (size_t k = 0; k < m.wheel_contacts.size(); ++k) {
      const std::string& n = m.wheel_contacts[k].name;
      if (n.rfind(prefix, 0) != 0) continue;
      const bool left = n.size() >= 5 && n.compare(n.size() - 5, 5, ".left") == 0;
      s.wheels.push_back({static_cast<int>(k), left ? 0 : 1, q_static, section});
    }
  }
  return s;
}

std::vector<Channel> all_channels(const model::Model& m, const ChannelSites& sites) {
  using S = Channel::Source;
  using G = ChannelGroup;
  std::vector<Channel> ch;
  auto add = [&](std::string name, std::string unit, G g, S s, int index, int component) {
    ch.push_back({std::move(name), std::move(unit), g, s, index, component});
  };
  static const char* free_q[] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};
  static const char* ws_q[] = {"x_m", "y_m", "z_m", "roll_rad", "yaw_rad"};
  static const char* axes[] = {"x", "y", "z"};
  // bodies
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const auto& b = m.bodies[i];
    if (b.kind == model::BodyKind::Prescribed) continue;
    for (int k = 0; k < b.ndof; ++k) {
      const std::string q = b.ndof == 6 ? free_q[k] : b.ndof == 5 ? ws_q[k] : "u_y_m";
      add(b.name + "." + q, q.back() == 'm' ? "m" : "rad", G::Bodies, S::BodyQ, static_cast<int>(i), k);
    }
  }
  // section
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const auto& b = m.bodies[i];
    if (b.kind != model::BodyKind::Prescribed || b.motion < 0) continue;
    const int bi = static_cast<int>(i);
    for (int k = 0; k < 3; ++k) add(b.name + ".d" + axes[k] + "_m", "m", G::Section, S::PrescribedDisp, bi, k);
    for (int k = 0; k < 3; ++k) add(b.name + ".v" + axes[k] + "_mps", "m/s", G::Section, S::PrescribedVel, bi, k);
    for (int k = 0; k < 3; ++k) add(b.name + ".a" + axes[k] + "_mps2", "m/s^2", G::Section, S::PrescribedAcc, bi, k);
  }
  // responding decks: absolute motion as for a prescribed section, then the SDOF's own channels
  for (size_t i = 0; i < m.deck_sdofs.size(); ++i) {
    const int bi = m.deck_sdofs[i].body, di = static_cast<int>(i);
    const std::string& n = m.bodies[bi].name;
    for (int k = 0; k < 3; ++k) add(n + ".d" + axes[k] + "_m", "m", G::Section, S::PrescribedDisp, bi, k);
    for (int k = 0; k < 3; ++k) add(n + ".v" + axes[k] + "_mps", "m/s", G::Section, S::PrescribedVel, bi, k);
    for (int k = 0; k < 3; ++k) add(n + ".a" + axes[k] + "_mps2", "m/s^2", G::Section, S::DeckAcc, di, k);
    add(n + ".ground_ay_mps2", "m/s^2", G::Section, S::GroundAcc, di, 0);
    add(n + ".u_y_m", "m", G::Section, S::DeckU, di, 0);
    add(n + ".du_y_mps", "m/s", G::Section, S::DeckDu, di, 0);
    add(n + ".ddu_y_mps2", "m/s^2", G::Section, S::DeckDdu, di, 0);
    add(n + ".restoring_force_y_N", "N", G::Section, S::DeckForce, di, 0);
    add(n + ".ductility_y", "1", G::Section, S::DeckDuctility, di, 0);
  }
  // floor
  for (size_t i = 0; i < sites.floor_points.size(); ++i) {
    const std::string& n = sites.floor_points[i].name;
    const int pi = static_cast<int>(i);
    for (int k = 1; k < 3; ++k) add(n + ".d" + axes[k] + "_m", "m", G::Floor, S::PointDisp, pi, k);
    for (int k = 1; k < 3; ++k) add(n + ".v" + axes[k] + "_mps", "m/s", G::Floor, S::PointVel, pi, k);
    for (int k = 1; k < 3; ++k) add(n + ".a" + axes[k] + "_mps2", "m/s^2", G::Floor, S::PointAcc, pi, k);
  }
  // elements
  for (size_t i = 0; i < m.spring_dampers.size(); ++i) {
    const int ei = static_cast<int>(i);
    for (int k = 0; k < 3; ++k) add(m.spring_dampers[i].name + ".f" + axes[k] + "_N", "N", G::Elements, S::SpringForce, ei, k);
    for (int k = 0; k < 3; ++k) add(m.spring_dampers[i].name + ".d" + axes[k] + "_m", "m", G::Elements, S::SpringStroke, ei, k);
  }
  for (size_t i = 0; i < m.multilinear_springs.size(); ++i) {
    add(m.multilinear_springs[i].name + ".force_N", "N", G::Elements, S::MlForce, static_cast<int>(i), 0);
    add(m.multilinear_springs[i].name + ".stroke_m", "m", G::Elements, S::MlStroke, static_cast<int>(i), 0);
  }
  for (size_t i = 0; i < m.windowed_dampers.size(); ++i) {
    add(m.windowed_dampers[i].name + ".force_N", "N", G::Elements, S::WdForce, static_cast<int>(i), 0);
    add(m.windowed_dampers[i].name + ".stroke_m", "m", G::Elements, S::WdStroke, static_cast<int>(i), 0);
    add(m.windowed_dampers[i].name + ".active", "1", G::Elements, S::WdActive, static_cast<int>(i), 0);
  }
  // couplers
  for (size_t i = 0; i < m.couplers.size(); ++i) {
    const std::string& n = m.couplers[i].name;
    const int ci = static_cast<int>(i);
    for (int k = 0; k < 3; ++k) add(n + ".buffer_1.f" + axes[k] + "_N", "N", G::Couplers, S::CouplerForce1, ci, k);
    for (int k = 0; k < 3; ++k) add(n + ".buffer_2.f" + axes[k] + "_N", "N", G::Couplers, S::CouplerForce2, ci, k);
    add(n + ".bar_force_N", "N", G::Couplers, S::CouplerBar, ci, 0);
    add(n + ".buffer_1.stroke_m", "m", G::Couplers, S::CouplerStroke, ci, 0);
    add(n + ".buffer_2.stroke_m", "m", G::Couplers, S::CouplerStroke, ci, 1);
  }
  // wheels
  for (size_t i = 0; i < m.wheel_contacts.size(); ++i) {
    const std::string& n = m.wheel_contacts[i].name;
    const int wi = static_cast<int>(i);
    add(n + ".rail_normal_N", "N", G::Wheels, S::WheelRailNormal, wi, 0);
    add(n + ".rail_lateral_N", "N", G::Wheels, S::WheelRailLateral, wi, 0);
    add(n + ".flange_contact", "1", G::Wheels, S::WheelFlange, wi, 0);
    add(n + ".slab_normal_N", "N", G::Wheels, S::WheelSlabNormal, wi, 0);
  }
  for (size_t i = 0; i < sites.wheels.size(); ++i) {
    const std::string& n = m.wheel_contacts[sites.wheels[i].contact].name;
    add(n + ".Y_N", "N", G::Wheels, S::WheelY, static_cast<int>(i), 0);
    add(n + ".Q_N", "N", G::Wheels, S::WheelQ, static_cast<int>(i), 0);
  }
  // safety
  for (size_t i = 0; i < m.derailment_monitors.size(); ++i) {
    add(m.derailment_monitors[i].name + ".dy_rel_m", "m", G::Safety, S::WheelRailDy, static_cast<int>(i), 0);
    add(m.derailment_monitors[i].name + ".dz_rel_m", "m", G::Safety, S::WheelRailDz, static_cast<int>(i), 0);
  }
  for (size_t i = 0; i < sites.wheels.size(); ++i) {
    const std::string& n = m.wheel_contacts[sites.wheels[i].contact].name;
    add(n + ".Y_Q", "1", G::Safety, S::WheelYQ, static_cast<int>(i), 0);
    add(n + ".dQ_Q", "1", G::Safety, S::WheelDQQ, static_cast<int>(i), 0);
    add(n + ".lift_m", "m", G::Safety, S::WheelLift, static_cast<int>(i), 0);
  }
  return ch;
}

std::vector<Channel> select_channels(const std::vector<Channel>& all, const std::vector<ChannelGroup>& groups) {
  std::vector<Channel> out;
  for (const Channel& c : all)
    if (std::find(groups.begin(), groups.end(), c.group) != groups.end()) out.push_back(c);
  return out;
}

ChannelEvaluator::ChannelEvaluator(const model::Model& m, ChannelSites sites, std::vector<Channel> channels)
    : model_(m), sites_(std::move(sites)), channels_(std::move(channels)), ws_(m), ydot_(m.n_state()),
      values_(channels_.size(), 0.0) {}

void ChannelEvaluator::evaluate(double t, const double* y, const model::Modes& modes) {
  // Element outputs and accelerations at this instant: one RHS evaluation in our own workspace.
  model::rhs(model_, modes, model::Part::All, t, y, ydot_.data(), ws_);
  for (size_t i = 0; i < channels_.size(); ++i) values_[i] = value(channels_[i], t, y, modes);
}

double ChannelEvaluator::value(const Channel& c, double t, const double* y, const model::Modes& modes) const {
  using S = Channel::Source;
  const model::Model& m = model_;
  const model::Workspace& ws = ws_;
  switch (c.source) {
    case S::BodyQ: return y[m.bodies[c.index].q_offset + c.component];
    case S::PrescribedDisp: return ws.p_W[c.index][c.component] - m.bodies[c.index].position0_W[c.component];
    case S::PrescribedVel: return ws.v_W[c.index][c.component];
    case S::PrescribedAcc: {
      const model::Body& b = m.bodies[c.index];
      return model::evaluate_motion(m.motions[b.motion], t, modes.motion_phase_t_s).a[c.component];
    }
    case S::PointDisp:
    case S::PointVel:
    case S::PointAcc: {
      const OutputPoint& p = sites_.floor_points[c.index];
      const int what = c.source == S::PointDisp ? 0 : c.source == S::PointVel ? 1 : 2;
      return (track_axes(ws, p.frame_body).transpose() * point_motion(m, ws, ydot_, p, what))[c.component];
    }
    case S::SpringForce: return ws.sd_force_F[c.index][c.component];
    case S::SpringStroke: return ws.sd_stroke_F[c.index][c.component];
    case S::MlForce: return ws.ml_force[c.index];
    case S::MlStroke: return ws.ml_stroke[c.index];
    case S::WdForce: return ws.wd_force[c.index];
    case S::WdStroke: return ws.wd_stroke[c.index];
    case S::WdActive: return modes.wd_active[c.index];
    case S::CouplerForce1: return ws.cp_state[c.index].force_1_B[c.component];
    case S::CouplerForce2: return ws.cp_state[c.index].force_2_B[c.component];
    case S::CouplerBar: return ws.cp_state[c.index].bar_force_N;
    case S::CouplerStroke: return c.component == 0 ? ws.cp_state[c.index].stroke_1_m : ws.cp_state[c.index].stroke_2_m;
    case S::WheelRailNormal:
    case S::WheelSlabNormal:
    case S::WheelFlange: {
      // Sum of zone normal forces per target kind; flange: a rail zone in flange contact.
      const auto& wc = m.wheel_contacts[c.index];
      const auto& res = ws.wc_result[c.index];
      double v = 0;
      for (size_t z = 0; z < wc.contact->zones.size(); ++z) {
        const auto kind = wc.contact->targets[wc.contact->zones[z].target]->kind;
        const bool rail = kind == contact::TargetKind::Rail;
        if (c.source == S::WheelRailNormal && rail) v += res.zone[z].normal_force;
        if (c.source == S::WheelSlabNormal && kind == contact::TargetKind::Slab) v += res.zone[z].normal_force;
        if (c.source == S::WheelFlange && rail && res.zone[z].flange_contact) v = 1;
      }
      return v;
    }
    case S::WheelRailLateral: return rail_force_W(m, ws, c.index).y();
    case S::WheelY: return wheel_yq(m, ws, sites_.wheels[c.index]).x();
    case S::WheelQ: return wheel_yq(m, ws, sites_.wheels[c.index]).y();
    case S::WheelYQ: {
      const WheelLoad& w = sites_.wheels[c.index];
      const Vec2 yq = wheel_yq(m, ws, w);
      return yq.y() > kYqMinLoadShare * w.static_load_N ? yq.x() / yq.y() : kNaN;
    }
    case S::WheelDQQ: {
      const WheelLoad& w = sites_.wheels[c.index];
      return (w.static_load_N - wheel_yq(m, ws, w).y()) / w.static_load_N;
    }
    case S::WheelLift: return wheel_lift(m, ws, sites_.wheels[c.index]);
    case S::WheelRailDy: return model::wheel_rail_displacement(m.derailment_monitors[c.index], ws).x();
    case S::WheelRailDz: return model::wheel_rail_displacement(m.derailment_monitors[c.index], ws).y();
    case S::DeckU:
    case S::DeckDu:
    case S::DeckDdu:
    case S::DeckAcc:
    case S::GroundAcc:
    case S::DeckForce:
    case S::DeckDuctility: {
      const model::DeckResponse r = model::deck_response(m, modes, c.index, t, y, ydot_.data());
      switch (c.source) {
        case S::DeckU: return r.u_m;
        case S::DeckDu: return r.du_mps;
        case S::DeckDdu: return r.ddu_mps2;
        case S::DeckAcc: {
          // Absolute: the ground's acceleration, plus the SDOF's own along Y.
          const model::Body& b = m.bodies[m.deck_sdofs[c.index].body];
          const Vec3 a_g = b.motion >= 0 ? model::evaluate_motion(m.motions[b.motion], t, modes.motion_phase_t_s).a : Vec3::Zero();
          return a_g[c.component] + (c.component == 1 ? r.ddu_mps2 : 0.0);
        }
        case S::GroundAcc: return r.ground_acc_mps2;
        case S::DeckForce: return r.restoring_force_N;
        default: return r.ductility;
      }
    }
  }
  return kNaN;
}

}  // namespace quakerail::io
