// timeseries.csv / timeseries.h5 and summary.json.
#include "quakerail/io/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace quakerail::io {

namespace {
constexpr size_t kDeckPeaks = 5;  // |u|, |du|, |a|, |R|, |u|/u_y
}  // namespace

TimeseriesWriter::TimeseriesWriter(const Case& c, const std::string& dir_path)
    : model_(c.model),
      eval_(c.model, c.sites, select_channels(all_channels(c.model, c.sites), c.outputs.groups)),
      csv_(c.outputs.csv) {
  const model::Model& m = c.model;
  if (csv_) {
    out_.open(dir_path + "/timeseries.csv");
    if (!out_) throw std::runtime_error("cannot write " + dir_path + "/timeseries.csv");
    out_ << "t_s";
    for (const auto& ch : eval_.channels()) out_ << ',' << ch.name;
    out_ << '\n';
  }
  if (c.outputs.hdf5) h5_ = std::make_unique<Hdf5Series>(dir_path + "/timeseries.h5", eval_.channels(), c.name);
  deck_peaks_.assign(kDeckPeaks * m.deck_sdofs.size(), 0.0);
  if (!m.part_contacts.empty()) {
    const std::string dir = dir_path + "/";
    parts_out_.open(dir + "part_contacts.csv");
    if (!parts_out_) throw std::runtime_error("cannot write " + dir + "part_contacts.csv");
    parts_out_ << "t_s,pair,normal_N,friction_N,points,penetration_mm,x_m,y_m,z_m\n";
    pc_first_s_.assign(m.part_contacts.size(), -1.0);
    pc_last_s_.assign(m.part_contacts.size(), -1.0);
    pc_peak_N_.assign(m.part_contacts.size(), 0.0);
  }
}

nlohmann::json TimeseriesWriter::deck_summary() const {
  nlohmann::json out = nlohmann::json::array();
  for (size_t k = 0; k < model_.deck_sdofs.size(); ++k) {
    const model::DeckSdof& d = model_.deck_sdofs[k];
    const double* p = deck_peaks_.data() + kDeckPeaks * k;
    static const char* kLaw[] = {"linear", "bilinear", "clough"};
    out.push_back({{"deck", d.name}, {"law", kLaw[static_cast<int>(d.law.kind)]},
                   {"stiffness_N_per_m", d.law.stiffness_N_per_m}, {"yield_displacement_m", d.law.yield_displacement_m()},
                   {"max_abs_u_m", p[0]}, {"max_abs_du_mps", p[1]}, {"max_abs_acceleration_mps2", p[2]},
                   {"max_abs_restoring_force_N", p[3]}, {"ductility_demand", p[4]}, {"interaction", d.interaction}});
  }
  return out;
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
  // Channel values at this instant (one RHS evaluation in the evaluator's own workspace).
  eval_.evaluate(t, y, modes);
  if (csv_) {
    // fmt's "{:.10g}" is printf's %.10g (what the stream's precision 10 gave), 5x faster; the
    // format is compiled once, not parsed per value.
    line_.clear();
    auto it = std::back_inserter(line_);
    fmt::format_to(it, FMT_COMPILE("{:.10g}"), t);
    for (double v : eval_.values()) fmt::format_to(it, FMT_COMPILE(",{:.10g}"), v);
    line_ += '\n';
    out_ << line_;
  }
  if (h5_) h5_->append(t, eval_.values());
  for (size_t k = 0; k < model_.deck_sdofs.size(); ++k) {
    const model::DeckResponse r = model::deck_response(model_, modes, static_cast<int>(k), t, y, eval_.rates().data());
    const double v[kDeckPeaks] = {r.u_m, r.du_mps, r.ground_acc_mps2 + r.ddu_mps2, r.restoring_force_N, r.ductility};
    for (size_t i = 0; i < kDeckPeaks; ++i) deck_peaks_[kDeckPeaks * k + i] = std::max(deck_peaks_[kDeckPeaks * k + i], std::abs(v[i]));
  }
  for (size_t k = 0; k < eval_.workspace().pc_result.size(); ++k) {
    const contact::PartPairResult& r = eval_.workspace().pc_result[k];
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

TimeseriesWriter::TimeseriesWriter(const Case& c, const std::string& dir_path, const WriterState& resume)
    : model_(c.model),
      eval_(c.model, c.sites, select_channels(all_channels(c.model, c.sites), c.outputs.groups)),
      csv_(true),
      rows_(resume.rows) {
  if (c.outputs.hdf5 || !c.outputs.csv)
    throw std::runtime_error("resuming a run needs outputs.format: csv (HDF5 outputs are not resumed)");
  deck_peaks_ = resume.deck_peaks;
  if (deck_peaks_.size() != kDeckPeaks * c.model.deck_sdofs.size()) deck_peaks_.assign(kDeckPeaks * c.model.deck_sdofs.size(), 0.0);
  const std::string csv = dir_path + "/timeseries.csv", parts = dir_path + "/part_contacts.csv";
  std::filesystem::resize_file(csv, resume.csv_bytes);
  out_.open(csv, std::ios::app);
  if (!out_) throw std::runtime_error("cannot append to " + csv);
  if (!c.model.part_contacts.empty()) {
    std::filesystem::resize_file(parts, resume.parts_bytes);
    parts_out_.open(parts, std::ios::app);
    if (!parts_out_) throw std::runtime_error("cannot append to " + parts);
    pc_first_s_ = resume.pc_first_s;
    pc_last_s_ = resume.pc_last_s;
    pc_peak_N_ = resume.pc_peak_N;
    if (pc_first_s_.size() != c.model.part_contacts.size()) throw std::runtime_error("checkpoint: part-contact count differs");
  }
}

void TimeseriesWriter::checkpoint(const solve::ResumePoint&) {
  flush();
  eval_.reset();
}

WriterState TimeseriesWriter::state() {
  flush();
  WriterState s;
  s.rows = rows_;
  s.csv_bytes = csv_ ? static_cast<std::uintmax_t>(out_.tellp()) : 0;
  s.parts_bytes = parts_out_.is_open() ? static_cast<std::uintmax_t>(parts_out_.tellp()) : 0;
  s.pc_first_s = pc_first_s_;
  s.pc_last_s = pc_last_s_;
  s.pc_peak_N = pc_peak_N_;
  s.deck_peaks = deck_peaks_;
  return s;
}

TimeseriesWriter::~TimeseriesWriter() = default;

void TimeseriesWriter::flush() {
  if (csv_) out_.flush();
  if (parts_out_.is_open()) parts_out_.flush();
  if (h5_) h5_->flush();
}

nlohmann::json solver_stats_json(const solve::SolverStats& s) {
  return {{"steps", s.steps},
          {"failed_steps", s.failed_steps},
          {"convergence_failures", s.convergence_failures},
          {"rhs_explicit_evals", s.rhs_explicit},
          {"rhs_implicit_evals", s.rhs_implicit},
          {"jacobian_evals", s.jacobian_evals},
          {"partial_jacobian_evals", s.partial_jacobian_evals},
          {"jacobian_blocks_refreshed", s.jacobian_blocks_refreshed},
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
  if (eq) j["equilibrium"] = {{"converged", eq->converged}, {"iterations", eq->iterations}, {"jacobians", eq->jacobians}, {"residual_N", eq->residual_N}};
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
