// One run of a study: its inputs, what happened, and its line in OUTDIR/runs.jsonl.
//
// A record keeps the raw facts (every derailment criterion crossed, the first event of every
// element, failure cause, solver statistics), so the outcome is decided from the record under the
// study's criteria when the search replays it. The identity of a run is its case name, the full
// override list and the derailment stop flag: a restarted sweep reuses a record only if all three
// are equal, so changing a study key that changes the runs never reuses stale results.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quakerail/solve/simulation.hpp"
#include "quakerail/study/study_file.hpp"

namespace quakerail::study {

/// The first event of one element in a run.
struct FirstEvent {
  std::string element;
  double t_s = 0;
};

struct RunRecord {
  // inputs
  std::string case_name;
  double frequency_hz = 0;
  double amplitude_mm = 0;
  std::vector<std::string> overrides;   ///< every --set applied to the base case, in order
  bool stop_at_derailment = false;      ///< passed to the solver
  std::string im;                        ///< suite: the intensity measure (empty otherwise)
  double im_level = 0;                   ///< suite: the level the record was scaled to
  double scale = 0;                      ///< suite: the factor on the record
  // what happened
  bool ok = true;                        ///< false: the run failed (cause in `failure`)
  std::string failure;
  double t_end_s = 0;                    ///< planned end time [s]
  double t_reached_s = 0;                ///< time reached [s]
  std::vector<solve::Derailment> derailments;
  std::vector<FirstEvent> first_events;
  solve::SolverStats stats;
  double wall_time_s = 0;                ///< whole run incl. loading and equilibrium [s]
};

/// The identity used to match a record with a run the search asks for.
std::string run_key(const std::string& case_name, const std::vector<std::string>& overrides, bool stop_at_derailment);
std::string run_key(const RunRecord& r);

/// The derailment that counts under the criteria: the earliest matching one. Event criteria give
/// {t of the element's first event, element name, "event:<element>"}.
struct Verdict {
  Outcome outcome = Outcome::Unknown;
  solve::Derailment derailment;   ///< when outcome == Derailed
};

/// Derailed if a counted criterion was met (even if the run failed later: the derailment happened
/// before the failure); else Unknown if the run failed; else Safe.
Verdict judge(const RunRecord& r, const Criteria& c);

/// One JSON line for runs.jsonl (no newline); `verdict` adds the human-readable outcome fields.
std::string to_json_line(const RunRecord& r, const Verdict& verdict);

/// Parses a runs.jsonl line; returns false for anything that is not a complete record (e.g. a torn
/// last line of a killed sweep).
bool from_json_line(const std::string& line, RunRecord* out);

/// Runs one case: load_case(base, overrides) with the derailment stop, static equilibrium if the
/// case asks for it, simulate without outputs (or into `timeseries_dir` if not empty). Never
/// throws for problems of the run itself: input errors, equilibrium failure and solver failure are
/// recorded as a failed run with the cause.
RunRecord execute_run(const Study& s, const std::string& case_name, double frequency_hz, double amplitude_mm,
                      const std::vector<std::string>& overrides, const std::string& timeseries_dir = {});

}  // namespace quakerail::study
