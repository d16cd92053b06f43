// Compiling a Model: state layout, reference lengths, event counts, breakpoints.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "quakerail/model/dynamics.hpp"
#include "quakerail/model/model.hpp"
#include "quakerail/model/rotation.hpp"

namespace quakerail::model {

int Model::body_index(const std::string& name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

static int dof_of(BodyKind kind) {
  switch (kind) {
    case BodyKind::Free6: return 6;
    case BodyKind::Wheelset5: return 5;
    case BodyKind::Prescribed: return 0;
    case BodyKind::Deck: return 1;
  }
  return 0;
}

static void check_body_index(const Model& m, int body, const std::string& element) {
  if (body < 0 || body >= static_cast<int>(m.bodies.size()))
    throw std::invalid_argument("compile: element '" + element + "' refers to body index " +
                                std::to_string(body) + " which does not exist");
}

// Reference pose of a body (no prescribed displacement): orientation and attachment positions.
static Mat3 reference_rotation(const Body& b) {
  return rotation_from_cardan(b.angles0.x(), b.angles0.y(), b.angles0.z());
}
static Vec3 reference_point_W(const Model& m, const Attachment& a) {
  const Body& b = m.bodies[a.body];
  return b.position0_W + reference_rotation(b) * a.p_B;
}

// Pose of a part contact's vehicle-part frame in its track-part frame at the reference pose.
static contact::Pose reference_part_pose(const Model& m, const PartContact& c) {
  auto frame_W = [&](const BodyFrame& f) {
    const Body& b = m.bodies[f.body];
    const Mat3 R = reference_rotation(b);
    return contact::Pose{R * f.R_B, b.position0_W + R * f.p_B};
  };
  const contact::Pose V = frame_W(c.vehicle), T = frame_W(c.track);
  return contact::Pose{T.R.transpose() * V.R, T.R.transpose() * (V.p - T.p)};
}

static double reference_stroke(const Model& m, const Stroke& s) {
  const Vec3 d = reference_point_W(m, s.b) - reference_point_W(m, s.a);
  if (s.measure == StrokeMeasure::Distance) return d.norm();
  return d.dot(reference_rotation(m.bodies[s.frame_body]) * s.axis_F);
}

void compile(Model& m) {
  // State layout: all q blocks, then all v blocks in the same body order.
  m.nq = 0;
  for (Body& b : m.bodies) {
    b.ndof = dof_of(b.kind);
    if (b.kind == BodyKind::Prescribed) {
      b.q_offset = b.v_offset = -1;
      if (b.motion >= static_cast<int>(m.motions.size()))
        throw std::invalid_argument("compile: body '" + b.name + "' has an unknown motion");
      continue;
    }
    if (!(b.mass_kg > 0)) throw std::invalid_argument("compile: body '" + b.name + "' mass <= 0");
    b.q_offset = m.nq;
    m.nq += b.ndof;
    b.inertia_inv_B = b.inertia_B.inverse();
  }
  m.nv = m.nq;
  for (Body& b : m.bodies)
    if (b.q_offset >= 0) b.v_offset = b.q_offset + m.nq;

  // Reference geometry of the elements.
  for (SpringDamper& e : m.spring_dampers) {
    check_body_index(m, e.a.body, e.name);
    check_body_index(m, e.b.body, e.name);
    check_body_index(m, e.frame_body, e.name);
    const Mat3 R_WF = reference_rotation(m.bodies[e.frame_body]);
    e.r0_F = R_WF.transpose() * (reference_point_W(m, e.b) - reference_point_W(m, e.a));
  }
  auto prepare_stroke = [&](Stroke& s, const std::string& name) {
    check_body_index(m, s.a.body, name);
    check_body_index(m, s.b.body, name);
    check_body_index(m, s.frame_body, name);
    if (s.measure == StrokeMeasure::Axis) s.axis_F.normalize();
    s.reference_m = reference_stroke(m, s);
  };

  // Event roots: interior points of each multilinear law, both edges of each damper window.
  m.n_roots = 0;
  m.ml_root_offset.clear();
  for (MultilinearSpring& e : m.multilinear_springs) {
    prepare_stroke(e.stroke, e.name);
    const size_t n = e.stroke_m.size();
    if (n < 2 || e.force_N.size() != n)
      throw std::invalid_argument("compile: multilinear spring '" + e.name + "' needs >= 2 points");
    for (size_t i = 1; i < n; ++i)
      if (!(e.stroke_m[i] > e.stroke_m[i - 1]))
        throw std::invalid_argument("compile: multilinear spring '" + e.name +
                                    "' strokes must increase");
    if (!(e.damping_Ns_per_m >= 0))
      throw std::invalid_argument("compile: multilinear spring '" + e.name + "' damping must be >= 0");
    // Free zone: the longest run of segments with zero force at both ends.
    e.free_first = e.free_last = -1;
    for (int j = 0, run = 0, longest = 0; j + 1 < static_cast<int>(n); ++j) {
      run = e.force_N[j] == 0.0 && e.force_N[j + 1] == 0.0 ? run + 1 : 0;
      if (run > longest) {
        longest = run;
        e.free_first = j - run + 1;
        e.free_last = j;
      }
    }
    m.ml_root_offset.push_back(m.n_roots);
    if (m.locate_spring_breakpoints) m.n_roots += static_cast<int>(n) - 2;
  }
  m.wd_root_offset.clear();
  for (WindowedDamper& e : m.windowed_dampers) {
    prepare_stroke(e.stroke, e.name);
    if (!(e.window_hi_m > e.window_lo_m))
      throw std::invalid_argument("compile: damper '" + e.name + "' window must have lo < hi");
    m.wd_root_offset.push_back(m.n_roots);
    m.n_roots += 2;
  }

  m.cp_root_offset.clear();
  for (Coupler& c : m.couplers) {
    check_body_index(m, c.body_1, c.name);
    check_body_index(m, c.body_2, c.name);
    for (const BufferLaw* law : {&c.buffer_1, &c.buffer_2}) {
      if (law->stroke_m.size() < 2 || law->force_N.size() != law->stroke_m.size())
        throw std::invalid_argument("compile: coupler '" + c.name + "' buffer law needs >= 2 points");
      for (size_t i = 1; i < law->stroke_m.size(); ++i)
        if (!(law->stroke_m[i] > law->stroke_m[i - 1]))
          throw std::invalid_argument("compile: coupler '" + c.name + "' buffer strokes must increase");
    }
    c.axis_1_B.normalize();
    c.axis_2_B.normalize();
    if (c.bar_length_m <= 0)
      c.bar_length_m = (reference_point_W(m, {c.body_2, c.head_2_B}) - reference_point_W(m, {c.body_1, c.head_1_B})).norm();
    m.cp_root_offset.push_back(m.n_roots);
    m.n_roots += static_cast<int>(c.buffer_1.stroke_m.size() + c.buffer_2.stroke_m.size()) - 4;
  }

  // Breakable spring-dampers: a root for the strength, and one for a bearing's lift-off; limits >= 0.
  m.sd_root_offset.clear();
  for (const SpringDamper& e : m.spring_dampers) {
    if (!(e.strength_N.minCoeff() >= 0))
      throw std::invalid_argument("compile: spring-damper '" + e.name + "' strength must be >= 0 (0 = none)");
    if (e.breakable() && e.broken == SpringDamper::Broken::Bearing && !(e.stiffness_N_per_m.z() > 0))
      throw std::invalid_argument("compile: spring-damper '" + e.name + "' bears on its pad once broken: its z stiffness must be > 0");
    m.sd_root_offset.push_back(e.breakable() ? m.n_roots : -1);
    if (e.breakable()) m.n_roots += e.broken == SpringDamper::Broken::Bearing ? 2 : 1;
  }

  // Wheel contacts: their bristle states follow the q and v blocks.
  m.nz = 0;
  for (WheelContact& c : m.wheel_contacts) {
    check_body_index(m, c.wheelset, c.name);
    if (!c.contact) throw std::invalid_argument("compile: wheel contact '" + c.name + "' has no contact model");
    if (c.targets.size() != c.contact->targets.size())
      throw std::invalid_argument("compile: wheel contact '" + c.name + "' needs one frame per target");
    for (const BodyFrame& f : c.targets) check_body_index(m, f.body, c.name);
    c.z_offset = m.nq + m.nv + m.nz;
    m.nz += static_cast<int>(c.contact->bristle_state_count());
  }

  // Part contacts: two bristle states each; no part may start more than 1 mm inside another.
  m.part_body_pairs.clear();
  for (PartContact& c : m.part_contacts) {
    const std::array<int, 2> bodies{c.vehicle.body, c.track.body};
    const auto it = std::find(m.part_body_pairs.begin(), m.part_body_pairs.end(), bodies);
    c.body_pair = static_cast<int>(it - m.part_body_pairs.begin());
    if (it == m.part_body_pairs.end()) m.part_body_pairs.push_back(bodies);
    check_body_index(m, c.vehicle.body, c.name);
    check_body_index(m, c.track.body, c.name);
    if (!c.vehicle_part || !c.track_part) throw std::invalid_argument("compile: part contact '" + c.name + "' has no parts");
    c.z_offset = m.nq + m.nv + m.nz;
    m.nz += 2;
    const double clearance = contact::part_clearance(*c.vehicle_part, *c.track_part, reference_part_pose(m, c));
    if (clearance < -1e-3)
      throw PartOverlapError("compile: parts '" + c.vehicle_part->name + "' and '" + c.track_part->spec.name +
                                 "' (pair '" + c.name + "') overlap by " + std::to_string(-clearance * 1e3) +
                                 " mm at the reference pose (at most 1 mm allowed); move one of them",
                             c.vehicle_part->name, c.track_part->spec.name);
  }

  // Bearings of breakable spring-dampers: two bristle states each, after the part contacts.
  for (SpringDamper& e : m.spring_dampers) {
    e.z_offset = -1;
    if (!e.breakable() || e.broken != SpringDamper::Broken::Bearing) continue;
    e.z_offset = m.nq + m.nv + m.nz;
    m.nz += 2;
  }

  // Derailment monitors: reference displacements and three roots each.
  m.dm_root_offset = m.n_roots;
  for (DerailmentMonitor& d : m.derailment_monitors) {
    check_body_index(m, d.wheel.body, d.name);
    check_body_index(m, d.rail.body, d.name);
    const Vec3 r = reference_point_W(m, d.wheel) - reference_point_W(m, d.rail);
    d.lateral_ref_m = r.y();
    d.vertical_ref_m = r.z();
    m.n_roots += 3;
  }

  // Structure envelopes: three roots per watched body, which must start inside.
  m.se_root_offset = m.n_roots;
  for (const StructureEnvelope& e : m.structure_envelopes) {
    check_body_index(m, e.section_body, e.name);
    if (!(e.y_min_m < e.y_max_m))
      throw std::invalid_argument("compile: structure envelope '" + e.name + "' needs y_min < y_max");
    const Body& section = m.bodies[e.section_body];
    for (int b : e.bodies) {
      check_body_index(m, b, e.name);
      const Vec3 p = reference_rotation(section).transpose() * (m.bodies[b].position0_W - section.position0_W);
      if (!(p.y() > e.y_min_m && p.y() < e.y_max_m && p.z() > e.z_min_m))
        throw std::invalid_argument("compile: body '" + m.bodies[b].name + "' starts outside structure envelope '" +
                                    e.name + "'");
      m.n_roots += 3;
    }
  }

  // Deck SDOFs: one per Deck body, three roots each (branch ends and velocity reversal).
  m.hy_root_offset = m.n_roots;
  for (const DeckSdof& d : m.deck_sdofs) {
    check_body_index(m, d.body, d.name);
    if (m.bodies[d.body].kind != BodyKind::Deck)
      throw std::invalid_argument("compile: deck SDOF '" + d.name + "' needs a Deck body");
    const HystereticLaw& l = d.law;
    const bool nonlinear = l.kind != HystereticKind::Linear;
    if (!(l.stiffness_N_per_m > 0) || !(d.damping_Ns_per_m >= 0) ||
        (nonlinear && !(l.yield_force_N > 0 && l.post_yield_ratio >= 0 && l.post_yield_ratio < 1)))
      throw std::invalid_argument("compile: deck SDOF '" + d.name +
                                  "' needs k > 0, c >= 0 and (nonlinear laws) F_y > 0, 0 <= alpha < 1");
    m.n_roots += 3;
  }
  for (size_t i = 0; i < m.bodies.size(); ++i)
    if (m.bodies[i].kind == BodyKind::Deck &&
        std::none_of(m.deck_sdofs.begin(), m.deck_sdofs.end(), [&](const DeckSdof& d) { return d.body == static_cast<int>(i); }))
      throw std::invalid_argument("compile: Deck body '" + m.bodies[i].name + "' has no DeckSdof");

  // Times where a prescribed motion has a kink or jump (restart the integrator there).
  m.breakpoints_s.clear();
  for (const Motion& mo : m.motions) {
    for (const SineMotion& s : mo.sines) {
      m.breakpoints_s.push_back(s.start_s);
      m.breakpoints_s.push_back(s.start_s + s.cycles / s.frequency_hz);
      if (s.start == SineMotion::Start::Tapered) {
        if (s.cycles < 2) throw std::invalid_argument("compile: a tapered sine needs at least 2 cycles");
        m.breakpoints_s.push_back(s.start_s + 1.0 / s.frequency_hz);
        m.breakpoints_s.push_back(s.start_s + (s.cycles - 1) / s.frequency_hz);
      }
    }
    for (const TableMotion& tb : mo.tables)
      for (double b : tb.table.breakpoints()) m.breakpoints_s.push_back(b);
  }
  std::sort(m.breakpoints_s.begin(), m.breakpoints_s.end());
  m.breakpoints_s.erase(std::unique(m.breakpoints_s.begin(), m.breakpoints_s.end()),
                        m.breakpoints_s.end());
}

std::string state_name(const Model& m, int i) {
  static const char* free_q[] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};
  static const char* wheelset_q[] = {"x_m", "y_m", "z_m", "roll_rad", "yaw_rad"};
  static const char* deck_q[] = {"u_y_m"};
  for (const Body& b : m.bodies) {
    if (b.q_offset < 0) continue;
    const char* const* q = b.ndof == 6 ? free_q : b.ndof == 5 ? wheelset_q : deck_q;
    if (i >= b.q_offset && i < b.q_offset + b.ndof) return b.name + "." + q[i - b.q_offset];
    if (i >= b.v_offset && i < b.v_offset + b.ndof) return b.name + ".rate(" + q[i - b.v_offset] + ")";
  }
  for (const WheelContact& c : m.wheel_contacts)
    if (i >= c.z_offset && i < c.z_offset + static_cast<int>(c.contact->bristle_state_count()))
      return c.name + ".bristle[" + std::to_string(i - c.z_offset) + "]";
  for (const PartContact& c : m.part_contacts)
    if (i >= c.z_offset && i < c.z_offset + 2) return c.name + ".bristle[" + std::to_string(i - c.z_offset) + "]";
  for (const SpringDamper& e : m.spring_dampers)
    if (e.z_offset >= 0 && i >= e.z_offset && i < e.z_offset + 2)
      return e.name + ".bearing_bristle[" + std::to_string(i - e.z_offset) + "]";
  return "state[" + std::to_string(i) + "]";
}

std::string state_owner(const Model& m, int i) {
  for (const Body& b : m.bodies)
    if (b.q_offset >= 0 && ((i >= b.q_offset && i < b.q_offset + b.ndof) || (i >= b.v_offset && i < b.v_offset + b.ndof)))
      return b.name;
  for (const WheelContact& c : m.wheel_contacts)
    if (i >= c.z_offset && i < c.z_offset + static_cast<int>(c.contact->bristle_state_count())) return c.name;
  for (const PartContact& c : m.part_contacts)
    if (i >= c.z_offset && i < c.z_offset + 2) return c.name;
  for (const SpringDamper& e : m.spring_dampers)
    if (e.z_offset >= 0 && i >= e.z_offset && i < e.z_offset + 2) return e.name;
  return "state[" + std::to_string(i) + "]";
}

std::vector<double> reference_state(const Model& m) {
  std::vector<double> y(m.n_state(), 0.0);
  for (const Body& b : m.bodies) {
    if (b.q_offset < 0) continue;
    double* q = y.data() + b.q_offset;
    double* v = y.data() + b.v_offset;
    if (b.kind == BodyKind::Deck) {
      v[0] = b.velocity0_W.y();  // relative to the ground, which starts at rest
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      q[k] = b.position0_W[k];
      v[k] = b.velocity0_W[k];
    }
    if (b.kind == BodyKind::Free6) {
      for (int k = 0; k < 3; ++k) {
        q[3 + k] = b.angles0[k];
        v[3 + k] = b.angular_velocity0_B[k];
      }
    } else {
      // Wheelset: roll and yaw; the initial rates are the body-x and body-z angular velocity.
      q[3] = b.angles0.x();
      q[4] = b.angles0.z();
      v[3] = b.angular_velocity0_B.x();
      v[4] = b.angular_velocity0_B.z() / std::cos(b.angles0.x());
    }
  }
  return y;
}

}  // namespace quakerail::model
