// Part contact shapes: cross-sections (validation, signed distance), track-part prisms and the
// sample points of vehicle parts (meshes, boxes, revolved wheels).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "quakerail/contact/part_contact.hpp"

namespace quakerail::contact {

namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Do the closed segments [p1, p2] and [q1, q2] touch?
bool segments_touch(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const double d1 = cross2(q2 - q1, p1 - q1), d2 = cross2(q2 - q1, p2 - q1);
  const double d3 = cross2(p2 - p1, q1 - p1), d4 = cross2(p2 - p1, q2 - p1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](const Vec2& a, const Vec2& b, const Vec2& c, double d) {
    return d == 0.0 && std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
  };
  return on(q1, q2, p1, d1) || on(q1, q2, p2, d2) || on(p1, p2, q1, d3) || on(p1, p2, q2, d4);
}

std::string vertex_text(const Vec2& v) { return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ") m"; }

}  // namespace

void finish_vehicle_part(VehiclePart& part) {
  part.bound_radius = 0.0;
  for (const Vec3& p : part.points) part.bound_radius = std::max(part.bound_radius, p.norm());
  part.cluster_centre.clear();
  part.cluster_radius.clear();
  part.cluster_covered.clear();
  const int n = static_cast<int>(part.points.size());
  for (int first = 0; first < n; first += VehiclePart::kClusterSize) {
    const int last = std::min(n, first + VehiclePart::kClusterSize);
    Vec3 lo = part.points[first], hi = lo;
    bool covered = true;
    for (int i = first; i < last; ++i) {
      lo = lo.cwiseMin(part.points[i]);
      hi = hi.cwiseMax(part.points[i]);
      covered = covered && part.strip_covered[i];
    }
    const Vec3 c = 0.5 * (lo + hi);
    double r = 0.0;
    for (int i = first; i < last; ++i) r = std::max(r, (part.points[i] - c).norm());
    part.cluster_centre.push_back(c);
    part.cluster_radius.push_back(r);
    part.cluster_covered.push_back(covered ? 1 : 0);
  }
}

CrossSection make_cross_section(std::vector<Vec2> v) {
  const size_t n = v.size();
  if (n < 3) throw std::invalid_argument("a cross-section needs at least 3 vertices, got " + std::to_string(n));
  for (size_t i = 0; i < n; ++i) {
    if (!v[i].allFinite()) throw std::invalid_argument("cross-section vertex " + std::to_string(i + 1) + " is not finite");
    if ((v[(i + 1) % n] - v[i]).norm() < 1e-6)
      throw std::invalid_argument("cross-section edge " + std::to_string(i + 1) + " from vertex " + std::to_string(i + 1) +
                                  " " + vertex_text(v[i]) + " is shorter than 1e-6 m (repeated vertex)");
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
      if (segments_touch(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]))
        throw std::invalid_argument("cross-section is self-intersecting: edge " + std::to_string(i + 1) + " " +
                                    vertex_text(v[i]) + " -> " + vertex_text(v[(i + 1) % n]) + " crosses edge " +
                                    std::to_string(j + 1) + " " + vertex_text(v[j]) + " -> " +
                                    vertex_text(v[(j + 1) % n]));
    }
  double area2 = 0.0;
  for (size_t i = 0; i < n; ++i) area2 += cross2(v[i], v[(i + 1) % n]);
  if (std::abs(area2) < 2e-9) throw std::invalid_argument("cross-section has no area (below 1e-9 m^2)");
  if (area2 < 0) std::reverse(v.begin(), v.end());
  return CrossSection{std::move(v)};
}

SectionDistance section_distance(const CrossSection& s, const Vec2& p) {
  const auto& v = s.vertices;
  const size_t n = v.size();
  double best = std::numeric_limits<double>::infinity();
  Vec2 closest = v[0];
  size_t best_edge = 0;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = v[j];
    const Vec2& b = v[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
    const Vec2 e = b - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vec2 c = a + t * e;
    const double d2 = (p - c).squaredNorm();
    if (d2 < best) {
      best = d2;
      closest = c;
      best_edge = j;
    }
  }
  SectionDistance out;
  const double d = std::sqrt(best);
  out.distance = inside ? -d : d;
  if (d > 1e-12) {
    out.normal = inside ? Vec2((closest - p) / d) : Vec2((p - closest) / d);
  } else {
    const Vec2 e = v[(best_edge + 1) % n] - v[best_edge];
    out.normal = Vec2(e.y(), -e.x()).normalized();
  }
  return out;
}

CrossSection circle_section(double a0, double b0, double r, int sides) {
  std::vector<Vec2> v;
  for (int i = 0; i < sides; ++i) {
    const double phi = 2.0 * kPi * i / sides;
    v.emplace_back(a0 + r * std::cos(phi), b0 + r * std::sin(phi));
  }
  return make_cross_section(std::move(v));
}

CrossSection rectangle_section(double a_min, double a_max, double b_min, double b_max) {
  return make_cross_section({{a_min, b_min}, {a_max, b_min}, {a_max, b_max}, {a_min, b_max}});
}

std::shared_ptr<const TrackPart> compile_track_part(TrackPartSpec spec) {
  if (!(spec.to_m > spec.from_m))
    throw std::invalid_argument("track part '" + spec.name + "': extrusion end must lie beyond its start");
  auto part = std::make_shared<TrackPart>();
  Vec2 lo = spec.section.vertices.front(), hi = lo;
  for (const Vec2& v : spec.section.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  if (spec.axis == ExtrusionAxis::X) {
    part->box_min = Vec3(spec.from_m, lo.x(), lo.y());
    part->box_max = Vec3(spec.to_m, hi.x(), hi.y());
  } else {
    part->box_min = Vec3(lo.x(), lo.y(), spec.from_m);
    part->box_max = Vec3(hi.x(), hi.y(), spec.to_m);
  }
  // Edges of the (counter-clockwise) cross-section, their normals, and runs of kRun edges.
  const auto& v = spec.section.vertices;
  const int n = static_cast<int>(v.size());
  SectionEdges& E = part->edges;
  for (int i = 0; i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    E.start.push_back(v[i]);
    E.dir.push_back(e);
    E.inv_length2.push_back(1.0 / e.squaredNorm());
    E.normal.push_back(Vec2(e.y(), -e.x()).normalized());
  }
  for (int i = 0; i < n; ++i) E.vertex_normal.push_back(E.normal[(i + n - 1) % n] + E.normal[i]);
  for (int first = 0; first < n; first += SectionEdges::kRun) {
    Vec2 rlo = v[first], rhi = rlo;
    for (int i = first; i < std::min(n, first + SectionEdges::kRun); ++i) {
      const Vec2& b = v[(i + 1) % n];
      rlo = rlo.cwiseMin(v[i]).cwiseMin(b);
      rhi = rhi.cwiseMax(v[i]).cwiseMax(b);
    }
    E.run_lo.push_back(rlo);
    E.run_hi.push_back(rhi);
  }
  part->spec = std::move(spec);
  return part;
}

SectionDistance section_distance(const SectionEdges& E, const Vec2& p) {
  const int n = static_cast<int>(E.start.size());
  const int runs = static_cast<int>(E.run_lo.size());
  double best = std::numeric_limits<double>::infinity(), best_t = 0.0;
  int best_edge = 0;
  auto scan = [&](int r) {
    for (int i = r * SectionEdges::kRun, end = std::min(n, i + SectionEdges::kRun); i < end; ++i) {
      const Vec2 ap = p - E.start[i];
      const double t = std::clamp(ap.dot(E.dir[i]) * E.inv_length2[i], 0.0, 1.0);
      const double d2 = (ap - t * E.dir[i]).squaredNorm();
      if (d2 < best) best = d2, best_t = t, best_edge = i;
    }
  };
  auto box_d2 = [&](int r) {
    const Vec2 d = (E.run_lo[r] - p).cwiseMax(p - E.run_hi[r]).cwiseMax(0.0);
    return d.squaredNorm();
  };
  // The run whose box is nearest first (a good bound), then every run that could hold a nearer edge.
  int first = 0;
  double first_d2 = box_d2(0);
  for (int r = 1; r < runs; ++r) {
    const double d2 = box_d2(r);
    if (d2 < first_d2) first_d2 = d2, first = r;
  }
  scan(first);
  for (int r = 0; r < runs; ++r)
    if (r != first && box_d2(r) < best) scan(r);
  // Sign from the nearest feature: the edge's normal inside it, a vertex's pseudo-normal at it.
  const int i = best_edge;
  const Vec2 c = E.start[i] + best_t * E.dir[i];
  const double side = best_t <= 0.0 ? (p - c).dot(E.vertex_normal[i])
                      : best_t >= 1.0 ? (p - c).dot(E.vertex_normal[(i + 1) % n])
                                      : (p - c).dot(E.normal[i]);
  SectionDistance out;
  const double d = std::sqrt(best);
  const bool inside = side < 0.0;
  out.distance = inside ? -d : d;
  out.normal = d > 1e-12 ? (inside ? Vec2((c - p) / d) : Vec2((p - c) / d)) : E.normal[i];
  return out;
}

PartDistance track_part_distance(const TrackPart& part, const Vec3& p) {
  const TrackPartSpec& s = part.spec;
  const bool x_axis = s.axis == ExtrusionAxis::X;
  const double along = x_axis ? p.x() : p.z();
  const SectionDistance sd = section_distance(part.edges, x_axis ? Vec2(p.y(), p.z()) : Vec2(p.x(), p.y()));
  const double d_lo = s.from_m - along, d_hi = along - s.to_m;
  PartDistance out;
  if (sd.distance >= d_lo && sd.distance >= d_hi) {
    out.distance = sd.distance;
    out.normal = x_axis ? Vec3(0, sd.normal.x(), sd.normal.y()) : Vec3(sd.normal.x(), sd.normal.y(), 0);
  } else {
    out.distance = std::max(d_lo, d_hi);
    const double sign = d_hi > d_lo ? 1.0 : -1.0;
    out.normal = x_axis ? Vec3(sign, 0, 0) : Vec3(0, 0, sign);
  }
  return out;
}

VehiclePart mesh_part(const std::string& name, const std::string& material, const std::vector<Vec3>& vertices,
                      const std::vector<std::array<int, 3>>& triangles, double spacing) {
  if (!(spacing > 0)) throw std::invalid_argument("part '" + name + "': sample spacing must be > 0 m");
  if (triangles.empty()) throw std::invalid_argument("part '" + name + "': the mesh has no triangles");
  const int nv = static_cast<int>(vertices.size());
  std::map<std::pair<int, int>, int> edge_use;
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
      if (tri[k] < 0 || tri[k] >= nv)
        throw std::invalid_argument("part '" + name + "': triangle " + std::to_string(t + 1) + " refers to vertex " +
                                    std::to_string(tri[k] + 1) + ", the mesh has " + std::to_string(nv));
    const Vec3 a = vertices[tri[0]], b = vertices[tri[1]], c = vertices[tri[2]];
    if (0.5 * (b - a).cross(c - a).norm() < 1e-12)
      throw std::invalid_argument("part '" + name + "': triangle " + std::to_string(t + 1) +
                                  " is degenerate (area below 1e-12 m^2)");
    for (int k = 0; k < 3; ++k) {
      const int i = tri[k], j = tri[(k + 1) % 3];
      ++edge_use[{std::min(i, j), std::max(i, j)}];
    }
  }
  for (const auto& [e, uses] : edge_use)
    if (uses != 2)
      throw std::invalid_argument("part '" + name + "': the mesh is not closed: edge between vertices " +
                                  std::to_string(e.first + 1) + " and " + std::to_string(e.second + 1) + " belongs to " +
                                  std::to_string(uses) + " triangle(s), a closed surface needs 2");

  // Lattice of each triangle's n-fold subdivision; each sub-triangle gives a third of its area to
  // each of its corners, and lattice points shared by neighbouring triangles merge (1 um grid).
  VehiclePart part;
  part.name = name;
  part.material = material;
  std::map<std::array<long long, 6>, int> index;
  Vec3 face_normal = Vec3::UnitZ();
  auto point_index = [&](const Vec3& p) {
    const std::array<long long, 6> key{std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6),
                                       std::llround(face_normal.x() * 1e3), std::llround(face_normal.y() * 1e3),
                                       std::llround(face_normal.z() * 1e3)};
    const auto it = index.find(key);
    if (it != index.end()) return it->second;
    const int id = static_cast<int>(part.points.size());
    index.emplace(key, id);
    part.points.push_back(p);
    part.normal.push_back(face_normal);
    part.area.push_back(0.0);
    return id;
  };
  for (const auto& tri : triangles) {
    const Vec3 a = vertices[tri[0]], b = vertices[tri[1]], c = vertices[tri[2]];
    face_normal = (b - a).cross(c - a).normalized();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    auto lattice = [&](int i, int j) { return a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n); };
    const double sub_area = 0.5 * (b - a).cross(c - a).norm() / (double(n) * n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        const int corners_up[3] = {point_index(lattice(i, j)), point_index(lattice(i + 1, j)), point_index(lattice(i, j + 1))};
        for (int k : corners_up) part.area[k] += sub_area / 3.0;
        if (i + j + 1 < n) {
          const int corners_down[3] = {point_index(lattice(i + 1, j)), point_index(lattice(i + 1, j + 1)),
                                       point_index(lattice(i, j + 1))};
          for (int k : corners_down) part.area[k] += sub_area / 3.0;
        }
      }
  }
  part.strip_covered.assign(part.points.size(), 0);
  finish_vehicle_part(part);
  return part;
}

VehiclePart box_part(const std::string& name, const std::string& material, const Vec3& centre, const Vec3& h,
                     double spacing) {
  if (!(h.minCoeff() > 0)) throw std::invalid_argument("part '" + name + "': box half extents must be > 0 m");
  if (!(spacing > 0)) throw std::invalid_argument("part '" + name + "': sample spacing must be > 0 m");
  VehiclePart part;
  part.name = name;
  part.material = material;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int nu = std::max(1, static_cast<int>(std::ceil(2 * h[u] / spacing)));
      const int nv = std::max(1, static_cast<int>(std::ceil(2 * h[v] / spacing)));
      const double du = 2 * h[u] / nu, dv = 2 * h[v] / nv;
      Vec3 n = Vec3::Zero();
      n[axis] = side;
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          Vec3 p = centre;
          p[axis] += side * h[axis];
          p[u] += -h[u] + i * du;
          p[v] += -h[v] + j * dv;
          part.points.push_back(p);
          part.normal.push_back(n);
          part.area.push_back(du * dv * (i == 0 || i == nu ? 0.5 : 1.0) * (j == 0 || j == nv ? 0.5 : 1.0));
        }
    }
  part.strip_covered.assign(part.points.size(), 0);
  finish_vehicle_part(part);
  return part;
}

VehiclePart wheel_part(const std::string& name, const std::string& material, const std::vector<Vec2>& profile,
                       double inner_radius, double profile_step, double angular_step, double sector_half_angle,
                       double face_radial_step) {
  if (profile.size() < 2) throw std::invalid_argument("part '" + name + "': the wheel profile needs 2 points");
  VehiclePart part;
  part.name = name;
  part.material = material;
  const int n_phi = std::max(1, static_cast<int>(std::ceil(2 * sector_half_angle / angular_step)));
  const double dphi = 2 * sector_half_angle / n_phi;
  // A ring of points at axle position y and radius r; (n_axial, n_radial) = outward normal.
  auto ring = [&](double y, double r, double width, bool covered, double n_axial, double n_radial) {
    for (int k = 0; k <= n_phi; ++k) {
      const double phi = -sector_half_angle + k * dphi;
      part.points.push_back(Vec3(r * std::sin(phi), y, -r * std::cos(phi)));
      part.normal.push_back(Vec3(n_radial * std::sin(phi), n_axial, -n_radial * std::cos(phi)));
      part.area.push_back(width * r * dphi * (k == 0 || k == n_phi ? 0.5 : 1.0));
      part.strip_covered.push_back(covered ? 1 : 0);
    }
  };
  // Tread and flange: the generatrix resampled about every profile_step.
  double length = 0.0;
  for (size_t i = 1; i < profile.size(); ++i) length += (profile[i] - profile[i - 1]).norm();
  const int n_s = std::max(1, static_cast<int>(std::ceil(length / profile_step)));
  const double ds = length / n_s;
  size_t seg = 1;
  double seg_start = 0.0;
  for (int i = 0; i <= n_s; ++i) {
    const double s = i * ds;
    while (seg + 1 < profile.size() && seg_start + (profile[seg] - profile[seg - 1]).norm() < s) {
      seg_start += (profile[seg] - profile[seg - 1]).norm();
      ++seg;
    }
    const double l = (profile[seg] - profile[seg - 1]).norm();
    const double t = std::clamp((s - seg_start) / l, 0.0, 1.0);
    const Vec2 p = profile[seg - 1] + t * (profile[seg] - profile[seg - 1]);
    // Outward (away from the axle) normal of the generatrix at the wheel bottom, (Y, Z) with Z < 0.
    const Vec2 d = (profile[seg] - profile[seg - 1]) / l;
    Vec2 n(d.y(), -d.x());
    if (n.y() > 0) n = -n;
    ring(p.x(), -p.y(), ds * (i == 0 || i == n_s ? 0.5 : 1.0), true, n.x(), -n.y());
  }
  // The two flat faces, from their end radius in to the inner radius.
  for (int e = 0; e < 2; ++e) {
    const Vec2& end = e == 0 ? profile.front() : profile.back();
    const Vec2& other = e == 0 ? profile.back() : profile.front();
    const double r_end = -end.y(), n_axial = end.x() > other.x() ? 1.0 : -1.0;
    if (!(r_end > inner_radius)) throw std::invalid_argument("part '" + name + "': inner radius beyond the tread");
    const int n_r = std::max(1, static_cast<int>(std::ceil((r_end - inner_radius) / face_radial_step)));
    const double dr = (r_end - inner_radius) / n_r;
    for (int i = 0; i <= n_r; ++i) ring(end.x(), r_end - i * dr, dr * (i == 0 || i == n_r ? 0.5 : 1.0), false, n_axial, 0.0);
  }
  finish_vehicle_part(part);
  return part;
}

}  // namespace quakerail::contact
