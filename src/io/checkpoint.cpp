// Checkpoint files: the resume point and the writer's progress as JSON.
#include "quakerail/io/checkpoint.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "quakerail/common/error.hpp"

namespace quakerail::io {

namespace fs = std::filesystem;

namespace {

nlohmann::json stats_json(const solve::SolverStats& s) {
  return {{"steps", s.steps}, {"failed_steps", s.failed_steps},
          {"convergence_failures", s.convergence_failures}, {"rhs_explicit", s.rhs_explicit},
          {"rhs_implicit", s.rhs_implicit}, {"jacobian_evals", s.jacobian_evals},
          {"partial_jacobian_evals", s.partial_jacobian_evals}, {"jacobian_blocks_refreshed", s.jacobian_blocks_refreshed},
          {"linear_setups", s.linear_setups},
          {"nonlinear_iters", s.nonlinear_iters}, {"restarts", s.restarts}, {"stable_step_s", s.stable_step_s},
          {"stable_step_min_s", s.stable_step_min_s}, {"stable_step_estimates", s.stable_step_estimates}};
}

solve::SolverStats stats_from(const nlohmann::json& j) {
  solve::SolverStats s;
  s.steps = j.at("steps");
  s.failed_steps = j.at("failed_steps");
  s.convergence_failures = j.value("convergence_failures", 0L);  // checkpoints before this counter
  s.rhs_explicit = j.at("rhs_explicit");
  s.rhs_implicit = j.at("rhs_implicit");
  s.jacobian_evals = j.at("jacobian_evals");
  s.partial_jacobian_evals = j.value("partial_jacobian_evals", 0L);  // checkpoints before these counters
  s.jacobian_blocks_refreshed = j.value("jacobian_blocks_refreshed", 0L);
  s.linear_setups = j.at("linear_setups");
  s.nonlinear_iters = j.at("nonlinear_iters");
  s.restarts = j.at("restarts");
  s.stable_step_s = j.at("stable_step_s");
  s.stable_step_min_s = j.at("stable_step_min_s");
  s.stable_step_estimates = j.at("stable_step_estimates");
  return s;
}

}  // namespace

std::string checkpoint_path(const std::string& out_dir, long k) {
  char name[40];
  std::snprintf(name, sizeof name, "checkpoint_%08ld.json", k);
  return (fs::path(out_dir) / "checkpoints" / name).string();
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const solve::ResumePoint& p = c.point;
  nlohmann::json j;
  j["t_s"] = p.t_s;
  j["next_output"] = p.next_output;
  j["checkpoint_every_s"] = c.checkpoint_every_s;
  j["y"] = p.y;
  j["modes"] = {{"ml_segment", p.modes.ml_segment}, {"wd_active", p.modes.wd_active}, {"cp_segment", p.modes.cp_segment},
                {"sd_broken", p.modes.sd_broken}, {"root_mask_dir", p.modes.root_mask_dir}, {"motion_phase_t_s", p.modes.motion_phase_t_s}};
  nlohmann::json hy = nlohmann::json::array();
  for (const model::HystereticState& h : p.modes.hy_state)
    hy.push_back({static_cast<int>(h.branch), h.offset_m, h.reload_origin_m, h.return_m, static_cast<int>(h.return_branch),
                  h.peak_pos_m, h.peak_neg_m, h.return_sign});
  j["modes"]["hy_state"] = hy;
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : p.events)
    ev.push_back({{"t_s", e.t_s}, {"element", e.element}, {"what", e.what}, {"criterion", e.criterion},
                  {"left_structure", e.left_structure}});
  j["events"] = ev;
  nlohmann::json de = nlohmann::json::array();
  for (const auto& d : p.derailments) de.push_back({{"t_s", d.t_s}, {"wheel", d.wheel}, {"criterion", d.criterion}});
  j["derailments"] = de;
  j["stats"] = stats_json(p.stats);
  const WriterState& w = c.writer;
  j["writer"] = {{"rows", w.rows}, {"csv_bytes", w.csv_bytes}, {"parts_bytes", w.parts_bytes},
                 {"pc_first_s", w.pc_first_s}, {"pc_last_s", w.pc_last_s}, {"pc_peak_N", w.pc_peak_N},
                 {"deck_peaks", w.deck_peaks}};
  fs::create_directories(fs::path(path).parent_path());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump() << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

Checkpoint read_checkpoint(const std::string& path, const model::Model& m) {
  auto bad = [&](const std::string& why) {
    InputIssue issue;
    issue.where.file = path;
    issue.message = why;
    return InputError(std::move(issue));
  };
  std::ifstream in(path);
  if (!in) throw bad("cannot read the checkpoint");
  Checkpoint c;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    solve::ResumePoint& p = c.point;
    p.t_s = j.at("t_s");
    p.next_output = j.at("next_output");
    c.checkpoint_every_s = j.at("checkpoint_every_s");
    p.y = j.at("y").get<std::vector<double>>();
    const auto& mo = j.at("modes");
    p.modes.ml_segment = mo.at("ml_segment").get<std::vector<int>>();
    p.modes.wd_active = mo.at("wd_active").get<std::vector<char>>();
    p.modes.cp_segment = mo.at("cp_segment").get<std::vector<int>>();
    p.modes.sd_broken = mo.at("sd_broken").get<std::vector<char>>();
    p.modes.root_mask_dir = mo.at("root_mask_dir").get<std::vector<int>>();
    p.modes.motion_phase_t_s = mo.at("motion_phase_t_s");
    if (mo.contains("hy_state"))
      for (const auto& h : mo.at("hy_state"))
        p.modes.hy_state.push_back({static_cast<model::HystereticBranch>(h.at(0).get<int>()), h.at(1), h.at(2), h.at(3),
                                    static_cast<model::HystereticBranch>(h.at(4).get<int>()), h.at(7).get<int>(), h.at(5), h.at(6)});
    for (const auto& e : j.at("events"))
      p.events.push_back({e.at("t_s"), e.at("element"), e.at("what"), e.at("criterion"), e.at("left_structure")});
    for (const auto& d : j.at("derailments")) p.derailments.push_back({d.at("t_s"), d.at("wheel"), d.at("criterion")});
    p.stats = stats_from(j.at("stats"));
    const auto& w = j.at("writer");
    c.writer.rows = w.at("rows");
    c.writer.csv_bytes = w.at("csv_bytes");
    c.writer.parts_bytes = w.at("parts_bytes");
    c.writer.pc_first_s = w.at("pc_first_s").get<std::vector<double>>();
    c.writer.pc_last_s = w.at("pc_last_s").get<std::vector<double>>();
    c.writer.pc_peak_N = w.at("pc_peak_N").get<std::vector<double>>();
    c.writer.deck_peaks = w.value("deck_peaks", std::vector<double>{});
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("not a quakerail checkpoint: ") + e.what());
  }
  const solve::ResumePoint& p = c.point;
  if (static_cast<int>(p.y.size()) != m.n_state() || p.modes.ml_segment.size() != m.multilinear_springs.size() ||
      p.modes.wd_active.size() != m.windowed_dampers.size() || p.modes.cp_segment.size() != 2 * m.couplers.size() ||
      p.modes.sd_broken.size() != m.spring_dampers.size() || static_cast<int>(p.modes.root_mask_dir.size()) != m.n_roots ||
      p.modes.hy_state.size() != m.deck_sdofs.size())
    throw bad("the checkpoint belongs to another model (" + std::to_string(p.y.size()) + " states and " +
              std::to_string(p.modes.root_mask_dir.size()) + " event roots; the case has " + std::to_string(m.n_state()) +
              " and " + std::to_string(m.n_roots) + ", e.g. after a change of solver.locate_spring_breakpoints)");
  return c;
}

std::string latest_checkpoint(const std::string& out_dir) {
  const fs::path dir = fs::path(out_dir) / "checkpoints";
  std::error_code ec;
  std::string best;
  if (!fs::is_directory(dir, ec)) return best;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("checkpoint_", 0) == 0 && e.path().extension() == ".json" && e.path().string() > best) best = e.path().string();
  }
  return best;
}

}  // namespace quakerail::io
