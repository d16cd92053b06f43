// Event-driven elements: root functions at breakpoints and window edges, and the mode switches.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "piecewise_linear.hpp"
#include "quakerail/model/dynamics.hpp"

namespace quakerail::model {


static bool inside_window(const WindowedDamper& e, double s) {
  return s > e.window_lo_m && s < e.window_hi_m;
}

// Strength margin of an intact breakable spring: the smallest (L - F) / L over its limited axes,
// F = |f_x|, |f_y| and the tension f_z; negative past a limit.
static double strength_margin(const SpringDamper& e, const Vec3& f_F) {
  const double load[3] = {std::abs(f_F.x()), std::abs(f_F.y()), f_F.z()};
  double g = 1e300;
  for (int i = 0; i < 3; ++i)
    if (e.strength_N[i] > 0) g = std::min(g, 1.0 - load[i] / e.strength_N[i]);
  return g;
}

static double strength_margin(const SpringDamper& e, const Workspace& ws) {
  return strength_margin(e, spring_damper_force_F(e, spring_damper_kinematics(e, ws)));
}

// Elastic compression of a broken spring's bearing [m].
static double bearing_compression(const SpringDamper& e, const Workspace& ws) {
  return bearing_compression_m(e, spring_damper_kinematics(e, ws));
}

static bool has_bearing(const SpringDamper& e) { return e.breakable() && e.broken == SpringDamper::Broken::Bearing; }

Modes modes_from_state(const Model& m, double t, const double* y, Workspace& ws) {
  Modes modes;
  modes.motion_phase_t_s = t;
  compute_kinematics(m, modes, t, y, ws);
  for (const MultilinearSpring& e : m.multilinear_springs)
    modes.ml_segment.push_back(law_segment(e.stroke_m, stroke_value(e.stroke, ws)));
  for (const WindowedDamper& e : m.windowed_dampers)
    modes.wd_active.push_back(inside_window(e, stroke_value(e.stroke, ws)) ? 1 : 0);
  for (const SpringDamper& e : m.spring_dampers) {
    const bool broken = e.breakable() && strength_margin(e, ws) < 0;
    modes.sd_broken.push_back(!broken ? 0 : has_bearing(e) && bearing_compression(e, ws) <= 0 ? 2 : 1);
  }
  // Coupler buffers: segments from the strokes solved with the segments of zero stroke, repeated
  // until they agree (the laws are monotone, so this settles in a few passes).
  for (const Coupler& c : m.couplers) {
    modes.cp_segment.push_back(law_segment(c.buffer_1.stroke_m, 0.0));
    modes.cp_segment.push_back(law_segment(c.buffer_2.stroke_m, 0.0));
  }
  for (size_t k = 0; k < m.couplers.size(); ++k)
    for (int pass = 0; pass < 10; ++pass) {
      const CouplerState st = solve_coupler(m, modes, static_cast<int>(k), ws);
      const int j1 = law_segment(m.couplers[k].buffer_1.stroke_m, st.stroke_1_m);
      const int j2 = law_segment(m.couplers[k].buffer_2.stroke_m, st.stroke_2_m);
      if (j1 == modes.cp_segment[2 * k] && j2 == modes.cp_segment[2 * k + 1]) break;
      modes.cp_segment[2 * k] = j1;
      modes.cp_segment[2 * k + 1] = j2;
    }
  for (const DeckSdof& d : m.deck_sdofs) modes.hy_state.push_back(initial_hysteretic_state(d.law));
  modes.root_mask_dir.assign(m.n_roots, 0);
  return modes;
}

// A root masked after a crossing in direction d reports d*|g| until g has truly moved to the new
// side, so numerical noise at the restart point cannot trigger the same event twice.
static double masked(Modes& modes, int r, double g) {
  const int d = modes.root_mask_dir[r];
  if (d == 0) return g;
  if (d * g > 0) {
    modes.root_mask_dir[r] = 0;
    return g;
  }
  return d * std::abs(g) + d * 1e-300;
}

// Hysteresis of every switch [m]: a breakpoint b is crossed upwards at b + delta and downwards at
// b - delta, so a root function is never exactly zero at a restart (e.g. a buffer at rest on the
// kink of its law) and cannot fire twice for one crossing.
constexpr double kSwitchHysteresis_m = 1e-9;
// The same for a velocity reversal of a deck SDOF [m/s].
constexpr double kReversalHysteresis_mps = 1e-9;

// Roots of deck SDOF k: its branch's upper end (rising), lower end (falling) and the loading
// velocity reversing; a branch without that end reports a constant. Never masked: every event
// of the deck changes the branch, and the new ends lie at least the hysteresis away.
static void deck_roots(const Model& m, const Modes& modes, size_t k, const double* y, double* g) {
  const DeckSdof& d = m.deck_sdofs[k];
  const Body& b = m.bodies[d.body];
  const double u = y[b.q_offset], du = y[b.v_offset];
  const BranchEnds e = branch_ends(d.law, modes.hy_state[k]);
  g[0] = std::isfinite(e.upper_m) ? u - e.upper_m - kSwitchHysteresis_m : -1.0;
  g[1] = std::isfinite(e.lower_m) ? u - e.lower_m + kSwitchHysteresis_m : 1.0;
  g[2] = e.reversal ? e.loading_sign * du + kReversalHysteresis_mps : 1.0;
}

// Root function of a threshold b for a state currently above it (fires when s < b - delta) or
// below it (fires when s > b + delta).
static double threshold(double s, double b, bool above) {
  return above ? s - b + kSwitchHysteresis_m : s - b - kSwitchHysteresis_m;
}

// CG of body b in the frame of envelope e's section [m].
static Vec3 position_in_section(const StructureEnvelope& e, int b, const Workspace& ws) {
  return ws.R_WB[e.section_body].transpose() * (ws.p_W[b] - ws.p_W[e.section_body]);
}

bool root_functions(const Model& m, Modes& modes, double t, const double* y, double* g,
                    Workspace& ws) {
  compute_kinematics(m, modes, t, y, ws);
  bool finite = true;
  for (size_t k = 0; m.locate_spring_breakpoints && k < m.multilinear_springs.size(); ++k) {
    const MultilinearSpring& e = m.multilinear_springs[k];
    const double s = stroke_value(e.stroke, ws);
    const int r0 = m.ml_root_offset[k];
    for (size_t i = 1; i + 1 < e.stroke_m.size(); ++i) {
      const int r = r0 + static_cast<int>(i) - 1;
      const bool above = modes.ml_segment[k] >= static_cast<int>(i);
      g[r] = masked(modes, r, threshold(s, e.stroke_m[i], above));
      finite = finite && std::isfinite(g[r]);
    }
  }
  for (size_t k = 0; k < m.windowed_dampers.size(); ++k) {
    const WindowedDamper& e = m.windowed_dampers[k];
    const double s = stroke_value(e.stroke, ws);
    const int r = m.wd_root_offset[k];
    // Outside the window the side is the one of the window middle (it cannot change unseen).
    const bool inside = modes.wd_active[k] != 0;
    const bool upper_side = s > 0.5 * (e.window_lo_m + e.window_hi_m);
    g[r] = masked(modes, r, threshold(s, e.window_lo_m, inside || upper_side));
    g[r + 1] = masked(modes, r + 1, threshold(s, e.window_hi_m, !inside && upper_side));
    finite = finite && std::isfinite(g[r]) && std::isfinite(g[r + 1]);
  }
  for (size_t k = 0; k < m.couplers.size(); ++k) {
    const Coupler& c = m.couplers[k];
    const CouplerState st = solve_coupler(m, modes, static_cast<int>(k), ws);
    int r = m.cp_root_offset[k];
    for (int side = 0; side < 2; ++side) {
      const BufferLaw& law = side == 0 ? c.buffer_1 : c.buffer_2;
      const double s = side == 0 ? st.stroke_1_m : st.stroke_2_m;
      for (size_t i = 1; i + 1 < law.stroke_m.size(); ++i, ++r) {
        const bool above = modes.cp_segment[2 * k + side] >= static_cast<int>(i);
        g[r] = masked(modes, r, threshold(s, law.stroke_m[i], above));
        finite = finite && std::isfinite(g[r]);
      }
    }
  }
  for (size_t k = 0; k < m.spring_dampers.size(); ++k) {
    const int r = m.sd_root_offset[k];
    if (r < 0) continue;
    const SpringDamper& e = m.spring_dampers[k];
    const int mode = k < modes.sd_broken.size() ? modes.sd_broken[k] : 0;
    g[r] = masked(modes, r, mode != 0 ? -1.0 : strength_margin(e, ws));
    finite = finite && std::isfinite(g[r]);
    if (!has_bearing(e)) continue;
    g[r + 1] = masked(modes, r + 1, mode == 0 ? 1.0 : threshold(bearing_compression(e, ws), 0.0, mode == 1));
    finite = finite && std::isfinite(g[r + 1]);
  }
  for (size_t k = 0; k < m.derailment_monitors.size(); ++k) {
    const DerailmentMonitor& d = m.derailment_monitors[k];
    const Vec2 r = wheel_rail_displacement(d, ws);
    const int r0 = m.dm_root_offset + 3 * static_cast<int>(k);
    g[r0] = masked(modes, r0, r.x() + d.lateral_limit_m);
    g[r0 + 1] = masked(modes, r0 + 1, r.x() - d.lateral_limit_m);
    g[r0 + 2] = masked(modes, r0 + 2, r.y() + d.drop_limit_m);
    finite = finite && std::isfinite(g[r0]) && std::isfinite(g[r0 + 1]) && std::isfinite(g[r0 + 2]);
  }
  for (size_t k = 0; k < m.deck_sdofs.size(); ++k) {
    double* gk = g + m.hy_root_offset + 3 * static_cast<int>(k);
    deck_roots(m, modes, k, y, gk);
    finite = finite && std::isfinite(gk[0]) && std::isfinite(gk[1]) && std::isfinite(gk[2]);
  }
  int r = m.se_root_offset;
  for (const StructureEnvelope& e : m.structure_envelopes)
    for (int b : e.bodies) {
      const Vec3 p = position_in_section(e, b, ws);
      g[r] = masked(modes, r, p.y() - e.y_min_m);
      g[r + 1] = masked(modes, r + 1, e.y_max_m - p.y());
      g[r + 2] = masked(modes, r + 2, p.z() - e.z_min_m);
      finite = finite && std::isfinite(p.squaredNorm());
      r += 3;
    }
  return finite;
}

Vec2 wheel_rail_displacement(const DerailmentMonitor& d, const Workspace& ws) {
  const Vec3 pw = ws.p_W[d.wheel.body] + ws.R_WB[d.wheel.body] * d.wheel.p_B;
  const Vec3 pr = ws.p_W[d.rail.body] + ws.R_WB[d.rail.body] * d.rail.p_B;
  return {pw.y() - pr.y() - d.lateral_ref_m, pw.z() - pr.z() - d.vertical_ref_m};
}

// A spring broken at this event bears on its pad only if it is compressed there: set its bearing's
// mode from the state, masking the lift-off root so that it reports that side.
static void settle_bearing_modes(const Model& m, Modes& modes, Workspace& ws) {
  for (size_t k = 0; k < m.spring_dampers.size() && k < modes.sd_broken.size(); ++k) {
    const SpringDamper& e = m.spring_dampers[k];
    if (!has_bearing(e) || modes.sd_broken[k] == 0) continue;
    const int r = m.sd_root_offset[k] + 1;
    if (modes.root_mask_dir[r] != 0) continue;  // the bearing root itself has just fired
    const bool compressed = bearing_compression(e, ws) > 0;
    if (modes.sd_broken[k] == 1 && !compressed) {
      modes.sd_broken[k] = 2;
      modes.root_mask_dir[r] = -1;
    }
  }
}

std::vector<EventRecord> settle_modes_after_events(const Model& m, Modes& modes, double t, const double* y,
                                                   Workspace& ws) {
  std::vector<EventRecord> switched;
  if (!m.spring_dampers.empty()) {
    compute_kinematics(m, modes, t, y, ws);
    settle_bearing_modes(m, modes, ws);
  }
  if (m.couplers.empty()) return switched;
  compute_kinematics(m, modes, t, y, ws);
  for (size_t k = 0; k < m.couplers.size(); ++k)
    for (int pass = 0; pass < 10; ++pass) {
      const CouplerState st = solve_coupler(m, modes, static_cast<int>(k), ws);
      bool changed = false;
      for (int side = 0; side < 2; ++side) {
        const BufferLaw& law = side == 0 ? m.couplers[k].buffer_1 : m.couplers[k].buffer_2;
        const double s = side == 0 ? st.stroke_1_m : st.stroke_2_m;
        int& seg = modes.cp_segment[2 * k + side];
        const int n_seg = static_cast<int>(law.stroke_m.size()) - 1;
        const bool below = seg > 0 && s < law.stroke_m[seg] - kSwitchHysteresis_m;
        const bool above = seg + 1 < n_seg && s > law.stroke_m[seg + 1] + kSwitchHysteresis_m;
        if (!below && !above) continue;
        const int before = seg;
        seg = law_segment(law.stroke_m, s);
        // Mask the roots passed so that they report the new side (as after a crossing).
        const int r0 = m.cp_root_offset[k] + (side == 0 ? 0 : static_cast<int>(m.couplers[k].buffer_1.stroke_m.size()) - 2);
        for (int i = std::min(before, seg) + 1; i <= std::max(before, seg); ++i) modes.root_mask_dir[r0 + i - 1] = above ? 1 : -1;
        EventRecord ev;
        ev.t_s = t;
        ev.element = m.couplers[k].name + (side == 0 ? ".buffer_1" : ".buffer_2");
        ev.what = "stroke moved past a breakpoint when the other buffer switched: segment " + std::to_string(before) +
                  " -> " + std::to_string(seg);
        switched.push_back(ev);
        changed = true;
      }
      if (!changed) break;
    }
  return switched;
}

EventRecord apply_root(const Model& m, Modes& modes, int root, int direction, double t, const double* y) {
  EventRecord ev;
  ev.t_s = t;
  modes.root_mask_dir[root] = direction;
  // Deck SDOFs: the law's next branch from the displacement at the event.
  if (root >= m.hy_root_offset && root < m.hy_root_offset + 3 * static_cast<int>(m.deck_sdofs.size())) {
    const int k = (root - m.hy_root_offset) / 3, which = (root - m.hy_root_offset) % 3;
    const DeckSdof& d = m.deck_sdofs[k];
    for (int i = 0; i < 3; ++i) modes.root_mask_dir[m.hy_root_offset + 3 * k + i] = 0;
    if (!y) throw std::invalid_argument("apply_root: a deck SDOF event needs the state");
    const double u = y[m.bodies[d.body].q_offset];
    HystereticState& s = modes.hy_state[k];
    const HystereticBranch before = s.branch;
    static const HystereticEvent kEvent[3] = {HystereticEvent::Upper, HystereticEvent::Lower, HystereticEvent::Reversal};
    // Each root ends the branch one way only: the upper end rising, the others falling.
    if (direction == (which == 0 ? 1 : -1)) s = next_hysteretic_state(d.law, s, kEvent[which], u);
    ev.element = d.name;
    ev.what = std::string(which == 2 ? "velocity reverses" : which == 0 ? "displacement rises to the branch end"
                                                                         : "displacement falls to the branch end") +
              " at u = " + std::to_string(u) + " m: " + branch_name(before) + " -> " + branch_name(s.branch);
    return ev;
  }
  // Multilinear spring: crossing point i upwards enters segment i, downwards segment i-1.
  for (size_t k = 0; k < m.multilinear_springs.size(); ++k) {
    const MultilinearSpring& e = m.multilinear_springs[k];
    const int r0 = m.ml_root_offset[k];
    const int n_r = m.locate_spring_breakpoints ? static_cast<int>(e.stroke_m.size()) - 2 : 0;
    if (root < r0 || root >= r0 + n_r) continue;
    const int point = root - r0 + 1;
    const int before = modes.ml_segment[k];
    modes.ml_segment[k] = direction > 0 ? point : point - 1;
    ev.element = e.name;
    ev.what = "stroke " + std::string(direction > 0 ? "rises" : "falls") + " through " +
              std::to_string(e.stroke_m[point]) + " m: segment " + std::to_string(before) +
              " -> " + std::to_string(modes.ml_segment[k]);
    return ev;
  }
  // Windowed damper: root 0 is the lower edge, root 1 the upper edge.
  for (size_t k = 0; k < m.windowed_dampers.size(); ++k) {
    const int r0 = m.wd_root_offset[k];
    if (root < r0 || root > r0 + 1) continue;
    const bool lower = root == r0;
    const bool active = lower ? direction > 0 : direction < 0;
    modes.wd_active[k] = active ? 1 : 0;
    ev.element = m.windowed_dampers[k].name;
    ev.what = std::string("stroke leaves/enters ") + (lower ? "lower" : "upper") +
              " window edge: damping " + (active ? "on" : "off");
    return ev;
  }
  // Coupler buffers: roots of buffer 1, then of buffer 2.
  for (size_t k = 0; k < m.couplers.size(); ++k) {
    const Coupler& c = m.couplers[k];
    const int n1 = static_cast<int>(c.buffer_1.stroke_m.size()) - 2;
    const int n2 = static_cast<int>(c.buffer_2.stroke_m.size()) - 2;
    const int r0 = m.cp_root_offset[k];
    if (root < r0 || root >= r0 + n1 + n2) continue;
    const int side = root - r0 < n1 ? 0 : 1;
    const int point = (side == 0 ? root - r0 : root - r0 - n1) + 1;
    int& seg = modes.cp_segment[2 * k + side];
    const int before = seg;
    seg = direction > 0 ? point : point - 1;
    ev.element = c.name + (side == 0 ? ".buffer_1" : ".buffer_2");
    ev.what = "stroke " + std::string(direction > 0 ? "rises" : "falls") + " through breakpoint " +
              std::to_string(point) + ": segment " + std::to_string(before) + " -> " + std::to_string(seg);
    return ev;
  }
  // Breakable spring-dampers: a falling margin breaks the spring for good.
  for (size_t k = 0; k < m.spring_dampers.size(); ++k) {
    const SpringDamper& e = m.spring_dampers[k];
    if (m.sd_root_offset[k] < 0 || root < m.sd_root_offset[k] || root > m.sd_root_offset[k] + (has_bearing(e) ? 1 : 0)) continue;
    ev.element = e.name;
    if (root == m.sd_root_offset[k] + 1) {  // the bearing: lifts off (N falls through 0) or lands
      if (k < modes.sd_broken.size() && modes.sd_broken[k] != 0) modes.sd_broken[k] = direction < 0 ? 2 : 1;
      ev.what = direction < 0 ? "bearing lifts off its pad" : "bearing lands on its pad";
      return ev;
    }
    if (direction < 0 && k < modes.sd_broken.size()) modes.sd_broken[k] = 1;
    auto limit = [&](int i) { return e.strength_N[i] > 0 ? std::to_string(e.strength_N[i]) + " N" : std::string("none"); };
    ev.what = std::string(direction < 0 ? "breaks" : "strength margin rises") + ": force reaches its strength (|x| " +
              limit(0) + ", |y| " + limit(1) + ", tension z " + limit(2) + ")" +
              (e.broken == SpringDamper::Broken::Bearing ? "; bears in compression with friction from now on" : "");
    return ev;
  }
  // Derailment monitors: outward crossings are derailment criteria, inward ones are logged.
  if (root >= m.dm_root_offset && root < m.dm_root_offset + 3 * static_cast<int>(m.derailment_monitors.size())) {
    const DerailmentMonitor& d = m.derailment_monitors[(root - m.dm_root_offset) / 3];
    const int which = (root - m.dm_root_offset) % 3;
    const bool outward = which == 0 ? direction < 0 : which == 1 ? direction > 0 : direction < 0;
    ev.element = d.name;
    const std::string mm = std::to_string(static_cast<int>(std::lround(1000 * (which == 2 ? d.drop_limit_m : d.lateral_limit_m))));
    const std::string crit = which == 2 ? "wheel_drop_" + mm + "mm" : "lateral_" + mm + "mm";
    ev.what = std::string(outward ? "reaches " : "returns inside ") + crit;
    if (outward) ev.criterion = crit;
    return ev;
  }
  // Structure envelopes: a body's CG crossing a bound outwards ends the run.
  int r = m.se_root_offset;
  for (const StructureEnvelope& e : m.structure_envelopes)
    for (int b : e.bodies) {
      if (root >= r && root < r + 3) {
        static const char* kBound[3] = {"y_min", "y_max", "z_min"};
        static const char* kWhere[3] = {"beyond the structure's edge (-Y)", "beyond the structure's edge (+Y)",
                                        "below the deck"};
        const int which = root - r;
        const double bound = which == 0 ? e.y_min_m : which == 1 ? e.y_max_m : e.z_min_m;
        ev.element = m.bodies[b].name;
        ev.what = std::string("left_structure: CG ") + kWhere[which] + ", " + kBound[which] + " = " +
                  std::to_string(bound) + " m of " + m.bodies[e.section_body].name;
        ev.left_structure = direction < 0;
        return ev;
      }
      r += 3;
    }
  ev.element = "?";
  ev.what = "unknown root " + std::to_string(root);
  return ev;
}

}  // namespace quakerail::model
