// Work-precision comparison of the schemes on one case.
#include "quakerail/compare/compare.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "quakerail/model/dynamics.hpp"

namespace quakerail::compare {

namespace {

// Keeps the compared channels of every output sample of a run.
class ChannelRecorder : public solve::Observer {
 public:
  ChannelRecorder(const model::Model& m, const ComparedChannels& ch) : m_(m), ch_(ch), ws_(m) {}
  void sample(double t, const double* y, const model::Modes& modes) override {
    model::compute_kinematics(m_, modes, t, y, ws_);
    std::vector<double> row;
    for (int k : ch_.monitors) row.push_back(model::wheel_rail_displacement(m_.derailment_monitors[k], ws_).x());
    for (int b : ch_.lateral_bodies) row.push_back(y[m_.bodies[b].q_offset + 1]);
    for (int b : ch_.roll_bodies) row.push_back(y[m_.bodies[b].q_offset + 3]);
    times.push_back(t);
    rows.push_back(std::move(row));
  }
  std::vector<double> times;
  std::vector<std::vector<double>> rows;

 private:
  const model::Model& m_;
  const ComparedChannels& ch_;
  model::Workspace ws_;
};

struct Run {
  solve::RunResult result;
  std::vector<double> times;
  std::vector<std::vector<double>> rows;
};

Run run_once(const io::Case& c, const solve::SolverOptions& opt, const std::vector<double>& y0,
             const ComparedChannels& ch) {
  ChannelRecorder rec(c.model, ch);
  Run r;
  r.result = solve::simulate(c.model, opt, c.run, y0, &rec);
  r.times = std::move(rec.times);
  r.rows = std::move(rec.rows);
  return r;
}

std::string format_setting(const char* name, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s=%.3g", name, v);
  return buf;
}

}  // namespace

ComparedChannels compared_channels(const model::Model& m) {
  ComparedChannels ch;
  for (size_t k = 0; k < m.derailment_monitors.size(); ++k) ch.monitors.push_back(static_cast<int>(k));
  for (size_t b = 0; b < m.bodies.size(); ++b)
    if (m.bodies[b].kind == model::BodyKind::Free6 && m.bodies[b].name.find("carbody") != std::string::npos)
      ch.roll_bodies.push_back(static_cast<int>(b));
  if (ch.roll_bodies.empty())
    for (size_t b = 0; b < m.bodies.size(); ++b)
      if (m.bodies[b].kind == model::BodyKind::Free6) ch.roll_bodies.push_back(static_cast<int>(b));
  if (ch.monitors.empty()) ch.lateral_bodies = ch.roll_bodies;
  return ch;
}

Variant parse_variant(const std::string& spec) {
  Variant v;
  v.label = spec;
  const size_t colon = spec.find(':');
  v.scheme = solve::scheme_from_name(spec.substr(0, colon));
  for (size_t start = colon; start != std::string::npos;) {
    const size_t next = spec.find(':', start + 1);
    const std::string item = spec.substr(start + 1, next == std::string::npos ? std::string::npos : next - start - 1);
    if (item.find('=') == std::string::npos || item.front() == '=')
      throw std::invalid_argument("scheme variant '" + spec + "': item '" + item +
                                  "' is not KEY=VALUE (KEY a key of the solver block, e.g. imex_table=ARK548L2SA)");
    v.solver_sets.push_back("solver." + item);
    start = next;
  }
  return v;
}

std::vector<CompareRow> run_comparison(const io::Case& c, const CompareOptions& opt) {
  std::vector<Variant> variants;
  std::vector<const io::Case*> cases;
  for (solve::Scheme s : opt.schemes) {
    variants.push_back({solve::scheme_name(s), s, {}});
    cases.push_back(&c);
  }
  return run_comparison(c, variants, cases, opt);
}

std::vector<CompareRow> run_comparison(const io::Case& c, const std::vector<Variant>& variants,
                                       const std::vector<const io::Case*>& cases, const CompareOptions& opt) {
  if (cases.size() != variants.size()) throw std::invalid_argument("run_comparison: one case per variant");
  std::vector<double> y0 = model::reference_state(c.model);
  if (c.start_from_equilibrium) {
    const auto eq = solve::solve_static_equilibrium(c.model, c.run.t_start_s, y0);
    if (!eq.converged) throw std::runtime_error(eq.message);
  }
  const ComparedChannels ch = compared_channels(c.model);
  const size_t n_lat = ch.monitors.size() + ch.lateral_bodies.size();

  // Reference: ImEx at a very tight tolerance.
  solve::SolverOptions ref_opt = c.solver;
  ref_opt.scheme = solve::Scheme::Imex;
  ref_opt.rtol = opt.reference_rtol;
  ref_opt.atol_position_m = c.solver.atol_position_m * opt.reference_rtol / c.solver.rtol;
  ref_opt.atol_velocity_mps = c.solver.atol_velocity_mps * opt.reference_rtol / c.solver.rtol;
  ref_opt.atol_internal = c.solver.atol_internal * opt.reference_rtol / c.solver.rtol;
  const Run ref = run_once(c, ref_opt, y0, ch);
  if (!ref.result.ok) throw std::runtime_error("reference run failed: " + ref.result.failure);
  const double ref_t_derail = ref.result.derailed() ? ref.result.derailments.front().t_s : -1;

  std::vector<CompareRow> rows;
  for (size_t vi = 0; vi < variants.size(); ++vi) {
    const solve::Scheme scheme = variants[vi].scheme;
    const io::Case& vc = *cases[vi];
    for (int level = 0; level < opt.levels; ++level) {
      solve::SolverOptions o = vc.solver;
      o.scheme = scheme;
      CompareRow row;
      row.scheme = variants[vi].label;
      if (scheme == solve::Scheme::CentralDifference) {
        // From the stable step downwards, halving.
        o.cd_step_s = 0;
        o.cd_safety = 0.9 / std::pow(2.0, level);
      } else {
        const double f = std::pow(10.0, -level);
        o.rtol = opt.rtol_loosest * f;
        const double scale = o.rtol / vc.solver.rtol;
        o.atol_position_m = vc.solver.atol_position_m * scale;
        o.atol_velocity_mps = vc.solver.atol_velocity_mps * scale;
        o.atol_internal = vc.solver.atol_internal * scale;
        row.setting = format_setting("rtol", o.rtol);
      }
      const Run r = run_once(vc, o, y0, ch);
      const auto& s = r.result.stats;
      if (scheme == solve::Scheme::CentralDifference) row.setting = format_setting("h", o.cd_safety * s.stable_step_s);
      row.ok = r.result.ok;
      row.wall_time_s = s.wall_time_s;
      row.rhs_evals = s.rhs_explicit + s.rhs_implicit;
      row.steps = s.steps;
      // Errors on the common output grid (both runs sample at the same output times).
      const size_t n = std::min(r.rows.size(), ref.rows.size());
      for (size_t i = 0; i < n; ++i)
        for (size_t k = 0; k < r.rows[i].size(); ++k) {
          const double e = std::abs(r.rows[i][k] - ref.rows[i][k]);
          if (k < n_lat) row.err_rel_lateral_mm = std::max(row.err_rel_lateral_mm, 1000 * e);
          else row.err_carbody_roll_rad = std::max(row.err_carbody_roll_rad, e);
        }
      if (!row.ok || r.rows.size() < ref.rows.size()) row.err_rel_lateral_mm = row.err_carbody_roll_rad = NAN;
      row.derailed = r.result.derailed();
      if (row.derailed) {
        row.derailment_time_s = r.result.derailments.front().t_s;
        if (ref_t_derail >= 0) row.derailment_time_error_s = std::abs(row.derailment_time_s - ref_t_derail);
      }
      rows.push_back(row);
    }
  }
  return rows;
}

void write_work_precision_csv(const std::string& path, const std::vector<CompareRow>& rows) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "scheme,setting,wall_time_s,rhs_evals,steps,err_rel_lateral_mm,err_carbody_roll_rad,derailed,"
         "derailment_time_s,derailment_time_error_s\n";
  char buf[512];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%s,%s,%.6g,%ld,%ld,%.6g,%.6g,%s,%.6g,%.6g\n", r.scheme.c_str(), r.setting.c_str(),
                  r.wall_time_s, r.rhs_evals, r.steps, r.err_rel_lateral_mm, r.err_carbody_roll_rad,
                  r.derailed ? "true" : "false", r.derailment_time_s, r.derailment_time_error_s);
    out << buf;
  }
}

}  // namespace quakerail::compare
