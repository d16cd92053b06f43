// Study file -> Study: typed reading through the schema, then the checks the schema cannot express
// (the two shapes of frequencies_hz, the named excitation cases, criterion names, units of keys).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

#include "quakerail/study/study_file.hpp"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "quakerail/excitation/intensity_measures.hpp"

namespace quakerail::study {

namespace {

// A scalar as a finite double (the whole text must be the number).
bool parse_number(const YAML::Node& n, double* out) {
  if (!n.IsScalar()) return false;
  std::string_view s = n.Scalar();
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*out);
}

double round9(double v) { return std::round(v * 1e9) / 1e9; }

// Collects problems with their locations; throws them all at the end.
struct Issues {
  const io::Document& doc;
  std::vector<InputIssue> list;
  void add(const YAML::Node& at, const std::string& key, std::string message) {
    InputIssue i;  // field by field: braces trip a GCC 12 -Wmaybe-uninitialized false positive
    i.where = doc.location(at);
    i.key = key;
    i.message = std::move(message);
    list.push_back(std::move(i));
  }
};

// frequencies_hz: a list of numbers, or {from, step, to} with both ends included.
std::vector<double> read_frequencies(const YAML::Node& n, Issues& is) {
  const std::string key = "frequencies_hz";
  std::vector<double> f;
  auto check = [&](const YAML::Node& v, const std::string& k, double* out, bool step) {
    if (!parse_number(v, out)) return is.add(v, k, "expected a number in [Hz], got '" + (v.IsScalar() ? v.Scalar() : "a list or map") + "'"), false;
    if (!(*out > 0) || (!step && *out > 100))
      return is.add(v, k, std::string("must be > 0") + (step ? "" : " and <= 100") + " Hz, got " + v.Scalar()), false;
    return true;
  };
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      double v = 0;
      if (check(n[i], key + "[" + std::to_string(i) + "]", &v, false)) f.push_back(round9(v));
    }
    if (n.size() == 0) is.add(n, key, "needs at least one frequency");
  } else if (n.IsMap()) {
    double r[3] = {0, 0, 0};
    const char* names[3] = {"from", "step", "to"};
    bool ok = true;
    for (const auto& kv : n) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (k != "from" && k != "step" && k != "to")
        is.add(kv.first, key + "." + k, "unknown key in a frequency range; valid keys: `from`, `step`, `to`"), ok = false;
    }
    for (int i = 0; i < 3; ++i) {
      if (!n[names[i]]) {
        is.add(n, key, std::string("missing `") + names[i] + "` in the range {from, step, to} [Hz]"), ok = false;
        continue;
      }
      ok = check(n[names[i]], key + "." + names[i], &r[i], i == 1) && ok;
    }
    if (!ok) return f;
    if (r[2] < r[0]) return is.add(n["to"], key + ".to", "must be >= from"), f;
    const double count = std::floor((r[2] - r[0]) / r[1] + 1e-9);
    if (count > 1e5) return is.add(n["step"], key + ".step", "gives more than 100000 frequencies"), f;
    for (int i = 0; i <= static_cast<int>(count); ++i) f.push_back(round9(r[0] + i * r[1]));
  } else {
    is.add(n, key, "expected a list of frequencies [Hz] or a range {from, step, to}");
  }
  std::sort(f.begin(), f.end());
  if (std::adjacent_find(f.begin(), f.end()) != f.end()) is.add(n, key, "frequencies must be distinct");
  return f;
}

// A name usable in a CSV field and a directory name.
bool plain_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

// excitation_cases: {name: [KEY=VALUE, ...], ...}; an empty list or null means the base case.
std::vector<ExcitationCase> read_cases(const YAML::Node& n, Issues& is) {
  const std::string key = "excitation_cases";
  std::vector<ExcitationCase> cases;
  if (!n.IsMap() || n.size() == 0) {
    is.add(n, key, "expected a map of named cases, each a list of KEY=VALUE overrides, e.g. {single_car: [], car1_only: [\"train.excited_cars=[1]\", \"excitation.sine.start=tapered\"]}");
    return cases;
  }
  std::set<std::string> seen;
  for (const auto& kv : n) {
    ExcitationCase c;
    c.name = kv.first.IsScalar() ? kv.first.Scalar() : "";
    const std::string k = key + "." + c.name;
    if (!plain_name(c.name)) is.add(kv.first, k, "case names may use letters, digits, '_', '-' and '.' only");
    if (!seen.insert(c.name).second) is.add(kv.first, k, "duplicate case name");
    const YAML::Node& v = kv.second;
    if (v.IsSequence()) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i].IsScalar() && v[i].Scalar().find('=') != std::string::npos) c.overrides.push_back(v[i].Scalar());
        else is.add(v[i], k + "[" + std::to_string(i) + "]", "expected a KEY=VALUE override string (quote it if VALUE is a list)");
      }
    } else if (!v.IsNull()) {
      is.add(v, k, "expected a list of KEY=VALUE overrides ([] for none)");
    }
    cases.push_back(std::move(c));
  }
  std::sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return cases;
}

// criteria: any | <criterion name> | event:<element>.
Criteria read_criteria(const io::View& root, Issues& is) {
  Criteria c;
  const auto names = root.strings("criteria");
  if (names.empty()) is.list.push_back(root.issue("criteria", "needs at least one criterion (`any` counts every derailment criterion)"));
  for (const std::string& n : names) {
    if (n == "any") c.any = true;
    else if (n.rfind("event:", 0) == 0 && n.size() > 6) c.event_elements.push_back(n.substr(6));
    else if (plain_name(n)) c.names.push_back(n);
    else is.list.push_back(root.issue("criteria", "'" + n + "' is not `any`, a criterion name (e.g. lateral_70mm) or event:<element>"));
  }
  return c;
}

// A record path's format: .at2 (any case) -> at2, else csv.
std::string format_of(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".at2" ? "at2" : "csv";
}

// suite: the records (read now, to know their measure and length), the levels, the settings.
Suite read_suite(const io::View& v, const std::string& base_dir, Issues& is) {
  Suite su;
  su.measure = v.string("measure");
  const auto measure = excitation::parse_scalable_measure(su.measure);
  su.unit = std::string(excitation::unit_of(*measure));
  su.records_key = v.string("records_key");
  su.bootstrap = v.integer("bootstrap");
  su.seed = static_cast<std::uint64_t>(v.integer("seed"));
  std::set<std::string> seen;
  for (const io::View& r : v.list("records")) {
    SuiteRecord rec;
    rec.name = r.string("name");
    if (!plain_name(rec.name)) is.list.push_back(r.issue("name", "record names may use letters, digits, '_', '-' and '.' only"));
    if (!seen.insert(rec.name).second) is.list.push_back(r.issue("name", "duplicate record name '" + rec.name + "'"));
    // Each component is read now: the primary's measure, every component's length.
    auto component = [&](const io::View& c, bool primary) {
      SuiteComponent k;
      const std::filesystem::path f = c.string("file");
      k.file = std::filesystem::absolute(f.is_absolute() ? f : std::filesystem::path(base_dir) / f).lexically_normal().string();
      k.format = c.has("format") ? c.string("format") : format_of(k.file);
      k.unit = c.string("unit");
      k.axis = c.string("axis");
      try {
        excitation::GroundMotionRecord g;
        if (k.format == "at2") {
          g = excitation::read_peer_at2(k.file);
        } else {
          const auto unit = k.unit == "g" ? excitation::AccelerationUnit::g : excitation::AccelerationUnit::m_per_s2;
          g = excitation::read_csv_record(k.file, {unit, 0.0});
        }
        rec.t_end_s = std::max(rec.t_end_s, g.t_end());
        if (primary) {
          rec.im_value = excitation::measure_value(g, *measure);
          if (!(rec.im_value > 0))
            is.list.push_back(c.issue("file", fmt::format("record '{}' has {} = 0, so it cannot be scaled to a level", rec.name, su.measure)));
        }
      } catch (const InputError& e) {
        for (InputIssue i : e.issues()) {
          i.message = "(suite record '" + rec.name + "' of " + c.location().file + ") " + i.message;
          is.list.push_back(std::move(i));
        }
      }
      return k;
    };
    rec.primary = component(r, true);
    std::set<std::string> axes{rec.primary.axis};
    for (const io::View& c : r.list("also")) {
      rec.also.push_back(component(c, false));
      if (!axes.insert(rec.also.back().axis).second)
        is.list.push_back(c.issue("axis", "two components of record '" + rec.name + "' drive axis " + rec.also.back().axis));
    }
    if (rec.also.size() > 2) is.list.push_back(r.issue("also", "a record has at most three components (x, y, z)"));
    su.records.push_back(std::move(rec));
  }
  su.levels = v.numbers("levels");
  for (double l : su.levels)
    if (!(l > 0) || !std::isfinite(l))
      is.list.push_back(v.issue("levels", fmt::format("every level must be > 0 {}, got {}", su.unit, l)));
  std::sort(su.levels.begin(), su.levels.end());
  if (su.levels.empty()) is.list.push_back(v.issue("levels", "needs at least one level [" + su.unit + "]"));
  if (std::adjacent_find(su.levels.begin(), su.levels.end()) != su.levels.end())
    is.list.push_back(v.issue("levels", "levels must be distinct"));
  for (double& l : su.levels) l = round9(l);
  return su;
}

// A suite's internal cases: one per (excitation case, record), named `<case>.<record>`.
std::vector<ExcitationCase> suite_cases(const std::vector<ExcitationCase>& cases, const Suite& su) {
  std::vector<ExcitationCase> out;
  for (const ExcitationCase& c : cases)
    for (std::size_t r = 0; r < su.records.size(); ++r)
      out.push_back({c.name + "." + su.records[r].name, c.overrides, c.name, static_cast<int>(r)});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

Study build(const io::Document& doc, const std::string& base_dir) {
  const io::View root(doc, study_schema());
  Issues is{doc, {}};
  Study s;
  s.file = doc.file();
  s.name = root.map("study").string("name");
  s.description = root.map("study").string("description");

  // Base case, relative to the study file.
  const std::filesystem::path base = root.string("base_case");
  s.base_case = (base.is_absolute() ? base : std::filesystem::path(base_dir) / base).lexically_normal().string();
  if (!std::filesystem::is_regular_file(s.base_case))
    is.list.push_back(root.issue("base_case", "no case file at " + s.base_case + " (paths are relative to the study file)"));
  s.overrides = root.strings("overrides");

  // A suite replaces frequencies and amplitudes: one "frequency" 0 per task, levels per run.
  s.cases = read_cases(root.raw("excitation_cases"), is);
  if (root.has("suite")) {
    for (const char* k : {"frequencies_hz", "amplitude"})
      if (root.has(k)) is.list.push_back(root.issue(k, "not used in a suite study (the levels are suite.levels)"));
    s.suite = read_suite(root.map("suite"), base_dir, is);
    s.cases = suite_cases(s.cases, *s.suite);
    s.frequencies_hz = {0};
  } else {
    for (const char* k : {"frequencies_hz", "amplitude"})
      if (!root.has(k)) is.list.push_back(root.issue(k, "required (or give `suite` for a suite of records)"));
    if (root.has("frequencies_hz")) s.frequencies_hz = read_frequencies(root.raw("frequencies_hz"), is);
  }

  // Amplitude grid and search.
  const io::View a = root.map("amplitude");
  if (!s.suite && root.has("amplitude")) {
    s.amplitude.from_mm = a.number("from_mm");
    s.amplitude.to_mm = a.number("to_mm");
    s.amplitude.resolution_mm = a.number("resolution_mm");
    s.amplitude.method = a.string("method") == "bisection" ? SearchMethod::Bisection : SearchMethod::Stepping;
    s.amplitude.bracket = a.string("bracket") == "doubling" ? Bracket::Doubling : Bracket::Range;
    s.amplitude.check_steps = a.integer("check_steps");
    if (const std::string g = a.string("guess_from"); !g.empty()) {
      const auto it = std::find_if(s.cases.begin(), s.cases.end(), [&](const ExcitationCase& c) { return c.name == g; });
      std::string names;
      for (const auto& c : s.cases) names += (names.empty() ? "" : ", ") + c.name;
      if (it == s.cases.end())
        is.list.push_back(a.issue("guess_from", "'" + g + "' is not an excitation case (cases: " + names + ")"));
      else if (s.amplitude.method != SearchMethod::Bisection)
        is.list.push_back(a.issue("guess_from", "needs method: bisection (stepping always starts at from_mm)"));
      else
        s.guess_case = static_cast<int>(it - s.cases.begin());
    }
    if (s.amplitude.to_mm < s.amplitude.from_mm)
      is.list.push_back(a.issue("to_mm", "must be >= from_mm (" + format_number(s.amplitude.from_mm) + " mm)"));
    else if ((s.amplitude.to_mm - s.amplitude.from_mm) / s.amplitude.resolution_mm > 1e6)
      is.list.push_back(a.issue("resolution_mm", "gives more than 1e6 grid amplitudes"));
  }

  // Keys set per run; the amplitude key's unit comes from its name.
  s.frequency_key = root.string("frequency_key");
  s.amplitude_key = root.string("amplitude_key");
  auto ends_with = [](const std::string& t, const std::string& e) {
    return t.size() >= e.size() && t.compare(t.size() - e.size(), e.size(), e) == 0;
  };
  if (ends_with(s.amplitude_key, "_mm")) s.amplitude_key_per_mm = 1;
  else if (ends_with(s.amplitude_key, "_m")) s.amplitude_key_per_mm = 1e-3;
  else is.list.push_back(root.issue("amplitude_key", "must end in _mm or _m (the unit of the case key)"));

  // Duration rule.
  const io::View d = root.map("duration");
  s.duration.periods = d.number("periods");
  s.duration.free_s = d.number("free_s");
  s.duration.start_s = d.number("start_s");
  s.duration.key = d.string("key");
  s.duration.periods_key = d.string("periods_key");

  // Outcome.
  s.criteria = read_criteria(root, is);
  s.stop_at_derailment = root.boolean("stop_at_derailment");
  s.stop_at_derailment_key = root.string("stop_at_derailment_key");
  s.save_timeseries = root.boolean("save_timeseries");
  if (!is.list.empty()) throw InputError(is.list);
  return s;
}

}  // namespace

std::string format_number(double v) {
  if (v == 0) return "0";  // also -0
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Study load_study(const std::string& path, const std::vector<std::string>& overrides) {
  io::Document doc = io::Document::load_file(path);
  doc.apply_overrides(overrides);
  return build(doc, std::filesystem::path(path).parent_path().string());
}

Study load_study_text(const std::string& text, const std::string& name, const std::string& base_dir,
                      const std::vector<std::string>& overrides) {
  io::Document doc = io::Document::load_string(text, name);
  doc.apply_overrides(overrides);
  return build(doc, base_dir);
}

double run_end_time_s(const Study& s, double frequency_hz) {
  return round9(s.duration.start_s + s.duration.periods / frequency_hz + s.duration.free_s);
}

double suite_scale(const Study& s, const ExcitationCase& c, double level) {
  return level / s.suite->records[static_cast<std::size_t>(c.record)].im_value;
}

std::vector<std::string> suite_run_overrides(const Study& s, const ExcitationCase& c, double level) {
  const SuiteRecord& r = s.suite->records[static_cast<std::size_t>(c.record)];
  std::vector<std::string> o = s.overrides;
  o.insert(o.end(), c.overrides.begin(), c.overrides.end());
  std::string list;
  auto add = [&](const SuiteComponent& k) {
    list += fmt::format("{}{{file: {}, format: {}, unit: {}, axis: {}, scale: {}, start_s: {}}}", list.empty() ? "" : ", ",
                        nlohmann::json(k.file).dump(), k.format, k.unit, k.axis, format_number(suite_scale(s, c, level)),
                        format_number(s.duration.start_s));
  };
  add(r.primary);
  for (const SuiteComponent& k : r.also) add(k);
  o.push_back(s.suite->records_key + "=[" + list + "]");
  if (!s.duration.key.empty())
    o.push_back(s.duration.key + "=" + format_number(round9(s.duration.start_s + r.t_end_s + s.duration.free_s)));
  if (!s.duration.periods_key.empty()) o.push_back(s.duration.periods_key + "=" + format_number(s.duration.periods));
  if (!s.stop_at_derailment_key.empty())
    o.push_back(s.stop_at_derailment_key + "=" + (effective_stop_at_derailment(s) ? "true" : "false"));
  return o;
}

bool effective_stop_at_derailment(const Study& s) { return s.stop_at_derailment && s.criteria.any; }

std::vector<std::string> run_overrides(const Study& s, const ExcitationCase& c, double frequency_hz,
                                       double amplitude_mm) {
  std::vector<std::string> o = s.overrides;
  o.insert(o.end(), c.overrides.begin(), c.overrides.end());
  o.push_back(s.frequency_key + "=" + format_number(frequency_hz));
  const double a = s.amplitude_key_per_mm == 1 ? amplitude_mm : amplitude_mm / 1000;
  o.push_back(s.amplitude_key + "=" + format_number(a));
  if (!s.duration.key.empty()) o.push_back(s.duration.key + "=" + format_number(run_end_time_s(s, frequency_hz)));
  if (!s.duration.periods_key.empty()) o.push_back(s.duration.periods_key + "=" + format_number(s.duration.periods));
  if (!s.stop_at_derailment_key.empty())
    o.push_back(s.stop_at_derailment_key + "=" + (effective_stop_at_derailment(s) ? "true" : "false"));
  return o;
}

}  // namespace quakerail::study
