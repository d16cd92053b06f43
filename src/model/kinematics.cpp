// Stage 1: pose and velocity of every body from the state vector (and time, for prescribed bodies).
#include <cmath>

#include "quakerail/model/dynamics.hpp"
#include "quakerail/model/rotation.hpp"

namespace quakerail::model {

void compute_kinematics(const Model& m, const Modes& modes, double t, const double* y, Workspace& ws) {
  for_each_kept(ws, &ElementMask::bodies, m.bodies.size(), [&](size_t i) {
    const Body& b = m.bodies[i];
    switch (b.kind) {
      case BodyKind::Prescribed: {
        // Reference pose translated by the prescribed displacement; no rotation.
        const MotionValue mv =
            b.motion >= 0 ? evaluate_motion(m.motions[b.motion], t, modes.motion_phase_t_s) : MotionValue{};
        ws.R_WB[i] = rotation_from_cardan(b.angles0.x(), b.angles0.y(), b.angles0.z());
        ws.p_W[i] = b.position0_W + mv.d;
        ws.v_W[i] = mv.v;
        ws.w_B[i].setZero();
        break;
      }
      case BodyKind::Deck: {
        // Ground motion plus the SDOF's lateral displacement relative to it; no rotation.
        const MotionValue mv =
            b.motion >= 0 ? evaluate_motion(m.motions[b.motion], t, modes.motion_phase_t_s) : MotionValue{};
        ws.R_WB[i] = rotation_from_cardan(b.angles0.x(), b.angles0.y(), b.angles0.z());
        ws.p_W[i] = b.position0_W + mv.d + Vec3(0, y[b.q_offset], 0);
        ws.v_W[i] = mv.v + Vec3(0, y[b.v_offset], 0);
        ws.w_B[i].setZero();
        break;
      }
      case BodyKind::Free6: {
        const double* q = y + b.q_offset;
        const double* v = y + b.v_offset;
        ws.R_WB[i] = rotation_from_cardan(q[3], q[4], q[5]);
        ws.p_W[i] = Vec3(q[0], q[1], q[2]);
        ws.v_W[i] = Vec3(v[0], v[1], v[2]);
        ws.w_B[i] = Vec3(v[3], v[4], v[5]);
        break;
      }
      case BodyKind::Wheelset5: {
        // R = Rz(yaw) Rx(roll); body rates w_B = [roll_rate, sin(roll) yaw_rate, cos(roll) yaw_rate].
        const double* q = y + b.q_offset;
        const double* v = y + b.v_offset;
        ws.R_WB[i] = rot_z(q[4]) * rot_x(q[3]);
        ws.p_W[i] = Vec3(q[0], q[1], q[2]);
        ws.v_W[i] = Vec3(v[0], v[1], v[2]);
        ws.w_B[i] = Vec3(v[3], std::sin(q[3]) * v[4], std::cos(q[3]) * v[4]);
        break;
      }
    }
    ws.w_W[i] = ws.R_WB[i] * ws.w_B[i];
  });
}

}  // namespace quakerail::model
