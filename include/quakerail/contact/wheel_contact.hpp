// Wheel contact: compiled contact targets (rail head, slab top, guards), the compiled per-wheel
// contact model, its preallocated workspace, and the allocation-free evaluation of contact
// forces, friction-state derivatives and their Jacobian.
//
// Method (docs/contact.md):
//  * Every target is a profile extruded along its X axis (rail head, slab top, a box or profiled
//    guard), given in its own body frame T near the origin. The wheel is its profile revolved about
//    the axle, sliced into strips (circles of radius r_i at axle position u_i, arc-length width
//    ds_i).
//  * Broad phase (Embree, float): one ray per strip along the wheel surface normal from the
//    strip's lowest point finds which targets a strip faces and where. Queries are cached and
//    repeated only after the wheel moved more than margin/2 relative to the target.
//  * Narrow phase (double): for each candidate strip, the point of its circle deepest in the
//    target (extreme point along the target normal) and its signed distance to the smooth target
//    profile, by a few fixed-point/Newton steps from the cached foot point. The faceted mesh never
//    enters the forces, so they do not jump when a point crosses a mesh edge.
//  * Forces: contact_law.hpp per strip (normal) and per zone (friction).
//
// Frames: T = target body frame (X along the extrusion); W = wheel frame (origin on the axle in
// the taping-line plane, Y_W along the axle to the left, see rigid_geometry.hpp). The caller passes
// X_TW (pose of W in T) and V_TW (twist of W relative to T, expressed in T) per target, and applies
// the opposite of each returned wrench to the target body.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "quakerail/contact/contact_law.hpp"
#include "quakerail/contact/rigid_geometry.hpp"

namespace quakerail::contact {

/// Pose X_AB of frame B in frame A: p_A = R * p_B + p.
struct Pose {
  Mat3 R = Mat3::Identity();  ///< R_AB [-]
  Vec3 p = Vec3::Zero();      ///< position of B's origin in A [m]
};

/// Twist of frame B relative to frame A, expressed in A.
struct Twist {
  Vec3 w = Vec3::Zero();  ///< angular velocity [rad/s]
  Vec3 v = Vec3::Zero();  ///< velocity of B's origin [m/s]
};

/// Pose and twist of the wheel frame W in one target frame T.
struct TargetMotion {
  Pose X_TW;
  Twist V_TW;
};

/// Contact wrench on the wheel from one target, expressed in the target frame.
struct TargetWrench {
  Vec3 force = Vec3::Zero();   ///< [N]
  Vec3 torque = Vec3::Zero();  ///< about the wheel frame origin [N m]
};

/// Pose and twist of the wheel relative to a target from the world motion of both bodies
/// (twists in world: angular velocity and velocity of the frame origin, both in world).
/// X_TW = X_WT^-1 X_WW; V_TW in T: w = R_WT^T (w_W - w_T),
/// v = R_WT^T (v_W - v_T - w_T x (p_W - p_T)).
TargetMotion relative_motion(const Pose& X_world_target, const Twist& V_world_target,
                             const Pose& X_world_wheel, const Twist& V_world_wheel);

/// Pose of a wheel frame in its wheelset frame (placed wheel: Y = +-y_taping).
Pose wheel_in_wheelset(const PlacedWheel& wheel);
/// Nominal pose of a rail frame in the track frame (placed rail: origin at the rail top).
Pose rail_in_track(const PlacedRail& rail);

/// The reaction of a wheel's contact wrench on the target body: force and torque about the
/// target frame origin, expressed in the target frame (the multibody layer applies it).
TargetWrench reaction_on_target(const TargetMotion& motion, const TargetWrench& on_wheel);

/// An Embree device (RAII). Pinned ISA for reproducible broad-phase results; if the requested
/// ISA is not available the device falls back to "isa=sse4.2". Thread-safe for queries.
class ContactDevice {
 public:
  explicit ContactDevice(const std::string& config = "isa=avx2,threads=1");
  struct Impl;
  const std::shared_ptr<Impl>& impl() const { return impl_; }
  /// The configuration the device was created with.
  const std::string& config() const;

 private:
  std::shared_ptr<Impl> impl_;
};

/// What a target is (decides its friction zones and diagnostics).
enum class TargetKind { Rail, Slab, Guard };

/// Description of a contact target before compilation.
struct TargetSpec {
  std::string name;
  TargetKind kind = TargetKind::Rail;
  ProfileCurve profile_T;      ///< profile in the target frame's (Y, Z) plane [m], material right
  ContactLaw law = wheel_rail_law();
  double mesh_step = 2e-3;     ///< broad-phase mesh: profile sampling [m]
  double half_length = 1.0;    ///< broad-phase mesh extent along X, +-half_length [m]
};

/// Rail head target in the rail frame (profile curve_R of the placed rail).
TargetSpec rail_target(const PlacedRail& rail, ContactLaw law = wheel_rail_law());
/// Slab top: the plane Z = z_top of the slab frame for y_min <= Y <= y_max (material below) [m].
TargetSpec slab_target(double z_top, double y_min, double y_max, ContactLaw law = wheel_slab_law());
/// Box guard (e.g. a deviation-prevention guard) with rounded top corners, in the guard frame:
/// y_min <= Y <= y_max, z_bottom <= Z <= z_top, corner radius r_corner [m]. The faces run down to
/// z_bottom (normally the slab top) and are open below.
TargetSpec box_guard_target(double y_min, double y_max, double z_bottom, double z_top,
                            double r_corner = 5e-3, ContactLaw law = wheel_rail_law());
/// Guard from a track-side profile (read_track_side_profile) mapped into the guard frame by
/// Y = sign * u + y_offset, Z = v + z_offset (sign = -1 mirrors it for the right side).
TargetSpec profile_guard_target(const RailProfile& shape, double y_offset, double z_offset,
                                double sign = 1.0, ContactLaw law = wheel_rail_law());

/// A compiled target: immutable (held through shared_ptr<const>), shareable between wheels and
/// threads.
struct ContactTarget {
  std::string name;
  TargetKind kind = TargetKind::Rail;
  ProfileCurve profile;            ///< (Y, Z) in the target frame [m]
  ContactLaw law;
  double half_length = 1.0;        ///< broad-phase mesh extent along X [m]
  std::size_t triangle_count = 0;  ///< broad-phase triangles
  std::vector<double> mesh_s;      ///< profile parameter of each mesh vertex column [m]
  struct Scene;
  std::shared_ptr<const Scene> scene;  ///< Embree scene in the target frame
};

/// Builds the broad-phase scene of a target. Throws std::invalid_argument on an empty profile.
std::shared_ptr<const ContactTarget> compile_target(const ContactDevice& device, TargetSpec spec);

/// Broad-phase settings.
struct BroadPhaseOptions {
  bool use_embree = true;    ///< false: every strip is a candidate of every target (reference)
  double margin = 5e-3;      ///< strips within this gap are candidates [m]; re-query after margin/2
  double ray_backoff = 30e-3;  ///< rays start this far inside the wheel [m]
  double sweep_margin = 0.5e-3;  ///< re-evaluate all candidates after this much motion [m]
};

/// Wheel surface mesh (revolved profile) for ray queries against the wheel itself.
struct WheelMeshOptions {
  bool build = true;
  double profile_step = 2e-3;    ///< [m]
  double angular_step = 0.5 * kPi / 180.0;  ///< [rad]
  double sector = kPi / 3.0;     ///< angular sector around the lowest point (-Z_W) [rad]; 2 pi = full
};

/// Everything needed to compile one wheel's contact model.
struct WheelSpec {
  PlacedWheel wheel;            ///< profile, side and nominal radius (place_wheel)
  double strip_width = 2e-3;    ///< arc-length width of the strips [m] (1-3 mm)
  double flange_zone_angle = 0.785;  ///< strips on the flange side steeper than this [rad] form
                                     ///< the flange friction zone on rail targets
  double flange_contact_angle = 1.0;  ///< a zone whose contact angle exceeds this flags flange
                                      ///< contact [rad]
  BroadPhaseOptions broad_phase;
  WheelMeshOptions mesh;
};

/// Friction zone of a wheel: which target it belongs to and what it is.
enum class ZoneKind { Tread, Flange, Slab, Guard };
struct ZoneInfo {
  ZoneKind kind;
  int target;  ///< index into WheelContactModel::targets
};

/// The compiled, immutable contact model of one wheel against its targets.
struct WheelContactModel {
  Side side = Side::Left;
  double nominal_radius = 0.46;  ///< [m]
  // Strips (structure of arrays), one per profile slice:
  std::vector<double> strip_y;    ///< Y_W of the strip circle centre [m]
  std::vector<double> strip_r;    ///< circle radius [m]
  std::vector<double> strip_ds;   ///< arc-length width [m]
  std::vector<double> strip_nu;   ///< profile outward normal, component along +u [-]
  std::vector<double> strip_nf;   ///< profile outward normal, radial component [-]
  std::vector<double> strip_kappa;  ///< profile curvature, positive convex [1/m]
  std::vector<std::uint8_t> strip_flange;  ///< 1: belongs to the flange zone on rails
  double max_radius = 0.0;        ///< largest strip radius [m]
  double bound_radius = 0.0;      ///< bound of |P - wheel origin| over the strips [m]
  std::vector<std::shared_ptr<const ContactTarget>> targets;
  std::vector<ZoneInfo> zones;        ///< friction zones; bristle state = 2 per zone
  std::vector<int> zone_of_target;    ///< first zone of each target
  double flange_contact_angle = 1.0;
  BroadPhaseOptions broad_phase;
  std::shared_ptr<const ContactDevice::Impl> device;
  struct WheelScene;
  std::shared_ptr<const WheelScene> wheel_scene;  ///< revolved wheel mesh (may be null)

  std::size_t strip_count() const { return strip_y.size(); }
  std::size_t bristle_state_count() const { return 2 * zones.size(); }
};

/// Compiles the contact model of one wheel against `targets` (shared with other wheels).
WheelContactModel compile_wheel_contact(const ContactDevice& device, const WheelSpec& spec,
                                        std::vector<std::shared_ptr<const ContactTarget>> targets);

/// Per-strip cache of the narrow phase.
struct StripCache {
  double s = 0.0;        ///< foot point on the target profile [m]
  std::size_t seg = 0;   ///< segment hint
  Vec2 n = Vec2(0, 1);   ///< last target normal (Y, Z) [-]
  double gap = 1e9;      ///< gap at the last full sweep [m]
  ProfileCurve::Sample at{};  ///< target profile at s (the next projection's warm start)
  bool has_sample = false;    ///< `at` belongs to the current s (false after a new guess)
};

/// Mutable state of one wheel's evaluation (one per wheel per thread); preallocated.
struct WheelContactWorkspace {
  // filled by the broad phase, per target:
  struct Target {
    bool queried = false;
    Pose X_query;                 ///< pose at the last broad-phase query
    Pose X_sweep;                 ///< pose at the last full narrow-phase sweep
    std::vector<int> candidates;  ///< strips facing this target (capacity = strip count)
    int candidate_count = 0;
    std::vector<StripCache> strip;  ///< per strip
  };
  std::vector<Target> target;
  std::vector<double> bristle_scratch;  ///< perturbed bristle states (Jacobian)
  // counters (diagnostics, benchmarks):
  long evaluations = 0;         ///< evaluate_wheel calls
  long broad_phase_queries = 0; ///< target re-queries
  long rays = 0;                ///< rays cast
  long strip_evaluations = 0;   ///< narrow-phase strip evaluations
};

/// Diagnostics of one friction zone.
struct ZoneResult {
  double normal_force = 0.0;          ///< sum of strip normal forces [N]
  Vec3 point = Vec3::Zero();          ///< force-weighted contact point, target frame [m]
  Vec3 normal = Vec3::UnitZ();        ///< force-weighted target normal [-]
  double contact_angle = 0.0;         ///< angle between the normal and the wheel's radial
                                      ///< direction, positive towards the flange [rad]
  double penetration = 0.0;           ///< largest strip penetration [m]
  int strips_in_contact = 0;
  bool flange_contact = false;        ///< contact_angle > flange_contact_angle
  Vec2 tangential_force = Vec2::Zero();  ///< in the zone basis (X_T, n x X_T) [N]
  Vec2 slip_velocity = Vec2::Zero();  ///< [m/s]
  double sliding = 0.0;               ///< alpha of the bristle law (0 = stick)
};

/// Results of one evaluation (preallocated by make_result).
struct WheelContactResult {
  std::vector<TargetWrench> wrench;  ///< per target
  std::vector<ZoneResult> zone;      ///< per zone
  std::vector<double> bristle_rate;  ///< dz/dt, 2 per zone [m/s]
};

WheelContactWorkspace make_workspace(const WheelContactModel& model);
WheelContactResult make_result(const WheelContactModel& model);

/// Contact forces on one wheel. `motion` has one entry per target, `bristle` 2 per zone [m].
/// Allocation-free; deterministic for a given call sequence.
void evaluate_wheel(const WheelContactModel& model, const TargetMotion* motion,
                    const double* bristle, WheelContactWorkspace& ws, WheelContactResult& out);

/// Dense Jacobian blocks of one wheel (finite differences, preallocated by
/// make_jacobian). Pose perturbations are (dp, dtheta) in the target frame:
/// p -> p + dp, R -> exp([dtheta]x) R; twist perturbations (dw, dv). Wrench rows are
/// (force, torque). Only a target's own motion affects its wrench.
struct WheelContactJacobian {
  std::vector<Eigen::Matrix<double, 6, 6>> wrench_pose;   ///< per target: d wrench / d pose
  std::vector<Eigen::Matrix<double, 6, 6>> wrench_twist;  ///< per target: d wrench / d twist
  Eigen::MatrixXd wrench_bristle;  ///< (6 targets) x (2 zones): d wrench / d z
  Eigen::MatrixXd rate_pose;       ///< (2 zones) x (6 targets): d zdot / d pose
  Eigen::MatrixXd rate_twist;      ///< (2 zones) x (6 targets): d zdot / d twist
  Eigen::MatrixXd rate_bristle;    ///< (2 zones) x (2 zones): d zdot / d z
};
WheelContactJacobian make_jacobian(const WheelContactModel& model);

/// Step sizes of the finite differences.
struct JacobianSteps {
  double position = 1e-8;   ///< [m]
  double angle = 1e-8;      ///< [rad]
  double velocity = 1e-6;   ///< [m/s]
  double rate = 1e-6;       ///< [rad/s]
  double bristle = 1e-9;    ///< [m]
  bool central = true;      ///< central differences; false: forward (half the evaluations)
};

/// Fills `jac` at the given state; `scratch` is a second result buffer (make_result). Uses the
/// workspace caches (the broad phase is not re-run for the tiny perturbations).
void evaluate_wheel_jacobian(const WheelContactModel& model, const TargetMotion* motion,
                             const double* bristle, WheelContactWorkspace& ws,
                             WheelContactResult& scratch, WheelContactJacobian& jac,
                             const JacobianSteps& steps = {});

/// Distance [m] along a ray (wheel frame) to the faceted wheel mesh, or +inf if it misses.
double wheel_mesh_ray(const WheelContactModel& model, const Vec3& origin_W, const Vec3& dir_W,
                      double tfar);

}  // namespace quakerail::contact
