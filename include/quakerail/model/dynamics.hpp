// The right-hand side dy/dt = f(t, y) of the multibody equations, split for ImEx integration.
//
//   dq/dt = map(q) v                                         (kinematics)
//   M(q) dv/dt = Q_elements(t, q, v) + Q_gravity - h(q, v)   (Newton-Euler)
//
// Each stage is a free function over (Model, state, Workspace) in its own source file; the
// Workspace holds every intermediate result and is sized once from the Model (no allocation here).
#pragma once

#include <vector>

#include "quakerail/model/model.hpp"

namespace quakerail::model {

/// Which terms of the right-hand side to evaluate.
enum class Part { All, Implicit, Explicit };

/// Solved configuration of a coupler (filled by the coupler stage).
struct CouplerState {
  double stroke_1_m = 0, stroke_2_m = 0;  // buffer extensions [m]
  double bar_force_N = 0;                  // tension positive [N]
  Vec3 force_1_B = Vec3::Zero();           // force of the bar on carbody 1, carbody-1 axes [N]
  Vec3 force_2_B = Vec3::Zero();           // force of the bar on carbody 2, carbody-2 axes [N]
  bool converged = true;
};

/// Elements kept in an evaluation, as ascending index lists per kind (part contacts per body pair,
/// Model::part_body_pairs: all pairs of two bodies or none, and the part contacts of those
/// pairs): the Jacobian's reduced evaluations (solve::ColouredJacobian) leave out what none of
/// their columns touches, and cost what they keep, not the size of the model.
struct ElementMask {
  std::vector<int> spring_dampers, multilinear_springs, windowed_dampers, couplers, wheel_contacts, part_body_pairs,
      part_contacts;
  // Bodies whose kinematics and equations of motion are evaluated. Must hold every body a kept
  // element reads; the rows of the others are left as they were.
  std::vector<int> bodies;
};

/// Scratch memory for one evaluation thread; one Model can serve many Workspaces.
struct Workspace {
  explicit Workspace(const Model& model);

  // Filled by kinematics: pose and velocity of every body (prescribed ones included).
  std::vector<Mat3> R_WB;          // body orientation
  std::vector<Vec3> p_W;           // CG position [m]
  std::vector<Vec3> v_W;           // CG velocity [m/s]
  std::vector<Vec3> w_B;           // angular velocity, body axes [rad/s]
  std::vector<Vec3> w_W;           // angular velocity, world axes [rad/s]
  // Filled by the element stages: resultant force [N] and torque about the CG in body axes [N m].
  std::vector<Vec3> force_W;
  std::vector<Vec3> torque_B;
  // Filled by the element stages: one force [N] and one stroke [m] per element, for output.
  std::vector<Vec3> sd_force_F;    // spring-damper force in its frame F (+ = pulling together)
  std::vector<Vec3> sd_stroke_F;   // spring-damper relative displacement r_F - r0_F
  std::vector<double> ml_force, ml_stroke;
  std::vector<double> wd_force, wd_stroke;
  std::vector<CouplerState> cp_state;
  // Filled by the wheel-contact stage, per wheel contact: the contact module's caches and results,
  // and the wheel's pose and twist in each of its target frames.
  std::vector<contact::WheelContactWorkspace> wc_workspace;
  std::vector<contact::WheelContactResult> wc_result;
  std::vector<std::vector<contact::TargetMotion>> wc_motion;
  // Filled by the part-contact stage, per part contact.
  std::vector<contact::PartPairWorkspace> pc_workspace;
  std::vector<contact::PartPairResult> pc_result;
  std::vector<contact::Pose> pc_body_pose;  // per body pair: vehicle body in track body frame
  std::vector<contact::Pose> pc_body_ref;   // per pair: that pose at the pair's last query
  // Per body pair: while every pair of the two bodies is idle, one test for all of them.
  struct PartGroup {
    contact::Pose ref;    // the body pair's pose when `slack` was computed
    double slack = -1.0;  // every pair stays idle while the bodies move less than this [m]; < 0: test each
    double lever = 0.0;   // largest |frame origin| + part radius over the pairs [m]
    double next_slack = 0.0;
    bool idle = false;
  };
  std::vector<PartGroup> pc_group;
  // Set only during a reduced evaluation (rhs with a mask): the elements it skips.
  const ElementMask* mask = nullptr;
};

/// Calls f(k) for every element k < n of a kind, or only for the kept ones during a masked
/// evaluation, in ascending order either way.
template <class F>
inline void for_each_kept(const Workspace& ws, const std::vector<int> ElementMask::*kind, size_t n, F&& f) {
  if (ws.mask) {
    for (int k : ws.mask->*kind) f(static_cast<size_t>(k));
  } else {
    for (size_t k = 0; k < n; ++k) f(k);
  }
}

/// Pose and velocity of every body at time t from the state (fills R_WB, p_W, v_W, w_B, w_W).
void compute_kinematics(const Model& model, const Modes& modes, double t, const double* y, Workspace& ws);

/// Adds the forces of the elements selected by `part` to force_W/torque_B.
void apply_elements(const Model& model, const Modes& modes, Part part, Workspace& ws);

/// Adds the bearing forces of the broken spring-dampers that have one (SpringDamper::Broken) and
/// writes their bristle rates into the z block of dy/dt.
void apply_spring_bearings(const Model& model, const Modes& modes, Part part, const double* y, double* ydot,
                           Workspace& ws);

/// Relative geometry of a spring-damper's points in its frame F (model.hpp, SpringDamper).
struct SpringDamperKinematics {
  Vec3 r_W = Vec3::Zero();       // p_b - p_a, world axes [m]
  Vec3 rdot_F = Vec3::Zero();    // dr_F/dt seen from F [m/s]
  Vec3 stroke_F = Vec3::Zero();  // r_F - r0_F [m]
};
SpringDamperKinematics spring_damper_kinematics(const SpringDamper& e, const Workspace& ws);
/// The intact spring's force f_F = preload + K stroke + C rate [N] (+ = pulling the points together).
Vec3 spring_damper_force_F(const SpringDamper& e, const SpringDamperKinematics& k);
/// Elastic compression of a broken spring's bearing, -(preload + K stroke)_z / K_z [m]: > 0 on its pad.
double bearing_compression_m(const SpringDamper& e, const SpringDamperKinematics& k);
/// Depth over which a bearing's damping ramps in from 0 [m] (as PartLaw::damping_ramp_m).
inline constexpr double kBearingDampingRamp_m = 1e-4;

/// Adds the wheel contact forces selected by `part` to force_W/torque_B and writes the bristle
/// rates of those contacts into zdot (the z block of dy/dt).
void apply_wheel_contacts(const Model& model, Part part, const double* y, double* ydot, Workspace& ws);

/// Adds the part contact forces selected by `part` to force_W/torque_B and writes their bristle
/// rates into the z block of dy/dt.
void apply_part_contacts(const Model& model, Part part, const double* y, double* ydot, Workspace& ws);

/// dy/dt for the selected part: ydot must have model.n_state() entries; every entry is written.
/// With a mask, the masked-out elements are skipped (as if they were in no part).
void rhs(const Model& model, const Modes& modes, Part part, double t, const double* y,
         double* ydot, Workspace& ws, const ElementMask* mask = nullptr);

/// dq/dt = map(q) v only (the kinematic rows of the RHS) for the state y; writes the q block.
void kinematic_rates(const Model& model, const double* y, double* qdot);

/// Displacement, velocity and acceleration [m, m/s, m/s^2] of a motion at time t.
struct MotionValue {
  Vec3 d = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
};
/// `phase_t` is a time in the current smooth interval (Modes::motion_phase_t_s): it selects the
/// active pieces; the values are those of that piece's formula at t.
MotionValue evaluate_motion(const Motion& motion, double t, double phase_t);

/// Response of deck SDOF k at (t, y) with the rates ydot of the full RHS there.
struct DeckResponse {
  double u_m = 0, du_mps = 0, ddu_mps2 = 0;  // relative to the ground [m, m/s, m/s^2]
  double ground_acc_mps2 = 0;                // a_g,y [m/s^2]
  double restoring_force_N = 0;              // R(u) [N]
  double ductility = 0;                      // u / u_y (signed) [-]
};
DeckResponse deck_response(const Model& model, const Modes& modes, int k, double t, const double* y,
                           const double* ydot);

/// The reference state: every body at its reference pose with its initial velocity.
std::vector<double> reference_state(const Model& model);

/// Root functions g (model.n_roots values) of the event-driven elements at (t, y); kinematics
/// are computed into ws. Masked roots (see Modes::root_mask_dir) keep the sign of their last
/// crossing until they truly pass it. Returns false if a value is NaN.
bool root_functions(const Model& model, Modes& modes, double t, const double* y, double* g,
                    Workspace& ws);

/// Modes consistent with the state (segments and windows from the current strokes); the motion
/// phase is set to t.
Modes modes_from_state(const Model& model, double t, const double* y, Workspace& ws);

/// An event: root `root` crossed in direction `direction` (+1 rising, -1 falling).
struct EventRecord {
  double t_s = 0;
  std::string element;
  std::string what;        // e.g. "segment 1 -> 2", "damping off"
  std::string criterion;   // derailment events only: "lateral_70mm" style name, else empty
  bool left_structure = false;  // a body crossed a StructureEnvelope bound: the run ends here
};

/// Relative lateral and vertical wheel/rail displacement of a monitor (dy, dz) [m].
Vec2 wheel_rail_displacement(const DerailmentMonitor& mon, const Workspace& ws);

/// Flips the mode of the element owning root `root` after a crossing in `direction`; masks the
/// root until its sign changes. Returns a description for the event log. `y` is the state at the
/// event (required for deck SDOF roots, whose next branch is anchored at the displacement there).
EventRecord apply_root(const Model& model, Modes& modes, int root, int direction, double t,
                       const double* y = nullptr);

/// After events: a coupler's strokes depend on both buffers' segments, so when one buffer switches
/// the other's stroke can jump past its own breakpoint with no root crossing to report it. Moves
/// every buffer whose stroke at (t, y) lies outside its segment (beyond the switch hysteresis)
/// to the segment of its stroke, repeated until consistent; returns one record per switch. Also
/// sets the bearing of a spring broken at this event as lifted if it is not compressed at (t, y).
std::vector<EventRecord> settle_modes_after_events(const Model& model, Modes& modes, double t, const double* y,
                                                   Workspace& ws);

/// Solves buffer strokes and bar force of coupler k for the current kinematics (ws) and modes.
CouplerState solve_coupler(const Model& model, const Modes& modes, int k, const Workspace& ws);

/// Strokes of the event-driven elements (helpers shared by events and elements).
double stroke_value(const Stroke& s, const Workspace& ws);
double stroke_rate(const Stroke& s, const Workspace& ws);

}  // namespace quakerail::model
