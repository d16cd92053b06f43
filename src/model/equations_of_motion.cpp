// Stage 3 and the top-level right-hand side: Newton-Euler equations of every dynamic body.
#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "quakerail/model/dynamics.hpp"
#include "quakerail/model/rotation.hpp"

namespace quakerail::model {

Workspace::Workspace(const Model& m)
    : R_WB(m.bodies.size(), Mat3::Identity()),
      p_W(m.bodies.size(), Vec3::Zero()),
      v_W(m.bodies.size(), Vec3::Zero()),
      w_B(m.bodies.size(), Vec3::Zero()),
      w_W(m.bodies.size(), Vec3::Zero()),
      force_W(m.bodies.size(), Vec3::Zero()),
      torque_B(m.bodies.size(), Vec3::Zero()),
      sd_force_F(m.spring_dampers.size(), Vec3::Zero()),
      sd_stroke_F(m.spring_dampers.size(), Vec3::Zero()),
      ml_force(m.multilinear_springs.size(), 0.0),
      ml_stroke(m.multilinear_springs.size(), 0.0),
      wd_force(m.windowed_dampers.size(), 0.0),
      wd_stroke(m.windowed_dampers.size(), 0.0),
      cp_state(m.couplers.size()) {
  for (const WheelContact& c : m.wheel_contacts) {
    wc_workspace.push_back(contact::make_workspace(*c.contact));
    wc_result.push_back(contact::make_result(*c.contact));
    wc_motion.emplace_back(c.targets.size());
  }
  for (const PartContact& c : m.part_contacts) {
    pc_workspace.push_back(contact::make_part_workspace(*c.vehicle_part));
    pc_result.emplace_back();
  }
  pc_body_pose.resize(m.part_body_pairs.size());
  pc_body_ref.resize(m.part_contacts.size());
  pc_group.resize(m.part_body_pairs.size());
  for (const PartContact& c : m.part_contacts)
    if (c.body_pair >= 0)
      pc_group[c.body_pair].lever = std::max(pc_group[c.body_pair].lever, c.vehicle.p_B.norm() + c.vehicle_part->bound_radius);
}

// Free body: m a = F + m g;  I dw/dt = tau - w x I w  (body axes);  dq/dt from the Cardan map.
static void free_body_equations(const Body& b, const Workspace& ws, size_t i, bool kinematics,
                                bool gravity, bool gyroscopic, const Vec3& g_W, const double* q,
                                double* qdot, double* vdot) {
  const Vec3& w = ws.w_B[i];
  if (kinematics) {
    const Vec3 rates = cardan_rates(q[3], q[4], w);
    for (int k = 0; k < 3; ++k) {
      qdot[k] = ws.v_W[i][k];
      qdot[3 + k] = rates[k];
    }
  } else {
    for (int k = 0; k < 6; ++k) qdot[k] = 0.0;
  }
  Vec3 f = ws.force_W[i];
  if (gravity) f += b.mass_kg * g_W;
  Vec3 tau = ws.torque_B[i];
  if (gyroscopic) tau -= w.cross(b.inertia_B * w);
  const Vec3 a = f / b.mass_kg;
  const Vec3 wdot = b.inertia_inv_B * tau;
  for (int k = 0; k < 3; ++k) {
    vdot[k] = a[k];
    vdot[3 + k] = wdot[k];
  }
}

// Wheelset with locked spin: generalized rates u = [roll_rate, yaw_rate], w_B = G(roll) u.
// Projected Newton-Euler: (G^T I G) du/dt = G^T (tau - w x I w - I dG/dt u).
static void wheelset_equations(const Body& b, const Workspace& ws, size_t i, bool kinematics,
                               bool gravity, bool gyroscopic, const Vec3& g_W, const double* q,
                               const double* v, double* qdot, double* vdot) {
  const double sr = std::sin(q[3]), cr = std::cos(q[3]);
  Eigen::Matrix<double, 3, 2> G;
  G << 1, 0, 0, sr, 0, cr;
  if (kinematics) {
    for (int k = 0; k < 3; ++k) qdot[k] = ws.v_W[i][k];
    qdot[3] = v[3];
    qdot[4] = v[4];
  } else {
    for (int k = 0; k < 5; ++k) qdot[k] = 0.0;
  }
  Vec3 f = ws.force_W[i];
  if (gravity) f += b.mass_kg * g_W;
  Vec3 tau = ws.torque_B[i];
  if (gyroscopic) {
    const Vec3& w = ws.w_B[i];
    const Vec3 Gdot_u(0, cr * v[3] * v[4], -sr * v[3] * v[4]);
    tau -= w.cross(b.inertia_B * w) + b.inertia_B * Gdot_u;
  }
  const Eigen::Matrix2d M = G.transpose() * b.inertia_B * G;
  const Eigen::Vector2d udot = M.inverse() * (G.transpose() * tau);
  for (int k = 0; k < 3; ++k) vdot[k] = f[k] / b.mass_kg;
  vdot[3] = udot[0];
  vdot[4] = udot[1];
}

// Deck SDOF (model.hpp, DeckSdof), relative coordinate u along world Y:
//   m du^2/dt^2 = F_vehicle - R(u) - c du/dt + m (g_y - a_g,y).
// The structure's own terms follow its `implicit` flag, the ground and gravity loads the gravity
// split, the vehicle's forces on the deck the part that computed them.
static void deck_equations(const Model& m, const DeckSdof& d, const Modes& modes, double t, const Workspace& ws,
                           bool kinematics, bool gravity, bool structure, const double* y, double* ydot) {
  const Body& b = m.bodies[d.body];
  const double u = y[b.q_offset], du = y[b.v_offset];
  ydot[b.q_offset] = kinematics ? du : 0.0;
  double f = d.interaction ? ws.force_W[d.body].y() : 0.0;
  if (structure) f -= restoring_force(d.law, modes.hy_state[&d - m.deck_sdofs.data()], u).force_N + d.damping_Ns_per_m * du;
  if (gravity) {
    const double a_g = b.motion >= 0 ? evaluate_motion(m.motions[b.motion], t, modes.motion_phase_t_s).a.y() : 0.0;
    f += b.mass_kg * (m.gravity_W.y() - a_g);
  }
  ydot[b.v_offset] = f / b.mass_kg;
}

void kinematic_rates(const Model& m, const double* y, double* qdot) {
  for (const Body& b : m.bodies) {
    if (b.q_offset < 0) continue;
    const double* q = y + b.q_offset;
    const double* v = y + b.v_offset;
    double* qd = qdot + b.q_offset;
    if (b.kind == BodyKind::Deck) {
      qd[0] = v[0];
      continue;
    }
    for (int k = 0; k < 3; ++k) qd[k] = v[k];
    if (b.kind == BodyKind::Free6) {
      const Vec3 rates = cardan_rates(q[3], q[4], Vec3(v[3], v[4], v[5]));
      for (int k = 0; k < 3; ++k) qd[3 + k] = rates[k];
    } else {
      qd[3] = v[3];
      qd[4] = v[4];
    }
  }
}

// M(q) dv/dt = Q_elements + Q_gravity - h(q, v);  dq/dt = map(q) v.
void rhs(const Model& m, const Modes& modes, Part part, double t, const double* y, double* ydot,
         Workspace& ws, const ElementMask* mask) {
  struct MaskScope {  // the mask holds for this evaluation only, even if a stage throws
    Workspace& ws;
    ~MaskScope() { ws.mask = nullptr; }
  } scope{ws};
  ws.mask = mask;
  compute_kinematics(m, modes, t, y, ws);
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    ws.force_W[i].setZero();
    ws.torque_B[i].setZero();
  }
  for (int k = m.nq + m.nv; k < m.n_state(); ++k) ydot[k] = 0.0;
  apply_elements(m, modes, part, ws);
  apply_spring_bearings(m, modes, part, y, ydot, ws);
  apply_wheel_contacts(m, part, y, ydot, ws);
  apply_part_contacts(m, part, y, ydot, ws);

  // Which of the body terms belong to this part of the split.
  auto in_part = [part](bool implicit) {
    return part == Part::All || (part == Part::Implicit) == implicit;
  };
  const bool kin = in_part(m.split.kinematics_implicit);
  const bool grav = in_part(m.split.gravity_implicit);
  const bool gyro = in_part(m.split.gyroscopic_implicit);

  for_each_kept(ws, &ElementMask::bodies, m.bodies.size(), [&](size_t i) {
    const Body& b = m.bodies[i];
    if (b.q_offset < 0 || b.kind == BodyKind::Deck) return;
    const double* q = y + b.q_offset;
    const double* v = y + b.v_offset;
    double* qdot = ydot + b.q_offset;
    double* vdot = ydot + b.v_offset;
    if (b.kind == BodyKind::Free6)
      free_body_equations(b, ws, i, kin, grav, gyro, m.gravity_W, q, qdot, vdot);
    else
      wheelset_equations(b, ws, i, kin, grav, gyro, m.gravity_W, q, v, qdot, vdot);
  });
  for (const DeckSdof& d : m.deck_sdofs)
    if (!ws.mask || std::binary_search(ws.mask->bodies.begin(), ws.mask->bodies.end(), d.body))
      deck_equations(m, d, modes, t, ws, kin, grav, in_part(d.implicit), y, ydot);
}

}  // namespace quakerail::model

namespace quakerail::model {

DeckResponse deck_response(const Model& m, const Modes& modes, int k, double t, const double* y, const double* ydot) {
  const DeckSdof& d = m.deck_sdofs[k];
  const Body& b = m.bodies[d.body];
  DeckResponse r;
  r.u_m = y[b.q_offset];
  r.du_mps = y[b.v_offset];
  r.ddu_mps2 = ydot[b.v_offset];
  r.ground_acc_mps2 = b.motion >= 0 ? evaluate_motion(m.motions[b.motion], t, modes.motion_phase_t_s).a.y() : 0.0;
  r.restoring_force_N = restoring_force(d.law, modes.hy_state[k], r.u_m).force_N;
  r.ductility = d.law.yield_force_N > 0 ? r.u_m / d.law.yield_displacement_m() : 0.0;
  return r;
}

}  // namespace quakerail::model
