// Part contact geometry against closed forms: signed distances to cross-sections and prisms,
// sample areas of boxes, meshes and wheels, the broad phase's re-query rule, the point law, and
// the bad-input catalogue (self-intersecting sections, open or degenerate meshes).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "allocation_counter.hpp"
#include "quakerail/contact/part_contact.hpp"

using namespace quakerail;
using namespace quakerail::contact;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CrossSection, SignedDistanceOfARectangleIsExact) {
  const CrossSection r = rectangle_section(-1, 1, -0.5, 0);
  EXPECT_NEAR(section_distance(r, Vec2(0, -0.1)).distance, -0.1, 1e-15);
  EXPECT_NEAR(section_distance(r, Vec2(0, -0.1)).normal.y(), 1.0, 1e-15);
  EXPECT_NEAR(section_distance(r, Vec2(0.95, -0.3)).distance, -0.05, 1e-15);
  EXPECT_NEAR(section_distance(r, Vec2(0.95, -0.3)).normal.x(), 1.0, 1e-15);
  EXPECT_NEAR(section_distance(r, Vec2(2, 1)).distance, std::sqrt(2.0), 1e-15);  // nearest: corner (1, 0)
  EXPECT_NEAR(section_distance(r, Vec2(2, 1)).normal.x(), std::sqrt(0.5), 1e-15);
}

TEST(CrossSection, ClockwiseInputIsReorientedAndSelfIntersectionRejected) {
  const CrossSection cw = make_cross_section({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_NEAR(section_distance(cw, Vec2(0.5, 0.9)).distance, -0.1, 1e-15);
  const std::string bow = message_of([] { make_cross_section({{0, 0}, {1, 1}, {1, 0}, {0, 1}}); });
  EXPECT_NE(bow.find("self-intersecting"), std::string::npos) << bow;
  EXPECT_NE(bow.find("edge 1"), std::string::npos) << "names the edges: " << bow;
  EXPECT_NE(message_of([] { make_cross_section({{0, 0}, {1, 0}}); }).find("at least 3"), std::string::npos);
  EXPECT_NE(message_of([] { make_cross_section({{0, 0}, {1, 0}, {1, 0}, {0, 1}}); }).find("repeated vertex"),
            std::string::npos);
  EXPECT_NE(message_of([] { make_cross_section({{0, 0}, {1, 0}, {2, 0}}); }).find("no area"), std::string::npos);
}

TEST(TrackPart, PrismDistanceUsesTheEndFacesAndTheAxis) {
  TrackPartSpec s;
  s.name = "slab";
  s.section = rectangle_section(-1.17, 1.17, -0.16, 0);
  s.from_m = -2.465;
  s.to_m = 2.465;
  const auto slab = compile_track_part(s);
  EXPECT_NEAR(track_part_distance(*slab, Vec3(0, 0, -0.01)).distance, -0.01, 1e-15);
  const PartDistance end = track_part_distance(*slab, Vec3(2.46, 0, -0.08));
  EXPECT_NEAR(end.distance, -0.005, 1e-12);
  EXPECT_NEAR(end.normal.x(), 1.0, 1e-15);
  // A bollard: a cylinder along Z.
  TrackPartSpec b;
  b.name = "stopper";
  b.axis = ExtrusionAxis::Z;
  b.section = circle_section(0, 0, 0.26, 64);
  b.from_m = -0.2;
  b.to_m = 0.0;
  const auto bollard = compile_track_part(b);
  const double apothem = 0.26 * std::cos(kPi / 64);
  EXPECT_NEAR(track_part_distance(*bollard, Vec3(0.25 * std::cos(kPi / 64), 0.25 * std::sin(kPi / 64), -0.1)).distance,
              0.25 - apothem, 1e-12);
  EXPECT_NEAR(track_part_distance(*bollard, Vec3(0, 0, -0.001)).normal.z(), 1.0, 1e-15);
}

TEST(VehiclePart, SampleAreasAddUpToTheSurface) {
  const VehiclePart box = box_part("box", "steel", Vec3(0.1, 0, 0), Vec3(0.5, 0.3, 0.2), 0.05);
  double area = 0;
  for (double a : box.area) area += a;
  EXPECT_NEAR(area, 2 * (1.0 * 0.6 + 1.0 * 0.4 + 0.6 * 0.4), 1e-12);
  // Flat faces: interior lattice points all carry the same area (uniform pressure on a plane).
  EXPECT_NEAR(box.bound_radius, std::sqrt(0.6 * 0.6 + 0.3 * 0.3 + 0.2 * 0.2), 1e-12);
  // Wheel: a cylinder of radius 0.43 m and width 0.1 m, sector +-60 deg, and its two end faces
  // from 0.43 down to 0.33 m.
  const VehiclePart w = wheel_part("wheel", "steel", {{-0.05, -0.43}, {0.05, -0.43}}, 0.33, 2e-3, 0.5 * kPi / 180,
                                   kPi / 3, 5e-3);
  double tread = 0, faces = 0;
  for (size_t i = 0; i < w.points.size(); ++i) (w.strip_covered[i] ? tread : faces) += w.area[i];
  EXPECT_NEAR(tread, 0.1 * 0.43 * 2 * kPi / 3, 1e-9);
  const double ring = 0.5 * (0.43 * 0.43 - 0.33 * 0.33) * 2 * kPi / 3;
  EXPECT_NEAR(faces, 2 * ring, 1e-9) << "face rings: trapezoid rule in r (exact for r dr)";
}

TEST(VehiclePart, BadMeshesAreRejectedWithTheirFault) {
  const std::vector<Vec3> v{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<std::array<int, 3>> t{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_NO_THROW(mesh_part("tet", "steel", v, t, 0.5));
  auto open = t;
  open.pop_back();
  const std::string o = message_of([&] { mesh_part("tet", "steel", v, open, 0.5); });
  EXPECT_NE(o.find("not closed"), std::string::npos) << o;
  EXPECT_NE(o.find("1 triangle"), std::string::npos) << o;
  const std::vector<Vec3> flat{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 1}};
  const std::string d = message_of([&] { mesh_part("tet", "steel", flat, t, 0.5); });
  EXPECT_NE(d.find("triangle 1 is degenerate"), std::string::npos) << d;
  auto bad_index = t;
  bad_index[2][1] = 7;
  EXPECT_NE(message_of([&] { mesh_part("tet", "steel", v, bad_index, 0.5); }).find("vertex 8"), std::string::npos);
}

TEST(PartPair, PointLawAndBroadPhase) {
  TrackPartSpec s;
  s.name = "plane";
  s.section = rectangle_section(-2, 2, -0.5, 0);
  s.from_m = -2;
  s.to_m = 2;
  const auto plane = compile_track_part(s);
  const VehiclePart box = box_part("box", "steel", Vec3::Zero(), Vec3(0.5, 0.5, 0.5), 0.25);
  PartLaw law;
  law.modulus_N_per_m3 = 1e9;
  law.damping_time_s = 0.0;
  PartBroadPhase broad;
  PartPairWorkspace ws = make_part_workspace(box);
  PartPairResult res;
  const double z[2] = {0, 0};
  TargetMotion m;
  m.X_TW.p = Vec3(0, 0, 0.5 - 1e-4);  // bottom face 0.1 mm deep
  evaluate_part_pair(box, *plane, law, broad, m, z, ws, res);
  EXPECT_NEAR(res.normal_force, 1e9 * 1.0 * 1e-4, 1e-3) << "k A delta over the bottom face";
  EXPECT_NEAR(res.wrench.force.z(), res.normal_force, 1e-9);
  EXPECT_NEAR(res.wrench.torque.norm(), 0.0, 1e-6);
  EXPECT_EQ(ws.queries, 1);
  EXPECT_EQ(ws.candidate_count, 5 * 5 + 4 * 5) << "the bottom face's 5 x 5 grid and the bottom row of each side";
  // Lifted 0.2 m: re-queried once, then no re-query while it moves less than half its clearance.
  m.X_TW.p.z() = 0.7;
  evaluate_part_pair(box, *plane, law, broad, m, z, ws, res);
  EXPECT_EQ(ws.queries, 2);
  EXPECT_EQ(res.points_in_contact, 0);
  const long evaluated = ws.point_evaluations;
  const std::size_t before = quakerail::testing::allocation_count();
  for (int i = 0; i < 100; ++i) {
    m.X_TW.p.z() = 0.7 - 0.0009 * i;
    evaluate_part_pair(box, *plane, law, broad, m, z, ws, res);
  }
  EXPECT_EQ(quakerail::testing::allocation_count(), before) << "the pair evaluation allocates nothing";
  EXPECT_EQ(ws.queries, 2) << "moved 0.09 m of 0.2 m clearance: no re-query";
  EXPECT_EQ(ws.point_evaluations, evaluated) << "and no point evaluated";
  m.X_TW.p.z() = 0.55;
  evaluate_part_pair(box, *plane, law, broad, m, z, ws, res);
  EXPECT_EQ(ws.queries, 3);
}

TEST(CrossSection, EdgeRunsGiveTheBruteForceDistanceOnConcaveSections) {
  // A comb (concave, 40 edges: runs of 8 matter) and an L-shaped guard; points on a grid around
  // and inside, on vertices and edges. The compiled query must equal the brute force scan.
  std::vector<Vec2> comb;
  for (int k = 0; k < 10; ++k) {
    comb.emplace_back(0.1 * k, 0.0);
    comb.emplace_back(0.1 * k + 0.05, 0.0);
  }
  comb.emplace_back(1.0, 0.0);
  comb.emplace_back(1.0, 0.3);
  for (int k = 9; k >= 0; --k) {
    comb.emplace_back(0.1 * k + 0.07, 0.3);
    comb.emplace_back(0.1 * k + 0.05, 0.1);
    comb.emplace_back(0.1 * k + 0.03, 0.3);
  }
  const std::vector<CrossSection> sections = {
      make_cross_section(comb),
      make_cross_section({{0.50, 0.0}, {0.62, 0.0}, {0.62, 0.194}, {0.59, 0.194}, {0.59, 0.02}, {0.50, 0.02}}),
      circle_section(0.2, -0.1, 0.26)};
  for (const CrossSection& cs : sections) {
    TrackPartSpec spec;
    spec.name = "s";
    spec.section = cs;
    const auto part = compile_track_part(spec);
    std::vector<Vec2> probes = cs.vertices;
    for (size_t i = 0; i < cs.vertices.size(); ++i)
      probes.push_back(0.5 * (cs.vertices[i] + cs.vertices[(i + 1) % cs.vertices.size()]));
    for (int i = -30; i <= 30; ++i)
      for (int j = -30; j <= 30; ++j) probes.emplace_back(0.5 + 0.037 * i, 0.1 + 0.023 * j);
    int inside = 0;
    for (const Vec2& p : probes) {
      const SectionDistance ref = section_distance(cs, p), fast = section_distance(part->edges, p);
      ASSERT_NEAR(fast.distance, ref.distance, 1e-12) << p.transpose();
      if (std::abs(ref.distance) > 1e-9) {
        EXPECT_LT((fast.normal - ref.normal).norm(), 1e-9) << p.transpose();
      }
      inside += ref.distance < 0;
    }
    EXPECT_GT(inside, 0);
  }
}

TEST(PartPair, ClearanceEqualsTheBruteForceMinimumOverThePoints) {
  // A concave L-shaped guard along X and a box at poses far, near, touching and overlapping: the
  // pruned search (runs ordered by their spheres' box bounds) must give the exact point minimum.
  TrackPartSpec s;
  s.name = "guard";
  s.section = make_cross_section({{0.50, 0.0}, {0.62, 0.0}, {0.62, 0.194}, {0.59, 0.194}, {0.59, 0.02}, {0.50, 0.02}});
  s.from_m = -1.0;
  s.to_m = 1.0;
  const auto guard = compile_track_part(s);
  const VehiclePart box = box_part("box", "steel", Vec3::Zero(), Vec3(0.3, 0.2, 0.1), 0.02);
  int overlapping = 0;
  for (int k = 0; k < 60; ++k) {
    Pose X;
    const double a = 0.11 * k;
    X.R = (Eigen::AngleAxisd(0.3 * std::sin(a), Vec3::UnitX()) * Eigen::AngleAxisd(0.2 * std::cos(1.7 * a), Vec3::UnitZ()))
              .toRotationMatrix();
    X.p = Vec3(0.9 * std::sin(0.7 * a), 0.35 + 0.4 * std::cos(a), 0.12 + 0.25 * std::sin(1.3 * a));
    double brute = std::numeric_limits<double>::infinity();
    for (const Vec3& p : box.points) brute = std::min(brute, track_part_distance(*guard, X.R * p + X.p).distance);
    ASSERT_EQ(part_clearance(box, *guard, X), brute) << "pose " << k;
    overlapping += brute < 0.0;
  }
  EXPECT_GT(overlapping, 3);
  EXPECT_LT(overlapping, 57);
}
