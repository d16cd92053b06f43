// `quakerail sweep`: derailment-limit sweeps on local threads or MPI ranks, resumable.
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include <nlohmann/json.hpp>

#include "quakerail/study/sweep.hpp"

namespace quakerail::cli {

namespace {

struct SweepArgs {
  std::string study_file;
  std::string out_dir;
  int jobs = 1;
  std::vector<std::string> sets;
  std::string shard;
  std::vector<std::string> merge;
  bool limits_only = false;
  bool quiet = false;
  bool schema = false;
  std::string mpi = "auto";
};

[[noreturn]] void exit_with(int code) { throw CLI::RuntimeError(code); }

// "I/N" -> shard I of N (0-based).
void parse_shard(const std::string& text, study::SweepOptions& o) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    o.shard_index = std::stoi(text.substr(0, slash));
    o.shard_count = std::stoi(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw CLI::ValidationError("--shard", "expected I/N with 0 <= I < N, got '" + text + "'");
  }
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw CLI::ValidationError("--shard", "expected I/N with 0 <= I < N, got '" + text + "'");
}

// A suite's outcome: per case the fitted median and beta with their intervals, or why there is none.
void print_fragility_summary(const study::Study& s, const study::SweepReport& rep, const std::string& out_dir) {
  fmt::print("{}: {} tasks ({} records x {} levels of {}), fragility in {}/fragility.csv and fragility_fit.json\n", s.name,
             rep.limits.size(), s.suite->records.size(), s.suite->levels.size(), s.suite->measure, out_dir);
  std::ifstream in(out_dir + "/fragility_fit.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("cases")) return;
  for (const auto& [name, c] : j["cases"].items()) {
    if (c.value("status", "") == "ok" && c.value("separated", false))
      fmt::print("  {}: median between {:.4g} and {:.4g} {}; {} ({} of {} runs derailed)\n", name,
                 c["median_bracket"][0].get<double>(), c["median_bracket"][1].get<double>(), s.suite->unit,
                 c["message"].get<std::string>(), c["derailed"].get<int>(), c["runs"].get<int>());
    else if (c.value("status", "") == "ok")
      fmt::print("  {}: median {:.4g} {} [{:.4g}, {:.4g}], beta {:.3g} [{:.3g}, {:.3g}] ({} of {} runs derailed)\n", name,
                 c["median"].get<double>(), s.suite->unit, c["median_interval"][0].get<double>(),
                 c["median_interval"][1].get<double>(), c["beta"].get<double>(), c["beta_interval"][0].get<double>(),
                 c["beta_interval"][1].get<double>(), c["derailed"].get<int>(), c["runs"].get<int>());
    else
      fmt::print("  {}: {}\n", name, c.value("message", c.value("status", "")));
  }
}

void run_sweep_command(const SweepArgs& a) {
  if (a.schema) {
    fmt::print("{}", study::study_reference_markdown());
    return;
  }
  if (a.study_file.empty() || a.out_dir.empty())
    throw CLI::ValidationError("sweep", "needs a study file and -o OUTDIR (or --schema)");
  const study::Study s = study::load_study(a.study_file, a.sets);

  // Options; -j 0 means one worker per hardware thread.
  study::SweepOptions o;
  o.out_dir = a.out_dir;
  o.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.limits_only = a.limits_only;
  o.progress = !a.quiet;
  if (!a.shard.empty()) parse_shard(a.shard, o);

  // Shards' logs first, so the resume below sees their runs.
  if (!a.merge.empty()) {
    std::vector<std::string> logs;
    for (const auto& d : a.merge) logs.push_back((std::filesystem::path(d) / "runs.jsonl").string());
    std::filesystem::create_directories(a.out_dir);
    const int n = study::merge_run_logs(a.out_dir + "/runs.jsonl", logs);
    fmt::print(stderr, "sweep: merged {} runs from {} logs into {}/runs.jsonl\n", n, logs.size(), a.out_dir);
  }

  // Local threads, or MPI ranks when launched by mpirun/srun (or --mpi on).
  const bool use_mpi = a.mpi == "on" || (a.mpi == "auto" && study::launched_by_mpi());
  if (use_mpi && !study::mpi_available())
    throw CLI::ValidationError("--mpi", "this quakerail was built without MPI (install libopenmpi-dev and rebuild)");
  bool root = true;
  const study::SweepReport rep = use_mpi ? study::run_sweep_mpi(s, o, &root) : study::run_sweep(s, o);
  if (!root) return;

  // Summary and exit code: 1 if a run failed or a task is incomplete.
  const int incomplete = rep.incomplete();
  if (s.suite) {
    print_fragility_summary(s, rep, a.out_dir);
  } else {
    fmt::print("{}: {} tasks, limits in {}/limits.csv\n", s.name, rep.limits.size(), a.out_dir);
  }
  if (rep.skipped_lines > 0)
    fmt::print(stderr, "sweep: skipped {} incomplete line(s) of runs.jsonl (a killed sweep's last line)\n", rep.skipped_lines);
  if (rep.runs_failed > 0)
    fmt::print(stderr, "sweep: {} run(s) failed; their outcome counts as unknown (see \"failure\" in runs.jsonl)\n",
               rep.runs_failed);
  if (incomplete > 0)
    fmt::print(stderr, "sweep: {} task(s) incomplete (missing runs); they are not in limits.csv\n", incomplete);
  if (rep.runs_failed > 0 || incomplete > 0) exit_with(kRunFailed);
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "sweep", "derailment-limit sweep of a study file; writes OUTDIR/runs.jsonl, limits.csv, limits.json (resumable)");
  auto a = std::make_shared<SweepArgs>();
  cmd->add_option("study", a->study_file, "study file (YAML)");
  cmd->add_option("-o,--out", a->out_dir, "output directory (an existing one is resumed)");
  cmd->add_option("-j,--jobs", a->jobs, "local worker threads (0: one per hardware thread)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", a->sets, "override a study key: KEY=VALUE (repeatable)");
  cmd->add_option("--shard", a->shard, "run only the tasks t with t % N == I (I/N, 0-based; with amplitude.guess_from, the frequencies f with f % N == I), e.g. for job arrays");
  cmd->add_option("--merge", a->merge, "first merge the runs.jsonl of these output directories into OUTDIR")->expected(1, -1);
  cmd->add_flag("--limits-only", a->limits_only, "run nothing: rewrite limits.csv and limits.json (a suite: fragility.csv, fragility_fit.json) from runs.jsonl");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress on stderr");
  cmd->add_option("--mpi", a->mpi, "MPI ranks: auto (when started by mpirun/srun), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  cmd->add_flag("--schema", a->schema, "print the study-file reference (Markdown) and exit");
  cmd->callback([a] { run_sweep_command(*a); });
}

}  // namespace quakerail::cli
