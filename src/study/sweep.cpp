// The sweep: tasks, replay from runs.jsonl, the local worker pool, limits.csv and limits.json.
#include "quakerail/study/sweep.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "quakerail/io/case_file.hpp"
#include "quakerail/io/run_output.hpp"
#include "sweep_internal.hpp"

namespace quakerail::study {

namespace detail {

namespace {
// Thrown by a replay oracle at the first amplitude without a record (ends the search early).
struct MissingRun {};
}  // namespace

TaskLimit search_task(const Study& s, const Task& t, const RunIndex& known, std::optional<double> guess_mm,
                      const Executor* execute, int* executed) {
  const ExcitationCase& c = s.cases[t.case_index];
  const double f = s.frequencies_hz[t.frequency_index];
  const bool stop = effective_stop_at_derailment(s);
  TaskLimit tl{c.name, f, {}, false};
  std::vector<Evaluation> seen;

  // Oracle: the recorded run if there is one, else a new run (or the end of a replay). In a
  // suite, `a` is the intensity level.
  auto oracle = [&](double a) {
    const auto overrides = s.suite ? suite_run_overrides(s, c, a) : run_overrides(s, c, f, a);
    Outcome o;
    if (auto it = known.find(run_key(c.name, overrides, stop)); it != known.end()) {
      o = judge(it->second, s.criteria).outcome;
    } else {
      if (!execute) throw MissingRun{};
      o = judge((*execute)(overrides, a), s.criteria).outcome;
      if (executed) ++*executed;
    }
    seen.push_back({a, o});
    return o;
  };
  SearchOptions opt = s.amplitude;
  opt.guess_mm = guess_mm;
  try {
    if (s.suite) {  // every level, no search
      for (double level : s.suite->levels) oracle(level);
      tl.result.evaluations = seen;
      tl.complete = true;
      return tl;
    }
    tl.result = search_limit(opt, oracle);
    tl.complete = true;
  } catch (const MissingRun&) {
    tl.result.evaluations = seen;
  }
  return tl;
}

std::optional<Task> guess_source(const Study& s, const Task& t) {
  if (s.guess_case < 0 || t.case_index == s.guess_case) return std::nullopt;
  return Task{s.guess_case, t.frequency_index};
}

Guess guess_for(const Study& s, const Task& t, const RunIndex& runs) {
  const auto source = guess_source(s, t);
  if (!source) return {};
  const TaskLimit l = search_task(s, *source, runs, std::nullopt, nullptr, nullptr);
  if (!l.complete) return {false, std::nullopt};
  switch (l.result.status) {
    case LimitResult::Status::Found: return {true, *l.result.limit_mm};
    case LimitResult::Status::DerailsAtFrom: return {true, s.amplitude.from_mm};
    case LimitResult::Status::NeverDerails: break;
  }
  return {true, s.amplitude.to_mm};
}

std::vector<Task> hand_out_order(const Study& s, std::vector<Task> pending) {
  std::stable_sort(pending.begin(), pending.end(), [&](const Task& a, const Task& b) {
    const bool ga = guess_source(s, a).has_value(), gb = guess_source(s, b).has_value();
    if (ga != gb) return gb;
    return ga && a.frequency_index < b.frequency_index;
  });
  return pending;
}

std::string no_guess_message(const Study& s, const std::vector<Task>& order, const std::vector<char>& started) {
  for (std::size_t i = 0; i < order.size(); ++i)
    if (!started[i])
      return "sweep: the guess of excitation case '" + s.cases[order[i].case_index].name + "' at " +
             format_number(s.frequencies_hz[order[i].frequency_index]) + " Hz cannot be replayed from runs.jsonl: the search of '" +
             s.cases[s.guess_case].name + "' there is incomplete although it has finished (an unreadable record?)";
  return "sweep: no task left";
}

int next_ready(const Study& s, const std::vector<Task>& order, const std::vector<char>& started, const RunIndex& runs) {
  for (std::size_t i = 0; i < order.size(); ++i)
    if (!started[i] && guess_for(s, order[i], runs).ready) return static_cast<int>(i);
  return -1;
}

std::string timeseries_dir(const std::string& out_dir, const Study& s, const Task& t, double amplitude_mm) {
  if (!s.save_timeseries) return {};
  if (s.suite) return out_dir + "/runs/" + s.cases[t.case_index].name + "/" + s.suite->measure + "_" + format_number(amplitude_mm);
  return out_dir + "/runs/" + s.cases[t.case_index].name + "/" + format_number(s.frequencies_hz[t.frequency_index]) +
         "Hz_" + format_number(amplitude_mm) + "mm";
}

RunRecord execute_and_log(const Study& s, const Task& t, const std::vector<std::string>& overrides,
                          double amplitude_mm, const std::string& out_dir, RunLog* log) {
  RunRecord r = execute_run(s, s.cases[t.case_index].name, s.frequencies_hz[t.frequency_index], amplitude_mm,
                            overrides, timeseries_dir(out_dir, s, t, amplitude_mm));
  if (s.suite) {  // the level is not an amplitude
    r.amplitude_mm = 0;
    r.im = s.suite->measure;
    r.im_level = amplitude_mm;
    r.scale = suite_scale(s, s.cases[t.case_index], amplitude_mm);
  }
  if (log) log->append(to_json_line(r, judge(r, s.criteria)));
  return r;
}

double expected_runs_per_task(const Study& s) {
  if (s.suite) return static_cast<double>(s.suite->levels.size());
  const double n = static_cast<double>(amplitude_grid(s.amplitude).size());
  if (s.amplitude.method == SearchMethod::Bisection) return std::ceil(std::log2(n)) + 2 + 2 * s.amplitude.check_steps;
  return n / 2 + s.amplitude.check_steps;
}

std::vector<Task> pending_tasks(const Study& s, const std::vector<Task>& tasks, const RunIndex& known) {
  std::vector<Task> pending;
  for (const Task& t : tasks)
    if (!replay_task(s, t, known).complete) pending.push_back(t);
  return pending;
}

void finish(const Study& s, const SweepOptions& opt, const std::vector<Task>& tasks,
            std::chrono::steady_clock::time_point t0, SweepReport& rep) {
  // Replay every task from the file, whoever ran it: the limits depend on the results only.
  const RunIndex all = index_runs(read_run_log(opt.out_dir + "/runs.jsonl", &rep.skipped_lines));
  rep.limits.clear();
  int evaluations = 0;
  for (const Task& t : tasks) {
    rep.limits.push_back(replay_task(s, t, all));
    evaluations += rep.limits.back().result.runs();
  }
  rep.runs_reused = std::max(0, evaluations - rep.runs_executed);
  if (s.suite) write_suite_outputs(opt.out_dir, s, rep.limits);
  else write_limits(opt.out_dir, s, rep.limits);
  rep.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace detail

std::vector<Task> study_tasks(const Study& s, int shard_index, int shard_count) {
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw std::invalid_argument("study_tasks: shard_index must be in 0..shard_count-1");
  // With a guess case, a shard holds whole frequencies: every task's guess source is in its shard.
  std::vector<Task> tasks;
  int k = 0;
  for (int c = 0; c < static_cast<int>(s.cases.size()); ++c)
    for (int f = 0; f < static_cast<int>(s.frequencies_hz.size()); ++f, ++k)
      if ((s.guess_case < 0 ? k : f) % shard_count == shard_index) tasks.push_back({c, f});
  return tasks;
}

TaskLimit replay_task(const Study& s, const Task& t, const RunIndex& runs) {
  const detail::Guess g = detail::guess_for(s, t, runs);
  if (!g.ready) return {s.cases[t.case_index].name, s.frequencies_hz[t.frequency_index], {}, false};
  return detail::search_task(s, t, runs, g.mm, nullptr, nullptr);
}

int SweepReport::incomplete() const {
  return static_cast<int>(std::count_if(limits.begin(), limits.end(), [](const TaskLimit& l) { return !l.complete; }));
}

void preflight(const Study& s) {
  std::vector<InputIssue> issues;
  const double a0 = s.suite ? s.suite->levels.front() : amplitude_grid(s.amplitude).front();
  for (const ExcitationCase& c : s.cases) {
    try {
      // The case must load with its overrides; event criteria must name elements with events.
      const io::Case k = io::load_case(
          s.base_case, s.suite ? suite_run_overrides(s, c, a0) : run_overrides(s, c, s.frequencies_hz.front(), a0));
      std::vector<std::string> names;
      // (A spring's breakpoints are events only when located and when it has interior points.)
      for (const auto& e : k.model.multilinear_springs)
        if (k.model.locate_spring_breakpoints && e.stroke_m.size() > 2) names.push_back(e.name);
      for (const auto& e : k.model.windowed_dampers) names.push_back(e.name);
      for (const auto& e : k.model.couplers) names.insert(names.end(), {e.name + ".buffer_1", e.name + ".buffer_2"});
      for (const auto& e : k.model.derailment_monitors) names.push_back(e.name);
      for (const auto& e : s.criteria.event_elements) {
        if (std::find(names.begin(), names.end(), e) != names.end()) continue;
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        // Built field by field: a braced InputIssue trips a GCC 12 -Wmaybe-uninitialized false positive.
        InputIssue i;
        i.where.file = s.file;
        i.key = "criteria";
        i.message = "event:" + e + ": excitation case '" + c.name + "' has no element '" + e +
                    "' with events (elements with events: " + (list.empty() ? "none" : list) +
                    "; a multilinear spring has events only with solver.locate_spring_breakpoints: true)";
        issues.push_back(std::move(i));
      }
    } catch (const InputError& e) {
      for (InputIssue i : e.issues()) {
        i.message = "(excitation case '" + c.name + "' of " + s.file + ") " + i.message;
        issues.push_back(std::move(i));
      }
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
}

SweepReport run_sweep(const Study& s, const SweepOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepReport rep;
  std::filesystem::create_directories(opt.out_dir);
  const std::string log_path = opt.out_dir + "/runs.jsonl";
  const std::vector<Task> tasks = study_tasks(s, opt.shard_index, opt.shard_count);
  if (opt.limits_only) {
    detail::finish(s, opt, tasks, t0, rep);
    return rep;
  }

  // What is left to do after the recorded runs.
  preflight(s);
  RunLog log(log_path);
  const RunIndex known = index_runs(read_run_log(log_path));
  const std::vector<Task> pending = detail::pending_tasks(s, tasks, known);
  rep.workers = std::clamp(opt.jobs, 1, std::max(1, static_cast<int>(pending.size())));
  detail::Progress progress(opt.progress, static_cast<int>(tasks.size()), static_cast<int>(pending.size()),
                            detail::expected_runs_per_task(s));

  // Workers take the next ready task (its guess source finished) as they finish; each search runs
  // sequentially on its worker. `runs` holds every record, old and new, for the guesses.
  const std::vector<Task> order = detail::hand_out_order(s, pending);
  std::vector<char> started(order.size(), 0);
  RunIndex runs = known;
  std::mutex mutex;
  std::condition_variable changed;
  std::atomic<int> executed{0}, failed{0};
  bool abort = false;
  int busy = 0;  // workers running a task
  std::exception_ptr error;
  auto worker = [&] {
    try {
      for (;;) {
        int i = -1;
        std::optional<double> guess;
        {
          std::unique_lock<std::mutex> lock(mutex);
          changed.wait(lock, [&] {
            i = detail::next_ready(s, order, started, runs);
            const bool left = std::find(started.begin(), started.end(), 0) != started.end();
            if (i < 0 && left && busy == 0) throw std::runtime_error(detail::no_guess_message(s, order, started));
            return abort || i >= 0 || !left;
          });
          if (abort || i < 0) return;
          started[static_cast<std::size_t>(i)] = 1;
          ++busy;
          guess = detail::guess_for(s, order[static_cast<std::size_t>(i)], runs).mm;
        }
        const Task& t = order[static_cast<std::size_t>(i)];
        detail::Executor ex = [&](const std::vector<std::string>& overrides, double a) {
          RunRecord r = detail::execute_and_log(s, t, overrides, a, opt.out_dir, &log);
          {
            const std::lock_guard<std::mutex> lock(mutex);
            runs.emplace(run_key(r), r);
          }
          ++executed;
          failed += !r.ok;
          progress.run_done(!r.ok);
          return r;
        };
        int n = 0;
        detail::search_task(s, t, known, guess, &ex, &n);
        progress.task_done(n);
        {
          const std::lock_guard<std::mutex> lock(mutex);
          --busy;
        }
        changed.notify_all();
      }
    } catch (...) {
      // Only the run log can throw here (disk full, ...): stop every worker, rethrow after join.
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        abort = true;
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < rep.workers; ++w) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);

  // Limits from the file, whoever ran what.
  rep.runs_executed = executed;
  rep.runs_failed = failed;
  detail::finish(s, opt, tasks, t0, rep);
  progress.finish(rep);
  return rep;
}

std::string limits_csv(const std::vector<TaskLimit>& limits) {
  std::string out = "case,frequency_hz,limit_amplitude_mm,first_derailing_amplitude_mm,limit_acceleration_mps2,runs,monotone\n";
  for (const TaskLimit& l : limits) {
    if (!l.complete) continue;
    const LimitResult& r = l.result;
    const double w = 2 * std::numbers::pi * l.frequency_hz;
    const std::string lim = r.limit_mm ? format_number(*r.limit_mm) : "";
    const std::string first = r.first_derailing_mm ? format_number(*r.first_derailing_mm) : "";
    const std::string acc = r.limit_mm ? fmt::format("{:.6g}", *r.limit_mm / 1000 * w * w) : "";
    out += fmt::format("{},{},{},{},{},{},{}\n", l.case_name, format_number(l.frequency_hz), lim, first, acc, r.runs(),
                       r.monotone ? "true" : "false");
  }
  return out;
}

// Writes text atomically (temporary file, then rename).
static void write_text(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

void write_limits(const std::string& out_dir, const Study& s, const std::vector<TaskLimit>& limits) {
  using nlohmann::json;
  write_text(out_dir + "/limits.csv", limits_csv(limits));

  // limits.json: the same and everything the search saw.
  json tasks = json::array();
  for (const TaskLimit& l : limits) {
    const LimitResult& r = l.result;
    json ev = json::array();
    for (const Evaluation& e : r.evaluations)
      ev.push_back({{"amplitude_mm", e.amplitude_mm},
                    {"outcome", e.outcome == Outcome::Derailed ? "derailed" : e.outcome == Outcome::Safe ? "safe" : "unknown"}});
    json t = {{"case", l.case_name}, {"frequency_hz", l.frequency_hz}, {"complete", l.complete}, {"evaluations", ev}};
    if (l.complete) {
      const double w = 2 * std::numbers::pi * l.frequency_hz;
      t["status"] = status_name(r.status);
      t["limit_amplitude_mm"] = r.limit_mm ? json(*r.limit_mm) : json(nullptr);
      t["first_derailing_amplitude_mm"] = r.first_derailing_mm ? json(*r.first_derailing_mm) : json(nullptr);
      t["limit_acceleration_mps2"] = r.limit_mm ? json(*r.limit_mm / 1000 * w * w) : json(nullptr);
      t["limit_verified"] = r.limit_verified;
      t["monotone"] = r.monotone;
      t["runs"] = r.runs();
      t["unknown"] = r.unknown;
    }
    tasks.push_back(t);
  }
  json cases = json::object();
  for (const auto& c : s.cases) cases[c.name] = c.overrides;
  json criteria = json::array();
  if (s.criteria.any) criteria.push_back("any");
  for (const auto& n : s.criteria.names) criteria.push_back(n);
  for (const auto& e : s.criteria.event_elements) criteria.push_back("event:" + e);
  const json j = {{"study", s.name},
                  {"study_file", s.file},
                  {"base_case", s.base_case},
                  {"excitation_cases", cases},
                  {"criteria", criteria},
                  {"method", s.amplitude.method == SearchMethod::Bisection ? "bisection" : "stepping"},
                  {"bracket", s.amplitude.bracket == Bracket::Doubling ? "doubling" : "range"},
                  {"guess_from", s.guess_case >= 0 ? json(s.cases[s.guess_case].name) : json(nullptr)},
                  {"from_mm", s.amplitude.from_mm},
                  {"to_mm", s.amplitude.to_mm},
                  {"resolution_mm", s.amplitude.resolution_mm},
                  {"limit_definition", "first derailing amplitude minus one resolution step"},
                  {"tasks", tasks}};
  io::write_json(out_dir + "/limits.json", j);
}

}  // namespace quakerail::study
