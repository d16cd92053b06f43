// One study run: execution, verdict under the criteria, and its runs.jsonl line.
#include "quakerail/study/run_record.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <memory>

#include "quakerail/io/case_file.hpp"
#include "quakerail/io/run_output.hpp"

namespace quakerail::study {

std::string run_key(const std::string& case_name, const std::vector<std::string>& overrides, bool stop_at_derailment) {
  std::string k = case_name;
  for (const auto& o : overrides) k += '\x1f' + o;
  return k + (stop_at_derailment ? "\x1fstop" : "\x1frun-on");
}

std::string run_key(const RunRecord& r) { return run_key(r.case_name, r.overrides, r.stop_at_derailment); }

Verdict judge(const RunRecord& r, const Criteria& c) {
  // The earliest counted derailment, over the criteria names and the event elements.
  Verdict v;
  bool found = false;
  auto take = [&](const solve::Derailment& d) {
    if (!found || d.t_s < v.derailment.t_s) v.derailment = d;
    found = true;
  };
  for (const auto& d : r.derailments)
    if (c.any || std::find(c.names.begin(), c.names.end(), d.criterion) != c.names.end()) take(d);
  for (const auto& e : r.first_events)
    if (std::find(c.event_elements.begin(), c.event_elements.end(), e.element) != c.event_elements.end())
      take({e.t_s, e.element, "event:" + e.element});
  v.outcome = found ? Outcome::Derailed : r.ok ? Outcome::Safe : Outcome::Unknown;
  return v;
}

static const char* outcome_name(Outcome o) {
  return o == Outcome::Derailed ? "derailed" : o == Outcome::Safe ? "safe" : "unknown";
}

std::string to_json_line(const RunRecord& r, const Verdict& verdict) {
  using json = nlohmann::ordered_json;  // keys in the order written: inputs first
  json j;
  // Inputs.
  j["case"] = r.case_name;
  j["frequency_hz"] = r.frequency_hz;
  j["amplitude_mm"] = r.amplitude_mm;
  if (!r.im.empty()) {
    j["im"] = r.im;
    j["im_level"] = r.im_level;
    j["scale"] = r.scale;
  }
  j["overrides"] = r.overrides;
  j["stop_at_derailment"] = r.stop_at_derailment;
  // Outcome under the criteria of the sweep that wrote the line (replays re-judge the raw facts).
  j["status"] = r.ok ? "ok" : "failed";
  j["failure"] = r.failure;
  j["outcome"] = outcome_name(verdict.outcome);
  const bool d = verdict.outcome == Outcome::Derailed;
  j["criterion"] = d ? json(verdict.derailment.criterion) : json(nullptr);
  j["wheel"] = d ? json(verdict.derailment.wheel) : json(nullptr);
  j["t_derail_s"] = d ? json(verdict.derailment.t_s) : json(nullptr);
  // Raw facts.
  j["t_end_s"] = r.t_end_s;
  j["t_reached_s"] = r.t_reached_s;
  json all = json::array();
  for (const auto& x : r.derailments) all.push_back({{"t_s", x.t_s}, {"wheel", x.wheel}, {"criterion", x.criterion}});
  j["derailments"] = all;
  json ev = json::array();
  for (const auto& e : r.first_events) ev.push_back({{"element", e.element}, {"t_s", e.t_s}});
  j["first_events"] = ev;
  // Cost.
  const auto& s = r.stats;
  j["wall_time_s"] = r.wall_time_s;
  j["solver"] = io::solver_stats_json(s);
  j["solver"]["simulated_time_s"] = s.simulated_time_s;
  j["solver"]["solver_wall_time_s"] = s.wall_time_s;
  return j.dump();
}

bool from_json_line(const std::string& line, RunRecord* out) {
  using nlohmann::json;
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  try {
    RunRecord r;
    r.case_name = j.at("case").get<std::string>();
    r.frequency_hz = j.at("frequency_hz").get<double>();
    r.amplitude_mm = j.at("amplitude_mm").get<double>();
    r.im = j.value("im", "");
    r.im_level = j.value("im_level", 0.0);
    r.scale = j.value("scale", 0.0);
    r.overrides = j.at("overrides").get<std::vector<std::string>>();
    r.stop_at_derailment = j.at("stop_at_derailment").get<bool>();
    r.ok = j.at("status").get<std::string>() == "ok";
    r.failure = j.value("failure", "");
    r.t_end_s = j.value("t_end_s", 0.0);
    r.t_reached_s = j.value("t_reached_s", 0.0);
    for (const auto& d : j.at("derailments"))
      r.derailments.push_back({d.at("t_s").get<double>(), d.at("wheel").get<std::string>(), d.at("criterion").get<std::string>()});
    for (const auto& e : j.at("first_events"))
      r.first_events.push_back({e.at("element").get<std::string>(), e.at("t_s").get<double>()});
    r.wall_time_s = j.value("wall_time_s", 0.0);
    if (j.contains("solver")) {
      const json& s = j["solver"];
      r.stats.steps = s.value("steps", 0L);
      r.stats.failed_steps = s.value("failed_steps", 0L);
      r.stats.convergence_failures = s.value("convergence_failures", 0L);
      r.stats.rhs_explicit = s.value("rhs_explicit_evals", 0L);
      r.stats.rhs_implicit = s.value("rhs_implicit_evals", 0L);
      r.stats.jacobian_evals = s.value("jacobian_evals", 0L);
      r.stats.linear_setups = s.value("linear_setups", 0L);
      r.stats.nonlinear_iters = s.value("nonlinear_iters", 0L);
      r.stats.roots = s.value("roots", 0L);
      r.stats.restarts = s.value("restarts", 0L);
      r.stats.simulated_time_s = s.value("simulated_time_s", 0.0);
      r.stats.wall_time_s = s.value("solver_wall_time_s", 0.0);
    }
    *out = std::move(r);
    return true;
  } catch (const json::exception&) {
    return false;
  }
}

RunRecord execute_run(const Study& s, const std::string& case_name, double frequency_hz, double amplitude_mm,
                      const std::vector<std::string>& overrides, const std::string& timeseries_dir) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunRecord rec;
  rec.case_name = case_name;
  rec.frequency_hz = frequency_hz;
  rec.amplitude_mm = amplitude_mm;
  rec.overrides = overrides;
  rec.stop_at_derailment = effective_stop_at_derailment(s);
  try {
    // Case with this run's overrides; the derailment stop goes to the run options directly.
    io::Case c = io::load_case(s.base_case, overrides);
    c.run.stop_at_derailment = rec.stop_at_derailment;
    rec.t_end_s = c.run.t_end_s;

    // Initial state: settled under gravity if the case asks for it.
    std::vector<double> y0 = model::reference_state(c.model);
    solve::EquilibriumResult eq;
    if (c.start_from_equilibrium) eq = solve::solve_static_equilibrium(c.model, c.run.t_start_s, y0);

    // Time integration, with outputs only when asked for.
    std::unique_ptr<io::TimeseriesWriter> writer;
    if (!timeseries_dir.empty()) {
      std::filesystem::create_directories(timeseries_dir);
      writer = std::make_unique<io::TimeseriesWriter>(c, timeseries_dir);
    }
    solve::RunResult r;
    if (c.start_from_equilibrium && !eq.converged) {
      r.ok = false;
      r.failure = "static equilibrium: " + eq.message;
    } else {
      r = solve::simulate(c.model, c.solver, c.run, y0, writer.get());
    }
    if (writer) {
      writer->flush();
      io::write_json(timeseries_dir + "/summary.json",
                     io::run_summary(c, r, solve::scheme_name(c.solver.scheme), c.start_from_equilibrium ? &eq : nullptr));
    }

    // Raw facts for the record.
    rec.ok = r.ok;
    rec.failure = r.failure;
    rec.t_reached_s = r.t_reached_s;
    rec.derailments = r.derailments;
    for (const auto& e : r.events)
      if (std::none_of(rec.first_events.begin(), rec.first_events.end(), [&](const FirstEvent& f) { return f.element == e.element; }))
        rec.first_events.push_back({e.element, e.t_s});
    rec.stats = r.stats;
  } catch (const InputError& e) {
    rec.ok = false;
    rec.failure = std::string("input: ") + e.what();
  } catch (const std::exception& e) {
    rec.ok = false;
    rec.failure = std::string("error: ") + e.what();
  }
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return rec;
}

}  // namespace quakerail::study
