// Readers of the railway-level case-file maps: typed values through the schema views, then the
// checks a schema cannot express, each reported at its key's file:line.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "input_schema.hpp"
#include "quakerail/excitation/ground_motion_record.hpp"
#include "quakerail/excitation/record_processing.hpp"

namespace quakerail::railway {

namespace {

int axis_index(const std::string& a) { return a == "x" ? 0 : a == "y" ? 1 : 2; }

// Collects semantic problems; throws them together.
struct Issues {
  std::vector<InputIssue> list;
  void check(bool ok, const io::View& v, std::string_view key, const std::string& message) {
    if (!ok) list.push_back(v.issue(key, message));
  }
  void finish() const {
    if (!list.empty()) throw InputError(list);
  }
};

RigidBodyParameters read_rigid_body(const io::View& v, Issues& issues) {
  RigidBodyParameters b{v.number("mass_kg"), v.vec3("inertia_kgm2")};
  // Principal moments of a real body obey the triangle inequality.
  const Vec3& I = b.inertia_kgm2;
  issues.check(I.x() <= I.y() + I.z() && I.y() <= I.x() + I.z() && I.z() <= I.x() + I.y(), v, "inertia_kgm2",
               "principal moments must each be <= the sum of the other two (not a physical body)");
  return b;
}

// A stopper table `<name>_stroke_m` / `<name>_force_N` and its damping, with the checks of a
// mirrored gap law: >= 2 points, strokes strictly increasing from a gap > 0, force 0 at the gap,
// forces non-decreasing.
StopperLaw read_stopper(const io::View& v, const std::string& name, Issues& issues) {
  StopperLaw law{v.numbers(name + "_stroke_m"), v.numbers(name + "_force_N"),
                 v.number(name + "_damping_Ns_per_m")};
  const std::string sk = name + "_stroke_m", fk = name + "_force_N";
  const auto& s = law.stroke_m;
  const auto& f = law.force_N;
  if (s.size() < 2) {
    issues.check(false, v, sk, "needs at least 2 points (the gap and one more), got " + std::to_string(s.size()));
    return law;
  }
  if (f.size() != s.size()) {
    issues.check(false, v, fk, "needs as many values as " + sk + " (" + std::to_string(s.size()) + "), got " +
                                   std::to_string(f.size()));
    return law;
  }
  issues.check(s[0] > 0, v, sk, "the first stroke is the free gap and must be > 0 m, got " + num(s[0]));
  for (size_t i = 1; i < s.size(); ++i)
    if (!(s[i] > s[i - 1])) {
      issues.check(false, v, sk, "strokes must increase strictly: point " + std::to_string(i) + " (" + num(s[i]) +
                                     " m) is not above point " + std::to_string(i - 1) + " (" + num(s[i - 1]) + " m)");
      break;
    }
  issues.check(f[0] == 0, v, fk, "the force at the gap (first point) must be 0 N, got " + num(f[0]));
  for (size_t i = 1; i < f.size(); ++i)
    if (f[i] < f[i - 1]) {
      issues.check(false, v, fk, "forces must not decrease: point " + std::to_string(i) + " (" + num(f[i]) +
                                     " N) is below point " + std::to_string(i - 1) + " (" + num(f[i - 1]) + " N)");
      break;
    }
  return law;
}

}  // namespace

VehicleParameters read_vehicle(const io::View& root) {
  Issues issues;
  VehicleParameters p;
  p.carbody = read_rigid_body(root.map("carbody"), issues);
  p.bogie = read_rigid_body(root.map("bogie"), issues);
  p.wheelset = read_rigid_body(root.map("wheelset"), issues);

  // Suspension.
  const io::View pr = root.map("primary");
  p.primary.stiffness_N_per_m = pr.vec3("stiffness_N_per_m");
  p.primary.damping_Ns_per_m = pr.vec3("damping_Ns_per_m");
  p.primary.half_span_m = pr.number("half_span_m");
  const io::View se = root.map("secondary");
  p.secondary.stiffness_N_per_m = se.vec3("stiffness_N_per_m");
  p.secondary.damping_Ns_per_m = se.vec3("damping_Ns_per_m");
  p.secondary.half_span_m = se.number("half_span_m");
  p.secondary.lateral_damper_Ns_per_m = se.number("lateral_damper_Ns_per_m");
  p.secondary.yaw_damper_Ns_per_m = se.number("yaw_damper_Ns_per_m");
  p.secondary.yaw_damper_half_span_m = se.number("yaw_damper_half_span_m");
  p.secondary.traction_rod_N_per_m = se.number("traction_rod_N_per_m");
  p.secondary.anti_roll_Nm_per_rad = se.number("anti_roll_Nm_per_rad");
  p.secondary.anti_roll_half_span_m = se.number("anti_roll_half_span_m");
  const io::View st = root.map("stoppers");
  p.stoppers.carbody_bogie_lateral = read_stopper(st, "carbody_bogie_lateral", issues);
  p.stoppers.axle_box_lateral = read_stopper(st, "axle_box_lateral", issues);
  p.stoppers.secondary_vertical = read_stopper(st, "secondary_vertical", issues);

  // Geometry, with the orderings a car needs.
  const io::View ge = root.map("geometry");
  auto& g = p.geometry;
  g.car_length_m = ge.number("car_length_m");
  g.bogie_centre_distance_m = ge.number("bogie_centre_distance_m");
  g.wheelbase_m = ge.number("wheelbase_m");
  g.wheel_radius_m = ge.number("wheel_radius_m");
  g.carbody_cg_height_m = ge.number("carbody_cg_height_m");
  g.bogie_cg_height_m = ge.number("bogie_cg_height_m");
  g.secondary_height_m = ge.number("secondary_height_m");
  g.lateral_stopper_height_m = ge.number("lateral_stopper_height_m");
  g.traction_rod_height_m = ge.number("traction_rod_height_m");
  issues.check(g.wheelbase_m < g.bogie_centre_distance_m, ge, "wheelbase_m",
               "must be shorter than bogie_centre_distance_m (" + num(g.bogie_centre_distance_m) +
                   " m), or the bogies overlap");
  issues.check(g.bogie_centre_distance_m + g.wheelbase_m <= g.car_length_m, ge, "bogie_centre_distance_m",
               "the outer axles (bogie_centre_distance_m + wheelbase_m) must lie within car_length_m (" +
                   num(g.car_length_m) + " m)");
  issues.finish();
  return p;
}

TrackParameters read_track(const io::View& v) {
  Issues issues;
  TrackParameters t;
  t.gauge_m = v.number("gauge_m");
  t.rail_inclination = v.number("rail_inclination");
  t.rail_axis_offset_m = v.number("rail_axis_offset_m");
  t.rail_origin_y_m = v.has("rail_origin_y_m") ? v.number("rail_origin_y_m") : t.gauge_m / 2 + t.rail_axis_offset_m;
  t.rail_origin_z_m = v.number("rail_origin_z_m");
  t.rail_height_m = v.number("rail_height_m");
  t.rail_foot_width_m = v.number("rail_foot_width_m");
  t.rail_mass_per_length_kg_per_m = v.number("rail_mass_per_length_kg_per_m");
  t.rail_density_kg_per_m3 = v.number("rail_density_kg_per_m3");
  t.rail_second_moment_y_m4 = v.number("rail_second_moment_y_m4");
  t.rail_second_moment_z_m4 = v.number("rail_second_moment_z_m4");
  t.rail_piece_length_m = v.number("rail_piece_length_m");
  t.fastener_spacing_m = v.number("fastener_spacing_m");
  t.fastener_stiffness_N_per_m = v.vec3("fastener_stiffness_N_per_m");
  t.fastener_damping_Ns_per_m = v.vec3("fastener_damping_Ns_per_m");
  t.fastener_strength_N = v.vec3("fastener_strength_N");
  t.fastener_bearing_friction = v.number("fastener_bearing_friction");
  if (v.has("overturning_device")) {
    const io::View d = v.map("overturning_device");
    auto& od = t.overturning_device;
    od.present = true;
    od.count = d.integer("count");
    od.gap_m = d.number("gap_m");
    od.height_m = d.number("height_m");
    od.stiffness_N_per_m = d.number("stiffness_N_per_m");
    od.damping_Ns_per_m = d.number("damping_Ns_per_m");
  }
  t.fastening_height_m = v.number("fastening_height_m");
  t.structure_left_edge_y_m = v.number("structure_left_edge_y_m");
  t.structure_right_edge_y_m = v.number("structure_right_edge_y_m");
  t.deck_top_below_slab_top_m = v.number("deck_top_below_slab_top_m");
  issues.check(t.rail_piece_length_m >= 0.5 * t.fastener_spacing_m, v, "rail_piece_length_m",
               "must be at least half a fastener spacing (" + num(t.fastener_spacing_m) +
                   " m) so that the piece has a fastener");
  issues.check(t.rail_origin_y_m > 0, v, "rail_origin_y_m", "must be > 0 (the left rail is at +Y)");
  if (t.overturning_device.present)
    issues.check(t.overturning_device.height_m < t.rail_height_m, v.map("overturning_device"), "height_m",
                 "must be below the rail top: at most the rail height " + num(t.rail_height_m) + " m (rail_height_m)");
  issues.finish();
  return t;
}

double sine_amplitude_m(const io::View& s) {
  const bool m = s.has("amplitude_m"), mm = s.has("amplitude_mm");
  if (m == mm)
    throw InputError(s.issue(mm ? "amplitude_mm" : "amplitude_m",
                             mm ? "give the amplitude once: amplitude_m or amplitude_mm, not both"
                                : "missing required key: the amplitude, amplitude_m [m] or amplitude_mm [mm]"));
  return m ? s.number("amplitude_m") : 1e-3 * s.number("amplitude_mm");
}

model::Motion read_excitation(const io::View& v, const std::string& case_dir) {
  model::Motion motion;
  motion.name = v.path().empty() ? "excitation" : v.path();

  // N-cycle sine, amplitude converted from mm once.
  if (v.has("sine")) {
    const io::View s = v.map("sine");
    motion.sines.push_back({axis_index(s.string("axis")), sine_amplitude_m(s), s.number("frequency_hz"),
                            s.number("cycles"), s.number("start_s"), model::sine_start_from_name(s.string("start"))});
  }

  // Recorded components: read, integrate with baseline correction, shift to simulation time.
  Issues issues;
  for (const io::View& r : v.list("records")) {
    const std::string file = r.string("file");
    std::filesystem::path path(file);
    if (path.is_relative()) path = std::filesystem::path(case_dir) / path;
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    const std::string format = r.has("format") ? r.string("format") : (ext == ".at2" ? "at2" : "csv");
    if (format == "at2" && r.has("unit") && r.string("unit") != "g") {
      issues.check(false, r, "unit", "a PEER .AT2 file is always in g; remove `unit` or use format: csv");
      continue;
    }
    try {
      excitation::CsvRecordOptions csv;
      csv.unit = r.string("unit") == "g" ? excitation::AccelerationUnit::g : excitation::AccelerationUnit::m_per_s2;
      const excitation::GroundMotionRecord rec =
          format == "at2" ? excitation::read_peer_at2(path) : excitation::read_csv_record(path, csv);
      excitation::ProcessingOptions opt;
      opt.scale = r.number("scale");
      opt.baseline = *excitation::parse_baseline(r.string("baseline"));
      opt.time_offset = r.number("start_s");
      motion.tables.push_back({axis_index(r.string("axis")), excitation::build_motion_table(rec, opt)});
    } catch (const InputError& e) {
      // The record's own problems (file:line in the record), then where the case file names it.
      for (const InputIssue& i : e.issues()) issues.list.push_back(i);
      issues.check(false, r, "file", "record '" + path.string() + "' could not be used (see above)");
    }
  }
  issues.finish();
  return motion;
}

ViaductResponseParameters read_viaduct_response(const io::View& v) {
  ViaductResponseParameters p;
  const io::View l = v.map("lateral");
  p.period_s = l.number("period_s");
  p.damping_ratio = l.number("damping_ratio");
  p.mass_kg = l.number("mass_kg");
  const std::string law = l.string("law");
  p.law = law == "bilinear" ? ViaductResponseParameters::Law::Bilinear
          : law == "clough" ? ViaductResponseParameters::Law::Clough : ViaductResponseParameters::Law::Linear;
  p.yield_seismic_coefficient = l.number("yield_seismic_coefficient");
  p.post_yield_stiffness_ratio = l.number("post_yield_stiffness_ratio");
  p.interaction = v.boolean("interaction");
  return p;
}

}  // namespace quakerail::railway
