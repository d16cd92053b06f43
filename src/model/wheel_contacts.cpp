// Wheel-contact stage: pose and twist of each wheel in its target frames, the contact module's
// forces, and their application to the wheelset and (opposite) to the target bodies.
#include "quakerail/model/dynamics.hpp"

namespace quakerail::model {

void apply_wheel_contacts(const Model& m, Part part, const double* y, double* ydot, Workspace& ws) {
  for_each_kept(ws, &ElementMask::wheel_contacts, m.wheel_contacts.size(), [&](size_t k) {
    const WheelContact& c = m.wheel_contacts[k];
    if (!(part == Part::All || (part == Part::Implicit) == c.implicit)) return;

    // Wheel frame W: axes of the wheelset, origin at the wheel's taping-line plane on the axle.
    const int s = c.wheelset;
    const Mat3& R_WS = ws.R_WB[s];
    const Vec3 r_SW = R_WS * c.wheel_origin_B;            // wheelset CG -> wheel origin, world
    const Vec3 p_Wo = ws.p_W[s] + r_SW;
    const Vec3 v_Wo = ws.v_W[s] + ws.w_W[s].cross(r_SW);

    // Pose and twist of W in each target frame T (relative velocity of material points).
    auto& motion = ws.wc_motion[k];
    for (size_t t = 0; t < c.targets.size(); ++t) {
      const BodyFrame& f = c.targets[t];
      const Mat3 R_T = ws.R_WB[f.body] * f.R_B;
      const Vec3 p_T = ws.p_W[f.body] + ws.R_WB[f.body] * f.p_B;
      const Vec3& w_T = ws.w_W[f.body];
      const Vec3 d = p_Wo - p_T;
      motion[t].X_TW.R = R_T.transpose() * R_WS;
      motion[t].X_TW.p = R_T.transpose() * d;
      motion[t].V_TW.w = R_T.transpose() * (ws.w_W[s] - w_T);
      motion[t].V_TW.v = R_T.transpose() * (v_Wo - ws.v_W[f.body] - w_T.cross(p_Wo - ws.p_W[f.body]));
    }

    const double* z = y + c.z_offset;
    contact::WheelContactResult& res = ws.wc_result[k];
    contact::evaluate_wheel(*c.contact, motion.data(), z, ws.wc_workspace[k], res);

    // Each target's wrench acts on the wheel at W's origin, and oppositely on the target body.
    for (size_t t = 0; t < c.targets.size(); ++t) {
      const BodyFrame& f = c.targets[t];
      const Mat3 R_T = ws.R_WB[f.body] * f.R_B;
      const Vec3 F = R_T * res.wrench[t].force;
      const Vec3 tau = R_T * res.wrench[t].torque;  // about W's origin
      ws.force_W[s] += F;
      ws.torque_B[s] += R_WS.transpose() * (tau + r_SW.cross(F));
      const Vec3 r_BW = p_Wo - ws.p_W[f.body];
      ws.force_W[f.body] -= F;
      ws.torque_B[f.body] -= ws.R_WB[f.body].transpose() * (tau + r_BW.cross(F));
    }
    for (size_t i = 0; i < res.bristle_rate.size(); ++i) ydot[c.z_offset + i] = res.bristle_rate[i];
  });
}

}  // namespace quakerail::model
