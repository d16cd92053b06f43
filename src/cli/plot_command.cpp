// `quakerail plot`: figures from saved results through the matplotlib scripts.
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "quakerail/common/error.hpp"
#include "quakerail/io/channels.hpp"
#include "quakerail/study/plots.hpp"

namespace quakerail::cli {

void add_plot_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plot", "figures (PNG at 300 dpi, SVG, PDF) from a results folder: limits.csv -> limit diagrams, timeseries.csv -> time histories");
  auto dir = std::make_shared<std::string>();
  auto o = std::make_shared<study::PlotOptions>();
  cmd->add_option("results", *dir, "output directory of `quakerail sweep` or `quakerail run`")->required();
  cmd->add_option("--scripts", o->scripts_dir, "folder of the figure scripts")->capture_default_str();
  cmd->add_option("--python", o->python, "Python with matplotlib")->capture_default_str();
  cmd->add_option("--reference", o->reference_case, "excitation case the ratio figure divides by")->capture_default_str();
  cmd->add_option("--scale", o->scale, "limit diagram axes")->check(CLI::IsMember({"loglog", "linear"}))->capture_default_str();
  cmd->add_option("--formats", o->formats, "comma-separated figure formats: png (300 dpi), svg, pdf")
      ->check([](const std::string& v) {
        std::string bad;
        for (size_t b = 0; b <= v.size();) {
          const size_t e = std::min(v.find(',', b), v.size());
          const std::string f = v.substr(b, e - b);
          if (f != "png" && f != "svg" && f != "pdf") bad = "unknown figure format '" + f + "'; allowed: png, svg, pdf";
          b = e + 1;
        }
        return bad;
      })
      ->capture_default_str();
  cmd->add_option("--channels", o->channels,
                  "time histories of these channels only: globs (car1.wheelset1.*.Y_Q) or re:REGEX, comma-separated or repeated");
  cmd->add_option("--groups", o->groups, "time histories of these channel groups (docs/outputs.md), comma-separated")
      ->delimiter(',')
      ->check(CLI::IsMember(io::group_names()));
  cmd->callback([dir, o] {
    namespace fs = std::filesystem;
    const fs::path p(*dir);
    const bool results = fs::is_regular_file(p / "limits.csv") || fs::is_regular_file(p / "fragility.csv") || fs::is_regular_file(p / "timeseries.csv") ||
                         fs::is_regular_file(p / "timeseries.h5") || fs::is_directory(p / "runs");
    if (!fs::is_directory(p) || !results) {
      InputIssue issue;
      issue.where = {*dir, 0, 0};
      issue.message = fs::is_directory(p) ? "no results here (limits.csv, fragility.csv, timeseries.csv, timeseries.h5 or runs/): give the output "
                                             "folder of `quakerail run` or `quakerail sweep`"
                      : fs::exists(p) ? "not a folder: give the output folder of `quakerail run` or `quakerail sweep`"
                                      : "results folder not found";
      throw InputError(std::move(issue));
    }
    const auto jobs = study::plot_jobs(*dir, *o);
    const bool series = std::any_of(jobs.begin(), jobs.end(), [](const auto& j) { return j.what.rfind("time histories", 0) == 0; });
    if ((!o->channels.empty() || !o->groups.empty()) && !series) {
      InputIssue issue;
      issue.where = {*dir, 0, 0};
      issue.message = "--channels and --groups select time-series channels, and this folder has no timeseries.csv or timeseries.h5";
      throw InputError(std::move(issue));
    }
    // Each script call; a failing one is reported and the others still run. A script's exit 2
    // (nothing matches the selection) is bad input.
    int failed = 0;
    bool bad_input = false;
    for (const auto& job : jobs) {
      const int rc = study::run_program(job.argv);
      bad_input = bad_input || rc == kBadInput;
      if (rc != 0) {
        ++failed;
        fmt::print(stderr, "plot: {} failed (exit {}): {}\n", job.what, rc, fmt::join(job.argv, " "));
      } else {
        fmt::print("plot: {}\n", job.what);
      }
    }
    if (failed > 0) throw CLI::RuntimeError(bad_input ? kBadInput : kRunFailed);
  });
}

}  // namespace quakerail::cli
