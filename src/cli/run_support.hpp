// Support of `quakerail run`: the build and command line for provenance, the output folder
// rules, Ctrl-C / SIGTERM handling and the console report of the outcome.
#pragma once

#include <string>
#include <vector>

#include "quakerail/io/case_file.hpp"
#include "quakerail/io/provenance.hpp"

namespace quakerail::cli {

/// Version, `git describe` and build type baked in at configure time (build_info.cpp).
io::BuildInfo build_info();

/// The program's command line, kept by main() for provenance.
void set_command_line(int argc, char** argv);
const std::vector<std::string>& command_line();

/// Makes `dir` ready for a run's outputs. Throws InputError (exit 2) if it is a file, cannot be
/// created or is not writable, or holds a previous run's outputs (summary.json, timeseries.csv or .h5)
/// and `force` is false; with `force`, removes quakerail's own outputs there (summary.json,
/// timeseries.csv, timeseries.h5, part_contacts.csv, resolved_case.yaml, figures/, vtk/,
/// checkpoints/) and nothing else.
void prepare_output_dir(const std::string& dir, bool force);

/// Installs SIGINT and SIGTERM handlers that only set a flag (a second signal kills as usual);
/// restores the previous handlers on destruction.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static bool requested();
};

/// The final line (outcome: not derailed / DERAILED / FAILED / INTERRUPTED, the first criterion,
/// wheel and time, time reached, solver statistics) and the table of the first crossing per criterion.
std::string outcome_report(const io::Case& c, const solve::RunResult& r);

}  // namespace quakerail::cli
