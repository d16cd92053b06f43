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
#include "quakerail/io/checkpoint.hpp"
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
  double checkpoint_every_s = 0;
  std::string resume_dir;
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
  void checkpoint(const solve::ResumePoint& p) override { inner_.checkpoint(p); }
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

// Writes OUTDIR/checkpoints/checkpoint_N.json at every checkpoint of the run (after the outputs).
class CheckpointWriter : public solve::Observer {
 public:
  CheckpointWriter(solve::Observer& inner, io::TimeseriesWriter& writer, std::string dir, double every_s)
      : inner_(inner), writer_(writer), dir_(std::move(dir)), every_s_(every_s) {}
  void sample(double t, const double* y, const model::Modes& modes) override { inner_.sample(t, y, modes); }
  void event(const model::EventRecord& ev) override { inner_.event(ev); }
  bool stop_requested() override { return inner_.stop_requested(); }
  void checkpoint(const solve::ResumePoint& p) override {
    inner_.checkpoint(p);
    io::write_checkpoint(io::checkpoint_path(dir_, p.next_output - 1), {p, writer_.state(), every_s_});
  }

 private:
  solve::Observer& inner_;
  io::TimeseriesWriter& writer_;
  std::string dir_;
  double every_s_;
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

// Bad use of the command (exit 2), named at `where` (an option or a folder).
InputError usage_error(const std::string& where, const std::string& message) {
  InputIssue issue;
  issue.where.file = where;
  issue.message = message;
  return InputError(std::move(issue));
}

// Throws the CLI11 exit so main() returns the code after printing.
[[noreturn]] void exit_with(int code) { throw CLI::RuntimeError(code); }

// The run of a case into a new output folder, or (--resume) the continuation of a checkpointed
// run in its folder from its last checkpoint, with the case it was run with (resolved_case.yaml).
void run_case(const RunArgs& a) {
  const bool resuming = !a.resume_dir.empty();
  const std::string out_dir = resuming ? a.resume_dir : a.out_dir;
  std::vector<std::string> sets = a.sets;
  if (!a.scheme.empty()) sets.push_back("solver.scheme=" + a.scheme);
  io::Checkpoint cp;
  std::string case_file = a.case_file;
  if (resuming) {
    if (!a.case_file.empty() || !a.out_dir.empty() || !sets.empty() || a.vtk || a.force)
      throw usage_error("--resume", "resumes the run in OUTDIR with its own case (resolved_case.yaml): "
                                                           "give no case file, -o, --set, --scheme, --vtk or --force");
    case_file = out_dir + "/resolved_case.yaml";
  }
  io::Case c = io::load_case(case_file, sets);
  if (resuming) {
    const std::string last = io::latest_checkpoint(out_dir);
    if (last.empty())
      throw usage_error(out_dir, "no checkpoint in " + out_dir + "/checkpoints (run with --checkpoint-every S)");
    cp = io::read_checkpoint(last, c.model);
    c.run.checkpoint_every_s = cp.checkpoint_every_s;
    fmt::print(stderr, "resuming {} from its checkpoint at t = {:.3f} s\n", out_dir, cp.point.t_s);
  } else {
    c.run.checkpoint_every_s = a.checkpoint_every_s;
    if (a.checkpoint_every_s > 0 && a.checkpoint_every_s < c.run.output_dt_s * (1 - 1e-9))
      throw usage_error("--checkpoint-every", fmt::format("must be at least the output interval ({} s), got {} s",
                                                                               c.run.output_dt_s, a.checkpoint_every_s));
    const io::ResolvedCase resolved = io::resolve_case_document(io::load_case_document(case_file, sets));
    prepare_output_dir(out_dir, a.force);
    std::ofstream rc(out_dir + "/resolved_case.yaml");
    rc << io::resolved_case_yaml(resolved);
    if (!rc) throw std::runtime_error("cannot write " + out_dir + "/resolved_case.yaml");
  }
  const io::ResolvedCase resolved = io::resolve_case_document(io::load_case_document(case_file, sets));
  const nlohmann::json provenance = io::provenance_json(build_info(), command_line(), sets, resolved.input_files);
  const InterruptGuard interrupt_guard;

  // Initial state: settled under gravity, or the reference pose as written (not when resuming).
  std::vector<double> y0 = model::reference_state(c.model);
  solve::EquilibriumResult eq;
  if (c.start_from_equilibrium && !resuming) eq = solve::solve_static_equilibrium(c.model, c.run.t_start_s, y0);
  if (resuming) eq.converged = true;

  std::unique_ptr<io::TimeseriesWriter> writer =
      resuming ? std::make_unique<io::TimeseriesWriter>(c, out_dir, cp.writer) : std::make_unique<io::TimeseriesWriter>(c, out_dir);
  std::unique_ptr<io::VtkWriter> vtk;
  if (a.vtk) vtk = std::make_unique<io::VtkWriter>(c.model, out_dir + "/vtk", a.vtk_dt_s);
  // The post-derailment outcome needs the whole run: a resumed run (only the samples after its
  // checkpoint) writes none.
  io::PostDerailmentObserver post(c.model, c.case_parts, resuming ? "" : out_dir + "/post_derailment.csv");
  std::vector<solve::Observer*> observers{writer.get()};
  if (!resuming) observers.push_back(&post);
  if (vtk) observers.push_back(vtk.get());
  io::ObserverFan outputs(observers);
  CheckpointWriter checkpoints(outputs, *writer, out_dir, c.run.checkpoint_every_s);
  ProgressObserver progress(checkpoints, c.run.t_end_s);
  solve::RunResult r;
  if (c.start_from_equilibrium && !eq.converged) {
    r.ok = false;
    r.failure = eq.message;
  } else {
    r = solve::simulate(c.model, c.solver, c.run, y0, &progress, resuming ? &cp.point : nullptr);
  }
  writer->flush();
  auto summary = io::run_summary(c, r, solve::scheme_name(c.solver.scheme), c.start_from_equilibrium && !resuming ? &eq : nullptr);
  if (!c.model.part_contacts.empty()) summary["part_contacts"] = writer->part_contact_summary();
  if (!c.model.deck_sdofs.empty()) summary["viaduct_response"] = writer->deck_summary();
  if (resuming) summary["resumed_from_s"] = cp.point.t_s;
  if (!resuming && c.model.body_index("car1.section") >= 0) summary["post_derailment"] = post.summary(r);
  summary["provenance"] = provenance;
  io::write_json(out_dir + "/summary.json", summary);

  fmt::print("{}", outcome_report(c, r));
  if (!r.ok) {
    fmt::print(stderr, "run failed: {}\noutputs so far are in {}\n", r.failure, out_dir);
    exit_with(kRunFailed);
  }
  if (r.interrupted) {
    fmt::print(stderr, "interrupted at t = {:.3f} s; the outputs up to then are in {} (summary.json: status interrupted)\n",
               r.t_reached_s, out_dir);
    if (c.run.checkpoint_every_s > 0) fmt::print(stderr, "continue with: quakerail run --resume {}\n", out_dir);
    exit_with(kInterrupted);
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run", "run a case; writes OUTDIR/summary.json, OUTDIR/timeseries.csv and OUTDIR/resolved_case.yaml");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("case", a->case_file, "case file (YAML); not with --resume");
  cmd->add_option("-o,--out", a->out_dir, "output directory (required unless --resume)");
  cmd->add_option("--scheme", a->scheme, "integration scheme (overrides solver.scheme)")
      ->check(CLI::IsMember({"imex", "erk", "cd", "dirk"}));
  cmd->add_option("--set", a->sets, "override a case key: KEY=VALUE (repeatable)");
  cmd->add_flag("--vtk", a->vtk, "write a ParaView animation to OUTDIR/vtk/animation.pvd");
  cmd->add_flag("--force", a->force, "replace the outputs of a previous run in OUTDIR");
  cmd->add_option("--vtk-dt", a->vtk_dt_s, "animation frame interval [s], > 0")->check(positive_seconds())->capture_default_str();
  cmd->add_option("--checkpoint-every", a->checkpoint_every_s,
                  "write a checkpoint every S simulated seconds (a multiple of the output interval) to OUTDIR/checkpoints")
      ->check(positive_seconds());
  cmd->add_option("--resume", a->resume_dir, "continue the run in OUTDIR from its last checkpoint (same time series as without the stop)");
  cmd->callback([a] {
    if (a->resume_dir.empty() && (a->case_file.empty() || a->out_dir.empty()))
      throw usage_error("run", "give a case file and -o OUTDIR, or --resume OUTDIR");
    run_case(*a);
  });
}

void add_schema_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("schema", "print the case-file reference (Markdown) generated from the schema");
  cmd->callback([] { fmt::print("{}", io::case_reference_markdown()); });
}

}  // namespace quakerail::cli
