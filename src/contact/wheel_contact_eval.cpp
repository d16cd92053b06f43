// Evaluation of one wheel's contact: Embree broad phase (cached), double-precision narrow phase
// per strip against the smooth target profile, strip normal forces, zone friction.
#include <algorithm>
#include <cmath>

#include "embree_handles.hpp"
#include "wheel_contact_internal.hpp"

namespace quakerail::contact {

namespace {

// Below this |n_perp| the extreme point of a strip circle is blended towards its lowest point.
constexpr double kParallelBlend = 0.2;

// The wheel in one target frame during one evaluation.
struct Frame {
  const Mat3* R;
  Vec3 p;  // wheel origin [m]
  Vec3 a;  // axle direction (+Y_W) [-]
  Vec3 w;  // angular velocity [rad/s]
  Vec3 v;  // velocity of the wheel origin [m/s]
};

// Bound on the motion of any wheel point relative to an extruded target between two poses,
// ignoring translation along the extrusion [m].
double motion_bound(const Pose& a, const Pose& b, double bound_radius) {
  const double dy = a.p.y() - b.p.y(), dz = a.p.z() - b.p.z();
  return std::sqrt(dy * dy + dz * dz) + (a.R - b.R).norm() * bound_radius;
}

// Direction (unit, perpendicular to the axle) from a strip centre to the point of its circle that
// is extreme along d; blended towards the lowest point where d is nearly along the axle. Returns
// |d_perp| (the component of d perpendicular to the axle) in m_out.
inline Vec3 circle_direction(const Vec3& d, const Vec3& a, double& m_out) {
  Vec3 e = d - d.dot(a) * a;
  const double m2 = e.squaredNorm();
  const double m = std::sqrt(m2);
  m_out = m;
  if (m >= kParallelBlend) return e * (1.0 / m);
  const Vec3 g(0.0, 0.0, -1.0);
  Vec3 gp = g - g.dot(a) * a;
  const double lam = (1.0 - m / kParallelBlend) * (1.0 - m / kParallelBlend);
  if (gp.squaredNorm() < 1e-12) gp = Vec3(1.0, 0.0, 0.0) - a.x() * a;  // axle vertical
  e += lam * gp;
  const double n = e.norm();
  return n > 0.0 ? Vec3(e * (1.0 / n)) : Vec3(0.0, 0.0, -1.0);
}

// circle_direction(-n, a) for a target normal n = (0, ny, nz) (targets are extruded along X).
inline Vec3 circle_direction_yz(double ny, double nz, const Vec3& a, double& m_out) {
  const double da = -(ny * a.y() + nz * a.z());  // d . a with d = -n
  const double ex = -da * a.x(), ey = -ny - da * a.y(), ez = -nz - da * a.z();
  const double m = std::sqrt(ex * ex + ey * ey + ez * ez);
  if (m >= kParallelBlend) {
    m_out = m;
    const double inv = 1.0 / m;
    return Vec3(ex * inv, ey * inv, ez * inv);
  }
  return circle_direction(Vec3(0.0, -ny, -nz), a, m_out);
}

// circle_direction(-n, a) for the target normal n along (-dp_Z, dp_Y) / |dp| of a profile
// tangent dp = (dp_Y, dp_Z), without normalising n first.
inline Vec3 circle_direction_tangent(const Vec2& dp, const Vec3& a, double& m_out) {
  const double da = dp.y() * a.y() - dp.x() * a.z();  // d . a with d = (0, dp_Z, -dp_Y)
  const double ex = -da * a.x(), ey = dp.y() - da * a.y(), ez = -dp.x() - da * a.z();
  const double e2 = ex * ex + ey * ey + ez * ez, d2 = dp.x() * dp.x() + dp.y() * dp.y();
  if (e2 >= kParallelBlend * kParallelBlend * d2) {
    m_out = std::sqrt(e2 / d2);
    const double inv = 1.0 / std::sqrt(e2);
    return Vec3(ex * inv, ey * inv, ez * inv);
  }
  const double inv_d = 1.0 / std::sqrt(d2);
  return circle_direction(Vec3(0.0, dp.y() * inv_d, -dp.x() * inv_d), a, m_out);
}

// Narrow phase of one strip: deepest point of its circle in the target and its signed distance.
// (No default member values: a chunk buffer of these is not cleared on every evaluation;
// narrow_phase sets every member.)
struct StripContact {
  Vec3 P;         // point of the circle [m]
  Vec3 n;         // target outward normal at the foot point [-]
  double n_perp;  // |component of n perpendicular to the axle| [-]
  double kappa;   // target curvature at the foot point, positive convex [1/m]
  Vec3 e_r;       // unit vector from the circle centre to P [-]
  double gap;     // signed distance (negative = penetration) [m]
  bool valid;     // foot point inside the profile (not clamped to an end)
};

inline StripContact narrow_phase(const ProfileCurve& prof, const Frame& f, double y_w, double r,
                                 StripCache& c) {
  StripContact out;
  const Vec3 C = f.p + f.a * y_w;
  if (!c.has_sample) {
    std::size_t h = c.seg;
    c.s = std::clamp(c.s, 0.0, prof.length());
    c.at = prof.eval(c.s, h);
    c.seg = h;
    c.has_sample = true;
  }
  // Fixed point: extreme point along -n, its foot point, the new normal; stops when the point no
  // longer moves (one projection without yaw and roll, two or three otherwise). The direction is
  // taken from the foot point's tangent; the normalised projection only once, at the end.
  double m;
  Vec3 e = circle_direction_yz(c.n.x(), c.n.y(), f.a, m);
  Vec3 P = C + r * e;
  Vec2 q(P.y(), P.z());
  for (int it = 0; it < 8; ++it) {
    q = Vec2(P.y(), P.z());
    c.s = prof.foot_point(q, c.s, c.seg, c.at);
    const Vec3 e_new = circle_direction_tangent(c.at.dp, f.a, m);
    const double moved = r * r * (e_new - e).squaredNorm();
    if (moved < 1e-26) break;
    e = e_new;
    P = C + r * e;
  }
  const ProfileCurve::Projection pr = prof.projection_at(q, c.s, c.seg, c.at);
  out.P = P;
  out.e_r = e;
  out.n_perp = m;
  out.kappa = pr.curvature;
  c.n = pr.n;
  out.n = Vec3(0.0, pr.n.x(), pr.n.y());
  out.gap = pr.signed_distance;
  out.valid = !pr.at_end;
  return out;
}

// Broad phase of one target: one ray per strip along the wheel's outward surface normal from the
// strip's lowest point; strips hit within the margin, or close at the last sweep, are candidates.
void broad_phase(const WheelContactModel& m, const ContactTarget& tg, const Frame& f,
                 const Pose& X, WheelContactWorkspace::Target& wt, WheelContactWorkspace& ws) {
  const BroadPhaseOptions& bp = m.broad_phase;
  const double sg = side_sign(m.side);
  int count = 0;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  const Vec3 down(0.0, 0.0, -1.0);
  double m_down;
  const Vec3 e_r = circle_direction(down, f.a, m_down);
  for (std::size_t i = 0; i < m.strip_count(); ++i) {
    StripCache& c = wt.strip[i];
    const bool was_close = wt.queried && c.gap < bp.margin;
    bool hit = false;
    if (bp.use_embree) {
      const Vec3 C = f.p + f.a * m.strip_y[i];
      const Vec3 P = C + m.strip_r[i] * e_r;
      const Vec3 nW = m.strip_nu[i] * sg * f.a + m.strip_nf[i] * e_r;
      const Vec3 o = P - bp.ray_backoff * nW;
      RTCRayHit rh{};
      rh.ray.org_x = static_cast<float>(o.x() - f.p.x());  // the extrusion is X-invariant
      rh.ray.org_y = static_cast<float>(o.y());
      rh.ray.org_z = static_cast<float>(o.z());
      rh.ray.dir_x = static_cast<float>(nW.x());
      rh.ray.dir_y = static_cast<float>(nW.y());
      rh.ray.dir_z = static_cast<float>(nW.z());
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = static_cast<float>(bp.ray_backoff + bp.margin);
      rh.ray.mask = 0xFFFFFFFFu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(tg.scene->scene, &ctx, &rh);
      ++ws.rays;
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        hit = true;
        // Foot-point guess from the hit segment, unless the strip already tracks one.
        if (!was_close) {
          const std::size_t j = std::min<std::size_t>(rh.hit.primID / 2, tg.mesh_s.size() - 2);
          const Vec2 A = tg.profile.point(tg.mesh_s[j]), B = tg.profile.point(tg.mesh_s[j + 1]);
          const Vec2 H(static_cast<double>(o.y() + rh.ray.tfar * nW.y()),
                       static_cast<double>(o.z() + rh.ray.tfar * nW.z()));
          const double t = std::clamp((H - A).dot(B - A) / std::max((B - A).squaredNorm(), 1e-300), 0.0, 1.0);
          c.s = tg.mesh_s[j] + t * (tg.mesh_s[j + 1] - tg.mesh_s[j]);
          c.seg = tg.profile.locate(c.s, c.seg);
          c.n = tg.profile.normal(c.s);
          c.has_sample = false;
        }
      }
    } else if (!wt.queried) {
      // Reference mode: every strip is a candidate, foot point from a global projection.
      const Vec3 P = f.p + f.a * m.strip_y[i] + m.strip_r[i] * e_r;
      const auto pr = tg.profile.project_global(Vec2(P.y(), P.z()));
      c.s = pr.s;
      c.seg = pr.segment;
      c.n = pr.n;
      c.has_sample = false;
    }
    if (hit || was_close || !bp.use_embree)
      wt.candidates[static_cast<std::size_t>(count++)] = static_cast<int>(i);
    else
      c.gap = 1e9;
  }
  wt.candidate_count = count;
  wt.queried = true;
  wt.X_query = X;
  ++ws.broad_phase_queries;
}

}  // namespace

namespace detail {

// Contact of one wheel with one target: strip normal forces and zone friction.
void evaluate_target(const WheelContactModel& m, std::size_t ti, const TargetMotion& mo,
                     const double* bristle, WheelContactWorkspace& ws, WheelContactResult& out) {
  const ContactTarget& tg = *m.targets[ti];
  WheelContactWorkspace::Target& wt = ws.target[ti];
  const BroadPhaseOptions& bp = m.broad_phase;
  Frame f{&mo.X_TW.R, mo.X_TW.p, mo.X_TW.R.col(1), mo.V_TW.w, mo.V_TW.v};
  // Broad phase when the wheel moved more than margin/2 since the last query.
  bool full = false;
  if (!wt.queried || motion_bound(mo.X_TW, wt.X_query, m.bound_radius) > 0.5 * bp.margin) {
    broad_phase(m, tg, f, mo.X_TW, wt, ws);
    full = true;
  }
  // A full sweep refreshes every candidate's gap; in between, strips whose gap exceeds the
  // motion since the sweep cannot touch and are skipped.
  const double moved = full ? 0.0 : motion_bound(mo.X_TW, wt.X_sweep, m.bound_radius);
  full = full || moved > bp.sweep_margin;

  const int z0 = m.zone_of_target[ti];
  const bool rail = tg.kind == TargetKind::Rail;
  const int nzones = rail ? 2 : 1;
  for (int k = 0; k < nzones; ++k) out.zone[static_cast<std::size_t>(z0 + k)] = ZoneResult{};
  TargetWrench& wr = out.wrench[ti];
  wr = TargetWrench{};
  // Zone accumulators: sum F, sum F P, sum F n.
  double sumF[2] = {0.0, 0.0};
  Vec3 sumFP[2] = {Vec3::Zero(), Vec3::Zero()}, sumFn[2] = {Vec3::Zero(), Vec3::Zero()};

  const double sg = side_sign(m.side);
  const Vec3 axial = sg * f.a;
  // Strips in chunks: first the narrow phase of every strip of the chunk (independent of each
  // other, so that the processor overlaps their chains of square roots and divisions), then
  // their forces in strip order.
  constexpr int kChunk = 32;
  StripContact sc_buf[kChunk];
  int idx_buf[kChunk];
  int kc = 0;
  while (kc < wt.candidate_count) {
    int nb = 0;
    for (; kc < wt.candidate_count && nb < kChunk; ++kc) {
      const int i = wt.candidates[static_cast<std::size_t>(kc)];
      StripCache& c = wt.strip[static_cast<std::size_t>(i)];
      if (!full && c.gap > moved) continue;
      sc_buf[nb] = narrow_phase(tg.profile, f, m.strip_y[static_cast<std::size_t>(i)],
                                m.strip_r[static_cast<std::size_t>(i)], c);
      idx_buf[nb++] = i;
    }
    ws.strip_evaluations += nb;
    for (int b = 0; b < nb; ++b) {
      const auto i = static_cast<std::size_t>(idx_buf[b]);
      StripCache& c = wt.strip[i];
      const StripContact& sc = sc_buf[b];
      if (!sc.valid) {
        if (full) c.gap = 1e9;
        continue;
      }
      // Penetration across the strip: delta(t) = -gap_c - g1 t - g2 t^2 / 2 along the wheel
      // profile tangent t_W, with g1 = n . t_W and g2 the relative curvature of the two profiles.
      // (Scalars: n and the target tangent tau = (0, n_Z, -n_Y) have no X component.)
      const Vec3& e_r = sc.e_r;
      const double nf = m.strip_nf[i], nu = m.strip_nu[i];
      const Vec3 tW = nf * axial - nu * e_r;
      const double ny = sc.n.y(), nz = sc.n.z();
      const double nWy = nu * axial.y() + nf * e_r.y(), nWz = nu * axial.z() + nf * e_r.z();
      const double tt = nz * tW.y() - ny * tW.z();
      const double g1 = ny * tW.y() + nz * tW.z();
      const double g2 = -m.strip_kappa[i] * (ny * nWy + nz * nWz) + sc.kappa * tt * tt;
      const OverlapIntegral ov = strip_overlap(-sc.gap, g1, g2, 0.5 * m.strip_ds[i]);
      if (full) c.gap = -ov.max_penetration;
      if (!(ov.I > 0.0)) continue;
      // Normal force at the overlap centroid, along the target normal.
      const Vec3 Pc = sc.P + (ov.M / ov.I) * tW;
      const Vec3 rP = Pc - f.p;
      const Vec3 vP = f.v + f.w.cross(rP);
      const double delta_rate = -sc.n.dot(vP);
      const double F = strip_normal_force(tg.law.normal, ov.I, delta_rate, m.strip_r[i], sc.n_perp);
      const Vec3 Fn = F * sc.n;
      wr.force += Fn;
      wr.torque += rP.cross(Fn);
      const int zk = rail && m.strip_flange[i] != 0 ? 1 : 0;
      ZoneResult& z = out.zone[static_cast<std::size_t>(z0 + zk)];
      z.penetration = std::max(z.penetration, ov.max_penetration);
      ++z.strips_in_contact;
      sumF[zk] += F;
      sumFP[zk] += F * Pc;
      sumFn[zk] += Fn;
    }
  }
  if (full) wt.X_sweep = mo.X_TW;

  // Friction per zone at the force-weighted contact point.
  for (int k = 0; k < nzones; ++k) {
    const auto zi = static_cast<std::size_t>(z0 + k);
    ZoneResult& z = out.zone[zi];
    const Vec2 zs(bristle[2 * zi], bristle[2 * zi + 1]);
    Vec3 n = Vec3::UnitZ(), P = f.p;
    Vec2 slip = Vec2::Zero();
    Vec3 t1 = Vec3::UnitX(), t2 = Vec3::UnitY();
    if (sumF[k] > 0.0) {
      P = sumFP[k] / sumF[k];
      n = sumFn[k].normalized();
      t1 = (Vec3::UnitX() - n.x() * n).normalized();
      t2 = n.cross(t1);
      const Vec3 vP = f.v + f.w.cross(P - f.p);
      slip = Vec2(vP.dot(t1), vP.dot(t2));
      z.contact_angle = std::atan2(-sg * n.dot(f.a), (n - n.dot(f.a) * f.a).norm());
    }
    const BristleResult b = bristle_friction(tg.law.friction, sumF[k], slip, zs);
    const Vec3 Ft = b.force.x() * t1 + b.force.y() * t2;
    wr.force += Ft;
    wr.torque += (P - f.p).cross(Ft);
    out.bristle_rate[2 * zi] = b.rate.x();
    out.bristle_rate[2 * zi + 1] = b.rate.y();
    z.normal_force = sumF[k];
    z.point = P;
    z.normal = n;
    z.flange_contact = sumF[k] > 0.0 && z.contact_angle > m.flange_contact_angle;
    z.tangential_force = b.force;
    z.slip_velocity = slip;
    z.sliding = b.alpha;
  }
}

}  // namespace detail

void evaluate_wheel(const WheelContactModel& model, const TargetMotion* motion, const double* bristle,
                    WheelContactWorkspace& ws, WheelContactResult& out) {
  ++ws.evaluations;
  for (std::size_t t = 0; t < model.targets.size(); ++t)
    detail::evaluate_target(model, t, motion[t], bristle, ws, out);
}

}  // namespace quakerail::contact
