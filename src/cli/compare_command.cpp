// `quakerail compare`: work-precision comparison of the integration schemes on one case.
#include <fmt/core.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "quakerail/common/share_dir.hpp"
#include "quakerail/compare/compare.hpp"

namespace quakerail::cli {

namespace {

struct CompareArgs {
  std::string case_file, out_dir, schemes = "imex,erk,cd,dirk";
  int levels = 4;
  double reference_rtol = 1e-10, rtol_loosest = 1e-3;
  std::vector<std::string> sets;
  bool plot = true;
};

void run_compare(const CompareArgs& a) {
  const io::Case c = io::load_case(a.case_file, a.sets);
  compare::CompareOptions opt;
  opt.levels = a.levels;
  opt.reference_rtol = a.reference_rtol;
  opt.rtol_loosest = a.rtol_loosest;
  // Each variant runs on the case loaded with its own solver overrides (after the --set ones).
  std::vector<compare::Variant> variants;
  std::vector<std::unique_ptr<io::Case>> loaded;
  std::vector<const io::Case*> cases;
  std::stringstream list(a.schemes);
  for (std::string s; std::getline(list, s, ',');) {
    variants.push_back(compare::parse_variant(s));
    if (variants.back().solver_sets.empty()) {
      cases.push_back(&c);
      continue;
    }
    std::vector<std::string> sets = a.sets;
    sets.insert(sets.end(), variants.back().solver_sets.begin(), variants.back().solver_sets.end());
    loaded.push_back(std::make_unique<io::Case>(io::load_case(a.case_file, sets)));
    cases.push_back(loaded.back().get());
  }
  std::filesystem::create_directories(a.out_dir);
  const auto rows = compare::run_comparison(c, variants, cases, opt);
  const std::string csv = a.out_dir + "/work_precision.csv";
  compare::write_work_precision_csv(csv, rows);
  for (const auto& r : rows)
    fmt::print("{:5} {:14} wall {:8.4f} s  rhs {:9}  steps {:8}  err_lat {:10.3g} mm  err_roll {:10.3g} rad  {}\n", r.scheme,
               r.setting, r.wall_time_s, r.rhs_evals, r.steps, r.err_rel_lateral_mm, r.err_carbody_roll_rad,
               r.derailed ? fmt::format("derailed at {:.3f} s", r.derailment_time_s) : std::string("not derailed"));
  if (a.plot) {
    const std::string cmd = fmt::format("/usr/bin/python3 {}/scripts/plot_work_precision.py {} {}", share_dir(), csv, a.out_dir);
    if (std::system(cmd.c_str()) != 0) fmt::print(stderr, "warning: figure not made ({})\n", cmd);
  }
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "accuracy versus work of the schemes; writes OUTDIR/work_precision.csv and a figure");
  auto a = std::make_shared<CompareArgs>();
  cmd->add_option("case", a->case_file, "case file (YAML)")->required();
  cmd->add_option("-o,--out", a->out_dir, "output directory")->required();
  cmd->add_option("--schemes", a->schemes,
                  "comma-separated list of imex, erk, cd, dirk; each may carry solver-block overrides, "
                  "e.g. imex:imex_table=ARK548L2SA or imex:split.kinematics=explicit:deduce_implicit_rhs=true")
      ->capture_default_str();
  cmd->add_option("--levels", a->levels, "tolerances / step sizes per scheme")->check(CLI::Range(1, 10))->capture_default_str();
  cmd->add_option("--reference-rtol", a->reference_rtol, "rtol of the imex reference run (atol scaled alike)")
      ->check(CLI::Range(1e-14, 1e-3));
  cmd->add_option("--rtol-loosest", a->rtol_loosest, "loosest rtol of the adaptive schemes (then /10, /100, ...)")
      ->check(CLI::Range(1e-12, 0.1));
  cmd->add_option("--set", a->sets, "override a case key: KEY=VALUE (repeatable)");
  cmd->add_flag("!--no-plot", a->plot, "skip the figure");
  cmd->callback([a] { run_compare(*a); });
}

}  // namespace quakerail::cli
