// Part-contact stage: pose and twist of each vehicle part in its track part's frame, the contact
// module's forces, and their application to both bodies (equal and opposite, same points).
#include "quakerail/model/dynamics.hpp"

namespace quakerail::model {

void apply_part_contacts(const Model& m, Part part, const double* y, double* ydot, Workspace& ws) {
  // Pose of each vehicle body in each track body it has pairs with (shared by those pairs). A body
  // pair is idle as a whole while it has moved less than its slack: the smallest margin of its
  // pairs' own idle tests at `ref`; pose_motion_bound is a metric, so each pair's test then holds.
  for_each_kept(ws, &ElementMask::part_body_pairs, m.part_body_pairs.size(), [&](size_t g) {
    const int bv = m.part_body_pairs[g][0], bt = m.part_body_pairs[g][1];
    ws.pc_body_pose[g] = {ws.R_WB[bt].transpose() * ws.R_WB[bv], ws.R_WB[bt].transpose() * (ws.p_W[bv] - ws.p_W[bt])};
    Workspace::PartGroup& grp = ws.pc_group[g];
    grp.idle = grp.slack >= 0.0 && contact::pose_motion_bound(ws.pc_body_pose[g], grp.ref, grp.lever) <= grp.slack;
    grp.next_slack = 1e300;
  });
  for_each_kept(ws, &ElementMask::part_contacts, m.part_contacts.size(), [&](size_t k) {
    const PartContact& c = m.part_contacts[k];
    Workspace::PartGroup& grp = ws.pc_group[c.body_pair];
    const bool in_part = part == Part::All || (part == Part::Implicit) == c.implicit;
    const double beta = c.law.friction.relaxation_rate;
    if (grp.idle) {  // its result is still the zero of its last idle evaluation
      if (in_part) {
        ydot[c.z_offset] = -beta * y[c.z_offset];
        ydot[c.z_offset + 1] = -beta * y[c.z_offset + 1];
      }
      return;
    }
    contact::PartPairResult& res = ws.pc_result[k];
    contact::PartPairWorkspace& pw = ws.pc_workspace[k];
    const contact::Pose& B = ws.pc_body_pose[c.body_pair];
    const double lever = c.vehicle.p_B.norm() + c.vehicle_part->bound_radius;
    // This pair's margin towards its body pair's slack (taken before a possible re-query below,
    // which can only widen it; -1 while it has points near).
    auto margin = [&] {
      return pw.queried && pw.candidate_count == 0
                 ? pw.requery_motion_m - contact::pose_motion_bound(B, ws.pc_body_ref[k], lever) : -1.0;
    };
    if (!in_part) {
      grp.next_slack = std::min(grp.next_slack, margin());
      return;
    }
    // Idle pair: nothing near at its last query, and no point of the part has moved relative to
    // the track body (so to the track part) by the query's slack since: |dp| + |dR|_2 (|p_V| + r).
    const double own = margin();
    if (own >= 0.0) {
      grp.next_slack = std::min(grp.next_slack, own);
      res = contact::PartPairResult{};
      ydot[c.z_offset] = -beta * y[c.z_offset];
      ydot[c.z_offset + 1] = -beta * y[c.z_offset + 1];
      return;
    }
    // Frames P_V and P_T in world.
    const int bv = c.vehicle.body, bt = c.track.body;
    const Mat3 R_V = ws.R_WB[bv] * c.vehicle.R_B;
    const Vec3 p_V = ws.p_W[bv] + ws.R_WB[bv] * c.vehicle.p_B;
    const Mat3 R_T = ws.R_WB[bt] * c.track.R_B;
    const Vec3 p_T = ws.p_W[bt] + ws.R_WB[bt] * c.track.p_B;
    const contact::Pose X{R_T.transpose() * R_V, R_T.transpose() * (p_V - p_T)};
    const Vec3 v_V = ws.v_W[bv] + ws.w_W[bv].cross(p_V - ws.p_W[bv]);
    const Vec3& w_T = ws.w_W[bt];
    contact::TargetMotion motion;
    motion.X_TW = X;
    motion.V_TW.w = R_T.transpose() * (ws.w_W[bv] - w_T);
    motion.V_TW.v = R_T.transpose() * (v_V - ws.v_W[bt] - w_T.cross(p_V - ws.p_W[bt]));

    const long queries = pw.queries;
    contact::evaluate_part_pair(*c.vehicle_part, *c.track_part, c.law, c.broad_phase, motion, y + c.z_offset, pw, res);
    if (pw.queries != queries) ws.pc_body_ref[k] = B;
    grp.next_slack = std::min(grp.next_slack, margin());
    ydot[c.z_offset] = res.bristle_rate.x();
    ydot[c.z_offset + 1] = res.bristle_rate.y();
    if (res.points_in_contact == 0) return;
    // The wrench acts on the vehicle body at P_V's origin, the opposite on the track body there.
    const Vec3 F = R_T * res.wrench.force;
    const Vec3 tau = R_T * res.wrench.torque;
    ws.force_W[bv] += F;
    ws.torque_B[bv] += ws.R_WB[bv].transpose() * (tau + (p_V - ws.p_W[bv]).cross(F));
    ws.force_W[bt] -= F;
    ws.torque_B[bt] -= ws.R_WB[bt].transpose() * (tau + (p_V - ws.p_W[bt]).cross(F));
  });
  for_each_kept(ws, &ElementMask::part_body_pairs, m.part_body_pairs.size(), [&](size_t g) {
    Workspace::PartGroup& grp = ws.pc_group[g];
    if (grp.idle) return;
    grp.slack = grp.next_slack < 1e299 ? grp.next_slack : -1.0;
    grp.ref = ws.pc_body_pose[g];
  });
}

}  // namespace quakerail::model
