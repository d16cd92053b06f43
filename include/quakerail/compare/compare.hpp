// Accuracy versus work of the integration schemes on one case: every scheme over a range of
// tolerances (adaptive schemes) or step sizes (central difference, from its stable step
// downwards), each run's error measured against a reference run at very tight tolerance.
#pragma once

#include <string>
#include <vector>

#include "quakerail/io/case_file.hpp"

namespace quakerail::compare {

struct CompareOptions {
  std::vector<solve::Scheme> schemes{solve::Scheme::Imex, solve::Scheme::Erk, solve::Scheme::CentralDifference, solve::Scheme::Dirk};
  int levels = 4;                    // settings per scheme
  double rtol_loosest = 1e-3;        // adaptive: rtol = loosest, /10, /100, ...
  double reference_rtol = 1e-10;     // reference run (imex)
};

/// One row of work_precision.csv.
struct CompareRow {
  std::string scheme;
  std::string setting;               // "rtol=1e-05" or "h=2.3e-05"
  double wall_time_s = 0;
  long rhs_evals = 0;                // fe + fi (all evaluations, Jacobians included)
  long steps = 0;
  double err_rel_lateral_mm = 0;     // max |dy_rel - dy_rel_ref| over wheels and time [mm]
  double err_carbody_roll_rad = 0;   // max |roll - roll_ref| over carbodies and time [rad]
  bool ok = true;
  bool derailed = false;
  double derailment_time_s = -1;     // -1: not derailed
  double derailment_time_error_s = -1;
};

/// Channels compared: every wheel's relative lateral wheel/rail displacement (derailment
/// monitors) and the roll of every body whose name contains "carbody" (if none: every free body).
/// A model without wheels (generic cases) compares the lateral position of those bodies instead
/// of the wheel/rail displacement.
struct ComparedChannels {
  std::vector<int> monitors;
  std::vector<int> lateral_bodies;
  std::vector<int> roll_bodies;
};
ComparedChannels compared_channels(const model::Model& m);

/// One compared method: a scheme run on a case loaded with the method's own solver overrides
/// (an ARK table, the ImEx split, Newton options), e.g. "imex:imex_table=ARK548L2SA".
struct Variant {
  std::string label;                   // the CSV's scheme column
  solve::Scheme scheme = solve::Scheme::Imex;
  std::vector<std::string> solver_sets;  // case overrides, "solver.KEY=VALUE"
};

/// Parses "SCHEME[:KEY=VALUE[:KEY=VALUE...]]", KEY a key of the case file's solver block
/// (e.g. "imex:split.kinematics=explicit"). Throws std::invalid_argument on a bad scheme or item.
Variant parse_variant(const std::string& spec);

/// Runs the reference (on `c`) and every variant over the tolerance levels; `cases[i]` is the
/// case loaded with variants[i].solver_sets. Rows in variant order, tightest setting last.
std::vector<CompareRow> run_comparison(const io::Case& c, const std::vector<Variant>& variants,
                                       const std::vector<const io::Case*>& cases, const CompareOptions& opt);

/// The same for plain schemes (opt.schemes) on `c`.
std::vector<CompareRow> run_comparison(const io::Case& c, const CompareOptions& opt);

/// Writes the rows with the header
/// scheme,setting,wall_time_s,rhs_evals,steps,err_rel_lateral_mm,err_carbody_roll_rad,derailed,derailment_time_s,derailment_time_error_s
void write_work_precision_csv(const std::string& path, const std::vector<CompareRow>& rows);

}  // namespace quakerail::compare
