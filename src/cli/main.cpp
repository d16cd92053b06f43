// quakerail: seismic railway-vehicle simulation before and after derailment.
#include <fmt/core.h>

#include <algorithm>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "geometry_command.hpp"
#include "quakerail/common/error.hpp"
#include "run_support.hpp"

#ifndef QUAKERAIL_VERSION
#define QUAKERAIL_VERSION "unknown"
#endif

namespace {

// Levenshtein distance, for "did you mean".
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The first argument when it is neither an option nor a sub-command: the message names it and
// the nearest sub-command (CLI11 would only say that a sub-command is required).
bool reject_unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  const std::string word = argv[1];
  std::string nearest;
  size_t best = 3;  // suggest only close names
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->get_name() == word) return false;
    const size_t d = edit_distance(word, sub->get_name());
    if (d < best) best = d, nearest = sub->get_name();
  }
  fmt::print(stderr, "error: unknown subcommand '{}'{}\nRun with --help for the list of subcommands.\n", word,
             nearest.empty() ? "" : " (did you mean " + nearest + "?)");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  quakerail::cli::set_command_line(argc, argv);
  CLI::App app{"quakerail " QUAKERAIL_VERSION
               " - railway vehicles on an elevated slab track during an earthquake,\n"
               "before and after derailment (multibody + penalty contact on SUNDIALS ARKODE)."};
  app.set_version_flag("--version", std::string("quakerail ") + QUAKERAIL_VERSION);
  app.require_subcommand(1);
  quakerail::cli::add_check_command(app);
  quakerail::cli::add_run_command(app);
  quakerail::cli::add_schema_command(app);
  quakerail::cli::add_sweep_command(app);
  quakerail::cli::add_plot_command(app);
  quakerail::cli::add_compare_command(app);
  quakerail::cli::add_geometry_command(app);
  quakerail::cli::add_motion_command(app);
  quakerail::cli::add_synth_command(app);
  if (reject_unknown_subcommand(app, argc, argv)) return quakerail::cli::kBadInput;
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command's own exit code (e.g. a failed run)
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the usage error
    return code == 0 ? 0 : quakerail::cli::kBadInput;
  } catch (const quakerail::InputError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return quakerail::cli::kBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return quakerail::cli::kInternalError;
  }
  return 0;
}
