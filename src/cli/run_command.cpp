// `quakerail run` and `quakerail schema` (`check`: check_command.cpp).
#include <fmt/core.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "quakerail/io/case_file.hpp"
#include "quakerail/io/provenance.hpp"
#include "quakerail/io/post_derailment.hpp"
#include "quakerail/io/run_output.hpp"
#include "quakerail/io/vtk_writer.hpp"
#include "run_support.hpp"

namespace quakerail::cli {

namespace {

struct RunArgs {
  std::string case_file;
  std::string out_dir;
  std::string scheme;
  std::vector<std::string> sets;
  bool vtk = false;
  bool force = false;
  double vtk_dt_s = 0.05;
};

// Forwards samples to the time-series writer and shows progress on a terminal (at most every
// half second of wall time, with the first derailment once there is one; silent when stderr is
// not a terminal). Asks the run to stop after SIGINT / SIGTERM.
class ProgressObserver : public solve::Observer {
 public:
  ProgressObserver(solve::Observer& inner, double t_end) : inner_(inner), t_end_(t_end), tty_(isatty(2) != 0) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    inner_.sample(t, y, modes);
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500) && t < t_end_) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    fmt::print(stderr, "\r  t = {:7.3f} / {:.3f} s ({:3.0f} %), wall {:.1f} s", t, t_end_, 100 * t / t_end_, elapsed);
    if (derailed_at_ >= 0) fmt::print(stderr, ", derailed at {:.3f} s", derailed_at_);
    fmt::print(stderr, "   ");
    if (t >= t_end_) fmt::print(stderr, "\n");
  }
  void event(const model::EventRecord& ev) override {
    inner_.event(ev);
    if (!ev.criterion.empty() && derailed_at_ < 0) derailed_at_ = ev.t_s;
  }
  bool stop_requested() override {
    if (!InterruptGuard::requested()) return false;
    if (tty_) fmt::print(stderr, "\n");
    return true;
  }

 private:
  solve::Observer& inner_;
  double t_end_;
  bool tty_;
  double derailed_at_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
};

// A number of seconds > 0 (CLI::PositiveNumber would print the range of double).
CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        try {
          size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "'" + text + "' is not a number of seconds";
        } catch (const std::exception&) {
          return "'" + text + "' is not a number of seconds";
        }
        return v > 0 && std::isfinite(v) ? std::string() : "must be > 0 s, got " + text;
      },
      "SECONDS > 0");
}

// Throws the CLI11 exit so main() returns the code after printing.
[[noreturn]] void exit_with(int code) { throw CLI::RuntimeError(code); }

void run_case(const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.scheme.empty()) sets.push_back("solver.scheme=" + a.scheme);
  io::Case c = io::load_case(a.case_file, sets);
  const io::ResolvedCase resolved = io::resolve_case_document(io::load_case_document(a.case_file, sets));
  prepare_output_dir(a.out_dir, a.force);
  {
    std::ofstream rc(a.out_dir + "/resolved_case.yaml");
    rc << io::resolved_case_yaml(resolved);
    if (!rc) throw std::runtime_error("cannot write " + a.out_dir + "/resolved_case.yaml");
  }
  const nlohmann::json provenance = io::provenance_json(build_info(), command_line(), sets, resolved.input_files);
  const InterruptGuard interrupt_guard;

  // Initial state: settled under gravity, or the reference pose as written.
  std::vector<double> y0 = model::reference_state(c.model);
  solve::EquilibriumResult eq;
  if (c.start_from_equilibrium) eq = solve::solve_static_equilibrium(c.model, c.run.t_start_s, y0);

  io::TimeseriesWriter writer(c, a.out_dir);
  std::unique_ptr<io::VtkWriter> vtk;
  if (a.vtk) vtk = std::make_unique<io::VtkWriter>(c.model, a.out_dir + "/vtk", a.vtk_dt_s);
  io::PostDerailmentObserver post(c.model, c.case_parts, a.out_dir + "/post_derailment.csv");
  std::vector<solve::Observer*> observers{&writer, &post};
  if (vtk) observers.push_back(vtk.get());
  io::ObserverFan outputs(observers);
  ProgressObserver progress(outputs, c.run.t_end_s);
  solve::RunResult r;
  if (c.start_from_equilibrium && !eq.converged) {
    r.ok = false;
    r.failure = eq.message;
  } else {
    r = solve::simulate(c.model, c.solver, c.run, y0, &progress);
  }
  writer.flush();
  auto summary = io::run_summary(c, r, solve::scheme_name(c.solver.scheme), c.start_from_equilibrium ? &eq : nullptr);
  if (!c.model.part_contacts.empty()) summary["part_contacts"] = writer.part_contact_summary();
  if (c.model.body_index("car1.section") >= 0) summary["post_derailment"] = post.summary(r);
  summary["provenance"] = provenance;
  io::write_json(a.out_dir + "/summary.json", summary);

  fmt::print("{}", outcome_report(c, r));
  if (!r.ok) {
    fmt::print(stderr, "run failed: {}\noutputs so far are in {}\n", r.failure, a.out_dir);
    exit_with(kRunFailed);
  }
  if (r.interrupted) {
    fmt::print(stderr, "interrupted at t = {:.3f} s; the outputs up to then are in {} (summary.json: status interrupted)\n",
               r.t_reached_s, a.out_dir);
    exit_with(kInterrupted);
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "run a case; writes OUTDIR/summary.json, OUTDIR/timeseries.csv and OUTDIR/resolved_case.yaml");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("case", a->case_file, "case file (YAML)")->required();
  cmd->add_option("-o,--out", a->out_dir, "output directory")->required();
  cmd->add_option("--scheme", a->scheme, "integration scheme (overrides solver.scheme)")
      ->check(CLI::IsMember({"imex", "erk", "cd", "dirk"}));
  cmd->add_option("--set", a->sets, "override a case key: KEY=VALUE (repeatable)");
  cmd->add_flag("--vtk", a->vtk, "write a ParaView animation to OUTDIR/vtk/animation.pvd");
  cmd->add_flag("--force", a->force, "replace the outputs of a previous run in OUTDIR");
  cmd->add_option("--vtk-dt", a->vtk_dt_s, "animation frame interval [s], > 0")->check(positive_seconds())->capture_default_str();
  cmd->callback([a] { run_case(*a); });
}

void add_schema_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("schema", "print the case-file reference (Markdown) generated from the schema");
  cmd->callback([] { fmt::print("{}", io::case_reference_markdown()); });
}

}  // namespace quakerail::cli
