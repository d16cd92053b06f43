// Case-file parts (`parts`): track prisms, vehicle boxes and meshes on named body kinds, material
// pairs; the pairs they make; every bad input a clear error at its file:line; a mesh read from an
// STL file samples its surface and, resting on a base, carries its weight.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "case_text.hpp"
#include "quakerail/io/mesh_file.hpp"
#include "quakerail/railway/part_setup.hpp"
#include "quakerail/solve/simulation.hpp"
#include "recording_observer.hpp"

using namespace quakerail;

namespace {

// One car on the default viaduct with a guard, a rubber pad and an L-shaped guide on each side of
// every wheelset (the guide's foot 0.13 m above the rail top, outside the rail).
const std::string kCar = R"(case:
  name: parts
time:
  end_s: 0.1
vehicle: {}
track: {}
contact: {}
parts:
  materials:
    - materials: [rubber, steel]
      modulus_N_per_m3: 2.0e8
      mu: 0.6
  track:
    - name: guard_left
      material: steel
      section_yz_m: [0.55, 0.0, 0.60, 0.0, 0.60, 0.15, 0.55, 0.15]
    - name: pad
      material: rubber
      section_yz_m: [-0.3, 0.0, 0.3, 0.0, 0.3, 0.02, -0.3, 0.02]
      x_from_m: -1.0
      x_to_m: 1.0
    - name: stopper
      material: concrete
      shape: cylinder
      cylinder_xy_m: [5.0, 0.0]
      radius_m: 0.26
      z_from_m: -0.2
      z_to_m: 0.05
  vehicle:
    - name: l_guide
      body: wheelset
      centre_m: [0, 0.9, -0.3]
      half_size_m: [0.1, 0.02, 0.05]
      mirror_y: true
)";

// 1-based line of the first line of `text` containing `what`.
int line_of(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::string at_line(int line) { return "bad.yaml:" + std::to_string(line) + ":"; }

const model::PartContact* pair(const model::Model& m, const std::string& name) {
  for (const auto& c : m.part_contacts)
    if (c.name == name) return &c;
  return nullptr;
}

// An ASCII STL of the cube [-a, a]^3 (outward facets), without the first `skip` facets, plus a
// degenerate facet if asked.
std::string cube_stl(const std::string& file, double a, int skip = 0, bool degenerate = false) {
  const std::string path = (std::filesystem::temp_directory_path() / file).string();
  std::ofstream out(path);
  out << "solid cube\n";
  int k = 0;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Vec3 c[4];
      for (int i = 0; i < 4; ++i) {
        c[i][axis] = sign * a;
        c[i][u] = (i == 1 || i == 2) ? a : -a;
        c[i][v] = (i >= 2) ? a : -a;
      }
      // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
      const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
      for (const auto& t : tri) {
        if (k++ < skip) continue;
        out << " facet normal 0 0 0\n  outer loop\n";
        if (sign > 0)
          for (int i : {t[0], t[1], t[2]}) out << "   vertex " << c[i].x() << " " << c[i].y() << " " << c[i].z() << "\n";
        else
          for (int i : {t[0], t[2], t[1]}) out << "   vertex " << c[i].x() << " " << c[i].y() << " " << c[i].z() << "\n";
        out << "  endloop\n endfacet\n";
      }
    }
  if (degenerate)
    out << " facet normal 0 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 2 0 0\n  endloop\n endfacet\n";
  out << "endsolid cube\n";
  return path;
}

}  // namespace

TEST(CaseParts, TrackAndVehiclePartsMakeThePairsTheDocsDescribe) {
  const io::Case c = io::load_case_text(kCar, "parts.yaml");
  const model::Model& m = c.model;
  // The case-file track parts face the built-in vehicle parts and the case-file vehicle parts.
  for (const char* name : {"car1.wheelset1.left.wheel/car1.guard_left", "car1.wheelset4.right.axle_box/car1.pad",
                           "car1.bogie2.frame/car1.stopper", "car1.carbody/car1.guard_left",
                           "car1.wheelset2.l_guide/car1.rail2.left", "car1.wheelset3.l_guide_mirror/car1.rail3.right",
                           "car1.wheelset1.l_guide/car1.guard_left", "car1.wheelset1.l_guide/car1.parapet"})
    EXPECT_NE(pair(m, name), nullptr) << name;
  EXPECT_EQ(pair(m, "car1.wheelset2.l_guide/car1.rail1.left"), nullptr) << "a wheelset's part faces its own rails only";
  // Laws by material pair: steel/rubber from the table, steel/concrete and steel/steel from viaduct.
  const railway::ViaductParameters v;
  EXPECT_DOUBLE_EQ(pair(m, "car1.wheelset1.left.wheel/car1.pad")->law.modulus_N_per_m3, 2.0e8);
  EXPECT_DOUBLE_EQ(pair(m, "car1.wheelset1.left.wheel/car1.pad")->law.friction.mu, 0.6);
  EXPECT_DOUBLE_EQ(pair(m, "car1.bogie1.frame/car1.stopper")->law.friction.mu, v.steel_concrete_mu);
  EXPECT_DOUBLE_EQ(pair(m, "car1.wheelset1.l_guide/car1.guard_left")->law.modulus_N_per_m3, v.steel_steel_modulus_N_per_m3);
  // The stopper is a vertical cylinder at x = 5 m; the pad spans only x in [-1, 1] m.
  const auto& stopper = *pair(m, "car1.bogie1.frame/car1.stopper")->track_part;
  EXPECT_NEAR(contact::track_part_distance(stopper, Vec3(5.0, 0.0, 0.3)).distance, 0.25, 1e-9) << "above its top";
  EXPECT_NEAR(contact::track_part_distance(stopper, Vec3(5.0, 0.40, 0.0)).distance, 0.40 - 0.26, 0.003) << "beside it";
  const auto& pad = *pair(m, "car1.carbody/car1.pad")->track_part;
  EXPECT_NEAR(contact::track_part_distance(pad, Vec3(1.5, 0.0, 0.01)).distance, 0.5, 1e-9) << "beyond its end";
  // The mirror image of the guide: Y negated, normals still outward.
  const auto& g = *pair(m, "car1.wheelset1.l_guide/car1.slab")->vehicle_part;
  const auto& gm = *pair(m, "car1.wheelset1.l_guide_mirror/car1.slab")->vehicle_part;
  ASSERT_EQ(g.points.size(), gm.points.size());
  double y = 0, ym = 0;
  for (size_t i = 0; i < g.points.size(); ++i) {
    y += g.points[i].y();
    ym += gm.points[i].y();
    EXPECT_GT((gm.points[i] - Vec3(0, -0.9, -0.3)).dot(gm.normal[i]), 0.0);
  }
  EXPECT_NEAR(y / g.points.size(), 0.9, 1e-9);
  EXPECT_NEAR(ym / gm.points.size(), -0.9, 1e-9);
}

TEST(CaseParts, BadPartsAreErrorsAtTheirLine) {
  using test::error_of;
  using test::replace;
  struct Bad {
    std::string text, at, says;
  };
  const std::string bowtie = "section_yz_m: [1.5, 0.0, 1.6, 0.1, 1.6, 0.0, 1.5, 0.1]";
  const std::vector<Bad> cases = {
      {replace(kCar, "section_yz_m: [0.55, 0.0, 0.60, 0.0, 0.60, 0.15, 0.55, 0.15]", bowtie), bowtie, "intersect"},
      {replace(kCar, "section_yz_m: [0.55, 0.0, 0.60, 0.0, 0.60, 0.15, 0.55, 0.15]", "section_yz_m: [0.55, 0.0, 0.60]"),
       "section_yz_m: [0.55, 0.0, 0.60]", "even count"},
      {replace(kCar, "      mirror_y: true\n", "      mirror_y: true\n      material: wood\n"), "material: wood",
       "unknown material pair wood/concrete"},
      {replace(kCar, "      material: rubber\n", "      material: glass\n"), "material: glass", "unknown material pair glass/steel"},
      {replace(kCar, "centre_m: [0, 0.9, -0.3]", "centre_m: [0, 0.72, -0.45]"), "centre_m: [0, 0.72, -0.45]", "overlap"},
      {replace(kCar, "z_to_m: 0.05", "z_to_m: -0.5"), "z_to_m: -0.5", "must exceed z_from_m"},
      {replace(kCar, "contact: {}\n", "contact: {}\nviaduct: {enabled: false}\n"), "  materials:", "viaduct.enabled is false"},
      {replace(kCar, "    - materials: [rubber, steel]", "    - materials: [steel, concrete]"), "materials: [steel, concrete]",
       "viaduct"},
      {replace(kCar, "    - name: pad\n", "    - name: guard_left\n"), "    - name: guard_left\n      material: rubber",
       "duplicate name"},
  };
  for (const Bad& b : cases) {
    const std::string e = error_of(b.text);
    EXPECT_NE(e.find(at_line(line_of(b.text, b.at))), std::string::npos) << b.at << " -> " << e;
    EXPECT_NE(e.find(b.says), std::string::npos) << b.says << " -> " << e;
  }
}

TEST(CaseParts, MeshFilesAreReadAndBadMeshesNamed) {
  const std::string good = cube_stl("quakerail_cube.stl", 0.2);
  const io::TriangleMesh mesh = io::read_triangle_mesh(good);
  EXPECT_EQ(mesh.vertices.size(), 8u) << "the STL's facet corners merged";
  EXPECT_EQ(mesh.triangles.size(), 12u);
  const contact::VehiclePart part = contact::mesh_part("cube", "steel", mesh.vertices, mesh.triangles, 0.05);
  double area = 0;
  Vec3 flux = Vec3::Zero();
  for (size_t i = 0; i < part.points.size(); ++i) {
    area += part.area[i];
    flux += part.area[i] * part.normal[i];
    EXPECT_GT(part.points[i].dot(part.normal[i]), 0.0) << "outward";
  }
  EXPECT_NEAR(area, 6 * 0.4 * 0.4, 1e-6) << "the sampled areas add up to the surface (the reader is single precision)";
  EXPECT_LT(flux.norm(), 1e-6) << "a closed surface";

  // In a case: a mesh guide on the bogie, in mm; then an open mesh, a degenerate facet, no file.
  const std::string with_mesh = kCar +
                                "    - name: box_mesh\n      body: bogie\n      shape: mesh\n      mesh_file: " + good +
                                "\n      mesh_scale: 0.5\n      centre_m: [0, 0, 0.5]\n";
  const io::Case c = io::load_case_text(with_mesh, "parts.yaml");
  const auto* p = pair(c.model, "car1.bogie1.box_mesh/car1.slab");
  ASSERT_NE(p, nullptr);
  double top = -1;
  for (const Vec3& q : p->vehicle_part->points) top = std::max(top, q.z());
  EXPECT_NEAR(top, 0.5 + 0.1, 1e-7) << "scaled, then offset";
  const int line = line_of(with_mesh, "mesh_file:");
  for (const auto& [file, says] : std::vector<std::pair<std::string, std::string>>{
           {cube_stl("quakerail_open.stl", 0.2, 1), "not closed"},
           {cube_stl("quakerail_degenerate.stl", 0.2, 0, true), "degenerate"},
           {"/nonexistent/guide.stl", "could not be read"}}) {
    const std::string e = test::error_of(test::replace(with_mesh, good, file));
    EXPECT_NE(e.find(at_line(line)), std::string::npos) << e;
    EXPECT_NE(e.find(says), std::string::npos) << says << " -> " << e;
    EXPECT_NE(e.find(file), std::string::npos) << "names the mesh file: " << e;
  }
}

TEST(CaseParts, MeshCubeRestingOnABaseCarriesItsWeight) {
  const io::TriangleMesh mesh = io::read_triangle_mesh(cube_stl("quakerail_rest.stl", 0.2));
  const auto cube = std::make_shared<const contact::VehiclePart>(contact::mesh_part("cube", "steel", mesh.vertices, mesh.triangles, 0.1));
  contact::TrackPartSpec spec;
  spec.name = "base";
  spec.section = contact::rectangle_section(-5, 5, -0.5, 0);
  spec.from_m = -5;
  spec.to_m = 5;
  const contact::PartLaw law;
  const double mass = 300, g = 9.80665, k_area = law.modulus_N_per_m3 * 0.4 * 0.4;
  model::Model m;
  m.gravity_W = Vec3(0, 0, -g);
  m.bodies.push_back(test::ground_body("base"));
  const double delta = mass * g / k_area;  // uniform bottom face: W = k A delta
  m.bodies.push_back(test::free_body("cube", mass, Vec3(8, 8, 8), Vec3(0, 0, 0.2 - 0.5 * delta)));
  model::PartContact pc;
  pc.name = "cube/base";
  pc.vehicle = {1, Mat3::Identity(), Vec3::Zero()};
  pc.track = {0, Mat3::Identity(), Vec3::Zero()};
  pc.vehicle_part = cube;
  pc.track_part = contact::compile_track_part(spec);
  pc.law = law;
  m.part_contacts.push_back(pc);
  model::compile(m);
  test::RecordingObserver rec(m);
  solve::SolverOptions opt;
  opt.rtol = 1e-6;
  opt.atol_position_m = 1e-9;
  opt.atol_velocity_mps = 1e-7;
  solve::RunOptions ro;
  ro.t_end_s = 0.5;
  ro.output_dt_s = 0.01;
  const solve::RunResult r = solve::simulate(m, opt, ro, model::reference_state(m), &rec);
  ASSERT_TRUE(r.ok) << r.failure;
  const auto& y = rec.samples.back().y;
  const model::Workspace& ws = rec.at_last_sample();
  EXPECT_NEAR(ws.pc_result[0].wrench.force.z(), mass * g, 1e-4 * mass * g) << "the support carries the weight";
  EXPECT_NEAR(y[m.bodies[1].q_offset + 2], 0.2 - delta, 1e-3 * delta) << "at the static penetration W / (k A)";
}
