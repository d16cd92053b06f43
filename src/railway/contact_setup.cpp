// Wheel/rail and wheel/slab contact of the cars, and the derailment monitors of their wheels.
#include "quakerail/railway/contact_setup.hpp"

#include <algorithm>
#include <cmath>

#include "quakerail/common/share_dir.hpp"
#include "quakerail/model/rotation.hpp"

namespace quakerail::railway {

using contact::Side;

std::string bundled_data_dir() { return share_dir() + "/cases/data"; }

std::shared_ptr<const ContactSetup> build_contact_setup(const ContactParameters& p, const TrackParameters& track,
                                                        double wheel_radius_m) {
  auto setup = std::make_shared<ContactSetup>();
  const contact::WheelProfile wheel =
      p.wheel_profile.empty() ? contact::s1002_wheel() : contact::read_wheel_profile(p.wheel_profile);
  const std::string rail_file = p.rail_profile.empty()
                                    ? bundled_data_dir() + "/profiles/manchester_benchmark/MBench_UIC60_v3.prr"
                                    : p.rail_profile;
  const contact::RailProfile rail = contact::read_rail_profile(rail_file);

  // Placement: gauge points `gauge` apart, flange backs `flange_back` apart.
  contact::TrackLayout layout;
  layout.gauge = track.gauge_m;
  layout.gauge_height = p.gauge_height_m;
  const double cant = p.rail_profile_canted ? 0.0 : std::atan(track.rail_inclination);
  layout.rail_cant_left = layout.rail_cant_right = cant;
  contact::WheelsetLayout ws;
  ws.flange_back_distance = p.flange_back_m;
  ws.nominal_radius_left = ws.nominal_radius_right = wheel_radius_m;

  contact::ContactLaw rail_law = contact::wheel_rail_law();
  contact::ContactLaw slab_law = contact::wheel_slab_law();
  rail_law.friction.mu = slab_law.friction.mu = p.friction_coefficient;
  const auto slab = contact::compile_target(setup->device, contact::slab_target(0.0, -p.slab_half_width_m, p.slab_half_width_m, slab_law));
  for (int side = 0; side < 2; ++side) {
    const Side s = side == 0 ? Side::Left : Side::Right;
    setup->wheel[side] = contact::place_wheel(wheel, s, ws);
    setup->rail[side] = contact::place_rail(rail, s, layout);
  }
  // Height at which the centred wheelset touches both rails (rigid contact).
  const contact::RigidContactSolver rigid(setup->wheel[0], setup->wheel[1], setup->rail[0], setup->rail[1]);
  const contact::RigidContactState rest = rigid.solve(0.0);
  setup->touch_height_m = rest.z + rigid.mean_nominal_radius();
  setup->touches_at_rest = rest.converged;
  for (int side = 0; side < 2; ++side) {
    const auto rail_target = contact::compile_target(setup->device, contact::rail_target(setup->rail[side], rail_law));
    contact::WheelSpec spec;
    spec.wheel = setup->wheel[side];
    spec.strip_width = p.strip_width_m;
    setup->wheel_model[side] = std::make_shared<const contact::WheelContactModel>(
        contact::compile_wheel_contact(setup->device, spec, {rail_target, slab}));
  }
  return setup;
}

void attach_wheel(model::Model& m, const WheelSite& site, const ContactSetup& setup, const ContactParameters& p,
                  const std::string& name) {
  const int side = site.side;
  const double sign = side == 0 ? 1.0 : -1.0;

  // Rail target frame: track axes, origin at the top of the placed rail, fixed in the rail body
  // (which sits canted at its reference pose).
  const model::Body& rb = m.bodies[site.rail_body];
  const Mat3 R0 = model::rotation_from_cardan(rb.angles0.x(), rb.angles0.y(), rb.angles0.z());
  const Vec2& top = setup.rail[side].p_TR;
  const Vec3 p_top_W(rb.position0_W.x(), top.x(), top.y());
  const model::BodyFrame rail_frame{site.rail_body, R0.transpose(), R0.transpose() * (p_top_W - rb.position0_W)};
  const model::BodyFrame slab_frame{site.section_body, Mat3::Identity(), Vec3::Zero()};

  model::WheelContact wc;
  wc.name = name;
  wc.wheelset = site.wheelset_body;
  wc.wheel_origin_B = Vec3(0, sign * setup.wheel[side].y_taping, 0);
  wc.targets = {rail_frame, slab_frame};
  wc.contact = setup.wheel_model[side];
  m.wheel_contacts.push_back(wc);

  // Derailment monitor at rail level: the bottom of the taping-line circle (the contact level,
  // where the flange meets the head) against the rail top point, both fixed in their bodies. With
  // the spin locked, the body-fixed bottom point stays the lowest point of the circle under roll
  // and yaw; on the axle line instead, wheelset roll alone would add r sin(roll) to dy.
  model::DerailmentMonitor mon;
  mon.name = name;
  mon.wheel = {site.wheelset_body, wc.wheel_origin_B - Vec3(0, 0, setup.wheel[side].nominal_radius)};
  mon.rail = {site.rail_body, rail_frame.p_B};
  mon.lateral_limit_m = p.lateral_limit_m;
  mon.drop_limit_m = p.drop_limit_m;
  m.derailment_monitors.push_back(mon);
}

void attach_wheel_contacts(model::Model& m, const CarLayout& car, const ContactSetup& setup,
                           const ContactParameters& p, const std::string& prefix) {
  for (int axle = 0; axle < 4; ++axle)
    for (int side = 0; side < 2; ++side)
      attach_wheel(m, car.wheels[2 * axle + side], setup, p,
                   prefix + "wheelset" + std::to_string(axle + 1) + (side == 0 ? ".left" : ".right"));
}

// Points of a profile curve at even parameter spacing of about `step` [m] (coarse: for drawing).
static std::vector<Vec2> coarse_points(const contact::ProfileCurve& c, double step) {
  const int n = std::max(2, static_cast<int>(std::ceil(c.length() / step)));
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) pts.push_back(c.point(c.length() * i / n));
  return pts;
}

// Appends a grid of quads (rows of points) to a mesh as triangles.
static void add_grid(model::VisualMesh& mesh, const std::vector<std::vector<Vec3>>& rows) {
  const int base = static_cast<int>(mesh.vertices_B.size());
  const int n = static_cast<int>(rows.front().size());
  for (const auto& row : rows) mesh.vertices_B.insert(mesh.vertices_B.end(), row.begin(), row.end());
  for (int i = 0; i + 1 < static_cast<int>(rows.size()); ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = base + i * n + j, b = a + 1, c = a + n, d = c + 1;
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
}

void add_box_visual(model::VisualMesh& mesh, const Vec3& lo, const Vec3& hi, const model::BodyFrame& f) {
  const int base = static_cast<int>(mesh.vertices_B.size());
  for (int i = 0; i < 8; ++i)
    mesh.vertices_B.push_back(f.R_B * Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()) + f.p_B);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : faces) {
    mesh.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    mesh.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

void add_visual_meshes(model::Model& m, const CarLayout& car, const ContactSetup& setup, const TrackParameters& track,
                       double section_length_m) {
  // Wheels: the generatrix (Y, Z at the wheel bottom) revolved about the wheelset's Y axis.
  for (int axle = 0; axle < 4; ++axle) {
    model::VisualMesh& mesh = m.bodies[car.wheelsets[axle]].visual;
    for (int side = 0; side < 2; ++side) {
      const std::vector<Vec2> gen = coarse_points(setup.wheel[side].curve_S, 5e-3);
      std::vector<std::vector<Vec3>> rows;
      for (int k = 0; k <= 36; ++k) {
        const double phi = 2 * kPi * k / 36;
        std::vector<Vec3> row;
        for (const Vec2& p : gen) row.push_back(Vec3(-p.y() * std::sin(phi), p.x(), p.y() * std::cos(phi)));
        rows.push_back(row);
      }
      add_grid(mesh, rows);
    }
  }
  // Rails: the head profile in its target frame, extruded along the piece, in rail-body axes.
  for (const model::WheelContact& wc : m.wheel_contacts) {
    const model::BodyFrame& f = wc.targets[0];
    model::VisualMesh& mesh = m.bodies[f.body].visual;
    if (!mesh.vertices_B.empty()) continue;
    const int side = m.bodies[f.body].position0_W.y() > 0 ? 0 : 1;
    const std::vector<Vec2> prof = coarse_points(setup.rail[side].curve_R, 4e-3);
    std::vector<std::vector<Vec3>> rows;
    for (double x : {-0.5 * track.rail_piece_length_m, 0.5 * track.rail_piece_length_m}) {
      std::vector<Vec3> row;
      for (const Vec2& p : prof) row.push_back(f.R_B * Vec3(x, p.x(), p.y()) + f.p_B);
      rows.push_back(row);
    }
    add_grid(mesh, rows);
  }
  // Slab top of the section: a flat box below z = 0 of the section frame.
  const double hx = 0.5 * section_length_m, hy = 1.5, hz = 0.2;
  add_box_visual(m.bodies[car.section].visual, Vec3(-hx, -hy, -2 * hz), Vec3(hx, hy, 0),
                 {car.section, Mat3::Identity(), Vec3::Zero()});
}

}  // namespace quakerail::railway
