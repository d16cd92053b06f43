// Case-file key `parts`: schema, reading and the checks that need the whole part setup.
#include "parts_input.hpp"
#include "case_paths.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "quakerail/io/mesh_file.hpp"

namespace quakerail::io {

namespace {

const Schema kMaterialPairSchema{
    "material pair",
    "Contact law of one pair of materials (beyond steel/steel and steel/concrete, which `viaduct` sets).",
    {
        string_list("materials").required().doc("the two materials, e.g. [steel, rubber] (order free)"),
        number("modulus_N_per_m3", "N/m^3").required().min_exclusive(0).doc("contact pressure per unit penetration"),
        number("mu").required().min(0).max(2).doc("Coulomb coefficient"),
        number("damping_time_s", "s").min(0).max(0.1).def("1e-3").doc("Kelvin-Voigt damping time"),
    }};

const Schema kTrackPartSchema{
    "track part",
    "A prism fixed to each car's track section, in the section frame (origin on the slab top at the track centreline, X along the track from the car centre, Y to the left, Z up): a cross-section extruded along X, or a vertical cylinder (a slab stopper, a bollard).",
    {
        string("name").required().doc("unique; pair names are `<vehicle part>/<car>.<name>`"),
        string("material").required().doc("e.g. steel, concrete; every pair needs a law (steel/steel, steel/concrete or `parts.materials`)"),
        enumeration("shape", {"section", "cylinder"}).def("section").doc("section: `section_yz_m` extruded along X; cylinder: `cylinder_xy_m`, `radius_m`, from `z_from_m` to `z_to_m`"),
        number_list("section_yz_m", "m").doc("closed cross-section, vertices (Y, Z) in order: [y0, z0, y1, z1, ...], at least 3, not self-intersecting"),
        number("x_from_m", "m").doc("section: start of the extrusion (default: the car's structure, half car length + 2 m behind the centre)"),
        number("x_to_m", "m").doc("section: end of the extrusion (default: half car length + 2 m ahead)"),
        number_list("cylinder_xy_m", "m").doc("cylinder: axis position (X, Y)"),
        number("radius_m", "m").min_exclusive(0).doc("cylinder: radius (a 24-gon)"),
        number("z_from_m", "m").doc("cylinder: bottom"),
        number("z_to_m", "m").doc("cylinder: top"),
    }};

const Schema kVehiclePartSchema{
    "vehicle part",
    "A shape fixed to every body of one kind of every car, in that body's frame (origin at its centre of mass, track axes at rest: X forward, Y left, Z up; a wheelset's origin is on the axle, its rail tops at Z = -wheel radius), sampled on its surface.",
    {
        string("name").required().doc("unique; pair names are `<car>.<body>.<name>/<track part>`"),
        string("material").def("steel").doc("every pair needs a law (steel/steel, steel/concrete or `parts.materials`)"),
        enumeration("body", {"carbody", "bogie", "wheelset"}).required().doc("the body kind it is fixed to (every bogie / wheelset of each car)"),
        enumeration("shape", {"box", "mesh"}).def("box").doc("box: `centre_m`, `half_size_m`; mesh: a closed triangle mesh from `mesh_file`"),
        vec3("centre_m", "m").def("[0, 0, 0]").doc("box: centre; mesh: offset added to the scaled vertices"),
        vec3("half_size_m", "m").doc("box: half extents along X, Y, Z"),
        string("mesh_file").doc("mesh: STL, OBJ, PLY, ... (read with Assimp), relative to the case file; closed and outward-oriented"),
        number("mesh_scale").min_exclusive(0).def("1").doc("mesh: metres per file unit (0.001 for a file in mm)"),
        number("sample_spacing_m", "m").min(0.005).max(1).def("0.05").doc("surface sample spacing"),
        boolean("mirror_y").def("false").doc("also its mirror image in Y (the other side), named `<name>_mirror`"),
    }};

const Schema kPartsSchema{
    "parts",
    "Track and vehicle parts beyond the built-in viaduct and vehicle (docs/contact.md, \"Parts in the case file\"): guards, stoppers, guides, meshes. Needs `viaduct.enabled`.",
    {
        map_list("materials", &kMaterialPairSchema).doc("contact laws of further material pairs"),
        map_list("track", &kTrackPartSchema).doc("track-side prisms"),
        map_list("vehicle", &kVehiclePartSchema).doc("vehicle-side shapes"),
    }};

// The vertices of a flat list [a0, b0, a1, b1, ...], or an issue.
bool read_polygon(const View& v, const std::string& key, std::vector<Vec2>& out, std::vector<InputIssue>& issues) {
  if (!v.has(key)) {
    issues.push_back(v.issue(key, "missing: the cross-section's vertices [y0, z0, y1, z1, ...] in m"));
    return false;
  }
  const std::vector<double> xs = v.numbers(key);
  if (xs.size() % 2 != 0 || xs.size() < 6) {
    issues.push_back(v.issue(key, "needs an even count of at least 6 numbers (3 vertices as y, z pairs in m), got " +
                                      std::to_string(xs.size())));
    return false;
  }
  for (size_t i = 0; i < xs.size(); i += 2) out.emplace_back(xs[i], xs[i + 1]);
  return true;
}

std::shared_ptr<const contact::TrackPart> read_track_part(const View& v, double half_length,
                                                          std::vector<InputIssue>& issues) {
  contact::TrackPartSpec spec;
  spec.name = v.string("name");
  spec.material = v.string("material");
  const size_t before = issues.size();
  try {
    if (v.string("shape") == "section") {
      std::vector<Vec2> poly;
      if (!read_polygon(v, "section_yz_m", poly, issues)) return nullptr;
      spec.from_m = v.has("x_from_m") ? v.number("x_from_m") : -half_length;
      spec.to_m = v.has("x_to_m") ? v.number("x_to_m") : half_length;
      if (!(spec.to_m > spec.from_m))
        issues.push_back(v.issue("x_to_m", "must exceed x_from_m (" + std::to_string(spec.from_m) + " m)"));
      try {
        spec.section = contact::make_cross_section(std::move(poly));
      } catch (const std::invalid_argument& e) {
        issues.push_back(v.issue("section_yz_m", std::string(e.what()) + " (vertex k is the k-th (y, z) pair from 0)"));
      }
    } else {
      spec.axis = contact::ExtrusionAxis::Z;
      for (const char* key : {"cylinder_xy_m", "radius_m", "z_from_m", "z_to_m"})
        if (!v.has(key)) issues.push_back(v.issue(key, "missing: a cylinder needs cylinder_xy_m, radius_m, z_from_m, z_to_m"));
      if (issues.size() > before) return nullptr;
      const std::vector<double> xy = v.numbers("cylinder_xy_m");
      if (xy.size() != 2) {
        issues.push_back(v.issue("cylinder_xy_m", "needs 2 numbers (X, Y of the axis in m), got " + std::to_string(xy.size())));
        return nullptr;
      }
      spec.from_m = v.number("z_from_m");
      spec.to_m = v.number("z_to_m");
      if (!(spec.to_m > spec.from_m))
        issues.push_back(v.issue("z_to_m", "must exceed z_from_m (" + std::to_string(spec.from_m) + " m)"));
      spec.section = contact::circle_section(xy[0], xy[1], v.number("radius_m"));
    }
  } catch (const std::invalid_argument& e) {
    issues.push_back(v.issue(e.what()));
  }
  if (issues.size() > before) return nullptr;
  return contact::compile_track_part(std::move(spec));
}

// A box or mesh part with its visual shape, mirrored in Y if asked.
bool read_vehicle_part(const View& v, const std::string& case_dir, bool mirror, railway::UserVehiclePart& out,
                       std::vector<InputIssue>& issues) {
  const std::string name = v.string("name") + (mirror ? "_mirror" : "");
  const std::string material = v.string("material");
  const std::string body = v.string("body");
  out.body = body == "carbody" ? railway::PartBody::Carbody
             : body == "bogie" ? railway::PartBody::Bogie : railway::PartBody::Wheelset;
  const double spacing = v.number("sample_spacing_m");
  const double sy = mirror ? -1.0 : 1.0;
  Vec3 centre = v.vec3("centre_m");
  centre.y() *= sy;
  if (v.string("shape") == "box") {
    if (!v.has("half_size_m")) {
      issues.push_back(v.issue("half_size_m", "missing: a box needs its half extents [hx, hy, hz] in m"));
      return false;
    }
    const Vec3 h = v.vec3("half_size_m");
    if (!(h.minCoeff() > 0)) {
      issues.push_back(v.issue("half_size_m", "every half extent must be > 0 m"));
      return false;
    }
    out.part = std::make_shared<const contact::VehiclePart>(contact::box_part(name, material, centre, h, spacing));
    railway::add_box_visual(out.visual, centre - h, centre + h, {0, Mat3::Identity(), Vec3::Zero()});
    return true;
  }
  if (!v.has("mesh_file")) {
    issues.push_back(v.issue("mesh_file", "missing: a mesh part needs a mesh file (STL, OBJ, ...)"));
    return false;
  }
  const std::string file = v.string("mesh_file");
  const std::string path = case_relative(case_dir, file);
  try {
    TriangleMesh mesh = read_triangle_mesh(path);
    for (Vec3& p : mesh.vertices) {
      p *= v.number("mesh_scale");
      p.y() *= sy;
      p += centre;
    }
    if (mirror)
      for (auto& t : mesh.triangles) std::swap(t[1], t[2]);  // a reflection turns the faces inside out
    out.part = std::make_shared<const contact::VehiclePart>(
        contact::mesh_part(name, material, mesh.vertices, mesh.triangles, spacing));
    out.visual.vertices_B = mesh.vertices;
    out.visual.triangles = mesh.triangles;
    return true;
  } catch (const std::exception& e) {
    issues.push_back(v.issue("mesh_file", "mesh '" + path + "': " + e.what() +
                                              "; the part needs a closed, outward-oriented triangle mesh"));
    return false;
  }
}

}  // namespace

const Schema& parts_schema() { return kPartsSchema; }

railway::UserParts read_parts(const View& parts, const std::string& case_dir, double structure_half_length_m,
                              std::vector<InputIssue>& issues) {
  railway::UserParts user;
  std::set<std::string> names;
  for (const View& m : parts.list("materials")) {
    const std::vector<std::string> ab = m.strings("materials");
    if (ab.size() != 2) {
      issues.push_back(m.issue("materials", "needs exactly two material names, got " + std::to_string(ab.size())));
      continue;
    }
    const std::string key = std::min(ab[0], ab[1]) + "/" + std::max(ab[0], ab[1]);
    if (key == "steel/steel" || key == "concrete/steel") {
      issues.push_back(m.issue("materials", key + " is set by the `viaduct` keys (steel_steel_* / steel_concrete_*)"));
      continue;
    }
    if (!names.insert(key).second) {
      issues.push_back(m.issue("materials", "the pair " + key + " is given twice"));
      continue;
    }
    railway::MaterialPairLaw law{ab[0], ab[1], {}};
    law.law.modulus_N_per_m3 = m.number("modulus_N_per_m3");
    law.law.damping_time_s = m.number("damping_time_s");
    law.law.friction.mu = m.number("mu");
    user.materials.push_back(law);
  }
  for (const View& t : parts.list("track")) {  // names are unique (the schema checks)
    if (auto p = read_track_part(t, structure_half_length_m, issues)) user.track.push_back(p);
  }
  for (const View& v : parts.list("vehicle")) {
    for (bool mirror : {false, true}) {
      if (mirror && !v.boolean("mirror_y")) break;
      railway::UserVehiclePart u;
      if (!read_vehicle_part(v, case_dir, mirror, u, issues)) break;
      user.vehicle.push_back(std::move(u));
    }
  }
  return user;
}

void check_part_materials(const View& parts, const railway::PartSetup& setup, std::vector<InputIssue>& issues) {
  const railway::PartMaterials pm = railway::part_materials(setup);
  auto check = [&](const View& v, const std::vector<std::string>& others, const char* side) {
    const std::string mine = v.string("material");
    for (const std::string& o : others)
      if (!setup.law(mine, o))
        issues.push_back(v.issue("material", "unknown material pair " + mine + "/" + o + ": this part can touch " + side +
                                                 " parts of " + o + "; add `parts.materials: [{materials: [" + mine +
                                                 ", " + o + "], modulus_N_per_m3: ..., mu: ...}]` or change the material"));
  };
  for (const View& v : parts.list("vehicle")) check(v, pm.track, "track-side");
  for (const View& t : parts.list("track")) check(t, pm.vehicle, "vehicle-side");
}

InputIssue part_overlap_issue(const View& root, const std::string& vehicle_part, const std::string& track_part,
                              const std::string& message) {
  const View parts = root.map("parts");
  for (const View& v : parts.list("vehicle"))
    if (v.string("name") == vehicle_part || v.string("name") + "_mirror" == vehicle_part)
      return v.issue("centre_m", message);
  for (const View& t : parts.list("track"))
    if (t.string("name") == track_part) return t.issue(t.string("shape") == "section" ? "section_yz_m" : "cylinder_xy_m", message);
  return root.issue("viaduct", message);
}

}  // namespace quakerail::io
