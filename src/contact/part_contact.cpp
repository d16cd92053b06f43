// Part contact evaluation: the cached per-pair broad phase, point penalty forces and the pair's
// bristle friction (part_contact.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "quakerail/contact/part_contact.hpp"

namespace quakerail::contact {

namespace {

// Distance of p to the box [lo, hi] (0 inside) [m].
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.norm();
}

// Largest per-axis distance of p outside the box [lo, hi] (0 inside) [m]: a lower bound of
// track_part_distance outside the box, whose value there is the largest of the section distance
// and the distances beyond the end faces.
double box_axis_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).maxCoeff();
}

// Does a strip-covered point at height z ignore this part?
bool covered_here(const VehiclePart& v, const TrackPart& t, int i, double z) {
  return v.strip_covered[i] && z > t.spec.strip_cover_above_m;
}

void query_points(const VehiclePart& v, const TrackPart& t, const PartBroadPhase& broad, const Pose& X, int first,
                  int last, PartPairWorkspace& ws, double& nearest_other);

void query(const VehiclePart& v, const TrackPart& t, const PartBroadPhase& broad, const Pose& X,
           PartPairWorkspace& ws) {
  ++ws.queries;
  ws.queried = true;
  ws.X_query = X;
  ws.candidate_count = 0;
  double nearest_point = std::numeric_limits<double>::infinity();  // exact bounds of points seen
  const int n = static_cast<int>(v.points.size());
  const int runs = static_cast<int>(v.cluster_centre.size());
  constexpr int kRun = VehiclePart::kClusterSize;
  for (int k = 0; k < runs; ++k) {
    // A whole run of points farther than the margin: its sphere's bound stands for all of them.
    const Vec3 C = X.R * v.cluster_centre[k] + X.p;
    double run_bound = box_distance(C, t.box_min, t.box_max) - v.cluster_radius[k];
    if (v.cluster_covered[k]) run_bound = std::max(run_bound, C.z() - v.cluster_radius[k] - t.spec.strip_cover_above_m);
    ws.run_bound[k] = run_bound;
    if (run_bound >= broad.margin_m) continue;
    ws.run_bound[k] = std::numeric_limits<double>::infinity();  // its points are seen one by one
    query_points(v, t, broad, X, k * kRun, std::min(n, (k + 1) * kRun), ws, nearest_point);
  }
  // The slack is the smallest bound left; refine the runs that set it (their points' own bounds
  // are tighter than the sphere's) a few times, so a part far from everything is not re-queried
  // after moving a sphere radius.
  for (int pass = 0; pass < 4; ++pass) {
    int k_min = -1;
    for (int k = 0; k < runs; ++k)
      if (ws.run_bound[k] < nearest_point && (k_min < 0 || ws.run_bound[k] < ws.run_bound[k_min])) k_min = k;
    if (k_min < 0) break;
    ws.run_bound[k_min] = std::numeric_limits<double>::infinity();
    query_points(v, t, broad, X, k_min * kRun, std::min(n, (k_min + 1) * kRun), ws, nearest_point);
  }
  double nearest = nearest_point;
  for (int k = 0; k < runs; ++k) nearest = std::min(nearest, ws.run_bound[k]);
  ws.requery_motion_m = 0.5 * nearest;
}

// The points [first, last) of a run one by one.
void query_points(const VehiclePart& v, const TrackPart& t, const PartBroadPhase& broad, const Pose& X, int first,
                  int last, PartPairWorkspace& ws, double& nearest_other) {
  for (int i = first; i < last; ++i) {
    const Vec3 P = X.R * v.points[i] + X.p;
    double bound = box_distance(P, t.box_min, t.box_max);
    if (v.strip_covered[i]) bound = std::max(bound, P.z() - t.spec.strip_cover_above_m);
    if (bound < broad.margin_m) bound = std::max(bound, track_part_distance(t, P).distance);
    if (bound < broad.margin_m)
      ws.candidates[ws.candidate_count++] = i;
    else
      nearest_other = std::min(nearest_other, bound);
  }
}

}  // namespace

PartPairWorkspace make_part_workspace(const VehiclePart& part) {
  PartPairWorkspace ws;
  ws.candidates.assign(part.points.size(), 0);
  ws.run_bound.assign(part.cluster_centre.size(), 0.0);
  return ws;
}

void evaluate_part_pair(const VehiclePart& v, const TrackPart& t, const PartLaw& law, const PartBroadPhase& broad,
                        const TargetMotion& motion, const double* z, PartPairWorkspace& ws, PartPairResult& out) {
  out = PartPairResult{};
  ++ws.evaluations;
  const Pose& X = motion.X_TW;
  if (!ws.queried || pose_motion_bound(ws.X_query, X, v.bound_radius) > ws.requery_motion_m) query(v, t, broad, X, ws);

  Vec3 force = Vec3::Zero(), torque = Vec3::Zero(), normal_sum = Vec3::Zero(), point_sum = Vec3::Zero();
  double N = 0.0;
  for (int c = 0; c < ws.candidate_count; ++c) {
    const int i = ws.candidates[c];
    const Vec3 r = X.R * v.points[i];  // lever from the part origin, track-part axes
    const Vec3 P = r + X.p;
    ++ws.point_evaluations;
    if (covered_here(v, t, i, P.z())) continue;
    const PartDistance d = track_part_distance(t, P);
    if (!(d.distance < 0.0)) continue;
    const double facing = -(X.R * v.normal[i]).dot(d.normal);
    if (!(facing > 0.0)) continue;
    const double delta = -d.distance;
    const Vec3 vel = motion.V_TW.v + motion.V_TW.w.cross(r);
    const double approach = -d.normal.dot(vel);
    const double fn = part_point_force(law, v.area[i] * facing, delta, approach);
    const Vec3 f = fn * d.normal;
    force += f;
    torque += r.cross(f);
    normal_sum += f;
    point_sum += fn * P;
    N += fn;
    out.penetration = std::max(out.penetration, delta);
    ++out.points_in_contact;
  }

  // Friction of the pair: one bristle zone at the force-weighted point.
  Vec2 vt = Vec2::Zero();
  Vec3 t1 = Vec3::UnitX(), t2 = Vec3::UnitY();
  if (N > 0.0) {
    out.point = point_sum / N;
    out.normal = normal_sum.norm() > 0.0 ? Vec3(normal_sum.normalized()) : Vec3::UnitZ();
    const Vec3 axis = t.spec.axis == ExtrusionAxis::X ? Vec3::UnitX() : Vec3::UnitZ();
    t1 = axis - axis.dot(out.normal) * out.normal;
    if (t1.norm() < 0.3) {
      const Vec3 other = t.spec.axis == ExtrusionAxis::X ? Vec3::UnitY() : Vec3::UnitX();
      t1 = other - other.dot(out.normal) * out.normal;
    }
    t1.normalize();
    t2 = out.normal.cross(t1);
    const Vec3 r = out.point - X.p;
    const Vec3 slip = motion.V_TW.v + motion.V_TW.w.cross(r);
    vt = Vec2(t1.dot(slip), t2.dot(slip));
  }
  const BristleResult br = bristle_friction(law.friction, N, vt, Vec2(z[0], z[1]));
  out.bristle_rate = br.rate;
  if (N > 0.0) {
    out.friction_force = br.force.x() * t1 + br.force.y() * t2;
    force += out.friction_force;
    torque += (out.point - X.p).cross(out.friction_force);
  }
  out.normal_force = N;
  out.wrench.force = force;
  out.wrench.torque = torque;
}

double part_clearance(const VehiclePart& v, const TrackPart& t, const Pose& X) {
  // Runs of points in the order of their spheres' lower bounds; a run whose bound is not below
  // the smallest distance found so far cannot hold a nearer point (exact, not an estimate). The
  // per-axis distance to the part's box bounds the distance to the part only outside the box.
  constexpr double kNoBound = -std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(v.points.size());
  const int runs = static_cast<int>(v.cluster_centre.size());
  std::vector<std::pair<double, int>> order(runs);
  for (int k = 0; k < runs; ++k) {
    const Vec3 C = X.R * v.cluster_centre[k] + X.p;
    const double bound = box_axis_distance(C, t.box_min, t.box_max) - v.cluster_radius[k];
    order[k] = {bound > 0.0 ? bound : kNoBound, k};
  }
  std::sort(order.begin(), order.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [bound, k] : order) {
    if (bound >= best) break;
    for (int i = k * VehiclePart::kClusterSize; i < std::min(n, (k + 1) * VehiclePart::kClusterSize); ++i) {
      const Vec3 P = X.R * v.points[i] + X.p;
      if (covered_here(v, t, i, P.z())) continue;
      const double point_bound = box_axis_distance(P, t.box_min, t.box_max);
      if (point_bound > 0.0 && point_bound >= best) continue;
      best = std::min(best, track_part_distance(t, P).distance);
    }
  }
  return best;
}

}  // namespace quakerail::contact
