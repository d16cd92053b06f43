// timeseries.csv and summary.json.
#include "quakerail/io/run_output.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

namespace quakerail::io {

std::vector<Channel> default_channels(const model::Model& m) {
  using S = Channel::Source;
  std::vector<Channel> ch;
  static const char* free_q[] = {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"};
  static const char* ws_q[] = {"x_m", "y_m", "z_m", "roll_rad", "yaw_rad"};
  static const char* axes[] = {"x", "y", "z"};
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    const auto& b = m.bodies[i];
    const int bi = static_cast<int>(i);
    if (b.kind == model::BodyKind::Prescribed) {
      if (b.motion >= 0)
        for (int k = 0; k < 3; ++k) ch.push_back({b.name + ".d" + axes[k] + "_m", S::PrescribedDisp, bi, k});
      continue;
    }
    for (int k = 0; k < b.ndof; ++k)
      ch.push_back({b.name + "." + (b.ndof == 6 ? free_q[k] : ws_q[k]), S::BodyQ, bi, k});
  }
  for (size_t i = 0; i < m.spring_dampers.size(); ++i) {
    const int ei = static_cast<int>(i);
    for (int k = 0; k < 3; ++k) ch.push_back({m.spring_dampers[i].name + ".f" + axes[k] + "_N", S::SpringForce, ei, k});
    for (int k = 0; k < 3; ++k) ch.push_back({m.spring_dampers[i].name + ".d" + axes[k] + "_m", S::SpringStroke, ei, k});
  }
  for (size_t i = 0; i < m.multilinear_springs.size(); ++i) {
    ch.push_back({m.multilinear_springs[i].name + ".force_N", S::MlForce, static_cast<int>(i), 0});
    ch.push_back({m.multilinear_springs[i].name + ".stroke_m", S::MlStroke, static_cast<int>(i), 0});
  }
  for (size_t i = 0; i < m.windowed_dampers.size(); ++i) {
    ch.push_back({m.windowed_dampers[i].name + ".force_N", S::WdForce, static_cast<int>(i), 0});
    ch.push_back({m.windowed_dampers[i].name + ".stroke_m", S::WdStroke, static_cast<int>(i), 0});
    ch.push_back({m.windowed_dampers[i].name + ".active", S::WdActive, static_cast<int>(i), 0});
  }
  for (size_t i = 0; i < m.couplers.size(); ++i) {
    const std::string& n = m.couplers[i].name;
    const int ci = static_cast<int>(i);
    for (int k = 0; k < 3; ++k) ch.push_back({n + ".buffer_1.f" + axes[k] + "_N", S::CouplerForce1, ci, k});
    for (int k = 0; k < 3; ++k) ch.push_back({n + ".buffer_2.f" + axes[k] + "_N", S::CouplerForce2, ci, k});
    ch.push_back({n + ".bar_force_N", S::CouplerBar, ci, 0});
    ch.push_back({n + ".buffer_1.stroke_m", S::CouplerStroke, ci, 0});
    ch.push_back({n + ".buffer_2.stroke_m", S::CouplerStroke, ci, 1});
  }
  for (size_t i = 0; i < m.wheel_contacts.size(); ++i) {
    const std::string& n = m.wheel_contacts[i].name;
    const int wi = static_cast<int>(i);
    ch.push_back({n + ".rail_normal_N", S::WheelRailNormal, wi, 0});
    ch.push_back({n + ".rail_lateral_N", S::WheelRailLateral, wi, 0});
    ch.push_back({n + ".flange_contact", S::WheelFlange, wi, 0});
    ch.push_back({n + ".slab_normal_N", S::WheelSlabNormal, wi, 0});
  }
  for (size_t i = 0; i < m.derailment_monitors.size(); ++i) {
    ch.push_back({m.derailment_monitors[i].name + ".dy_rel_m", S::WheelRailDy, static_cast<int>(i), 0});
    ch.push_back({m.derailment_monitors[i].name + ".dz_rel_m", S::WheelRailDz, static_cast<int>(i), 0});
  }
  return ch;
}

// Contact outputs of wheel contact k: sum of zone normal forces per target kind, the lateral
// (track Y) force of the rail targets on the wheel, and whether a zone is in flange contact.
static double wheel_output(const model::Model& m, const model::Workspace& ws, int k, Channel::Source what) {
  using S = Channel::Source;
  const auto& c = m.wheel_contacts[k];
  const auto& res = ws.wc_result[k];
  double v = 0;
  for (size_t z = 0; z < c.contact->zones.size(); ++z) {
    const auto kind = c.contact->targets[c.contact->zones[z].target]->kind;
    const bool rail = kind == contact::TargetKind::Rail;
    if (what == S::WheelRailNormal && rail) v += res.zone[z].normal_force;
    if (what == S::WheelSlabNormal && kind == contact::TargetKind::Slab) v += res.zone[z].normal_force;
    if (what == S::WheelFlange && rail && res.zone[z].flange_contact) v = 1;
  }
  if (what == S::WheelRailLateral)
    for (size_t t = 0; t < c.targets.size(); ++t)
      if (c.contact->targets[t]->kind == contact::TargetKind::Rail)
        v += (ws.R_WB[c.targets[t].body] * c.targets[t].R_B * res.wrench[t].force).y();
  return v;
}

TimeseriesWriter::TimeseriesWriter(const model::Model& m, const std::string& path)
    : model_(m), channels_(default_channels(m)), ws_(m), ydot_(m.n_state()), out_(path) {
  if (!out_) throw std::runtime_error("cannot write " + path);
  out_ << "t_s";
  for (const auto& c : channels_) out_ << ',' << c.name;
  out_ << '\n';
  if (!m.part_contacts.empty()) {
    const std::string dir = path.substr(0, path.find_last_of('/') + 1);
    parts_out_.open(dir + "part_contacts.csv");
    if (!parts_out_) throw std::runtime_error("cannot write " + dir + "part_contacts.csv");
    parts_out_ << "t_s,pair,normal_N,friction_N,points,penetration_mm,x_m,y_m,z_m\n";
    pc_first_s_.assign(m.part_contacts.size(), -1.0);
    pc_last_s_.assign(m.part_contacts.size(), -1.0);
    pc_peak_N_.assign(m.part_contacts.size(), 0.0);
  }
}

nlohmann::json TimeseriesWriter::part_contact_summary() const {
  std::vector<size_t> order;
  for (size_t k = 0; k < pc_first_s_.size(); ++k)
    if (pc_first_s_[k] >= 0) order.push_back(k);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return pc_first_s_[a] < pc_first_s_[b]; });
  nlohmann::json out = nlohmann::json::array();
  for (size_t k : order) {
    const std::string& name = model_.part_contacts[k].name;
    const size_t slash = name.find('/');
    out.push_back({{"vehicle_part", name.substr(0, slash)}, {"track_part", name.substr(slash + 1)},
                   {"first_contact_s", pc_first_s_[k]}, {"last_contact_s", pc_last_s_[k]},
                   {"max_normal_force_N", pc_peak_N_[k]}});
  }
  return out;
}

void TimeseriesWriter::sample(double t, const double* y, const model::Modes& modes) {
  using S = Channel::Source;
  // Element outputs at this instant: one RHS evaluation in the writer's own workspace.
  model::rhs(model_, modes, model::Part::All, t, y, ydot_.data(), ws_);
  // fmt's "{:.10g}" is printf's %.10g (what the stream's precision 10 gave), 5x faster.
  line_.clear();
  auto it = std::back_inserter(line_);
  fmt::format_to(it, "{:.10g}", t);
  for (const auto& c : channels_) {
    double v = 0;
    switch (c.source) {
      case S::BodyQ: v = y[model_.bodies[c.index].q_offset + c.component]; break;
      case S::PrescribedDisp: v = ws_.p_W[c.index][c.component] - model_.bodies[c.index].position0_W[c.component]; break;
      case S::SpringForce: v = ws_.sd_force_F[c.index][c.component]; break;
      case S::SpringStroke: v = ws_.sd_stroke_F[c.index][c.component]; break;
      case S::MlForce: v = ws_.ml_force[c.index]; break;
      case S::MlStroke: v = ws_.ml_stroke[c.index]; break;
      case S::WdForce: v = ws_.wd_force[c.index]; break;
      case S::WdStroke: v = ws_.wd_stroke[c.index]; break;
      case S::WdActive: v = modes.wd_active[c.index]; break;
      case S::CouplerForce1: v = ws_.cp_state[c.index].force_1_B[c.component]; break;
      case S::CouplerForce2: v = ws_.cp_state[c.index].force_2_B[c.component]; break;
      case S::CouplerBar: v = ws_.cp_state[c.index].bar_force_N; break;
      case S::CouplerStroke: v = c.component == 0 ? ws_.cp_state[c.index].stroke_1_m : ws_.cp_state[c.index].stroke_2_m; break;
      case S::WheelRailDy: v = model::wheel_rail_displacement(model_.derailment_monitors[c.index], ws_).x(); break;
      case S::WheelRailDz: v = model::wheel_rail_displacement(model_.derailment_monitors[c.index], ws_).y(); break;
      case S::WheelRailNormal:
      case S::WheelRailLateral:
      case S::WheelFlange:
      case S::WheelSlabNormal: v = wheel_output(model_, ws_, c.index, c.source); break;
    }
    fmt::format_to(it, ",{:.10g}", v);
  }
  line_ += '\n';
  out_ << line_;
  for (size_t k = 0; k < ws_.pc_result.size(); ++k) {
    const contact::PartPairResult& r = ws_.pc_result[k];
    if (r.points_in_contact == 0) continue;
    if (pc_first_s_[k] < 0) pc_first_s_[k] = t;
    pc_last_s_[k] = t;
    pc_peak_N_[k] = std::max(pc_peak_N_[k], r.normal_force);
    parts_out_ << fmt::format("{:.10g},{},{:.6g},{:.6g},{},{:.4g},{:.6g},{:.6g},{:.6g}\n", t, model_.part_contacts[k].name,
                              r.normal_force, r.friction_force.norm(), r.points_in_contact, 1e3 * r.penetration,
                              r.point.x(), r.point.y(), r.point.z());
  }
  if (++rows_ % 200 == 0) {
    out_.flush();
    parts_out_.flush();
  }
}

nlohmann::json solver_stats_json(const solve::SolverStats& s) {
  return {{"steps", s.steps},
          {"failed_steps", s.failed_steps},
          {"rhs_explicit_evals", s.rhs_explicit},
          {"rhs_implicit_evals", s.rhs_implicit},
          {"jacobian_evals", s.jacobian_evals},
          {"linear_setups", s.linear_setups},
          {"nonlinear_iters", s.nonlinear_iters},
          {"roots", s.roots},
          {"restarts", s.restarts}};
}

nlohmann::json run_summary(const Case& c, const solve::RunResult& r, const std::string& scheme,
                           const solve::EquilibriumResult* eq) {
  nlohmann::json j;
  j["case"] = c.name;
  j["case_file"] = c.file;
  j["status"] = !r.ok ? "failed" : r.interrupted ? "interrupted" : "ok";
  j["t_reached_s"] = r.t_reached_s;
  j["simulated_time_s"] = r.stats.simulated_time_s;
  j["end_time_s"] = c.run.t_end_s;
  j["wall_time_s"] = r.stats.wall_time_s;
  j["real_time_factor"] = r.stats.real_time_factor();
  j["solver"] = solver_stats_json(r.stats);
  j["solver"]["scheme"] = scheme;
  j["solver"]["rtol"] = c.solver.rtol;
  if (scheme == "cd") {
    j["solver"]["stable_step_s"] = r.stats.stable_step_s;
    j["solver"]["stable_step_min_s"] = r.stats.stable_step_min_s;
    j["solver"]["stable_step_estimates"] = r.stats.stable_step_estimates;
  }
  if (eq) j["equilibrium"] = {{"converged", eq->converged}, {"iterations", eq->iterations}, {"residual_N", eq->residual_N}};
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : r.events) events.push_back({{"t_s", e.t_s}, {"element", e.element}, {"what", e.what}});
  j["events"] = events;
  j["left_structure"] = nullptr;  // the body that left the modelled structure and ended the run
  for (const auto& e : r.events)
    if (e.left_structure) j["left_structure"] = {{"t_s", e.t_s}, {"body", e.element}, {"what", e.what}};
  j["derailed"] = r.derailed();
  if (r.derailed()) {
    const auto& d = r.derailments.front();
    j["derailment"] = {{"t_s", d.t_s}, {"wheel", d.wheel}, {"criterion", d.criterion}};
  } else {
    j["derailment"] = nullptr;
  }
  nlohmann::json all = nlohmann::json::array();
  for (const auto& d : r.derailments) all.push_back({{"t_s", d.t_s}, {"wheel", d.wheel}, {"criterion", d.criterion}});
  j["derailment_criteria"] = all;
  if (!r.ok) {
    j["failure"] = {{"t_s", r.t_reached_s}, {"cause", r.failure}};
    if (!r.failure_element.empty()) {
      j["failure"]["element"] = r.failure_element;
      j["failure"]["state"] = r.failure_state;
    }
  }
  return j;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << j.dump(2) << '\n';
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + path);
}

}  // namespace quakerail::io
