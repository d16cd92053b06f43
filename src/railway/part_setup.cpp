// The viaduct cross-section, the rails' whole cross-section and the vehicle parts, as part pairs.
#include "quakerail/railway/part_setup.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quakerail/model/rotation.hpp"

namespace quakerail::railway {

namespace {

using contact::TrackPartSpec;

constexpr double kSideSign[2] = {1.0, -1.0};  // side 0 = left = +Y
constexpr double kInf = 1e300;

// The rail target frame of one side in its rail body (as attach_wheel builds it): track axes,
// origin at the rail top.
model::BodyFrame rail_frame_in_body(const ContactSetup& contact, const TrackParameters& t, int side) {
  const double sg = kSideSign[side];
  const Mat3 R0 = model::rotation_from_cardan(sg * std::atan(t.rail_inclination), 0, 0);
  const Vec2& top = contact.rail[side].p_TR;
  const Vec3 p_top(0, top.x(), top.y()), p_body(0, sg * t.rail_origin_y_m, t.rail_origin_z_m);
  return {0, R0.transpose(), R0.transpose() * (p_top - p_body)};
}

// The rail's whole cross-section in its target frame: the head profile of the strip contact on
// top, then the head's flanks down to its underside, the web and the foot (built in rail-body axes,
// symmetric about the rail axis, and mapped into the frame). Also the lowest head-profile point.
contact::CrossSection rail_section(const ContactSetup& contact, const TrackParameters& t, const ViaductParameters& v,
                                   int side, double& lowest_head_z) {
  const model::BodyFrame f = rail_frame_in_body(contact, t, side);
  const contact::ProfileCurve& c = contact.rail[side].curve_R;
  auto to_body = [&](const Vec2& q) {
    const Vec3 b = f.R_B * Vec3(0, q.x(), q.y()) + f.p_B;
    return Vec2(b.y(), b.z());
  };
  std::vector<Vec2> head;
  lowest_head_z = kInf;
  const int n = std::max(8, static_cast<int>(std::ceil(c.length() / 2e-3)));
  for (int i = 0; i <= n; ++i) {
    const Vec2 q = c.point(c.length() * i / n);
    lowest_head_z = std::min(lowest_head_z, q.y());
    head.push_back(to_body(q));
  }
  if (head.front().x() > head.back().x()) std::reverse(head.begin(), head.end());
  const double hd = -v.rail_head_depth_m, w = 0.5 * v.rail_web_thickness_m, fw = 0.5 * t.rail_foot_width_m;
  const double bottom = -t.rail_height_m;
  std::vector<Vec2> body = head;
  const Vec2 hi = head.back(), lo = head.front();
  if (hi.y() > hd) body.emplace_back(hi.x(), hd);
  body.insert(body.end(), {{w, hd}, {w, bottom + v.rail_foot_root_m}, {fw, bottom + v.rail_foot_edge_m}, {fw, bottom},
                           {-fw, bottom}, {-fw, bottom + v.rail_foot_edge_m}, {-w, bottom + v.rail_foot_root_m}, {-w, hd}});
  if (lo.y() > hd) body.emplace_back(lo.x(), hd);
  std::vector<Vec2> frame;
  for (const Vec2& b : body) {
    const Vec3 q = f.R_B.transpose() * (Vec3(0, b.x(), b.y()) - f.p_B);
    frame.emplace_back(q.y(), q.z());
  }
  return contact::make_cross_section(std::move(frame));
}

std::shared_ptr<const contact::TrackPart> prism(const std::string& name, const std::string& material,
                                                contact::CrossSection s, double half_length,
                                                double cover = kInf) {
  TrackPartSpec spec;
  spec.name = name;
  spec.material = material;
  spec.section = std::move(s);
  spec.from_m = -half_length;
  spec.to_m = half_length;
  spec.strip_cover_above_m = cover;
  return contact::compile_track_part(std::move(spec));
}

contact::CrossSection shifted(const contact::CrossSection& s, const Vec2& d) {
  std::vector<Vec2> v;
  for (const Vec2& p : s.vertices) v.push_back(p + d);
  return contact::make_cross_section(std::move(v));
}

}  // namespace

std::shared_ptr<const PartSetup> build_part_setup(const ViaductParameters& v, const VehiclePartDimensions& d,
                                                  const ContactSetup& contact, const TrackParameters& t,
                                                  const VehicleParameters& vehicle, UserParts user) {
  auto ps = std::make_shared<PartSetup>();
  ps->viaduct = v;
  ps->dims = d;
  const double L = structure_half_length_m(vehicle);  // structure prisms: +-L along the track
  const double z_mortar = -v.slab_thickness_m, z_roadbed = z_mortar - v.mortar_thickness_m;
  const double z_deck = z_roadbed - v.roadbed_thickness_m;
  const double rail_top = -t.slab_top_z_m();  // above the slab top
  const double hs = 0.5 * v.slab_width_m, hr = 0.5 * v.roadbed_width_m;
  auto bed = [&](const std::string& prefix, double y0, std::vector<std::shared_ptr<const contact::TrackPart>>& out,
                 double slab_cover) {
    out.push_back(prism(prefix + "slab", "concrete", contact::rectangle_section(y0 - hs, y0 + hs, z_mortar, 0), L, slab_cover));
    out.push_back(prism(prefix + "ca_mortar", "concrete", contact::rectangle_section(y0 - hs, y0 + hs, z_roadbed, z_mortar), L));
    out.push_back(prism(prefix + "roadbed", "concrete", contact::rectangle_section(y0 - hr, y0 + hr, z_deck, z_roadbed), L));
  };
  bed("", 0.0, ps->structure, -kInf);  // tread and flange on the slab top: the strip contact's
  const double th = v.parapet_thickness_m;
  ps->structure.push_back(prism("deck", "concrete",
                                contact::rectangle_section(v.far_parapet_inner_y_m - th, v.parapet_inner_y_m + th,
                                                           z_deck - v.deck_thickness_m, z_deck), L));
  ps->structure.push_back(prism("parapet", "concrete",
                                contact::rectangle_section(v.parapet_inner_y_m, v.parapet_inner_y_m + th, z_deck,
                                                           rail_top + v.parapet_height_m), L));
  ps->structure.push_back(prism("far_parapet", "concrete",
                                contact::rectangle_section(v.far_parapet_inner_y_m - th, v.far_parapet_inner_y_m, z_deck,
                                                           rail_top + v.parapet_height_m), L));
  bed("adjacent_", v.adjacent_track_y_m, ps->structure, kInf);
  for (int side = 0; side < 2; ++side) {
    double lowest = 0;
    const contact::CrossSection rs = rail_section(contact, t, v, side, lowest);
    ps->rail[side] = prism("rail", "steel", rs, 0.5 * t.rail_piece_length_m, lowest);
    // The adjacent track's rails, fixed to the section (frame: track axes at this rail's top).
    const Vec2& top = contact.rail[side].p_TR;
    ps->structure.push_back(prism(std::string("adjacent_rail_") + (side == 0 ? "left" : "right"), "steel",
                                  shifted(rs, Vec2(top.x() + v.adjacent_track_y_m, top.y() + rail_top)), L));
  }

  // Vehicle parts.
  const double r0 = vehicle.geometry.wheel_radius_m;
  for (int side = 0; side < 2; ++side) {
    const contact::PlacedWheel& w = contact.wheel[side];
    std::vector<Vec2> gen;
    const double y_w = kSideSign[side] * w.y_taping;
    const int n = std::max(8, static_cast<int>(std::ceil(w.curve_S.length() / 1e-3)));
    for (int i = 0; i <= n; ++i) gen.push_back(w.curve_S.point(w.curve_S.length() * i / n) - Vec2(y_w, 0));
    ps->wheel[side] = std::make_shared<const contact::VehiclePart>(
        contact::wheel_part("wheel", "steel", gen, w.nominal_radius - d.wheel_rim_depth_m, 5e-3, 1.5 * kPi / 180,
                            kPi / 3, 10e-3));
    ps->axle_box[side] = std::make_shared<const contact::VehiclePart>(contact::box_part(
        "axle_box", "steel", Vec3(0, kSideSign[side] * vehicle.primary.half_span_m, 0), d.axle_box_half_m, v.sample_spacing_m));
  }
  ps->gear_case = std::make_shared<const contact::VehiclePart>(contact::box_part(
      "gear_case", "steel", Vec3(0, d.gear_case_y_m, -r0 + d.gear_case_clearance_m + d.gear_case_half_m.z()),
      d.gear_case_half_m, v.sample_spacing_m));
  ps->bogie_frame = std::make_shared<const contact::VehiclePart>(
      contact::box_part("bogie_frame", "steel", Vec3::Zero(), d.bogie_frame_half_m, 2 * v.sample_spacing_m));
  ps->rail_piece = std::make_shared<const contact::VehiclePart>(contact::box_part(
      "rail_piece", "steel", Vec3(0, 0, -0.5 * t.rail_height_m),
      Vec3(0.5 * t.rail_piece_length_m, 0.5 * t.rail_foot_width_m, 0.5 * t.rail_height_m), v.sample_spacing_m));
  const double zc = 0.5 * (d.carbody_floor_height_m + d.carbody_roof_height_m) - vehicle.geometry.carbody_cg_height_m;
  ps->carbody = std::make_shared<const contact::VehiclePart>(contact::box_part(
      "carbody", "steel", Vec3(0, 0, zc),
      Vec3(0.5 * vehicle.geometry.car_length_m, 0.5 * d.carbody_width_m,
           0.5 * (d.carbody_roof_height_m - d.carbody_floor_height_m)),
      v.carbody_sample_spacing_m));

  ps->steel_steel.modulus_N_per_m3 = v.steel_steel_modulus_N_per_m3;
  ps->steel_steel.damping_time_s = v.damping_time_s;
  ps->steel_steel.friction.mu = v.steel_steel_mu;
  ps->steel_concrete = ps->steel_steel;
  ps->steel_concrete.modulus_N_per_m3 = v.steel_concrete_modulus_N_per_m3;
  ps->steel_concrete.friction.mu = v.steel_concrete_mu;

  for (const auto& tp : user.track) {
    for (const auto& p : ps->structure)
      if (p->spec.name == tp->spec.name)
        throw std::invalid_argument("track part '" + tp->spec.name + "' has the name of a viaduct part; rename it");
    ps->structure.push_back(tp);
  }
  ps->user = std::move(user);
  return ps;
}

const contact::PartLaw* PartSetup::law(const std::string& a, const std::string& b) const {
  auto is = [&](const char* x, const char* y) { return (a == x && b == y) || (a == y && b == x); };
  if (is("steel", "steel")) return &steel_steel;
  if (is("steel", "concrete")) return &steel_concrete;
  for (const MaterialPairLaw& m : user.materials)
    if ((a == m.a && b == m.b) || (a == m.b && b == m.a)) return &m.law;
  return nullptr;
}

PartMaterials part_materials(const PartSetup& ps) {
  PartMaterials pm{{"steel"}, {}};
  auto add = [](std::vector<std::string>& v, const std::string& m) {
    if (std::find(v.begin(), v.end(), m) == v.end()) v.push_back(m);
  };
  for (const UserVehiclePart& u : ps.user.vehicle) add(pm.vehicle, u.part->material);
  for (const auto& p : ps.structure) add(pm.track, p->spec.material);
  add(pm.track, ps.rail[0]->spec.material);
  return pm;
}

void attach_part_contacts(model::Model& m, const CarLayout& car, const PartSetup& ps, const ContactSetup& contact,
                          const TrackParameters& t, const std::string& prefix) {
  const model::BodyFrame section{car.section, Mat3::Identity(), Vec3::Zero()};
  auto structure = [&](const std::string& name) {
    for (const auto& p : ps.structure)
      if (p->spec.name == name) return p;
    throw std::invalid_argument("attach_part_contacts: no structure part '" + name + "'");
  };
  auto add = [&](const std::string& vname, const model::BodyFrame& vf, const std::shared_ptr<const contact::VehiclePart>& vp,
                 const std::string& tname, const model::BodyFrame& tf, const std::shared_ptr<const contact::TrackPart>& tp) {
    model::PartContact c;
    c.name = vname + "/" + tname;
    c.vehicle = vf;
    c.track = tf;
    c.vehicle_part = vp;
    c.track_part = tp;
    const contact::PartLaw* law = ps.law(vp->material, tp->spec.material);
    if (!law)
      throw std::invalid_argument("part pair '" + c.name + "': no contact law for the materials '" + vp->material +
                                  "' and '" + tp->spec.material + "'");
    c.law = *law;
    m.part_contacts.push_back(c);
  };
  auto rail = [&](int k, int s) {
    model::BodyFrame rf = rail_frame_in_body(contact, t, s);
    rf.body = car.rails[k][s];
    return rf;
  };
  auto rail_name = [&](int k, int s) { return prefix + "rail" + std::to_string(k + 1) + "." + (s == 0 ? "left" : "right"); };
  const char* side_name[2] = {"left", "right"};
  std::vector<std::string> bed = {"slab", "ca_mortar", "roadbed", "deck"};
  for (const auto& p : ps.user.track) bed.push_back(p->spec.name);  // the case file's track parts face every part
  const std::vector<std::string> outer = {"parapet", "far_parapet", "adjacent_slab", "adjacent_ca_mortar",
                                          "adjacent_roadbed", "adjacent_rail_left", "adjacent_rail_right"};
  for (int k = 0; k < 4; ++k) {
    const int ws = car.wheelsets[k];
    const std::string wsn = prefix + "wheelset" + std::to_string(k + 1) + ".";
    struct Item {
      std::string name;
      model::BodyFrame frame;
      std::shared_ptr<const contact::VehiclePart> part;
    };
    std::vector<Item> items;
    for (int s = 0; s < 2; ++s) {
      const Vec3 w_origin(0, kSideSign[s] * contact.wheel[s].y_taping, 0);
      items.push_back({wsn + side_name[s] + ".wheel", {ws, Mat3::Identity(), w_origin}, ps.wheel[s]});
      items.push_back({wsn + side_name[s] + ".axle_box", {ws, Mat3::Identity(), Vec3::Zero()}, ps.axle_box[s]});
    }
    items.push_back({wsn + "gear_case", {ws, Mat3::Identity(), Vec3::Zero()}, ps.gear_case});
    for (const Item& it : items) {
      for (int s = 0; s < 2; ++s) add(it.name, it.frame, it.part, rail_name(k, s), rail(k, s), ps.rail[s]);
      for (const std::string& b : bed) add(it.name, it.frame, it.part, prefix + b, section, structure(b));
    }
  }
  // Rail pieces on fasteners that can break: against the slab (their pads are the bearings).
  if (t.fastener_strength_N.maxCoeff() > 0)
    for (int k = 0; k < 4; ++k)
      for (int s = 0; s < 2; ++s)
        add(rail_name(k, s), {car.rails[k][s], Mat3::Identity(), Vec3::Zero()}, ps.rail_piece, prefix + "slab", section,
            structure("slab"));
  for (int b = 0; b < 2; ++b) {
    const std::string name = prefix + "bogie" + std::to_string(b + 1) + ".frame";
    const model::BodyFrame bf{car.bogies[b], Mat3::Identity(), Vec3::Zero()};
    for (const auto& list : {bed, outer})
      for (const std::string& p : list) add(name, bf, ps.bogie_frame, prefix + p, section, structure(p));
  }
  const model::BodyFrame cf{car.carbody, Mat3::Identity(), Vec3::Zero()};
  for (const auto& list : {bed, outer})
    for (const std::string& p : list) add(prefix + "carbody", cf, ps.carbody, prefix + p, section, structure(p));

  // The case file's vehicle parts, on every body of their kind: against the whole structure and
  // the rails under that body (a wheelset's own, a bogie's two wheelsets', all of the car's).
  for (const UserVehiclePart& u : ps.user.vehicle) {
    std::vector<std::pair<int, std::string>> bodies;  // body, name prefix
    std::vector<std::vector<int>> axles;              // the wheelsets whose rails it faces
    if (u.body == PartBody::Carbody) {
      bodies.push_back({car.carbody, prefix + "carbody."});
      axles.push_back({0, 1, 2, 3});
    } else if (u.body == PartBody::Bogie) {
      for (int b = 0; b < 2; ++b) {
        bodies.push_back({car.bogies[b], prefix + "bogie" + std::to_string(b + 1) + "."});
        axles.push_back({2 * b, 2 * b + 1});
      }
    } else {
      for (int k = 0; k < 4; ++k) {
        bodies.push_back({car.wheelsets[k], prefix + "wheelset" + std::to_string(k + 1) + "."});
        axles.push_back({k});
      }
    }
    for (size_t i = 0; i < bodies.size(); ++i) {
      const model::BodyFrame bf{bodies[i].first, Mat3::Identity(), Vec3::Zero()};
      const std::string name = bodies[i].second + u.part->name;
      for (const auto& list : {bed, outer})
        for (const std::string& p : list) add(name, bf, u.part, prefix + p, section, structure(p));
      for (int k : axles[i])
        for (int s = 0; s < 2; ++s) add(name, bf, u.part, rail_name(k, s), rail(k, s), ps.rail[s]);
    }
  }
}

namespace {

// The side walls of a prism (visual: its ends are left open), in the frame f of the body.
void add_prism(model::VisualMesh& mesh, const contact::TrackPart& p, const model::BodyFrame& f) {
  const auto& v = p.spec.section.vertices;
  const int n = static_cast<int>(v.size()), base = static_cast<int>(mesh.vertices_B.size());
  for (double x : {p.spec.from_m, p.spec.to_m})
    for (const Vec2& q : v) {
      const Vec3 local = p.spec.axis == contact::ExtrusionAxis::X ? Vec3(x, q.x(), q.y()) : Vec3(q.x(), q.y(), x);
      mesh.vertices_B.push_back(f.R_B * local + f.p_B);
    }
  for (int i = 0; i < n; ++i) {
    const int a = base + i, b = base + (i + 1) % n, c = a + n, d = b + n;
    mesh.triangles.push_back({a, b, d});
    mesh.triangles.push_back({a, d, c});
  }
}

// A box part (its sample grid's extent) as 12 triangles.
void add_box(model::VisualMesh& mesh, const contact::VehiclePart& p, const model::BodyFrame& f) {
  Vec3 lo = p.points.front(), hi = lo;
  for (const Vec3& q : p.points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  add_box_visual(mesh, lo, hi, f);
}

// Appends one mesh to another.
void append(model::VisualMesh& to, const model::VisualMesh& from) {
  const int base = static_cast<int>(to.vertices_B.size());
  to.vertices_B.insert(to.vertices_B.end(), from.vertices_B.begin(), from.vertices_B.end());
  for (const auto& t : from.triangles) to.triangles.push_back({base + t[0], base + t[1], base + t[2]});
}

}  // namespace

void add_part_visuals(model::Model& m, const CarLayout& car, const PartSetup& ps, const ContactSetup& contact,
                      const TrackParameters& t) {
  model::VisualMesh& section = m.bodies[car.section].visual;
  section = {};
  const model::BodyFrame sf{car.section, Mat3::Identity(), Vec3::Zero()};
  for (const auto& p : ps.structure) add_prism(section, *p, sf);
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      model::VisualMesh& rail = m.bodies[car.rails[k][s]].visual;
      rail = {};
      add_prism(rail, *ps.rail[s], rail_frame_in_body(contact, t, s));
    }
  const model::BodyFrame id{0, Mat3::Identity(), Vec3::Zero()};
  model::VisualMesh& carbody = m.bodies[car.carbody].visual;
  carbody = {};
  add_box(carbody, *ps.carbody, id);
  for (int b = 0; b < 2; ++b) {
    model::VisualMesh& bogie = m.bodies[car.bogies[b]].visual;
    bogie = {};
    add_box(bogie, *ps.bogie_frame, id);
  }
  for (int k = 0; k < 4; ++k) {
    model::VisualMesh& ws = m.bodies[car.wheelsets[k]].visual;  // keeps the wheels
    add_box(ws, *ps.axle_box[0], id);
    add_box(ws, *ps.axle_box[1], id);
    add_box(ws, *ps.gear_case, id);
  }
  for (const UserVehiclePart& u : ps.user.vehicle) {
    if (u.body == PartBody::Carbody) append(m.bodies[car.carbody].visual, u.visual);
    if (u.body == PartBody::Bogie)
      for (int b : car.bogies) append(m.bodies[b].visual, u.visual);
    if (u.body == PartBody::Wheelset)
      for (int w : car.wheelsets) append(m.bodies[w].visual, u.visual);
  }
}

}  // namespace quakerail::railway
