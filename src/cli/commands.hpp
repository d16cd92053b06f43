// Sub-commands of the quakerail program; each adds itself to the CLI11 app.
#pragma once

#include <CLI/CLI.hpp>

namespace quakerail::cli {

/// Exit codes (docs/cli.md): success, numerical failure of a run, bad input, internal error, and
/// a run stopped by SIGINT or SIGTERM (outputs kept, summary.json status "interrupted").
enum ExitCode { kOk = 0, kRunFailed = 1, kBadInput = 2, kInternalError = 3, kInterrupted = 130 };

void add_check_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_schema_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_motion_command(CLI::App& app);
void add_synth_command(CLI::App& app);

}  // namespace quakerail::cli
