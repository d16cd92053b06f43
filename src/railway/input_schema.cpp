// Schemas of the railway-level case-file maps. Defaults are generated from the default parameter
// sets, so the schema and parameters.hpp cannot drift apart; the docs carry the provenance labels.
#include <charconv>
#include <cstdlib>

#include "input_schema.hpp"

namespace quakerail::railway {

namespace {

using io::boolean;
using io::enumeration;
using io::integer;
using io::map;
using io::map_list;
using io::number;
using io::number_list;
using io::Schema;
using io::string;
using io::vec3;

std::string v3(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

std::string list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "[" : ", ") + num(x);
  return s + "]";
}

Schema rigid_body_schema(const std::string& name, const std::string& doc, const RigidBodyParameters& d,
                         const std::string& mass_source, const std::string& inertia_source) {
  return {name, doc, {
      number("mass_kg", "kg").min_exclusive(0).def(num(d.mass_kg)).doc("mass [" + mass_source + "]"),
      vec3("inertia_kgm2", "kg*m^2").min_exclusive(0).def(v3(d.inertia_kgm2))
          .doc("principal moments Ixx, Iyy, Izz about the CG, body axes [" + inertia_source + "]"),
  }};
}

}  // namespace

std::string num(double v) {
  // Shortest round-trip digits and decimal exponent, from the scientific form "d.ddde[+-]xx".
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  const std::string sci(buf, r.ptr);
  const size_t e = sci.find('e');
  const int exp10 = std::atoi(sci.c_str() + e + 1);
  std::string digits;
  for (size_t i = 0; i < e; ++i)
    if (sci[i] != '.' && sci[i] != '-') digits += sci[i];
  const std::string sign = v < 0 ? "-" : "";
  // Plain integers up to 99999 and plain decimals down to 0.001 as written; else engineering
  // notation (exponent a multiple of 3), so 1.1e6, 200e3 and 30.55e-6 read like the sources.
  const bool integer = exp10 >= 0 && static_cast<int>(digits.size()) <= exp10 + 1;
  if (v == 0 || (integer && exp10 < 5)) return sign + digits + std::string(integer ? exp10 + 1 - digits.size() : 0, '0');
  if (exp10 >= -3 && exp10 < 5) {
    if (exp10 < 0) return sign + "0." + std::string(-exp10 - 1, '0') + digits;
    return sign + digits.substr(0, exp10 + 1) + "." + digits.substr(exp10 + 1);
  }
  const int eng = (exp10 >= 0 ? exp10 / 3 : -((-exp10 + 2) / 3)) * 3;
  const int int_digits = exp10 - eng + 1;  // 1..3
  std::string mantissa = digits;
  if (static_cast<int>(mantissa.size()) < int_digits) mantissa += std::string(int_digits - mantissa.size(), '0');
  if (static_cast<int>(mantissa.size()) > int_digits) mantissa.insert(int_digits, ".");
  return sign + mantissa + "e" + std::to_string(eng);
}

RailwaySchemas::RailwaySchemas() {
  const VehicleParameters v;
  const TrackParameters t;

  // Vehicle (defaults: the Shinkansen-class reference car; labels as in parameters.hpp).
  carbody = rigid_body_schema("carbody", "Carbody (Free6 body).", v.carbody, "pub: CRH380A file", "pub: CRH380A file");
  bogie = rigid_body_schema("bogie", "Bogie frame, one of two (Free6 bodies).", v.bogie, "pub: CRH380A file",
                            "pub: CRH380A file");
  wheelset = rigid_body_schema("wheelset", "Wheelset, one of four (Wheelset5 bodies: spin about the axle locked).",
                               v.wheelset, "pub: CRH380A file", "pub: CRH380A file; Iyy is the (locked) spin");
  primary = {"primary", "Primary suspension: one linear spring-damper per axle box (8 per car), bogie-frame axes, at the wheelset centre height.", {
      vec3("stiffness_N_per_m", "N/m").min(0).def(v3(v.primary.stiffness_N_per_m))
          .doc("kx, ky, kz per axle box [derived: CRH380A file, coil springs (0.98, 0.98, 1.176 MN/m) in parallel with the axle-box arm bushing (kx 13.72, ky 5.52 MN/m)]"),
      vec3("damping_Ns_per_m", "N*s/m").min(0).def(v3(v.primary.damping_Ns_per_m))
          .doc("cx, cy, cz per axle box [pub: CRH380A file cz, low-speed branch, linear; assumed cy (generic HSR value), cx = 0]"),
      number("half_span_m", "m").min_exclusive(0).def(num(v.primary.half_span_m))
          .doc("lateral half-span of the axle boxes [pub: CRH380A file]"),
  }};
  secondary = {"secondary", "Secondary suspension: two air springs per bogie (3-axis spring-dampers) with a lateral damper and a bump stop beside each, two yaw dampers, a traction rod and an anti-roll bar per bogie; all at the secondary level except the traction rod (geometry.traction_rod_height_m).", {
      vec3("stiffness_N_per_m", "N/m").min(0).def(v3(v.secondary.stiffness_N_per_m))
          .doc("kx, ky, kz per air spring [pub: CRH380A file]"),
      vec3("damping_Ns_per_m", "N*s/m").min(0).def(v3(v.secondary.damping_Ns_per_m))
          .doc("cx, cy, cz per air spring [pub: CRH380A file cz]"),
      number("half_span_m", "m").min_exclusive(0).def(num(v.secondary.half_span_m))
          .doc("lateral half-span of the air springs [pub: CRH380A file]"),
      number("lateral_damper_Ns_per_m", "N*s/m").min(0).def(num(v.secondary.lateral_damper_Ns_per_m))
          .doc("secondary lateral damper, per damper, one beside each air spring [pub: CRH380A file, low-speed branch, linear; assumed: 2 per bogie]"),
      number("yaw_damper_Ns_per_m", "N*s/m").min(0).def(num(v.secondary.yaw_damper_Ns_per_m))
          .doc("bogie yaw damper, linear [derived: equal-energy linearisation of the CRH380A file's blow-off characteristic at an assumed 0.05 m/s; docs/vehicle_model.md]"),
      number("yaw_damper_half_span_m", "m").min_exclusive(0).def(num(v.secondary.yaw_damper_half_span_m))
          .doc("lateral half-span of the yaw dampers [pub: CRH380A file]"),
      number("traction_rod_N_per_m", "N/m").min(0).def(num(v.secondary.traction_rod_N_per_m))
          .doc("longitudinal carbody-bogie link per bogie [pub: CRH380A file]"),
      number("anti_roll_Nm_per_rad", "N*m/rad").min(0).def(num(v.secondary.anti_roll_Nm_per_rad))
          .doc("anti-roll bar per bogie, carbody-bogie relative roll; 0 = none [pub: CRH380A file]"),
      number("anti_roll_half_span_m", "m").min_exclusive(0).def(num(v.secondary.anti_roll_half_span_m))
          .doc("lateral half-span of the anti-roll bar links [assumed]"),
  }};
  const auto& s = v.stoppers;
  stoppers = {"stoppers", "Stoppers and bump stops, each a force-stroke table for positive strokes, mirrored for negative ones: `<name>_stroke_m` strictly increasing, its first point the free gap (> 0) where `<name>_force_N` is 0, forces non-decreasing; beyond the last point the last slope continues. A linear stopper is the two points [gap, gap + 1] -> [0, k]. Every breakpoint is an event (unless solver.locate_spring_breakpoints is false); `<name>_damping_Ns_per_m` acts while engaged (docs/vehicle_model.md).", {
      number_list("carbody_bogie_lateral_stroke_m", "m").min(0).def(list(s.carbody_bogie_lateral.stroke_m))
          .doc("carbody-bogie lateral stopper, one per bogie: strokes of the table [pub: CRH380A file, gap 20 mm, progressive]"),
      number_list("carbody_bogie_lateral_force_N", "N").min(0).def(list(s.carbody_bogie_lateral.force_N))
          .doc("its forces [pub: CRH380A file]"),
      number("carbody_bogie_lateral_damping_Ns_per_m", "N*s/m").min(0).def(num(s.carbody_bogie_lateral.damping_Ns_per_m))
          .doc("its damping while engaged [assumed: ~10 % of critical, half carbody on the end slope]"),
      number_list("axle_box_lateral_stroke_m", "m").min(0).def(list(s.axle_box_lateral.stroke_m))
          .doc("axle-box lateral stopper, per axle box: strokes [assumed: gap 10 mm, then 10 MN/m]"),
      number_list("axle_box_lateral_force_N", "N").min(0).def(list(s.axle_box_lateral.force_N))
          .doc("its forces [assumed]"),
      number("axle_box_lateral_damping_Ns_per_m", "N*s/m").min(0).def(num(s.axle_box_lateral.damping_Ns_per_m))
          .doc("its damping while engaged [assumed: ~10 % of critical, half a wheelset]"),
      number_list("secondary_vertical_stroke_m", "m").min(0).def(list(s.secondary_vertical.stroke_m))
          .doc("air-spring vertical bump stop, per air spring, both ways: strokes [pub: CRH380A file (earlier version) 25, 45 mm; assumed: free to 20 mm]"),
      number_list("secondary_vertical_force_N", "N").min(0).def(list(s.secondary_vertical.force_N))
          .doc("its forces [pub: CRH380A file (earlier version)]"),
      number("secondary_vertical_damping_Ns_per_m", "N*s/m").min(0).def(num(s.secondary_vertical.damping_Ns_per_m))
          .doc("its damping while engaged [assumed: ~10 % of critical, quarter carbody on the end slope]"),
  }};
  const auto& g = v.geometry;
  geometry = {"geometry", "Car geometry; heights above rail top, longitudinal positions from the car centre.", {
      number("car_length_m", "m").min_exclusive(0).def(num(g.car_length_m)).doc("car length over the body [pub]"),
      number("bogie_centre_distance_m", "m").min_exclusive(0).def(num(g.bogie_centre_distance_m))
          .doc("distance between the bogie centres [pub: CRH380A file; Wu & Yang 2003]"),
      number("wheelbase_m", "m").min_exclusive(0).def(num(g.wheelbase_m)).doc("bogie wheelbase [pub: CRH380A file]"),
      number("wheel_radius_m", "m").min_exclusive(0).def(num(g.wheel_radius_m))
          .doc("nominal rolling radius; wheelset centres at this height [pub: CRH380A file]"),
      number("carbody_cg_height_m", "m").min_exclusive(0).def(num(g.carbody_cg_height_m))
          .doc("carbody CG above rail top [pub: CRH380A file]"),
      number("bogie_cg_height_m", "m").min_exclusive(0).def(num(g.bogie_cg_height_m))
          .doc("bogie CG above rail top [pub: CRH380A file]"),
      number("secondary_height_m", "m").min_exclusive(0).def(num(g.secondary_height_m))
          .doc("level of air springs, bump stops, lateral/yaw dampers, anti-roll links [derived: CRH380A file, mid-plane of the air springs, 0.80-1.00 m]"),
      number("lateral_stopper_height_m", "m").min_exclusive(0).def(num(g.lateral_stopper_height_m))
          .doc("height of the carbody-bogie lateral stoppers [pub: CRH380A file]"),
      number("traction_rod_height_m", "m").min_exclusive(0).def(num(g.traction_rod_height_m))
          .doc("height of the traction rods [derived: CRH380A file, mean of the rod ends 0.38 and 0.3975 m]"),
  }};
  const std::vector<io::Field> vehicle_fields = {
      map("carbody", &carbody).doc("carbody mass and inertia"),
      map("bogie", &bogie).doc("bogie-frame mass and inertia"),
      map("wheelset", &wheelset).doc("wheelset mass and inertia"),
      map("primary", &primary).doc("primary suspension (axle boxes)"),
      map("secondary", &secondary).doc("secondary suspension (air springs, dampers, links)"),
      map("stoppers", &stoppers).doc("stoppers and bump stops"),
      map("geometry", &geometry).doc("lengths and heights"),
  };
  vehicle = {"vehicle file", "A vehicle parameter file (cases/data/vehicles/): the keys of a case's `vehicle` map except `file`. Every key is optional; defaults are the Shinkansen-class reference car (docs/vehicle_model.md).", vehicle_fields};
  vehicle_case = {"vehicle", "A Shinkansen-class car: carbody, 2 bogie frames, 4 wheelsets and the suspension between them. `file` names a vehicle file whose keys are the defaults of this map; any key written here (or set with --set) overrides the file's value. Without `file`, defaults are the Shinkansen-class reference car of docs/vehicle_model.md (= data/vehicles/shinkansen_reference.yaml).", vehicle_fields};
  vehicle_case.fields.insert(vehicle_case.fields.begin(),
      string("file").doc("vehicle parameter file (e.g. data/vehicles/shinkansen_reference.yaml), relative to the case file's folder; a vehicle file cannot name another"));

  // Track.
  const auto& od = t.overturning_device;
  overturning_device = {"overturning_device", "Rail overturning prevention device (JR East slab track, docs/countermeasures.md): brackets on the slab at both sides of each rail piece that stop the rail's web after a free gap, so that a rail whose fasteners broke neither tips nor shifts. Absent: none. Numbers assumed.", {
      integer("count").min(1).max(20).def(std::to_string(od.count)).doc("brackets per rail piece, evenly spaced [assumed]"),
      number("gap_m", "m").min_exclusive(0).max(0.05).def(num(od.gap_m)).doc("free lateral play between bracket and web, each side [assumed]"),
      number("height_m", "m").min_exclusive(0).def(num(od.height_m)).doc("height of the contact above the rail foot's underside, below the rail top [assumed: web]"),
      number("stiffness_N_per_m", "N/m").min_exclusive(0).def(num(od.stiffness_N_per_m)).doc("lateral stiffness of one bracket once engaged [assumed]"),
      number("damping_Ns_per_m", "N*s/m").min(0).def(num(od.damping_Ns_per_m)).doc("damping of one bracket while engaged [assumed]"),
  }};
  track = {"track", "The track under one car: a left and a right rail piece (Free6) under each wheelset, fastened to the slab by linear spring-dampers at both edges of the rail foot; track slab, CA mortar, roadbed and bridge superstructure as one prescribed body carrying the slab-top surface. Lateral values for the left rail; the right rail is mirrored.", {
      number("gauge_m", "m").min_exclusive(0).def(num(t.gauge_m)).doc("track gauge, 14 mm below rail top [pub]"),
      number("rail_inclination").min(0).max(0.2).def(num(t.rail_inclination))
          .doc("rail cant, inwards, as tan of the cant angle (1:40 = 0.025) [pub: JP practice]"),
      number("rail_axis_offset_m", "m").min(0).def(num(t.rail_axis_offset_m))
          .doc("gauge point -> rail symmetry axis at the crown [assumed: UIC60 head]"),
      number("rail_origin_y_m", "m")
          .doc("lateral position of the rail body frame origin (left rail) in the track frame; default gauge_m/2 + rail_axis_offset_m (the crown apex)"),
      number("rail_origin_z_m", "m").def(num(t.rail_origin_z_m))
          .doc("height of the rail body frame origin above rail top (0 = the crown apex)"),
      number("rail_height_m", "m").min_exclusive(0).def(num(t.rail_height_m)).doc("rail height [pub: JIS 60 kg]"),
      number("rail_foot_width_m", "m").min_exclusive(0).def(num(t.rail_foot_width_m)).doc("rail foot width [pub: JIS 60 kg]"),
      number("rail_mass_per_length_kg_per_m", "kg/m").min_exclusive(0).def(num(t.rail_mass_per_length_kg_per_m))
          .doc("rail mass per metre [pub: UIC60]"),
      number("rail_density_kg_per_m3", "kg/m^3").min_exclusive(0).def(num(t.rail_density_kg_per_m3))
          .doc("rail steel density (rotary inertia of the section) [pub]"),
      number("rail_second_moment_y_m4", "m^4").min(0).def(num(t.rail_second_moment_y_m4))
          .doc("second moment of area about the horizontal axis [pub: UIC60]"),
      number("rail_second_moment_z_m4", "m^4").min(0).def(num(t.rail_second_moment_z_m4))
          .doc("second moment of area about the vertical axis [pub: UIC60]"),
      number("rail_piece_length_m", "m").min_exclusive(0).def(num(t.rail_piece_length_m))
          .doc("length of each rail piece (one under each wheelset) [derived: 3 fastener spacings ~ 2/beta of a beam on elastic foundation]"),
      number("fastener_spacing_m", "m").min_exclusive(0).def(num(t.fastener_spacing_m))
          .doc("fastener spacing; a piece has round(length/spacing) fasteners, centred [pub: ~0.625 m, CRTS 0.629 m]"),
      vec3("fastener_stiffness_N_per_m", "N/m").min(0).def(v3(t.fastener_stiffness_N_per_m))
          .doc("kx, ky, kz per fastener, slab axes, split over both foot edges [pub: kz RTRI 30 MN/m; assumed kx, ky]"),
      vec3("fastener_damping_Ns_per_m", "N*s/m").min(0).def(v3(t.fastener_damping_Ns_per_m))
          .doc("cx, cy, cz per fastener [pub: cz CRTS 52 kN s/m; assumed cx, cy]"),
      vec3("fastener_strength_N", "N").min(0).def(v3(t.fastener_strength_N))
          .doc("strength per fastener (both clips), slab axes: |Fx|, |Fy| and uplift Fz at which it breaks (an event; then the rail bears on its pad in compression with friction); 0 = unbreakable [assumed where set: cases/countermeasures]"),
      number("fastener_bearing_friction").min(0).max(2).def(num(t.fastener_bearing_friction))
          .doc("Coulomb coefficient of the rail foot on its pad once a fastener has broken [assumed]"),
      map("overturning_device", &overturning_device).doc("rail overturning prevention device (absent: none)"),
      number("fastening_height_m", "m").min(0).def(num(t.fastening_height_m))
          .doc("rail pad + base plate between rail foot and slab top; slab top at -(rail_height_m + this) [assumed]"),
      number("structure_left_edge_y_m", "m").min_exclusive(0).def(num(t.structure_left_edge_y_m))
          .doc("modelled structure, +Y edge from the track centreline (a vehicle body's CG beyond it ends the run: left_structure) [assumed: parapet inner face ~3 m]"),
      number("structure_right_edge_y_m", "m").max_exclusive(0).def(num(t.structure_right_edge_y_m))
          .doc("modelled structure, -Y edge [assumed: adjacent track 4.3 m away (pub) + 3 m to its parapet]"),
      number("deck_top_below_slab_top_m", "m").min_exclusive(0).def(num(t.deck_top_below_slab_top_m))
          .doc("viaduct deck top below the slab top (a vehicle body's CG below it ends the run: left_structure) [derived: slab 0.16 + CA mortar 0.05 + roadbed 0.30 (assumed)]"),
  }};

  // Excitation.
  sine = {"excitation sine", "N-cycle displacement sine of the section, d(t) = A sin(2 pi f (t - t0)) for t0 <= t <= t0 + N/f, else 0.", {
      enumeration("axis", {"x", "y", "z"}).def("y").doc("track-frame axis of the displacement (y = lateral)"),
      number("frequency_hz", "Hz").min_exclusive(0).max(100).required().doc("frequency f"),
      number("amplitude_mm", "mm").min(-10000).max(10000).doc("displacement amplitude A (mm here, m inside); required unless amplitude_m is given"),
      number("amplitude_m", "m").min(-10).max(10).doc("the amplitude in metres instead (as in motions[].sines[]); give one of the two"),
      number("cycles").min_exclusive(0).max(1e6).def("5").doc("number of periods N"),
      number("start_s", "s").min(0).def("0").doc("start time t0"),
      enumeration("start", {"co_moving", "at_rest", "tapered"}).def("co_moving")
          .doc("co_moving: the car moves with the section when the sine starts (no velocity jump of 2 pi f A; a uniform drift is added, Galilean-equivalent; exact only when every section moves); at_rest: literal displacement sine from rest; tapered: half-cosine ramp over the first and last period (no jump, no drift)"),
  }};
  record = {"record", "A recorded ground acceleration, integrated to the section displacement with baseline correction (docs/ground_motions.md).", {
      string("file").required().doc("record file, relative to the case file's folder"),
      enumeration("format", {"at2", "csv"}).doc("PEER NGA .AT2 or two-column CSV; default from the extension (.at2 -> at2, else csv)"),
      enumeration("unit", {"g", "mps2"}).def("g").doc("acceleration unit of a CSV file (AT2 files are always in g)"),
      enumeration("axis", {"x", "y", "z"}).def("y").doc("track-frame axis the component drives"),
      number("scale").def("1").doc("factor on the acceleration (negative flips the direction)"),
      enumeration("baseline", {"none", "linear", "quadratic"}).def("quadratic").doc("baseline correction after integration"),
      number("start_s", "s").def("0").doc("simulation time of record time 0"),
  }};
  excitation = {"excitation", "Prescribed motion of a track section (forced displacement of the superstructure): a sine and/or recorded components, summed.", {
      map("sine", &sine).doc("N-cycle displacement sine (absent: none)"),
      map_list("records", &record).doc("recorded ground motions"),
  }};

  // Responding viaduct.
  const ViaductResponseParameters vr;
  viaduct_lateral = {"viaduct_response lateral", "Equivalent single-degree-of-freedom structure in the lateral (Y) direction: k = m (2 pi / T)^2, c = 2 zeta sqrt(k m), yield force F_y = k_h m g; backbone k u up to u_y = F_y / k, then slope alpha k (docs/viaduct_response.md).", {
      number("period_s", "s").min_exclusive(0).max(10).def(num(vr.period_s))
          .doc("equivalent natural period T [assumed: RC rigid-frame viaducts 0.3-1.0 s]"),
      number("damping_ratio").min(0).max_exclusive(1).def(num(vr.damping_ratio))
          .doc("equivalent viscous damping ratio zeta [assumed: reinforced concrete 5 %]"),
      number("mass_kg", "kg").min_exclusive(0).def(num(vr.mass_kg))
          .doc("equivalent mass of the structure under one car section [assumed: ~20 t/m of double-track viaduct x 25 m]"),
      enumeration("law", {"linear", "bilinear", "clough"}).def("linear")
          .doc("restoring force: linear; bilinear (kinematic hardening); clough (peak-oriented, degrading reloading stiffness; Clough & Johnston 1966)"),
      number("yield_seismic_coefficient").min_exclusive(0).max(5).def(num(vr.yield_seismic_coefficient))
          .doc("yield seismic coefficient k_h = F_y / (m g) (bilinear, clough) [assumed: 0.4-0.6]"),
      number("post_yield_stiffness_ratio").min(0).max_exclusive(1).def(num(vr.post_yield_stiffness_ratio))
          .doc("post-yield stiffness / initial stiffness alpha (bilinear, clough) [assumed]"),
  }};
  viaduct_response = {"viaduct_response", "A responding viaduct: each car section becomes a deck on an equivalent SDOF structure, driven at its base by the section's excitation (the ground motion); absent: the section moves as the excitation prescribes. Only the lateral direction is modelled; the deck is rigid vertically, longitudinally and in rotation.", {
      map("lateral", &viaduct_lateral).doc("the lateral SDOF"),
      boolean("interaction").def(vr.interaction ? "true" : "false")
          .doc("vehicle-structure interaction: the vehicle's forces on the deck (fasteners, contacts) act on the SDOF; false: the deck moves as the SDOF alone"),
  }};
}

const RailwaySchemas& railway_schemas() {
  static const RailwaySchemas schemas;
  return schemas;
}

const io::Schema& vehicle_schema() { return railway_schemas().vehicle; }
const io::Schema& vehicle_case_schema() { return railway_schemas().vehicle_case; }
const io::Schema& track_schema() { return railway_schemas().track; }
const io::Schema& excitation_schema() { return railway_schemas().excitation; }
const io::Schema& viaduct_response_schema() { return railway_schemas().viaduct_response; }

std::string railway_reference_markdown(int heading_level) {
  return io::schema_markdown(vehicle_case_schema(), heading_level) + "\n" +
         io::schema_markdown(track_schema(), heading_level) + "\n" +
         io::schema_markdown(excitation_schema(), heading_level);
}

}  // namespace quakerail::railway
