// The Model: everything that is fixed during a run, in SI units, compiled once from a case.
//
// State vector y = [q; v; z] (the ARKODE vector):
//   q  generalized positions of every dynamic body, body after body
//   v  generalized velocities, in the same order
//   z  internal states of force elements (friction bristles), appended by later layers
// Free body (6 DOF):   q = [x y z roll pitch yaw] [m, rad], v = [vx vy vz]_W [m/s] ++ w_B [rad/s]
// Wheelset (5 DOF):    q = [x y z roll yaw],       v = [vx vy vz]_W ++ [roll_rate yaw_rate]
// Prescribed body:     no states; pose and velocity are functions of time (ground, bridge).
// Deck (1 DOF):        q = [u_y] lateral displacement relative to its ground motion [m], v = [du_y/dt];
//                      pose = reference + ground motion (Body::motion) + u_y along world Y, no rotation.
#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "quakerail/common/math.hpp"
#include "quakerail/contact/part_contact.hpp"
#include "quakerail/contact/wheel_contact.hpp"
#include "quakerail/excitation/motion_table.hpp"
#include "quakerail/model/hysteresis.hpp"

namespace quakerail::model {

enum class BodyKind { Free6, Wheelset5, Prescribed, Deck };

/// One displacement component of a prescribed motion: an N-cycle sine along one world axis,
/// d(t) = A sin(w tau), tau = t - t0 in [0, N/f], w = 2 pi f, started in one of three ways:
///  * AtRest: literally (d = 0 outside). The section jumps to the velocity A w at t0 and back.
///  * CoMoving: the vehicle is taken to move with the section when the sine starts; by Galilean
///    invariance this is the sine with the uniform drift -A w tau added, so velocity and
///    acceleration start and end at zero and the acceleration is exactly -A w^2 sin(w tau); the
///    section then rests at -2 pi N A. Exact only if every moving body shares the drift (one
///    excited section, or all sections in phase).
///  * Tapered: the sine times a half-cosine ramp over the first and the last period (N >= 2);
///    displacement, velocity and acceleration start and end at zero, no drift.
struct SineMotion {
  int axis = 1;              // 0 = X, 1 = Y, 2 = Z (world)
  double amplitude_m = 0;    // [m]
  double frequency_hz = 1;   // [Hz]
  double cycles = 5;         // number of periods [-]
  double start_s = 0;        // [s]
  enum class Start { CoMoving, AtRest, Tapered };
  Start start = Start::CoMoving;
};

/// Start of a sine from its case-file name: "co_moving", "at_rest" or "tapered".
SineMotion::Start sine_start_from_name(const std::string& name);

/// A recorded motion along one world axis (ground-motion record integrated to displacement;
/// see quakerail/excitation/motion_table.hpp for its exact, consistent evaluation).
struct TableMotion {
  int axis = 1;
  excitation::MotionTable table;
};

/// Displacement of a prescribed body from its reference pose: the sum of its components.
struct Motion {
  std::string name;
  std::vector<SineMotion> sines;
  std::vector<TableMotion> tables;
};

/// A triangle mesh fixed in a body's frame, for animation output only (never in the physics).
struct VisualMesh {
  std::vector<Vec3> vertices_B;              // [m]
  std::vector<std::array<int, 3>> triangles;
};

struct Body {
  std::string name;
  BodyKind kind = BodyKind::Free6;
  double mass_kg = 0;                        // [kg]
  Mat3 inertia_B = Mat3::Zero();             // about the CG, body axes [kg m^2]
  Vec3 position0_W = Vec3::Zero();           // reference CG position [m]
  Vec3 angles0 = Vec3::Zero();               // reference roll, pitch, yaw [rad]
  Vec3 velocity0_W = Vec3::Zero();           // initial CG velocity [m/s] (used without equilibrium)
  Vec3 angular_velocity0_B = Vec3::Zero();   // initial angular velocity, body axes [rad/s]
  int motion = -1;                           // index into Model::motions (prescribed bodies)
  int block = 0;                             // Jacobian block (one car of a train with its track):
                                             // blocks whose modes did not change keep their columns
  VisualMesh visual;                         // shape for animation; empty = box of equal inertia
  // Filled by compile().
  Mat3 inertia_inv_B = Mat3::Zero();         // [1/(kg m^2)]
  // Offsets of this body's blocks in y (-1 for prescribed bodies).
  int q_offset = -1;
  int v_offset = -1;
  int ndof = 0;                              // 6, 5, 1 or 0
};

/// A point fixed on a body: body index and position in the body frame [m].
struct Attachment {
  int body = 0;
  Vec3 p_B = Vec3::Zero();
};

/// Linear spring-damper between two attachment points, per axis of a chosen frame F
/// (the frame of body `frame_body`): f_F = preload + K (r_F - r0_F) + C dr_F/dt, where r_F is the
/// position of point b relative to point a expressed in F, and r0_F its value in the reference pose.
/// The force f acts on b (negative) and a (positive): a positive component pulls the points together.
struct SpringDamper {
  std::string name;
  Attachment a, b;
  int frame_body = 0;                  // body whose axes define F (default: body of a)
  Vec3 stiffness_N_per_m = Vec3::Zero();
  Vec3 damping_Ns_per_m = Vec3::Zero();
  Vec3 preload_N = Vec3::Zero();       // force at the reference pose (e.g. air-spring load) [N]
  Vec3 r0_F = Vec3::Zero();            // filled by compile() [m]
  bool implicit = true;                // in the implicit part of an ImEx split
  // Strength (rail-fastener clips): limits of |f_x|, |f_y| and of the tension f_z > 0 (pulling
  // the points together) [N]; 0 = no limit on that axis. A spring with a limit breaks once and for
  // good at the event where a component reaches its limit (Modes::sd_broken, docs/countermeasures.md).
  Vec3 strength_N = Vec3::Zero();
  // What is left of a broken spring: nothing, or a bearing (a clip gone, its pad still there): the
  // same K and C along F's z in compression only (C ramping in over 0.1 mm), and bristle friction in F's x-y plane with that
  // compression as the normal force (two internal states z, relative slip of b on a).
  enum class Broken { Nothing, Bearing };
  Broken broken = Broken::Nothing;
  contact::FrictionLaw bearing_friction;
  int z_offset = -1;                   // filled by compile(): the bearing's two bristle states
  bool breakable() const { return strength_N.maxCoeff() > 0; }
};

/// How a one-dimensional element measures its stroke s [m] between two attachments.
enum class StrokeMeasure {
  Axis,      // s = (p_b - p_a) . e, e = unit axis fixed in the frame of `frame_body`, minus reference
  Distance,  // s = |p_b - p_a| minus reference length (hinge-to-hinge length change)
};

struct Stroke {
  Attachment a, b;
  StrokeMeasure measure = StrokeMeasure::Axis;
  int frame_body = 0;
  Vec3 axis_F = Vec3::UnitX();   // unit vector in the frame of frame_body (Axis measure)
  double reference_m = 0;        // filled by compile(): value of the raw measure in the reference pose
};

/// Multilinear force-stroke spring (stoppers, bump stops, buffers): the force F(s) [N] is the
/// piecewise-linear interpolation of the points (s_i, F_i), extended linearly beyond the end points
/// with the end segments' slopes. Tension is positive: a positive F resists extension (pulls the
/// attachments together), as for the spring-damper.
/// Interior points are breakpoints: each is an event, and between events the active segment is
/// frozen so the right-hand side stays smooth.
///
/// Optional damping while engaged (stoppers that do not rebound elastically): the law's free
/// zone is its run of segments whose end forces are all zero; outside it the spring is engaged
/// and adds c(s) ds/dt (tension positive), where c rises linearly from 0 at the free-zone edge to
/// `damping_Ns_per_m` at the far end of the first engaged segment and stays there beyond. The
/// force has no jump at engagement, and c is smooth between breakpoints (events). A law with no
/// free zone is engaged everywhere with the full c.
struct MultilinearSpring {
  std::string name;
  Stroke stroke;
  std::vector<double> stroke_m;   // strictly increasing, at least 2 points [m]
  std::vector<double> force_N;    // [N]
  double damping_Ns_per_m = 0;    // full damping while engaged [N s/m]
  bool implicit = true;
  // Filled by compile(): first and last segment of the free zone (-1, -1: none).
  int free_first = -1, free_last = -1;
};

/// Linear damper (F = c ds/dt, tension positive) whose force is zero while the stroke lies outside the window [lo, hi]
/// (yaw-damper pressure relief); the window edges are events.
struct WindowedDamper {
  std::string name;
  Stroke stroke;
  double damping_Ns_per_m = 0;    // [N s/m]
  double window_lo_m = -0.04;     // [m]
  double window_hi_m = 0.04;      // [m]
  bool implicit = true;
};

/// Force-stroke law of one buffer (tension positive: F > 0 resists extension); the same
/// piecewise-linear rule as MultilinearSpring.
struct BufferLaw {
  std::vector<double> stroke_m;   // strictly increasing, >= 2 points [m]
  std::vector<double> force_N;    // [N]
};

/// Coupler between two carbodies (seed paper, Fig. 4): on each carbody a buffer spring that moves
/// only along its axis, and a massless rigid bar hinged to both buffer heads. The buffer strokes
/// and the bar force are solved from the bar-length constraint at every evaluation (index
/// reduction, docs/coupler.md), so the coupler adds no states. The bar force acts on each carbody
/// at its buffer head: the axial part through the buffer spring, the rest through the hinge.
struct Coupler {
  std::string name;
  int body_1 = 0, body_2 = 0;          // the two carbodies
  Vec3 head_1_B = Vec3::Zero();        // buffer head at zero stroke, carbody-1 frame [m]
  Vec3 head_2_B = Vec3::Zero();        // buffer head at zero stroke, carbody-2 frame [m]
  Vec3 axis_1_B = Vec3::UnitX();       // unit buffer axis of carbody 1, towards carbody 2
  Vec3 axis_2_B = -Vec3::UnitX();      // unit buffer axis of carbody 2, towards carbody 1
  BufferLaw buffer_1, buffer_2;
  double bar_length_m = 0;             // hinge to hinge; 0 = the reference distance (compile)
  bool implicit = true;
};

/// Derailment criteria of one wheel, as event functions on kinematic measures (seed paper §3.1):
///  * relative lateral wheel/rail displacement dy = (p_wheel - p_rail).Y minus its reference value
///    reaching +-lateral_limit (70 mm: the criterion used for earthquake derailment in Japan);
///  * the wheel falling off the rail: relative vertical displacement dz = (p_wheel - p_rail).Z
///    minus its reference value below -drop_limit (the tread has dropped below the rail top).
/// The first crossing of each criterion is recorded; the monitor exerts no force.
struct DerailmentMonitor {
  std::string name;               // wheel name, e.g. "car1.wheelset1.left"
  Attachment wheel;               // point fixed in the wheelset (e.g. taping-line circle bottom)
  Attachment rail;                // point fixed in the rail (e.g. crown apex of the head)
  double lateral_limit_m = 0.07;  // [m]
  double drop_limit_m = 0.05;     // [m]
  // Filled by compile(): reference values of dy, dz [m].
  double lateral_ref_m = 0, vertical_ref_m = 0;
};

/// The modelled structure under a section, as bounds in the section body's frame (origin on the
/// slab top): a body whose CG crosses one — below z_min (through the deck) or beyond y_min / y_max
/// (past a parapet or the structure's edge) — has left what the model can carry it on. The run
/// ends there with a `left_structure` event naming the body and its position; three roots per
/// body (y - y_min, y_max - y, z - z_min). Every body must start inside.
struct StructureEnvelope {
  std::string name;             // e.g. "car1.structure"
  int section_body = 0;         // the section (prescribed body) whose frame holds the bounds
  double y_min_m = -3.0;        // [m]
  double y_max_m = 3.0;         // [m]
  double z_min_m = -1.0;        // [m]
  std::vector<int> bodies;      // bodies watched
};

/// A target frame fixed in a body: rotation and origin in the body frame.
struct BodyFrame {
  int body = 0;
  Mat3 R_B = Mat3::Identity();   // axes of the frame in body axes
  Vec3 p_B = Vec3::Zero();       // origin in body axes from the CG [m]
};

/// Penalty contact of one wheel against its targets (rail head, slab top, guards), evaluated by
/// quakerail::contact (strips of the revolved profile, Embree broad phase, elastic-foundation
/// normal force, bristle friction with a true stick state). The bristle states (2 per friction
/// zone) are internal states z of the state vector.
struct WheelContact {
  std::string name;                          // e.g. "car1.wheelset1.left"
  int wheelset = 0;                          // body carrying the wheel
  Vec3 wheel_origin_B = Vec3::Zero();        // wheel frame origin in the wheelset frame [m]
  std::vector<BodyFrame> targets;            // frame of each target of `contact`, same order
  std::shared_ptr<const contact::WheelContactModel> contact;
  bool implicit = true;
  int z_offset = -1;                         // filled by compile(): first bristle state in y
};

/// Contact of one vehicle part against one track part (quakerail/contact/part_contact.hpp):
/// penalty force per sample point, one bristle friction zone (2 internal states z). The vehicle
/// part's frame P_V is fixed in `vehicle` and the track part's frame P_T in `track`.
struct PartContact {
  std::string name;                          // "<vehicle part>/<track part>"
  BodyFrame vehicle, track;
  std::shared_ptr<const contact::VehiclePart> vehicle_part;
  std::shared_ptr<const contact::TrackPart> track_part;
  contact::PartLaw law;
  contact::PartBroadPhase broad_phase;
  bool implicit = true;
  int z_offset = -1;                         // filled by compile(): the pair's two bristle states
  int body_pair = -1;                        // filled by compile(): index into Model::part_body_pairs
};

/// Equivalent single-degree-of-freedom structure under a Deck body (docs/viaduct_response.md):
///   m (a_g + du^2/dt^2) = -R(u) - c du/dt + m g_y + F_y,vehicle
/// u = the deck's lateral displacement relative to the ground (the deck body's motion, a_g its
/// acceleration), R the restoring force of `law` (events: Modes::hy_state), F_y,vehicle the Y
/// resultant of every element and contact force on the deck (dropped when `interaction` is false,
/// so the deck moves as the SDOF alone). The deck is rigid in the other directions.
struct DeckSdof {
  std::string name;                 // e.g. "car1.section.lateral"
  int body = 0;                     // the Deck body (its mass is the SDOF mass)
  HystereticLaw law;
  double damping_Ns_per_m = 0;      // c [N s/m]
  bool interaction = true;
  bool implicit = true;             // R and c du/dt in the implicit part of an ImEx split
};

/// Which terms go to the implicit part of an ImEx integrator (the rest is explicit).
struct ImexSplit {
  bool kinematics_implicit = true;  // dq/dt = map(q) v
  bool gravity_implicit = false;
  bool gyroscopic_implicit = false; // w x I w and the wheelset's velocity-product terms
};

struct Model {
  std::vector<Body> bodies;
  std::vector<Motion> motions;
  std::vector<SpringDamper> spring_dampers;
  std::vector<MultilinearSpring> multilinear_springs;
  std::vector<WindowedDamper> windowed_dampers;
  std::vector<Coupler> couplers;
  std::vector<DerailmentMonitor> derailment_monitors;
  std::vector<StructureEnvelope> structure_envelopes;
  std::vector<WheelContact> wheel_contacts;
  std::vector<PartContact> part_contacts;
  std::vector<DeckSdof> deck_sdofs;
  std::vector<std::array<int, 2>> part_body_pairs;  // filled by compile(): distinct (vehicle, track) bodies
  Vec3 gravity_W{0, 0, -9.80665};   // [m/s^2]
  ImexSplit split;
  // Breakpoints of the multilinear springs (stoppers, bump stops): true, located as events (the
  // step ends there, the segment is a mode between events); false, the segment follows the stroke
  // at every evaluation and the adaptive step passes the kinks under its error control
  // (docs/solvers.md "Events").
  bool locate_spring_breakpoints = true;

  // Filled by compile().
  int nq = 0, nv = 0, nz = 0;       // sizes of the q, v, z blocks
  int n_state() const { return nq + nv + nz; }
  int n_roots = 0;                  // root functions (breakpoints and window edges)
  std::vector<int> ml_root_offset;  // first root of each multilinear spring (none of its own
                                    // unless locate_spring_breakpoints)
  std::vector<int> wd_root_offset;  // first root of each windowed damper
  std::vector<int> cp_root_offset;  // first root of each coupler (buffer 1, then buffer 2)
  std::vector<int> sd_root_offset;  // first root of each breakable spring-damper (-1: unbreakable):
                                    // its strength, then (bearing) its pad's lift-off / landing
  int dm_root_offset = 0;           // first derailment root; 3 per monitor (dy-, dy+, dz)
  int se_root_offset = 0;           // first structure-envelope root; 3 per watched body
  int hy_root_offset = 0;           // first deck-SDOF root; 3 per deck (upper end, lower end, reversal)
  std::vector<double> breakpoints_s;  // times where a prescribed motion is not smooth [s]

  int body_index(const std::string& name) const;  // -1 if absent
};

/// Readable name of state index i, e.g. "car1.wheelset2.q[1] (y_m)" or "car1.wheelset2.left.z[0]"
/// (for failure reports).
std::string state_name(const Model& model, int i);
/// The body or wheel contact that state i belongs to (e.g. "car1.rail4.left").
std::string state_owner(const Model& model, int i);

/// Lays out the state, computes reference lengths and event counts. Throws std::invalid_argument
/// on an inconsistent model (the case loader reports user errors before this).
void compile(Model& model);

/// What compile() throws for two parts that overlap at the reference pose (more than 1 mm).
struct PartOverlapError : std::invalid_argument {
  PartOverlapError(const std::string& message, std::string vehicle, std::string track)
      : std::invalid_argument(message), vehicle_part(std::move(vehicle)), track_part(std::move(track)) {}
  std::string vehicle_part, track_part;  ///< the parts' own names (VehiclePart::name, TrackPartSpec::name)
};

/// Discrete modes of the event-driven elements, flipped only at events.
struct Modes {
  std::vector<int> ml_segment;       // active segment of each multilinear spring, 0..n_points-2
                                     // (unused unless Model::locate_spring_breakpoints)
  std::vector<char> wd_active;       // windowed damper inside its window
  std::vector<int> cp_segment;       // active segment of each coupler buffer, 2 per coupler
  std::vector<char> sd_broken;       // spring-damper: 0 intact, 1 broken (a bearing on its pad),
                                     // 2 broken bearing lifted off its pad; never heals
  std::vector<HystereticState> hy_state;  // branch and anchors of each deck SDOF's law
  std::vector<int> root_mask_dir;    // per root: 0 = armed, else direction of the last crossing
  // A time inside the current smooth interval of the prescribed motions [s]: it decides which
  // piece of a motion is active (an N-cycle sine on or off), so an integrator restarted at a
  // breakpoint sees the motion of the interval ahead and never a jump inside a step.
  double motion_phase_t_s = -1e300;
};

}  // namespace quakerail::model
