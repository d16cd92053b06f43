// Outputs of a suite study: every run's outcome, the fragility counts, the lognormal fit with its
// bootstrap intervals and band (fragility.hpp).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "quakerail/io/run_output.hpp"
#include "quakerail/study/fragility.hpp"
#include "quakerail/study/sweep.hpp"

namespace quakerail::study {

namespace {

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

std::string outcome_text(Outcome o) { return o == Outcome::Derailed ? "derailed" : o == Outcome::Safe ? "safe" : "unknown"; }

}  // namespace

void write_suite_outputs(const std::string& out_dir, const Study& s, const std::vector<TaskLimit>& limits) {
  using nlohmann::json;
  const Suite& su = *s.suite;

  // Every run's outcome; the observations of each fragility case (Unknown outcomes left out).
  std::string runs = "case,record,im,im_value,scale,outcome\n";
  std::map<std::string, std::vector<FragilityObservation>> obs;
  std::map<std::string, int> incomplete, unknown;
  for (std::size_t t = 0; t < limits.size(); ++t) {
    const TaskLimit& l = limits[t];
    const auto it = std::find_if(s.cases.begin(), s.cases.end(), [&](const ExcitationCase& c) { return c.name == l.case_name; });
    if (it == s.cases.end()) continue;
    const std::string& record = su.records[static_cast<std::size_t>(it->record)].name;
    obs[it->group];  // every case gets a row in fragility_fit.json, even without known outcomes
    if (!l.complete) ++incomplete[it->group];
    for (const Evaluation& e : l.result.evaluations) {
      runs += fmt::format("{},{},{},{},{},{}\n", it->group, record, su.measure, format_number(e.amplitude_mm),
                          fmt::format("{:.6g}", suite_scale(s, *it, e.amplitude_mm)), outcome_text(e.outcome));
      if (e.outcome == Outcome::Unknown) ++unknown[it->group];
      else obs[it->group].push_back({it->record, e.amplitude_mm, e.outcome == Outcome::Derailed});
    }
  }
  write_text_atomically(out_dir + "/suite.csv", runs);

  // Counts, fit, bootstrap per case.
  std::string counts = "case,im,im_value,runs,derailed,probability\n";
  std::string band = "case,im,im_value,probability_fit,probability_lo,probability_hi\n";
  json cases = json::object();
  for (const auto& [name, o] : obs) {
    const FragilityResult r = fragility(o, su.bootstrap, su.seed);
    for (const FragilityLevel& l : r.levels)
      counts += fmt::format("{},{},{},{},{},{:.6g}\n", name, su.measure, format_number(l.im), l.runs, l.derailed,
                            static_cast<double>(l.derailed) / l.runs);
    for (std::size_t g = 0; g < r.band_im.size(); ++g)
      band += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g}\n", name, su.measure, r.band_im[g],
                          lognormal_fragility(r.band_im[g], r.fit.median, r.fit.beta), r.band_lo[g], r.band_hi[g]);
    int n = 0, d = 0;
    for (const FragilityLevel& l : r.levels) n += l.runs, d += l.derailed;
    json c = {{"status", r.fit.status}, {"runs", n}, {"derailed", d}, {"unknown_runs", unknown[name]},
              {"incomplete_records", incomplete[name]}};
    if (r.fit.ok()) {
      c["median"] = r.fit.median;
      c["beta"] = r.fit.beta;
      c["median_interval"] = {r.median_lo, r.median_hi};
      c["beta_interval"] = {r.beta_lo, r.beta_hi};
      c["log_likelihood"] = r.fit.log_likelihood;
      c["bootstrap_fitted"] = r.bootstrap_fitted;
      c["beta_at_bound"] = r.fit.beta <= kMinBeta * 1.0001 || r.fit.beta >= kMaxBeta * 0.9999;
      c["separated"] = r.fit.separated;
      if (r.fit.separated) c["median_bracket"] = {r.fit.bracket_lo, r.fit.bracket_hi};
      if (r.fit.separated)
        c["message"] = "the outcomes switch from no derailment to only derailments within one level step: beta is not "
                       "identified (the likelihood grows as beta -> 0); add records or levels between";
    } else {
      c["median"] = nullptr;
      c["beta"] = nullptr;
      c["message"] = r.message;
    }
    cases[name] = c;
  }
  write_text_atomically(out_dir + "/fragility.csv", counts);
  write_text_atomically(out_dir + "/fragility_band.csv", band);
  const json j = {{"study", s.name},
                  {"study_file", s.file},
                  {"im", su.measure},
                  {"im_unit", su.unit},
                  {"levels", su.levels},
                  {"records", static_cast<int>(su.records.size())},
                  {"model", "P(derail | im) = Phi(ln(im / median) / beta), binomial maximum likelihood over the levels"},
                  {"confidence", 0.95},
                  {"bootstrap", su.bootstrap},
                  {"bootstrap_seed", su.seed},
                  {"bootstrap_unit", "record (all its levels together), percentile intervals"},
                  {"cases", cases}};
  io::write_json(out_dir + "/fragility_fit.json", j);
}

}  // namespace quakerail::study
