// Part contact: what a derailed vehicle touches besides the rail head (docs/contact.md, "Part
// contact").
//
// Two kinds of parts:
//  * Track part: a prism fixed in a track-side body (rail piece, section body): a closed 2-D
//    cross-section extruded along the X axis of its frame (rails, slab, CA mortar, roadbed, deck,
//    parapet, adjacent track) or along Z (slab stoppers, cylindrical bollards). Frame P_T.
//  * Vehicle part: a set of sample points on the surface of a vehicle-side shape (box, revolved
//    wheel, triangle mesh), fixed in a vehicle body, each carrying its tributary area. Frame P_V.
// One PartPair is one vehicle part against one track part. Per point: signed distance to the prism
// (exact, double precision: the maximum of the cross-section's and the end planes' signed
// distances), penalty force k A' max(0, delta + tau s(delta) d(delta)/dt) along the normal of the
// nearest face (k: modulus per unit area [N/m^3]; A': the point's area projected on that face;
// tau: damping time [s], the Kelvin-Voigt damping k tau per unit area, ramped in by
// s = min(1, delta / delta_ramp) so the force is continuous at first touch and never pulls). Per pair: one bristle friction zone (the
// project's 2-D bristle law, contact_law.hpp: a true stick state, two internal states) acting at
// the force-weighted contact point, in the tangent basis built from the force-weighted normal and
// the prism's extrusion axis.
// Hand-over with the wheel strip contact: points on the tread and flange (strip_covered) ignore a
// track part above its `strip_cover_above_m` (the rail head modelled by the strips, the slab top);
// every other (point, part) combination is the part contact's alone, so nothing counts twice.
// Broad phase per pair: a query finds the candidate points (signed distance below `margin`) and a
// lower bound of every other point's distance; the pair is re-queried only after the relative
// motion bound (translation + rotation x radius) exceeds half that bound.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "quakerail/contact/contact_law.hpp"
#include "quakerail/contact/wheel_contact.hpp"

namespace quakerail::contact {

/// A closed polygon in the plane of two frame axes (a, b) [m], counter-clockwise.
struct CrossSection {
  std::vector<Vec2> vertices;
};

/// Checks and orients a cross-section: at least 3 vertices, no edge shorter than 1e-6 m, no two
/// non-adjacent edges touching (not self-intersecting), area above 1e-9 m^2. Throws
/// std::invalid_argument saying which vertices or edges are wrong.
CrossSection make_cross_section(std::vector<Vec2> vertices);

/// Signed distance of a point to a cross-section's boundary (negative inside) [m] and the outward
/// unit normal of the nearest boundary feature.
struct SectionDistance {
  double distance = 0.0;
  Vec2 normal = Vec2(0, 1);
};
/// By a scan of every edge: the reference the evaluation's run-based version (SectionEdges,
/// below) is tested against; the contact itself uses that one.
SectionDistance section_distance(const CrossSection& section, const Vec2& p);

/// Regular n-gon of radius r about (a0, b0) (a cylinder's cross-section), counter-clockwise.
CrossSection circle_section(double a0, double b0, double radius, int sides = 24);
/// Rectangle [a_min, a_max] x [b_min, b_max].
CrossSection rectangle_section(double a_min, double a_max, double b_min, double b_max);

enum class ExtrusionAxis { X, Z };

/// A track part before compilation: cross-section in (Y, Z) for an X extrusion, in (X, Y) for a
/// Z extrusion, extruded over [from, to] along the axis, all in the part frame.
struct TrackPartSpec {
  std::string name;
  std::string material;             ///< e.g. "steel", "concrete"
  ExtrusionAxis axis = ExtrusionAxis::X;
  CrossSection section;
  double from_m = -1.0, to_m = 1.0;
  /// Strip-covered vehicle points (wheel tread and flange) ignore this part where the point's
  /// Z in the part frame is above this [m]: +inf = never (not modelled by the strips),
  /// -inf = everywhere (the slab top, modelled by the strips).
  double strip_cover_above_m = 1e300;
};

/// A cross-section's edges prepared for distance queries: per edge its start, direction, 1/|e|^2
/// and outward normal, per vertex the sum of its two edges' normals (its pseudo-normal, which
/// gives the inside/outside sign when a vertex is the nearest feature), and runs of kRun edges
/// with their bounding boxes, so a query skips the runs farther than the best edge found.
struct SectionEdges {
  static constexpr int kRun = 8;
  std::vector<Vec2> start, dir, normal, vertex_normal;
  std::vector<double> inv_length2;
  std::vector<Vec2> run_lo, run_hi;
};

/// A compiled track part (immutable).
struct TrackPart {
  TrackPartSpec spec;
  Vec3 box_min = Vec3::Zero(), box_max = Vec3::Zero();  ///< bounds in the part frame [m]
  SectionEdges edges;
};
std::shared_ptr<const TrackPart> compile_track_part(TrackPartSpec spec);

/// A vehicle part: surface sample points in the part frame with their tributary areas and the
/// outward normals of the surface they sample. A point that lies on two faces (an edge) is one
/// sample per face; a point carries force only against a track face it faces, in proportion to
/// its area projected on that face (-n_point . n_track), so a face and its edges never count twice.
struct VehiclePart {
  std::string name;
  std::string material;
  std::vector<Vec3> points;                 ///< [m]
  std::vector<Vec3> normal;                 ///< outward unit normal [-]
  std::vector<double> area;                 ///< [m^2]
  std::vector<std::uint8_t> strip_covered;  ///< 1: tread/flange point (see TrackPartSpec)
  double bound_radius = 0.0;                ///< max |point| [m]
  /// Runs of kClusterSize consecutive points (the shapes emit them in spatial order: rings, grid
  /// rows, triangle lattices) bounded by spheres, so a query skips far runs whole.
  static constexpr int kClusterSize = 16;
  std::vector<Vec3> cluster_centre;         ///< [m]
  std::vector<double> cluster_radius;       ///< [m]
  std::vector<std::uint8_t> cluster_covered;  ///< 1: every point of the run is strip-covered
};

/// Fills bound_radius and the clusters of a part whose points are set (the shape builders call it).
void finish_vehicle_part(VehiclePart& part);

/// Box of half extents h about `centre`, every face sampled on a rectangular grid of about
/// `spacing` [m] including its edges and corners (trapezoid-rule areas).
VehiclePart box_part(const std::string& name, const std::string& material, const Vec3& centre,
                     const Vec3& half_extents, double spacing);

/// Wheel as a surface of revolution about the Y axis of the part frame (origin on the axle in the
/// taping-line plane, the wheel's own frame W): the generatrix `profile` (Y, Z at the wheel
/// bottom, Z = -radius, as PlacedWheel::curve_S shifted to W) sampled every `profile_step`, its
/// points strip-covered; the back face (the plane of the profile's end nearest the track centre)
/// and the front face (the other end), from their profile radius in to `inner_radius`. Only the
/// angular sector within `sector_half_angle` of the bottom (-Z) is sampled [rad].
VehiclePart wheel_part(const std::string& name, const std::string& material,
                       const std::vector<Vec2>& profile, double inner_radius, double profile_step,
                       double angular_step, double sector_half_angle, double face_radial_step);

/// Triangle mesh (closed, outward-oriented) sampled on the lattice of each triangle's subdivision
/// into sub-triangles no longer than `spacing`; each sub-triangle gives a third of its area to each
/// corner, and lattice points of coplanar neighbours merge. Throws std::invalid_argument naming the triangle or edge for a degenerate
/// triangle (area below 1e-12 m^2), an index out of range or an open edge (not shared by exactly
/// two triangles).
VehiclePart mesh_part(const std::string& name, const std::string& material, const std::vector<Vec3>& vertices,
                      const std::vector<std::array<int, 3>>& triangles, double spacing);

/// Normal and friction law of a material pair.
struct PartLaw {
  double modulus_N_per_m3 = 5e9;   ///< pressure per unit penetration [N/m^3]
  double damping_time_s = 1e-3;    ///< tau: damping per unit area = modulus * tau [s]
  double damping_ramp_m = 1e-4;    ///< delta_ramp: the damping ramps in over this depth [m]
  FrictionLaw friction;
};

/// Normal force of one point of area A' (projected) at penetration delta >= 0 approaching at
/// `approach` [m/s] (positive into the part) [N].
inline double part_point_force(const PartLaw& law, double area, double delta, double approach) {
  const double ramp = law.damping_ramp_m > 0 ? std::min(1.0, delta / law.damping_ramp_m) : 1.0;
  return law.modulus_N_per_m3 * area * std::max(0.0, delta + law.damping_time_s * ramp * approach);
}

/// Broad-phase settings of part pairs.
struct PartBroadPhase {
  double margin_m = 5e-3;  ///< points closer than this are candidates [m]
};

/// Bound on how far any point within `radius` of the origin of the moving frame moved between its
/// poses A and B [m]: |dp| + radius |R_A - R_B|_2 (|dR|_2 = |dR|_F / sqrt 2 for two rotations).
/// A metric on poses for a given radius, so bounds add along a chain of poses.
inline double pose_motion_bound(const Pose& a, const Pose& b, double radius) {
  return (a.p - b.p).norm() + radius * (a.R - b.R).norm() * 0.7071067811865476;
}

/// Per-pair mutable state (one per pair per thread), preallocated.
struct PartPairWorkspace {
  bool queried = false;
  Pose X_query;                 ///< pose of P_V in P_T at the last query
  double requery_motion_m = 0;  ///< re-query once the motion bound exceeds this [m]
  std::vector<int> candidates;  ///< capacity = point count
  int candidate_count = 0;
  std::vector<double> run_bound;  ///< per run of points: its sphere's distance bound (scratch)
  long queries = 0, point_evaluations = 0, evaluations = 0;
};
PartPairWorkspace make_part_workspace(const VehiclePart& part);

/// Result of one pair evaluation, on the vehicle part, in the track-part frame.
struct PartPairResult {
  TargetWrench wrench;           ///< about the vehicle-part frame origin [N, N m]
  Vec2 bristle_rate = Vec2::Zero();
  double normal_force = 0.0;     ///< sum of point normal forces [N]
  Vec3 friction_force = Vec3::Zero();  ///< [N]
  Vec3 point = Vec3::Zero();     ///< force-weighted contact point [m]
  Vec3 normal = Vec3::UnitZ();   ///< force-weighted normal (out of the track part) [-]
  double penetration = 0.0;      ///< largest point penetration [m]
  int points_in_contact = 0;
};

/// Evaluates one pair. `motion` = pose and twist of P_V in P_T (relative_motion); z = the pair's
/// two bristle states. Allocation-free.
void evaluate_part_pair(const VehiclePart& vehicle, const TrackPart& track, const PartLaw& law,
                        const PartBroadPhase& broad, const TargetMotion& motion, const double* z,
                        PartPairWorkspace& ws, PartPairResult& out);

/// Smallest signed distance of any point of `vehicle` at pose X (P_V in P_T) to `track` [m],
/// ignoring strip-covered points where the part is strip-covered (for the reference-pose check).
double part_clearance(const VehiclePart& vehicle, const TrackPart& track, const Pose& X);

/// The same from a compiled part's edges (what track_part_distance uses): equal to the above to
/// rounding, cost proportional to the edges near the point rather than to all of them.
SectionDistance section_distance(const SectionEdges& edges, const Vec2& p);

/// Signed distance of a point (part frame) to a track part (negative inside) [m] and the outward
/// normal of the face that decides it. Exposed for tests.
struct PartDistance {
  double distance = 0.0;
  Vec3 normal = Vec3::UnitZ();
};
PartDistance track_part_distance(const TrackPart& part, const Vec3& p);

}  // namespace quakerail::contact
