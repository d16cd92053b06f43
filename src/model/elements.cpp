// Stage 2: forces of the suspension-type elements (spring-dampers, multilinear springs, windowed
// dampers), accumulated as a force on each body's CG and a torque about it in body axes.
//
// Balance of a two-point element (docs/architecture.md, "Force elements"): the element pulls its
// points together with +f on a (at a's point) and -f on b (at b's point). Where f is not along
// r = p_b - p_a (axes fixed in a body frame F: anisotropic stiffness, preload, an axis stroke,
// damping in rotating axes), that pair alone is a couple r x f acting on nothing: angular momentum
// would not be conserved. The element's energy depends on the orientation of F too, and the
// moment that follows from it, -dV/dtheta_F = r x f, acts on the frame body. It balances the
// pair exactly (p_a x f - p_b x f + r x f = 0) and keeps the conservative part derivable from a
// potential. For a carbody on its air springs (F = the bogie) it is the P-Delta moment: the
// carbody's weight reaches the bogie where the carbody has shifted to.
#include <algorithm>
#include <cmath>

#include "piecewise_linear.hpp"
#include "quakerail/model/dynamics.hpp"

namespace quakerail::model {

// Position and velocity of an attachment point in world axes.
static Vec3 point_W(const Attachment& a, const Workspace& ws) {
  return ws.p_W[a.body] + ws.R_WB[a.body] * a.p_B;
}
static Vec3 point_velocity_W(const Attachment& a, const Workspace& ws) {
  return ws.v_W[a.body] + ws.w_W[a.body].cross(ws.R_WB[a.body] * a.p_B);
}

// A force f_W [N] applied at an attachment point.
static void apply_force(const Attachment& a, const Vec3& f_W, Workspace& ws) {
  ws.force_W[a.body] += f_W;
  ws.torque_B[a.body] += a.p_B.cross(ws.R_WB[a.body].transpose() * f_W);
}

// A two-point element's forces: +f_W on a at its point, -f_W on b at its point, and the moment
// r x f_W that balances them on the frame body F whose axes the element is measured in.
static void apply_pair(const Attachment& a, const Attachment& b, int frame_body, const Vec3& r_W, const Vec3& f_W,
                       Workspace& ws) {
  apply_force(a, f_W, ws);
  apply_force(b, -f_W, ws);
  ws.torque_B[frame_body] += ws.R_WB[frame_body].transpose() * r_W.cross(f_W);
}

// Unit direction along which the stroke grows, in world axes.
static Vec3 stroke_direction_W(const Stroke& s, const Workspace& ws) {
  if (s.measure == StrokeMeasure::Distance) return (point_W(s.b, ws) - point_W(s.a, ws)).normalized();
  return ws.R_WB[s.frame_body] * s.axis_F;
}

double stroke_value(const Stroke& s, const Workspace& ws) {
  const Vec3 d = point_W(s.b, ws) - point_W(s.a, ws);
  const double raw = s.measure == StrokeMeasure::Distance ? d.norm() : d.dot(stroke_direction_W(s, ws));
  return raw - s.reference_m;
}

double stroke_rate(const Stroke& s, const Workspace& ws) {
  const Vec3 d = point_W(s.b, ws) - point_W(s.a, ws);
  const Vec3 dd = point_velocity_W(s.b, ws) - point_velocity_W(s.a, ws);
  const Vec3 e = stroke_direction_W(s, ws);
  if (s.measure == StrokeMeasure::Distance) return dd.dot(e);
  return dd.dot(e) + d.dot(ws.w_W[s.frame_body].cross(e));
}

// Tension-positive force along the stroke: pulls b towards a.
static void apply_stroke_force(const Stroke& s, double force_N, Workspace& ws) {
  const Vec3 f_W = force_N * stroke_direction_W(s, ws);
  if (s.measure == StrokeMeasure::Distance) {  // along r: no couple
    apply_force(s.b, -f_W, ws);
    apply_force(s.a, f_W, ws);
    return;
  }
  apply_pair(s.a, s.b, s.frame_body, point_W(s.b, ws) - point_W(s.a, ws), f_W, ws);
}

// Damping coefficient of a multilinear spring on segment j at stroke s (model.hpp): zero in the
// free zone, rising linearly over the first engaged segment on either side, full beyond.
static double engaged_damping(const MultilinearSpring& e, int j, double s) {
  if (e.damping_Ns_per_m == 0.0) return 0.0;
  if (e.free_first < 0) return e.damping_Ns_per_m;
  if (j >= e.free_first && j <= e.free_last) return 0.0;
  const double s0 = e.stroke_m[j], s1 = e.stroke_m[j + 1];
  if (j == e.free_first - 1) return e.damping_Ns_per_m * std::clamp((s1 - s) / (s1 - s0), 0.0, 1.0);
  if (j == e.free_last + 1) return e.damping_Ns_per_m * std::clamp((s - s0) / (s1 - s0), 0.0, 1.0);
  return e.damping_Ns_per_m;
}

static bool selected(Part part, bool implicit) {
  return part == Part::All || (part == Part::Implicit) == implicit;
}

SpringDamperKinematics spring_damper_kinematics(const SpringDamper& e, const Workspace& ws) {
  const Mat3& R_WF = ws.R_WB[e.frame_body];
  SpringDamperKinematics k;
  k.r_W = point_W(e.b, ws) - point_W(e.a, ws);
  const Vec3 rdot_W = point_velocity_W(e.b, ws) - point_velocity_W(e.a, ws);
  const Vec3 r_F = R_WF.transpose() * k.r_W;
  k.rdot_F = R_WF.transpose() * rdot_W - ws.w_B[e.frame_body].cross(r_F);
  k.stroke_F = r_F - e.r0_F;
  return k;
}

double bearing_compression_m(const SpringDamper& e, const SpringDamperKinematics& k) {
  return -(e.preload_N.z() + e.stiffness_N_per_m.z() * k.stroke_F.z()) / e.stiffness_N_per_m.z();
}

Vec3 spring_damper_force_F(const SpringDamper& e, const SpringDamperKinematics& k) {
  return e.preload_N + e.stiffness_N_per_m.cwiseProduct(k.stroke_F) + e.damping_Ns_per_m.cwiseProduct(k.rdot_F);
}

static bool is_broken(const Modes& modes, size_t k) { return k < modes.sd_broken.size() && modes.sd_broken[k]; }

// f_F = preload + K (r_F - r0_F) + C dr_F/dt, acting on b as -R_WF f_F and on a as +R_WF f_F; a
// broken spring exerts nothing here (its bearing, if any, is apply_spring_bearings').
static void apply_spring_damper(const SpringDamper& e, const Modes& modes, size_t k, Workspace& ws) {
  const SpringDamperKinematics kin = spring_damper_kinematics(e, ws);
  ws.sd_stroke_F[k] = kin.stroke_F;
  if (is_broken(modes, k)) {
    if (e.z_offset < 0) ws.sd_force_F[k].setZero();
    return;
  }
  const Vec3 f_F = spring_damper_force_F(e, kin);
  apply_pair(e.a, e.b, e.frame_body, kin.r_W, ws.R_WB[e.frame_body] * f_F, ws);
  ws.sd_force_F[k] = f_F;
}

// Bearing of a broken spring on its pad: with delta its elastic compression (dynamics.hpp), the
// normal force N = K_z delta + C_z min(1, delta / ramp) d(delta)/dt, at least 0, pushes the points
// apart along F's z (the damping ramps in, as in the part contact, so that N has no jump at
// landing); the bristle force with normal force N opposes the slip of b on a in F's x-y plane.
// Lift-off and landing (delta through 0) are events (Modes::sd_broken 1 <-> 2).
void apply_spring_bearings(const Model& m, const Modes& modes, Part part, const double* y, double* ydot,
                           Workspace& ws) {
  for_each_kept(ws, &ElementMask::spring_dampers, m.spring_dampers.size(), [&](size_t k) {
    const SpringDamper& e = m.spring_dampers[k];
    if (e.z_offset < 0 || !is_broken(modes, k) || !selected(part, e.implicit)) return;
    if (modes.sd_broken[k] == 2) {  // lifted off its pad: no force, the bristle relaxes
      ws.sd_force_F[k].setZero();
      const double beta = e.bearing_friction.relaxation_rate;
      ydot[e.z_offset] = -beta * y[e.z_offset];
      ydot[e.z_offset + 1] = -beta * y[e.z_offset + 1];
      return;
    }
    const SpringDamperKinematics kin = spring_damper_kinematics(e, ws);
    const double delta = bearing_compression_m(e, kin);
    const double ramp = std::clamp(delta / kBearingDampingRamp_m, 0.0, 1.0);
    const double N = std::max(0.0, e.stiffness_N_per_m.z() * delta - e.damping_Ns_per_m.z() * ramp * kin.rdot_F.z());
    const contact::BristleResult fr = contact::bristle_friction(
        e.bearing_friction, N, Vec2(kin.rdot_F.x(), kin.rdot_F.y()), Vec2(y[e.z_offset], y[e.z_offset + 1]));
    const Vec3 f_F(-fr.force.x(), -fr.force.y(), -N);  // fr.force acts on b; f_F pulls b towards a
    apply_pair(e.a, e.b, e.frame_body, kin.r_W, ws.R_WB[e.frame_body] * f_F, ws);
    ws.sd_force_F[k] = f_F;
    ydot[e.z_offset] = fr.rate.x();
    ydot[e.z_offset + 1] = fr.rate.y();
  });
}

// Coupler: the bar force T n on carbody 1 at its buffer head, -T n on carbody 2 at its head.
static void apply_coupler(const Model& m, const Modes& modes, size_t k, Workspace& ws) {
  const Coupler& c = m.couplers[k];
  CouplerState st = solve_coupler(m, modes, static_cast<int>(k), ws);
  if (!st.converged) {
    // Poison the result: the integrator retries with a smaller step, the run reports the cause.
    st.force_1_B = st.force_2_B = Vec3::Constant(std::nan(""));
  }
  apply_force({c.body_1, c.head_1_B + st.stroke_1_m * c.axis_1_B}, ws.R_WB[c.body_1] * st.force_1_B, ws);
  apply_force({c.body_2, c.head_2_B + st.stroke_2_m * c.axis_2_B}, ws.R_WB[c.body_2] * st.force_2_B, ws);
  ws.cp_state[k] = st;
}

void apply_elements(const Model& m, const Modes& modes, Part part, Workspace& ws) {
  for_each_kept(ws, &ElementMask::spring_dampers, m.spring_dampers.size(), [&](size_t k) {
    const SpringDamper& e = m.spring_dampers[k];
    if (selected(part, e.implicit)) apply_spring_damper(e, modes, k, ws);
  });
  for_each_kept(ws, &ElementMask::multilinear_springs, m.multilinear_springs.size(), [&](size_t k) {
    const MultilinearSpring& e = m.multilinear_springs[k];
    if (!selected(part, e.implicit)) return;
    const double s = stroke_value(e.stroke, ws);
    const int j = m.locate_spring_breakpoints ? modes.ml_segment[k] : law_segment(e.stroke_m, s);
    const double c = engaged_damping(e, j, s);
    const double f = law_force(e.stroke_m, e.force_N, j, s) + (c != 0.0 ? c * stroke_rate(e.stroke, ws) : 0.0);
    apply_stroke_force(e.stroke, f, ws);
    ws.ml_stroke[k] = s;
    ws.ml_force[k] = f;
  });
  for_each_kept(ws, &ElementMask::windowed_dampers, m.windowed_dampers.size(), [&](size_t k) {
    const WindowedDamper& e = m.windowed_dampers[k];
    if (!selected(part, e.implicit)) return;
    const double f = modes.wd_active[k] ? e.damping_Ns_per_m * stroke_rate(e.stroke, ws) : 0.0;
    if (f != 0.0) apply_stroke_force(e.stroke, f, ws);
    ws.wd_stroke[k] = stroke_value(e.stroke, ws);
    ws.wd_force[k] = f;
  });
  for_each_kept(ws, &ElementMask::couplers, m.couplers.size(), [&](size_t k) {
    if (selected(part, m.couplers[k].implicit)) apply_coupler(m, modes, k, ws);
  });
}

}  // namespace quakerail::model
