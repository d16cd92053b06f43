// Case file -> Model: typed reading through the schema, then the semantic checks the schema
// cannot express (names that must exist, positive-definite inertia, consistent laws).
#include <Eigen/Eigenvalues>
#include <cmath>
#include <algorithm>
#include <filesystem>
#include <map>

#include "quakerail/railway/contact_setup.hpp"
#include "quakerail/railway/part_setup.hpp"
#include "quakerail/railway/input.hpp"
#include "quakerail/railway/train.hpp"
#include "quakerail/railway/viaduct_response.hpp"

#include "quakerail/io/case_file.hpp"
#include "case_paths.hpp"
#include "output_options.hpp"
#include "parts_input.hpp"

namespace quakerail::io {

namespace {

int axis_index(const std::string& a) { return a == "x" ? 0 : a == "y" ? 1 : 2; }

// Collects semantic problems with their locations; throws them all at the end.
struct Checker {
  std::vector<InputIssue> issues;
  void add(InputIssue i) { issues.push_back(std::move(i)); }
  void finish() const {
    if (!issues.empty()) throw InputError(issues);
  }
};

int find_body(const model::Model& m, const View& v, const std::string& key, Checker& chk) {
  const std::string name = v.string(key);
  const int i = m.body_index(name);
  if (i < 0) chk.add(v.issue(key, "no body named '" + name + "' (bodies are defined under `bodies`)"));
  return std::max(i, 0);
}

void read_motions(const View& root, model::Model& m) {
  for (const View& mv : root.list("motions")) {
    model::Motion mo;
    mo.name = mv.string("name");
    for (const View& s : mv.list("sines"))
      mo.sines.push_back({axis_index(s.string("axis")), railway::sine_amplitude_m(s), s.number("frequency_hz"),
                          s.number("cycles"), s.number("start_s"), model::sine_start_from_name(s.string("start"))});
    m.motions.push_back(std::move(mo));
  }
}

void read_bodies(const View& root, model::Model& m, Checker& chk) {
  std::map<std::string, int> motion_index;
  for (size_t i = 0; i < m.motions.size(); ++i) motion_index[m.motions[i].name] = static_cast<int>(i);
  for (const View& bv : root.list("bodies")) {
    model::Body b;
    b.name = bv.string("name");
    const std::string kind = bv.string("kind");
    b.kind = kind == "free" ? model::BodyKind::Free6
             : kind == "wheelset" ? model::BodyKind::Wheelset5 : model::BodyKind::Prescribed;
    b.position0_W = bv.vec3("position_m");
    b.angles0 = bv.vec3("angles_rad");
    b.velocity0_W = bv.vec3("velocity_mps");
    b.angular_velocity0_B = bv.vec3("angular_velocity_radps");
    if (b.kind == model::BodyKind::Prescribed) {
      if (bv.has("motion")) {
        const auto it = motion_index.find(bv.string("motion"));
        if (it == motion_index.end())
          chk.add(bv.issue("motion", "no motion named '" + bv.string("motion") + "' under `motions`"));
        else
          b.motion = it->second;
      }
    } else {
      if (!bv.has("mass_kg")) chk.add(bv.issue("mass_kg", "missing: a " + kind + " body needs a mass > 0 kg"));
      else b.mass_kg = bv.number("mass_kg");
      if (!bv.has("inertia_kgm2")) {
        chk.add(bv.issue("inertia_kgm2", "missing: a " + kind + " body needs principal moments > 0 kg*m^2"));
      } else {
        const Vec3 d = bv.vec3("inertia_kgm2"), p = bv.vec3("inertia_products_kgm2");
        b.inertia_B << d.x(), p.x(), p.y(), p.x(), d.y(), p.z(), p.y(), p.z(), d.z();
        // A physical inertia tensor is positive definite and obeys the triangle inequality.
        const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(b.inertia_B).eigenvalues();
        if (!(ev.minCoeff() > 0) || ev[0] + ev[1] < ev[2] * (1 - 1e-9))
          chk.add(bv.issue("inertia_kgm2", "inertia tensor is not physical: principal moments " +
                                               std::to_string(ev[0]) + ", " + std::to_string(ev[1]) + ", " +
                                               std::to_string(ev[2]) +
                                               " kg*m^2 must be > 0 and each <= the sum of the others"));
      }
      if (bv.has("motion")) chk.add(bv.issue("motion", "only a prescribed body can have a motion"));
    }
    m.bodies.push_back(b);
  }
}

model::Stroke read_stroke(const View& v, const model::Model& m, Checker& chk) {
  model::Stroke s;
  s.a = {find_body(m, v, "body_a", chk), v.vec3("point_a_m")};
  s.b = {find_body(m, v, "body_b", chk), v.vec3("point_b_m")};
  s.frame_body = v.has("frame") ? find_body(m, v, "frame", chk) : s.a.body;
  s.measure = v.string("measure") == "distance" ? model::StrokeMeasure::Distance : model::StrokeMeasure::Axis;
  s.axis_F = v.vec3("axis");
  if (s.measure == model::StrokeMeasure::Axis && s.axis_F.norm() < 1e-12)
    chk.add(v.issue("axis", "the stroke axis must not be the zero vector"));
  return s;
}

void read_elements(const View& root, model::Model& m, Checker& chk) {
  for (const View& v : root.list("spring_dampers")) {
    model::SpringDamper e;
    e.name = v.string("name");
    e.a = {find_body(m, v, "body_a", chk), v.vec3("point_a_m")};
    e.b = {find_body(m, v, "body_b", chk), v.vec3("point_b_m")};
    e.frame_body = v.has("frame") ? find_body(m, v, "frame", chk) : e.a.body;
    e.stiffness_N_per_m = v.vec3("stiffness_N_per_m");
    e.damping_Ns_per_m = v.vec3("damping_Ns_per_m");
    e.preload_N = v.vec3("preload_N");
    e.implicit = v.boolean("implicit");
    m.spring_dampers.push_back(e);
  }
  for (const View& v : root.list("multilinear_springs")) {
    model::MultilinearSpring e;
    e.name = v.string("name");
    e.stroke = read_stroke(v, m, chk);
    e.stroke_m = v.numbers("stroke_m");
    e.force_N = v.numbers("force_N");
    e.implicit = v.boolean("implicit");
    if (e.stroke_m.size() < 2) chk.add(v.issue("stroke_m", "needs at least 2 points"));
    if (e.force_N.size() != e.stroke_m.size())
      chk.add(v.issue("force_N", "needs as many values as stroke_m (" + std::to_string(e.stroke_m.size()) +
                                     "), got " + std::to_string(e.force_N.size())));
    for (size_t i = 1; i < e.stroke_m.size(); ++i)
      if (!(e.stroke_m[i] > e.stroke_m[i - 1])) {
        chk.add(v.issue("stroke_m", "strokes must increase strictly (point " + std::to_string(i) + ")"));
        break;
      }
    m.multilinear_springs.push_back(e);
  }
  for (const View& v : root.list("windowed_dampers")) {
    model::WindowedDamper e;
    e.name = v.string("name");
    e.stroke = read_stroke(v, m, chk);
    e.damping_Ns_per_m = v.number("damping_Ns_per_m");
    e.window_lo_m = v.number("window_lo_m");
    e.window_hi_m = v.number("window_hi_m");
    e.implicit = v.boolean("implicit");
    if (!(e.window_hi_m > e.window_lo_m)) chk.add(v.issue("window_hi_m", "must be greater than window_lo_m"));
    m.windowed_dampers.push_back(e);
  }
}

solve::SolverOptions read_solver(const View& sv) {
  solve::SolverOptions o;
  o.scheme = solve::scheme_from_name(sv.string("scheme"));
  o.rtol = sv.number("rtol");
  o.atol_position_m = sv.number("atol_position_m");
  o.atol_velocity_mps = sv.number("atol_velocity_mps");
  o.atol_internal = sv.number("atol_internal");
  o.max_step_s = sv.number("max_step_s");
  o.initial_step_s = sv.number("initial_step_s");
  o.max_steps = sv.integer("max_steps");
  o.imex_table = sv.string("imex_table");
  o.dirk_table = sv.string("dirk_table");
  o.erk_table = sv.string("erk_table");
  o.jacobian_max_age_steps = sv.integer("jacobian_max_age_steps");
  o.max_error_test_failures = static_cast<int>(sv.integer("max_error_test_failures"));
  o.jacobian_reuse_on_retry = sv.boolean("jacobian_reuse_on_retry");
  o.jacobian_partial_refresh = sv.boolean("jacobian_partial_refresh");
  o.max_nonlinear_iters = static_cast<int>(sv.integer("max_nonlinear_iters"));
  o.predictor = static_cast<int>(sv.integer("predictor"));
  o.deduce_implicit_rhs = sv.boolean("deduce_implicit_rhs");
  o.cd_step_s = sv.number("cd_step_s");
  o.cd_safety = sv.number("cd_safety");
  return o;
}

// Railway level: cars on their track sections with contact and derailment monitors, and the
// members between neighbouring cars. Returns false if the case has no railway level.
bool build_railway(const View& root, const std::string& case_dir, Case& c, Checker& chk) {
  if (!root.has("vehicle") && !root.has("train")) return false;
  model::Model& m = c.model;
  const railway::VehicleParameters vehicle = railway::read_vehicle(root.map("vehicle"));
  const railway::TrackParameters track = railway::read_track(root.map("track"));
  int motion = -1;
  if (root.has("excitation")) {
    m.motions.push_back(railway::read_excitation(root.map("excitation"), case_dir));
    motion = static_cast<int>(m.motions.size()) - 1;
  }

  // Which cars stand on a moving section.
  const View train = root.map("train");
  const int n_cars = train.integer("cars");
  std::vector<bool> excited(n_cars, true);
  if (train.has("excited_cars")) {
    excited.assign(n_cars, false);
    for (double k : train.numbers("excited_cars")) {
      if (k != std::floor(k) || k < 1 || k > n_cars)
        chk.add(train.issue("excited_cars", "car numbers are integers from 1 to " + std::to_string(n_cars) + ", got " + std::to_string(k)));
      else
        excited[static_cast<int>(k) - 1] = true;
    }
  }

  // A co-moving start drifts the excited sections: exact only if every section moves with it.
  if (motion >= 0 && std::count(excited.begin(), excited.end(), false) > 0)
    for (const auto& s : m.motions[motion].sines)
      if (s.start == model::SineMotion::Start::CoMoving)
        chk.add(root.map("excitation").map("sine").issue(
            "start", "co_moving drifts the excited sections away from the others; with only some cars excited "
                     "(train.excited_cars) use start: tapered (or at_rest)"));

  // Contact geometry shared by every wheel.
  const View cv = root.map("contact");
  railway::ContactParameters cp;
  cp.wheel_profile = case_relative(case_dir, cv.string("wheel_profile"));
  cp.rail_profile = case_relative(case_dir, cv.string("rail_profile"));
  cp.rail_profile_canted = cv.boolean("rail_profile_canted");
  cp.flange_back_m = 1e-3 * cv.number("flange_back_mm");
  cp.strip_width_m = 1e-3 * cv.number("strip_width_mm");
  cp.friction_coefficient = cv.number("friction_coefficient");
  cp.slab_half_width_m = cv.number("slab_half_width_m");
  const View dv = root.map("derailment");
  cp.lateral_limit_m = 1e-3 * dv.number("lateral_limit_mm");
  cp.drop_limit_m = 1e-3 * dv.number("drop_limit_mm");
  c.run.stop_at_derailment = dv.boolean("stop_at_first");
  const View vv = root.map("viaduct");
  railway::ViaductParameters vp;
  vp.enabled = vv.boolean("enabled");
  vp.slab_width_m = vv.number("slab_width_m");
  vp.slab_thickness_m = vv.number("slab_thickness_m");
  vp.mortar_thickness_m = vv.number("mortar_thickness_m");
  vp.roadbed_width_m = vv.number("roadbed_width_m");
  vp.roadbed_thickness_m = vv.number("roadbed_thickness_m");
  vp.parapet_inner_y_m = vv.number("parapet_inner_y_m");
  vp.parapet_height_m = vv.number("parapet_height_m");
  vp.adjacent_track_y_m = vv.number("adjacent_track_y_m");
  vp.far_parapet_inner_y_m = vv.number("far_parapet_inner_y_m");
  vp.steel_steel_mu = vv.number("steel_steel_mu");
  vp.steel_concrete_mu = vv.number("steel_concrete_mu");
  vp.steel_steel_modulus_N_per_m3 = vv.number("steel_steel_modulus_N_per_m3");
  vp.steel_concrete_modulus_N_per_m3 = vv.number("steel_concrete_modulus_N_per_m3");
  vp.damping_time_s = vv.number("damping_time_s");
  if (vp.enabled && vp.roadbed_width_m < vp.slab_width_m)
    chk.add(vv.issue("roadbed_width_m", "the roadbed (" + std::to_string(vp.roadbed_width_m) +
                                            " m) must be at least as wide as the slab (viaduct.slab_width_m = " +
                                            std::to_string(vp.slab_width_m) + " m)"));
  if (vp.enabled && vp.parapet_inner_y_m > track.structure_left_edge_y_m + 1e-9)
    chk.add(vv.issue("parapet_inner_y_m", "the parapet must stand within the modelled structure (track.structure_left_edge_y_m = " +
                                              std::to_string(track.structure_left_edge_y_m) + " m)"));
  // The wheel strips' slab top is the viaduct slab's unless the case sets it.
  if (vp.enabled && !cv.has("slab_half_width_m")) cp.slab_half_width_m = 0.5 * vp.slab_width_m;
  const View pv = root.map("parts");
  railway::UserParts user;
  if (root.has("parts") && !vp.enabled)
    chk.add(root.issue("parts", "case-file parts need the part contact: viaduct.enabled is false"));
  else if (vp.enabled)
    user = read_parts(pv, case_dir, railway::structure_half_length_m(vehicle), chk.issues);
  for (const auto& t : user.track) c.case_parts.push_back(t->spec.name);
  for (const auto& v : user.vehicle) c.case_parts.push_back(v.part->name);
  if (!chk.issues.empty()) return true;
  std::shared_ptr<const railway::ContactSetup> setup;
  try {
    setup = railway::build_contact_setup(cp, track, vehicle.geometry.wheel_radius_m);
  } catch (const InputError& e) {
    // Name the case key that pointed at the bad profile file, as well as the file's own line.
    for (const InputIssue& i : e.issues()) chk.add(i);
    const bool wheel = !cp.wheel_profile.empty() && e.issues().front().where.file == cp.wheel_profile;
    chk.add(cv.issue(wheel ? "wheel_profile" : "rail_profile", "profile file could not be used (errors above)"));
    return true;
  }
  if (!setup->touches_at_rest) {
    // Reported at the key(s) the case sets (gauge, back-to-back); at track.gauge_m if neither is set.
    const std::string why = "the centred wheelset does not touch both rails at rest (gauge " +
                            std::to_string(track.gauge_m) + " m, back-to-back " +
                            std::to_string(cp.flange_back_m) + " m): check track.gauge_m and contact.flange_back_mm";
    const View tv = root.map("track");
    if (tv.has("gauge_m") || !cv.has("flange_back_mm")) chk.add(tv.issue("gauge_m", why));
    if (cv.has("flange_back_mm")) chk.add(cv.issue("flange_back_mm", why));
    return true;
  }

  std::shared_ptr<const railway::PartSetup> parts;
  if (vp.enabled) {
    try {
      parts = railway::build_part_setup(vp, railway::VehiclePartDimensions{}, *setup, track, vehicle, std::move(user));
    } catch (const std::invalid_argument& e) {
      chk.add(root.issue(root.has("parts") ? "parts" : "viaduct", std::string("the parts could not be built: ") + e.what()));
      return true;
    }
    check_part_materials(pv, *parts, chk.issues);
    if (!chk.issues.empty()) return true;
  }

  // Cars from the front (car 1 at X = 0) backwards.
  railway::IntercarParameters ip;
  ip.car_spacing_m = train.number("car_spacing_m");
  const View cpl = train.map("coupler"), yd = train.map("yaw_damper");
  ip.coupler_height_m = cpl.number("height_m");
  ip.buffer_compression_N_per_m = cpl.number("compression_stiffness_N_per_m");
  ip.buffer_extension_N_per_m = cpl.number("extension_stiffness_N_per_m");
  ip.yaw_damper_damping_Ns_per_m = yd.number("damping_Ns_per_m");
  ip.yaw_damper_relief_m = 1e-3 * yd.number("relief_mm");
  ip.yaw_damper_stopper_m = 1e-3 * yd.number("stopper_mm");
  ip.yaw_damper_stopper_N_per_m = yd.number("stopper_stiffness_N_per_m");
  ip.yaw_damper_lateral_m = yd.number("lateral_m");
  ip.yaw_damper_height_m = yd.number("height_m");
  if (n_cars > 1 && ip.car_spacing_m <= vehicle.geometry.car_length_m)
    chk.add(train.issue("car_spacing_m", "must exceed the car length (" + std::to_string(vehicle.geometry.car_length_m) + " m)"));
  if (!chk.issues.empty()) return true;
  std::vector<railway::CarLayout> cars;
  for (int i = 0; i < n_cars; ++i) {
    const std::string prefix = "car" + std::to_string(i + 1) + ".";
    try {
      cars.push_back(railway::add_car(m, vehicle, track, prefix, -i * ip.car_spacing_m, excited[i] ? motion : -1));
      if (root.has("viaduct_response"))
        railway::make_section_respond(m, cars.back().section, railway::read_viaduct_response(root.map("viaduct_response")));
    } catch (const std::invalid_argument& e) {
      chk.add(root.issue("vehicle", e.what()));
      return true;
    }
    // Wheelsets start where they touch the rails (rigid contact), just loaded.
    for (int w : cars.back().wheelsets) m.bodies[w].position0_W.z() = setup->touch_height_m - 0.05e-3;
    railway::attach_wheel_contacts(m, cars.back(), *setup, cp, prefix);
    if (parts) railway::attach_part_contacts(m, cars.back(), *parts, *setup, track, prefix);
    railway::add_visual_meshes(m, cars.back(), *setup, track, std::min(ip.car_spacing_m, vehicle.geometry.car_length_m + 1.0));
    if (parts) railway::add_part_visuals(m, cars.back(), *parts, *setup, track);
  }
  for (int i = 1; i < n_cars; ++i)
    railway::add_intercar_members(m, vehicle, cars[i - 1], cars[i], ip, "joint" + std::to_string(i) + ".");
  return true;
}

Case build_case(const Document& doc) {
  const View root(doc, case_schema());
  Checker chk;
  Case c;
  c.file = doc.file();
  c.name = root.map("case").string("name");
  c.description = root.map("case").string("description");
  c.run.t_end_s = root.map("time").number("end_s");
  c.run.output_dt_s = root.map("time").number("output_dt_s");
  if (c.run.output_dt_s > c.run.t_end_s - c.run.t_start_s)
    chk.add(root.map("time").issue("output_dt_s", "the output interval (" + std::to_string(c.run.output_dt_s) +
                                                      " s) exceeds the run (time.end_s = " +
                                                      std::to_string(c.run.t_end_s) + " s); make it at most the run's length"));
  c.solver = read_solver(root.map("solver"));
  const View split = root.map("solver").map("split");
  c.model.split.kinematics_implicit = split.string("kinematics") == "implicit";
  c.model.split.gravity_implicit = split.string("gravity") == "implicit";
  c.model.split.gyroscopic_implicit = split.string("gyroscopic") == "implicit";
  c.model.locate_spring_breakpoints = root.map("solver").boolean("locate_spring_breakpoints");
  c.start_from_equilibrium = root.string("initial_state") == "equilibrium";
  c.model.gravity_W = root.vec3("gravity_mps2");
  read_motions(root, c.model);
  const std::string case_dir = std::filesystem::path(doc.file()).parent_path().string();
  build_railway(root, case_dir, c, chk);
  read_bodies(root, c.model, chk);
  read_elements(root, c.model, chk);
  int dynamic = 0;
  for (const auto& b : c.model.bodies) dynamic += b.kind == model::BodyKind::Free6 || b.kind == model::BodyKind::Wheelset5;
  if (dynamic == 0 && chk.issues.empty()) chk.add(root.issue("bodies", "at least one body must be free or a wheelset"));
  // Outputs: channel groups and the sites of the derived channels.
  read_outputs(doc, root, c, chk.issues);
  chk.finish();
  try {
    model::compile(c.model);
  } catch (const model::PartOverlapError& e) {
    throw InputError(part_overlap_issue(root, e.vehicle_part, e.track_part, e.what()));
  }
  c.sites = railway_channel_sites(c.model, c.outputs.floor_height_m);
  return c;
}

// The vehicle file named by `vehicle.file` (relative to the case file's folder), merged under
// `vehicle` as defaults: keys of the case and of --set win. Its problems are reported at its own
// file:line:column, followed by the case key that names it. A `file` that is not a string is
// left to the schema validation.
void include_vehicle_file(Document& doc) {
  const YAML::Node& root = doc.root();
  if (!root.IsMap()) return;
  const YAML::Node vehicle = root["vehicle"];
  if (!vehicle.IsDefined() || !vehicle.IsMap()) return;
  const YAML::Node file = vehicle["file"];
  if (!file.IsDefined() || !file.IsScalar()) return;
  const std::string case_dir = std::filesystem::path(doc.file()).parent_path().string();
  const std::string path = case_relative(case_dir, file.Scalar());
  const InputIssue named_here{doc.location(file), "vehicle.file",
                              "vehicle file '" + path + "' could not be used (see above)"};
  std::vector<InputIssue> issues;
  try {
    Document vf = Document::load_file(path, "vehicle file");
    if (vf.root().IsMap())
      for (const auto& kv : vf.root())
        if (kv.first.IsScalar() && kv.first.Scalar() == "file")
          issues.push_back({vf.location(kv.first), "file",
                            "a vehicle file cannot name another vehicle file: `file` is a key of the case's "
                            "`vehicle` map only; write the values here, or name the other file in the case"});
    if (issues.empty()) doc.merge_under("vehicle", std::move(vf));
  } catch (const InputError& e) {
    issues = e.issues();
  }
  if (issues.empty()) return;
  issues.push_back(named_here);
  throw InputError(std::move(issues));
}

}  // namespace

Document load_case_document(const std::string& path, const std::vector<std::string>& overrides) {
  Document doc = Document::load_file(path);
  doc.apply_overrides(overrides);
  include_vehicle_file(doc);
  return doc;
}

Document load_case_document_text(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides) {
  Document doc = Document::load_string(text, name);
  doc.apply_overrides(overrides);
  include_vehicle_file(doc);
  return doc;
}

Case load_case(const std::string& path, const std::vector<std::string>& overrides) {
  return build_case(load_case_document(path, overrides));
}

Case load_case_text(const std::string& text, const std::string& name,
                    const std::vector<std::string>& overrides) {
  return build_case(load_case_document_text(text, name, overrides));
}

}  // namespace quakerail::io
