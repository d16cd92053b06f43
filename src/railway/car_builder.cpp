// One car and its track section expanded into bodies and elements of the generic Model.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quakerail/model/rotation.hpp"
#include "quakerail/railway/car.hpp"

namespace quakerail::railway {

namespace {

using model::Attachment;
using model::Body;
using model::BodyKind;
using model::Model;

constexpr const char* kSideName[2] = {"left", "right"};
constexpr double kSideSign[2] = {1.0, -1.0};  // side 0 = left = +Y

// Throws for a parameter that is not physical (wrong use of the API: the readers check ranges).
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("add_car: " + what);
}

void check_parameters(const Model& m, const VehicleParameters& v, const TrackParameters& t,
                      int section_motion) {
  require(section_motion >= -1 && section_motion < static_cast<int>(m.motions.size()),
          "section_motion " + std::to_string(section_motion) + " is not -1 or an index into model.motions");
  for (const auto* b : {&v.carbody, &v.bogie, &v.wheelset})
    require(b->mass_kg > 0 && b->inertia_kgm2.minCoeff() > 0, "masses and inertias must be > 0");
  const auto& g = v.geometry;
  require(g.wheel_radius_m > 0 && g.wheelbase_m > 0 && g.car_length_m > 0, "lengths must be > 0");
  require(g.bogie_centre_distance_m > g.wheelbase_m, "bogie centre distance must exceed the wheelbase");
  for (const StopperLaw* s : {&v.stoppers.carbody_bogie_lateral, &v.stoppers.axle_box_lateral, &v.stoppers.secondary_vertical}) {
    bool ok = s->stroke_m.size() >= 2 && s->force_N.size() == s->stroke_m.size() && s->stroke_m[0] > 0;
    for (size_t i = 1; ok && i < s->stroke_m.size(); ++i) ok = s->stroke_m[i] > s->stroke_m[i - 1];
    require(ok, "a stopper table needs >= 2 points, as many forces as strokes, strokes increasing from a gap > 0");
  }
  require(t.rail_piece_length_m > 0 && t.fastener_spacing_m > 0 && t.rail_mass_per_length_kg_per_m > 0 &&
              t.rail_density_kg_per_m3 > 0 && t.rail_height_m > 0 && t.rail_foot_width_m > 0,
          "rail and fastener dimensions must be > 0");
}

// Everything the element helpers need: the model and the reference pose of each body.
struct Builder {
  Model& m;
  std::string prefix;

  int add_body(const std::string& name, BodyKind kind, double mass_kg, const Mat3& inertia_B,
               const Vec3& p_W, const Vec3& angles = Vec3::Zero()) {
    Body b;
    b.name = prefix + name;
    b.kind = kind;
    b.mass_kg = mass_kg;
    b.inertia_B = inertia_B;
    b.position0_W = p_W;
    b.angles0 = angles;
    m.bodies.push_back(b);
    return static_cast<int>(m.bodies.size()) - 1;
  }

  // The point p_W of the reference pose, fixed on `body`.
  Attachment at(int body, const Vec3& p_W) const {
    const Body& b = m.bodies[body];
    const Mat3 R_WB = model::rotation_from_cardan(b.angles0.x(), b.angles0.y(), b.angles0.z());
    return {body, R_WB.transpose() * (p_W - b.position0_W)};
  }

  // Spring-damper between `lower` and `upper` at the common point p_W (coincident in the
  // reference pose), axes of `frame`; a negative preload z pushes the bodies apart.
  void spring(const std::string& name, int lower, int upper, const Vec3& p_W, int frame,
              const Vec3& k_N_per_m, const Vec3& c_Ns_per_m, const Vec3& preload_N = Vec3::Zero()) {
    model::SpringDamper e;
    e.name = prefix + name;
    e.a = at(lower, p_W);
    e.b = at(upper, p_W);
    e.frame_body = frame;
    e.stiffness_N_per_m = k_N_per_m;
    e.damping_Ns_per_m = c_Ns_per_m;
    e.preload_N = preload_N;
    m.spring_dampers.push_back(e);
  }

  // Stopper along axis_F of `frame`: the law mirrored for negative strokes (free within +-gap,
  // then the table; beyond the end points the model extends the end segments), with its
  // damping while engaged.
  void stopper(const std::string& name, int a, int b, const Vec3& p_W, int frame, const Vec3& axis_F,
               const StopperLaw& law) {
    model::MultilinearSpring e;
    e.name = prefix + name;
    e.stroke.a = at(a, p_W);
    e.stroke.b = at(b, p_W);
    e.stroke.measure = model::StrokeMeasure::Axis;
    e.stroke.frame_body = frame;
    e.stroke.axis_F = axis_F;
    const size_t n = law.stroke_m.size();
    for (size_t i = n; i-- > 0;) {
      e.stroke_m.push_back(-law.stroke_m[i]);
      e.force_N.push_back(-law.force_N[i]);
    }
    e.stroke_m.insert(e.stroke_m.end(), law.stroke_m.begin(), law.stroke_m.end());
    e.force_N.insert(e.force_N.end(), law.force_N.begin(), law.force_N.end());
    e.damping_Ns_per_m = law.damping_Ns_per_m;
    m.multilinear_springs.push_back(e);
  }
};

Mat3 diagonal(const Vec3& d) { return d.asDiagonal(); }
std::string axle_name(int k) { return "axle" + std::to_string(k + 1); }
std::string bogie_name(int j) { return "bogie" + std::to_string(j + 1); }
std::string rail_name(int k, int s) { return "rail" + std::to_string(k + 1) + "." + kSideName[s]; }

// Longitudinal stations of a car: bogie j at +-half the bogie distance from the car centre,
// axle k at +-half the wheelbase from its bogie's centre (front first).
struct Stations {
  double x_bogie[2];
  double x_axle[4];
  Stations(double x0, const VehicleParameters::Geometry& g) {
    x_bogie[0] = x0 + g.bogie_centre_distance_m / 2;
    x_bogie[1] = x0 - g.bogie_centre_distance_m / 2;
    for (int k = 0; k < 4; ++k) x_axle[k] = x_bogie[k / 2] + (k % 2 == 0 ? 0.5 : -0.5) * g.wheelbase_m;
  }
};

// Carbody, bogie frames and wheelsets at the nominal geometry.
void add_vehicle_bodies(Builder& B, const VehicleParameters& v, double x0, const Stations& st, CarLayout& L) {
  const auto& g = v.geometry;
  L.carbody = B.add_body("carbody", BodyKind::Free6, v.carbody.mass_kg, diagonal(v.carbody.inertia_kgm2),
                         Vec3(x0, 0, g.carbody_cg_height_m));
  for (int j = 0; j < 2; ++j)
    L.bogies[j] = B.add_body(bogie_name(j), BodyKind::Free6, v.bogie.mass_kg, diagonal(v.bogie.inertia_kgm2),
                             Vec3(st.x_bogie[j], 0, g.bogie_cg_height_m));
  for (int k = 0; k < 4; ++k)
    L.wheelsets[k] = B.add_body("wheelset" + std::to_string(k + 1), BodyKind::Wheelset5, v.wheelset.mass_kg,
                                diagonal(v.wheelset.inertia_kgm2), Vec3(st.x_axle[k], 0, g.wheel_radius_m));
}

// The section body (slab, CA mortar, roadbed and bridge, origin on the slab top) and the rail
// pieces: mass lumped at the frame origin, canted inwards, centroidal rotary inertia of the
// section (slender beam: m L^2/12 + rho L I about the bending axes, rho L (Iy + Iz) in torsion).
void add_track_bodies(Builder& B, const TrackParameters& t, double x0, const Stations& st, int section_motion,
                      CarLayout& L) {
  L.section = B.add_body("section", BodyKind::Prescribed, 0.0, Mat3::Zero(), Vec3(x0, 0, L.slab_top_z_m));
  B.m.bodies[L.section].motion = section_motion;
  const double len = t.rail_piece_length_m, mass = t.rail_mass_per_length_kg_per_m * len;
  const double rho_L = t.rail_density_kg_per_m3 * len;
  const Vec3 inertia(rho_L * (t.rail_second_moment_y_m4 + t.rail_second_moment_z_m4),
                     mass * len * len / 12 + rho_L * t.rail_second_moment_y_m4,
                     mass * len * len / 12 + rho_L * t.rail_second_moment_z_m4);
  const double cant_rad = std::atan(t.rail_inclination);
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      const double sg = kSideSign[s];
      L.rails[k][s] = B.add_body(rail_name(k, s), BodyKind::Free6, mass, diagonal(inertia),
                                 Vec3(st.x_axle[k], sg * t.rail_origin_y_m, t.rail_origin_z_m), Vec3(sg * cant_rad, 0, 0));
      L.wheels[2 * k + s] = {L.wheelsets[k], s, L.rails[k][s], L.section};
    }
}

// Primary suspension and axle-box lateral stoppers at each axle box (wheelset centre height);
// each box carries an eighth of carbody + bogies.
void add_primary(Builder& B, const VehicleParameters& v, double g, const Stations& st, const CarLayout& L) {
  const double load_N = g * (v.carbody.mass_kg + 2 * v.bogie.mass_kg) / 8;
  for (int k = 0; k < 4; ++k) {
    const int bg = L.bogies[k / 2], ws = L.wheelsets[k];
    for (int s = 0; s < 2; ++s) {
      const Vec3 p_W(st.x_axle[k], kSideSign[s] * v.primary.half_span_m, v.geometry.wheel_radius_m);
      const std::string where = axle_name(k) + "." + kSideName[s];
      B.spring(bogie_name(k / 2) + ".primary." + where, ws, bg, p_W, bg, v.primary.stiffness_N_per_m,
               v.primary.damping_Ns_per_m, Vec3(0, 0, -load_N));
      B.stopper(bogie_name(k / 2) + ".axle_box_stopper." + where, bg, ws, p_W, bg, Vec3::UnitY(),
                v.stoppers.axle_box_lateral);
    }
  }
}

// Secondary suspension between each bogie and the carbody, at the secondary level; each air
// spring carries a quarter of the carbody.
void add_secondary(Builder& B, const VehicleParameters& v, double g, const Stations& st, const CarLayout& L) {
  const auto& sec = v.secondary;
  const double load_N = g * v.carbody.mass_kg / 4;
  const double h = v.geometry.secondary_height_m;
  for (int j = 0; j < 2; ++j) {
    const int bg = L.bogies[j], cb = L.carbody;
    const double x = st.x_bogie[j];
    const std::string name = bogie_name(j) + ".";
    for (int s = 0; s < 2; ++s) {
      const double sg = kSideSign[s];
      const std::string side = kSideName[s];
      // Air spring (3-axis, carries the carbody), its bump stop, the lateral damper beside it.
      const Vec3 p_air_W(x, sg * sec.half_span_m, h);
      B.spring(name + "air_spring." + side, bg, cb, p_air_W, bg, sec.stiffness_N_per_m, sec.damping_Ns_per_m,
               Vec3(0, 0, -load_N));
      B.stopper(name + "bump_stop." + side, bg, cb, p_air_W, bg, Vec3::UnitZ(), v.stoppers.secondary_vertical);
      B.spring(name + "lateral_damper." + side, bg, cb, p_air_W, bg, Vec3::Zero(),
               Vec3(0, sec.lateral_damper_Ns_per_m, 0));
      // Yaw damper: longitudinal, linear (the blow-off branch is not modelled; docs).
      B.spring(name + "yaw_damper." + side, bg, cb, Vec3(x, sg * sec.yaw_damper_half_span_m, h), bg, Vec3::Zero(),
               Vec3(sec.yaw_damper_Ns_per_m, 0, 0));
    }
    // Traction rod: longitudinal link at its own height.
    B.spring(name + "traction_rod", bg, cb, Vec3(x, 0, v.geometry.traction_rod_height_m), bg,
             Vec3(sec.traction_rod_N_per_m, 0, 0), Vec3::Zero());
    // Anti-roll bar as its exact linear stiffness: vertical links k at +-b and -2k at the centre,
    // so relative roll sees 2 k b^2 = K and relative bounce sees k + k - 2k = 0.
    if (sec.anti_roll_Nm_per_rad != 0) {
      const double b = sec.anti_roll_half_span_m;
      const double k = sec.anti_roll_Nm_per_rad / (2 * b * b);
      for (int s = 0; s < 2; ++s)
        B.spring(name + "anti_roll." + kSideName[s], bg, cb, Vec3(x, kSideSign[s] * b, h), bg, Vec3(0, 0, k),
                 Vec3::Zero());
      B.spring(name + "anti_roll.centre", bg, cb, Vec3(x, 0, h), bg, Vec3(0, 0, -2 * k), Vec3::Zero());
    }
    // Carbody-bogie lateral stopper at the bogie centre, at its own height.
    B.stopper("carbody_" + bogie_name(j) + ".lateral_stopper", bg, cb, Vec3(x, 0, v.geometry.lateral_stopper_height_m), bg,
              Vec3::UnitY(), v.stoppers.carbody_bogie_lateral);
  }
}

// Rail fasteners: at each fastener position a spring-damper at both edges of the rail foot (half
// the fastener's stiffness each, so the rail's roll stiffness follows from the foot width), in
// slab axes. Preloads carry the piece's weight (at its origin) plus one static wheel load (at the
// crown), shared between the edges so that their moment balances too.
void add_fasteners(Builder& B, const VehicleParameters& v, const TrackParameters& t, double g, const Stations& st,
                   const CarLayout& L) {
  const int n = t.fasteners_per_piece();
  const double wheel_load_N = g * v.total_mass_kg() / 8;
  const double rail_weight_N = g * t.rail_mass_per_length_kg_per_m * t.rail_piece_length_m;
  const double load_N = rail_weight_N + wheel_load_N;
  const double cant_rad = std::atan(t.rail_inclination);
  const double y_crown = t.gauge_m / 2 + t.rail_axis_offset_m;
  for (int k = 0; k < 4; ++k)
    for (int s = 0; s < 2; ++s) {
      const double sg = kSideSign[s];
      // Foot edges from the crown apex on the canted rail axis: gauge edge towards the track
      // centre (section y = -sg w/2), field edge outside.
      const Vec3 p_crown_W(st.x_axle[k], sg * y_crown, 0.0);
      const Mat3 R_cant = model::rot_x(sg * cant_rad);
      Vec3 p_edge_W[2];
      for (int edge = 0; edge < 2; ++edge)
        p_edge_W[edge] = p_crown_W + R_cant * Vec3(0, (edge == 0 ? -sg : sg) * t.rail_foot_width_m / 2, -t.rail_height_m);
      // Lever rule: the edges share the load so that its moment about them balances.
      const double y_load_W = (rail_weight_N * sg * t.rail_origin_y_m + wheel_load_N * p_crown_W.y()) / load_N;
      const double field_share = (y_load_W - p_edge_W[0].y()) / (p_edge_W[1].y() - p_edge_W[0].y());
      const double edge_load_N[2] = {(1 - field_share) * load_N / n, field_share * load_N / n};
      for (int i = 0; i < n; ++i) {
        const Vec3 dx_W((i - 0.5 * (n - 1)) * t.fastener_spacing_m, 0, 0);
        for (int edge = 0; edge < 2; ++edge) {
          B.spring(rail_name(k, s) + ".fastener" + std::to_string(i + 1) + (edge == 0 ? ".gauge" : ".field"), L.section,
                   L.rails[k][s], p_edge_W[edge] + dx_W, L.section, t.fastener_stiffness_N_per_m / 2,
                   t.fastener_damping_Ns_per_m / 2, Vec3(0, 0, -edge_load_N[edge]));
          // Its clip's strength; once broken, the edge bears on the pad (compression, friction).
          model::SpringDamper& clip = B.m.spring_dampers.back();
          clip.strength_N = t.fastener_strength_N / 2;
          clip.broken = model::SpringDamper::Broken::Bearing;
          // It sticks through the pad's lateral shear stiffness and damping, slips beyond mu N.
          clip.bearing_friction.mu = t.fastener_bearing_friction;
          clip.bearing_friction.stiffness = clip.stiffness_N_per_m.y();
          clip.bearing_friction.damping = clip.damping_Ns_per_m.y();
        }
      }
      // Overturning prevention brackets: a two-sided lateral stop at the web, in slab axes.
      const auto& od = t.overturning_device;
      if (!od.present) continue;
      const double len = t.rail_piece_length_m;
      const double travel_m = 0.01;  // the law's engaged segment (extended linearly beyond)
      const StopperLaw law{{od.gap_m, od.gap_m + travel_m}, {0.0, od.stiffness_N_per_m * travel_m}, od.damping_Ns_per_m};
      const Vec3 p_web_W = p_crown_W + R_cant * Vec3(0, 0, -(t.rail_height_m - od.height_m));
      for (int i = 0; i < od.count; ++i) {
        const Vec3 dx_W(((i + 0.5) / od.count - 0.5) * len, 0, 0);
        B.stopper(rail_name(k, s) + ".overturning_device" + std::to_string(i + 1), L.section, L.rails[k][s],
                  p_web_W + dx_W, L.section, Vec3::UnitY(), law);
      }
    }
}

}  // namespace

CarLayout add_car(Model& m, const VehicleParameters& v, const TrackParameters& t,
                  const std::string& prefix, double x_offset_m, int section_motion) {
  check_parameters(m, v, t, section_motion);
  Builder B{m, prefix};
  const size_t first_body = m.bodies.size();
  const double g = -m.gravity_W.z();  // weights of the preloads [m/s^2]
  const Stations st(x_offset_m, v.geometry);
  CarLayout L;
  L.x_offset_m = x_offset_m;
  L.slab_top_z_m = t.slab_top_z_m();
  add_vehicle_bodies(B, v, x_offset_m, st, L);
  add_track_bodies(B, t, x_offset_m, st, section_motion, L);
  add_primary(B, v, g, st, L);
  add_secondary(B, v, g, st, L);
  add_fasteners(B, v, t, g, st, L);
  // The modelled structure under the car: its vehicle bodies must stay on it (left_structure).
  model::StructureEnvelope env;
  env.name = prefix + "structure";
  env.section_body = L.section;
  env.y_min_m = t.structure_right_edge_y_m;
  env.y_max_m = t.structure_left_edge_y_m;
  env.z_min_m = -t.deck_top_below_slab_top_m;
  env.bodies = {L.carbody, L.bogies[0], L.bogies[1], L.wheelsets[0], L.wheelsets[1], L.wheelsets[2], L.wheelsets[3]};
  m.structure_envelopes.push_back(env);
  // One Jacobian block per car with its section and rails (solve::ColouredJacobian).
  int block = 0;
  for (size_t i = 0; i < first_body; ++i) block = std::max(block, m.bodies[i].block + 1);
  for (size_t i = first_body; i < m.bodies.size(); ++i) m.bodies[i].block = block;
  return L;
}

}  // namespace quakerail::railway
