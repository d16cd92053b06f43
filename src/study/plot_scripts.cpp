// Which figure scripts to call for a results folder, and calling them.
#include "quakerail/study/plots.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <utility>

#include "quakerail/common/share_dir.hpp"

extern char** environ;

namespace quakerail::study {

namespace fs = std::filesystem;

std::string default_plot_scripts_dir() { return share_dir() + "/scripts/plot"; }

std::string default_python() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

// The distinct values of the first column of a CSV file (header skipped).
static std::set<std::string> first_column(const fs::path& csv) {
  std::set<std::string> out;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line))
    if (!line.empty()) out.insert(line.substr(0, line.find(',')));
  return out;
}

std::vector<PlotJob> plot_jobs(const std::string& results_dir, const PlotOptions& opt) {
  const fs::path dir(results_dir);
  auto script = [&](const std::string& name) {
    const fs::path p = fs::path(opt.scripts_dir) / name;
    if (!fs::is_regular_file(p))
      throw std::runtime_error("figure script " + p.string() + " not found (give the folder with --scripts DIR)");
    return p.string();
  };
  std::vector<PlotJob> jobs;

  // Limit diagrams from limits.csv.
  const fs::path limits = dir / "limits.csv";
  if (fs::is_regular_file(limits)) {
    const std::string figs = (dir / "figures").string();
    jobs.push_back({{opt.python, script("limit_diagram.py"), limits.string(), "--out", figs + "/limit_diagram",
                     "--scale", opt.scale, "--formats", opt.formats},
                    "limit diagram of " + limits.string()});
    const auto cases = first_column(limits);
    if (cases.count(opt.reference_case) && cases.size() > 1)
      jobs.push_back({{opt.python, script("limit_ratio.py"), limits.string(), "--out", figs + "/limit_ratio",
                       "--reference", opt.reference_case, "--formats", opt.formats},
                      "limit ratio of " + limits.string()});
  }

  // Fragility curves of a suite from fragility.csv (+ fragility_band.csv, fragility_fit.json).
  const fs::path fragility = dir / "fragility.csv";
  if (fs::is_regular_file(fragility))
    jobs.push_back({{opt.python, script("fragility.py"), dir.string(), "--out", (dir / "figures" / "fragility").string(),
                     "--formats", opt.formats},
                    "fragility curves of " + fragility.string()});

  // Time histories of the folder itself and of every saved run below runs/.
  std::vector<fs::path> run_dirs;
  // A run folder holds timeseries.csv or (outputs.format: hdf5) timeseries.h5.
  auto has_series = [](const fs::path& d) {
    return fs::is_regular_file(d / "timeseries.csv") || fs::is_regular_file(d / "timeseries.h5");
  };
  if (has_series(dir)) run_dirs.push_back(dir);
  if (fs::is_directory(dir / "runs"))
    for (const auto& e : fs::recursive_directory_iterator(dir / "runs"))
      if (e.is_regular_file() && (e.path().filename() == "timeseries.csv" ||
                                  (e.path().filename() == "timeseries.h5" && !fs::exists(e.path().parent_path() / "timeseries.csv"))))
        run_dirs.push_back(e.path().parent_path());
  std::sort(run_dirs.begin() + (run_dirs.empty() || run_dirs.front() != dir ? 0 : 1), run_dirs.end());
  for (const auto& r : run_dirs) {
    PlotJob job{{opt.python, script("time_histories.py"), r.string(), "--out", (r / "figures").string(), "--formats", opt.formats},
                "time histories of " + r.string()};
    for (const auto& [flag, values] : {std::pair{"--groups", &opt.groups}, std::pair{"--channels", &opt.channels}}) {
      if (values->empty()) continue;
      job.argv.emplace_back(flag);
      job.argv.insert(job.argv.end(), values->begin(), values->end());
    }
    jobs.push_back(std::move(job));
  }

  if (jobs.empty()) throw std::runtime_error(results_dir + " has no limits.csv, fragility.csv, timeseries.csv or timeseries.h5");
  return jobs;
}

int run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace quakerail::study
