// Output folders, signal handling and the outcome report of `quakerail run`.
#include "run_support.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <map>
#include <system_error>

#include "quakerail/common/error.hpp"

namespace quakerail::cli {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad_output_dir(const std::string& dir, const std::string& message) {
  InputIssue issue;
  issue.where = {"-o " + dir, 0, 0};
  issue.message = message;
  throw InputError(std::move(issue));
}

volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int) { g_stop = 1; }

struct sigaction g_old_int {}, g_old_term {};

}  // namespace

void prepare_output_dir(const std::string& dir, bool force) {
  std::error_code ec;
  const fs::path p(dir);
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    bad_output_dir(dir, "'" + dir + "' is a file, not a folder: give a folder for the outputs");
  if (fs::is_directory(p, ec)) {
    const bool used = fs::exists(p / "summary.json", ec) || fs::exists(p / "timeseries.csv", ec) ||
                      fs::exists(p / "timeseries.h5", ec);
    if (used && !force)
      bad_output_dir(dir, "the folder '" + dir + "' holds the outputs of a previous run (summary.json or "
                          "timeseries.csv); choose a new folder, or pass --force to replace them");
    if (used)
      for (const char* own : {"summary.json", "summary.json.tmp", "timeseries.csv", "timeseries.h5", "part_contacts.csv",
                              "post_derailment.csv", "resolved_case.yaml", "figures", "vtk", "checkpoints"}) {
        fs::remove_all(p / own, ec);
        if (ec) bad_output_dir(dir, "--force: cannot remove " + (p / own).string() + ": " + ec.message());
      }
  }
  fs::create_directories(p, ec);
  if (ec) bad_output_dir(dir, "cannot create the output folder '" + dir + "': " + ec.message());
  if (access(p.c_str(), W_OK | X_OK) != 0)
    bad_output_dir(dir, "the output folder '" + dir + "' is not writable");
}

InterruptGuard::InterruptGuard() {
  g_stop = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // a second Ctrl-C ends the program at once
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool InterruptGuard::requested() { return g_stop != 0; }

// The body named by the run's left_structure event.
static std::string left_structure_body(const solve::RunResult& r) {
  for (const model::EventRecord& ev : r.events)
    if (ev.left_structure) return ev.element;
  return "a body";
}

std::string outcome_report(const io::Case& c, const solve::RunResult& r) {
  std::string first;
  if (r.derailed()) {
    const auto& d = r.derailments.front();
    first = fmt::format("DERAILED at t = {:.3f} s ({}, {})", d.t_s, d.criterion, d.wheel);
  }
  const bool monitored = !c.model.derailment_monitors.empty();
  std::string outcome;
  if (!r.ok)
    outcome = fmt::format("FAILED at t = {:.3f} s{}", r.t_reached_s,
                          r.derailed() ? "; " + first : monitored ? "; not derailed before" : "");
  else if (r.interrupted)
    outcome = fmt::format("INTERRUPTED at t = {:.3f} s of {:.3f} s{}", r.t_reached_s, c.run.t_end_s,
                          r.derailed() ? "; " + first : monitored ? "; not derailed so far" : "");
  else if (r.left_structure)
    outcome = fmt::format("{}; ended at {:.3f} s: {} left the modelled structure",
                          r.derailed() ? first : "ok, not derailed", r.t_reached_s, left_structure_body(r));
  else
    outcome = fmt::format("{}; ran to {:.3f} s", r.derailed() ? first : monitored ? "ok, not derailed" : "ok",
                          r.t_reached_s);
  const auto& s = r.stats;
  std::string out = fmt::format(
      "{}: {}, wall {:.1f} s ({:.1f}x real time), {} steps ({} failed), fe {} fi {} jac {} roots {}\n", c.name,
      outcome, s.wall_time_s, s.real_time_factor(), s.steps, s.failed_steps, s.rhs_explicit, s.rhs_implicit,
      s.jacobian_evals, s.roots);
  if (!r.derailed()) return out;

  // First crossing per criterion (derailments are in time order) and how many wheels reached it.
  struct Row {
    std::string wheel;
    double t_s = 0;
    int wheels = 0;
  };
  std::vector<std::string> order;
  std::map<std::string, Row> rows;
  for (const auto& d : r.derailments) {
    auto [it, fresh] = rows.try_emplace(d.criterion, Row{d.wheel, d.t_s, 0});
    if (fresh) order.push_back(d.criterion);
    ++it->second.wheels;
  }
  size_t wc = 9, ww = 11;
  for (const auto& [k, row] : rows) {
    wc = std::max(wc, k.size());
    ww = std::max(ww, row.wheel.size());
  }
  out += fmt::format("  {:<{}}  {:<{}}  {:>8}  {:>6}\n", "criterion", wc, "first wheel", ww, "t [s]", "wheels");
  for (const auto& k : order)
    out += fmt::format("  {:<{}}  {:<{}}  {:8.3f}  {:6}\n", k, wc, rows[k].wheel, ww, rows[k].t_s, rows[k].wheels);
  return out;
}

}  // namespace quakerail::cli
