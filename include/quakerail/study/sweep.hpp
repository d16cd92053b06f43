// A derailment-limit sweep: one limit search per (excitation case, frequency) task, run on a local
// pool of worker threads or on MPI ranks, resumable from OUTDIR/runs.jsonl.
//
// Each task's search runs sequentially on one worker (a search needs each result before choosing
// the next amplitude); workers take the next task from a shared queue as they finish, which
// balances the load across frequencies and cases. Every finished run is appended at once to
// runs.jsonl (see run_log.hpp). A restarted sweep replays the searches from the records already
// there and runs only what is missing. limits.csv is always computed at the end by replaying every
// task from runs.jsonl, so it depends only on the results, never on scheduling: -j 1, -j 8 and
// MPI give the same bytes.
//
// Outputs in OUTDIR: runs.jsonl, limits.csv (case,frequency_hz,limit_amplitude_mm,
// first_derailing_amplitude_mm,limit_acceleration_mps2,runs,monotone), limits.json (the same
// with status, evaluations and unknowns), runs/<case>/<f>Hz_<a>mm/ with save_timeseries.
#pragma once

#include <string>
#include <vector>

#include "quakerail/study/limit_search.hpp"
#include "quakerail/study/run_log.hpp"
#include "quakerail/study/study_file.hpp"

namespace quakerail::study {

/// One limit search: excitation case `case_index` (into Study::cases) at one frequency.
struct Task {
  int case_index = 0;
  int frequency_index = 0;
};

/// Every task in canonical order (case name, then frequency); with shards, only the tasks t with
/// t % shard_count == shard_index, or, when the study has a guess case (amplitude.guess_from),
/// the tasks of the frequencies f with f % shard_count == shard_index (a task and its guess
/// source stay in one shard).
std::vector<Task> study_tasks(const Study& s, int shard_index = 0, int shard_count = 1);

/// The limit of one task after the sweep.
struct TaskLimit {
  std::string case_name;
  double frequency_hz = 0;
  LimitResult result;
  bool complete = false;   ///< false: the search needs runs that are not in runs.jsonl
};

/// Replays the search of one task from recorded runs only; complete = false at the first amplitude
/// without a record (the result then holds the evaluations up to there), or when the search of
/// its guess source is not complete (the result then holds no evaluations).
TaskLimit replay_task(const Study& s, const Task& t, const RunIndex& runs);

struct SweepOptions {
  std::string out_dir;
  int jobs = 1;               ///< local worker threads
  int shard_index = 0;        ///< this shard, 0..shard_count-1
  int shard_count = 1;
  bool limits_only = false;   ///< run nothing: only rewrite limits.csv/limits.json from runs.jsonl
  bool progress = true;       ///< progress on stderr (a live line on a terminal, else a final line)
};

struct SweepReport {
  std::vector<TaskLimit> limits;   ///< every task of the shard, sorted by case then frequency
  int runs_executed = 0;           ///< run in this sweep
  int runs_reused = 0;             ///< replayed from runs.jsonl
  int runs_failed = 0;             ///< executed in this sweep and failed (outcome unknown)
  int skipped_lines = 0;           ///< lines of runs.jsonl that were not complete records
  int workers = 1;
  double wall_time_s = 0;
  int incomplete() const;
};

/// Checks, before any run, that every excitation case loads at the first frequency and amplitude
/// and that every `event:<element>` criterion names an element with events. Throws InputError.
void preflight(const Study& s);

/// Runs (or resumes) the sweep with `jobs` local threads and writes the outputs in out_dir.
SweepReport run_sweep(const Study& s, const SweepOptions& opt);

/// True if this process was started by an MPI launcher (mpirun, mpiexec, srun with PMI/PMIx).
bool launched_by_mpi();

/// True if the library was built with MPI.
bool mpi_available();

/// The sweep on MPI ranks: rank 0 hands out tasks and writes every output, the other ranks run
/// searches and send each finished run back at once; with one rank it is run_sweep(). Calls
/// MPI_Init/MPI_Finalize itself. Returns the report on rank 0 and an empty report elsewhere
/// (`is_root` says which). Throws std::logic_error if built without MPI.
SweepReport run_sweep_mpi(const Study& s, const SweepOptions& opt, bool* is_root);

/// Suite: suite.csv (case, record, im, im_value, scale, outcome per run), fragility.csv
/// (case, im, im_value, runs, derailed, probability), fragility_fit.json (median, beta and their
/// bootstrap intervals per case) and fragility_band.csv (the curve and its band) in out_dir.
void write_suite_outputs(const std::string& out_dir, const Study& s, const std::vector<TaskLimit>& limits);

/// limits.csv text (fixed formatting, byte-identical for equal results).
std::string limits_csv(const std::vector<TaskLimit>& limits);

/// Writes limits.csv and limits.json into out_dir (each atomically: temporary file, then rename).
void write_limits(const std::string& out_dir, const Study& s, const std::vector<TaskLimit>& limits);

}  // namespace quakerail::study
