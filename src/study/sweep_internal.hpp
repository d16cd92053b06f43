// Pieces shared by the local and the MPI sweep (not a public header).
#pragma once

#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "quakerail/study/sweep.hpp"

namespace quakerail::study::detail {

/// Runs one amplitude of a task (overrides already built) and records it; returns the record.
using Executor = std::function<RunRecord(const std::vector<std::string>& overrides, double amplitude_mm)>;

/// The search of one task from the first guess `guess_mm` (if any): each amplitude from `known`
/// if recorded, else through `execute` (counted in *executed); with execute == nullptr a missing
/// run ends the search incomplete.
TaskLimit search_task(const Study& s, const Task& t, const RunIndex& known, std::optional<double> guess_mm,
                      const Executor* execute, int* executed);

/// The task whose limit is t's first guess (the study's guess case at t's frequency), if any.
std::optional<Task> guess_source(const Study& s, const Task& t);

/// t's first guess from the recorded runs: `ready` is false while the source's search is not
/// complete in `runs`; mm is empty when t has no source. The guess is the source's limit, from_mm
/// if it derailed already there, to_mm if it never derailed.
struct Guess {
  bool ready = true;
  std::optional<double> mm;
};
Guess guess_for(const Study& s, const Task& t, const RunIndex& runs);

/// The order in which pending tasks are handed out: tasks without a guess source first (in
/// canonical order), then the others by frequency, so that each becomes ready in turn.
std::vector<Task> hand_out_order(const Study& s, std::vector<Task> pending);

/// The error when no worker is busy and the tasks left wait for a guess that cannot come (the
/// guess source finished, but its search does not replay from the records).
std::string no_guess_message(const Study& s, const std::vector<Task>& order, const std::vector<char>& started);

/// Index into `order` of the first task not yet started whose guess is ready, else -1.
int next_ready(const Study& s, const std::vector<Task>& order, const std::vector<char>& started, const RunIndex& runs);

/// OUTDIR/runs/<case>/<f>Hz_<a>mm when the study keeps time series, else "".
std::string timeseries_dir(const std::string& out_dir, const Study& s, const Task& t, double amplitude_mm);

/// Executes, logs and reports one run: the body of every Executor.
RunRecord execute_and_log(const Study& s, const Task& t, const std::vector<std::string>& overrides,
                          double amplitude_mm, const std::string& out_dir, RunLog* log);

/// A priori number of runs of one task's search (for the progress estimate).
double expected_runs_per_task(const Study& s);

/// The tasks that still need runs, given the recorded ones.
std::vector<Task> pending_tasks(const Study& s, const std::vector<Task>& tasks, const RunIndex& known);

/// Replays every task from OUTDIR/runs.jsonl, fills the report and writes limits.csv/limits.json.
void finish(const Study& s, const SweepOptions& opt, const std::vector<Task>& tasks,
            std::chrono::steady_clock::time_point t0, SweepReport& rep);

/// Progress on stderr: runs done / estimated total, tasks, elapsed, estimated remaining. A live
/// line (at most twice a second) when stderr is a terminal; otherwise only the final line.
/// Thread-safe.
class Progress {
 public:
  Progress(bool enabled, int tasks_total, int tasks_pending, double runs_per_task);
  void run_done(bool failed);
  void task_done(int runs_in_task);
  /// The final line; idempotent.
  void finish(const SweepReport& rep);

 private:
  void print_locked(bool force);

  std::mutex mutex_;
  bool enabled_, tty_;
  int tasks_total_, tasks_pending_;
  double runs_per_task_;
  int runs_ = 0, failed_ = 0, tasks_finished_ = 0, runs_in_finished_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

}  // namespace quakerail::study::detail
