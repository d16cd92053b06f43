// Study files: which case to sweep, over which frequencies and amplitudes, for which excitation
// cases, and what counts as derailment. YAML read through io::schema (unknown keys rejected with
// file:line:column); docs/studies.md holds the reference generated from the schema.
//
// A study file does not know the keys of the case it sweeps: each run is the base case with a list
// of `--set KEY=VALUE` overrides (common ones, the excitation case's, then the frequency,
// amplitude and end time). Amplitudes are in mm at this level only; a study's amplitude_key whose
// name ends in `_m` receives metres.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "quakerail/io/schema.hpp"
#include "quakerail/study/limit_search.hpp"

namespace quakerail::study {

/// One named excitation case: overrides applied to the base case (e.g. "excitation.sections=[1]").
/// In a suite study, one per (excitation case, record), named `<case>.<record>`.
struct ExcitationCase {
  std::string name;
  std::vector<std::string> overrides;
  std::string group;   ///< suite: the excitation case (the fragility curve it belongs to)
  int record = -1;     ///< suite: index into Suite::records
};

/// One component of a record: a CSV or AT2 file driving one axis of the track frame.
struct SuiteComponent {
  std::string file;          ///< absolute path
  std::string format;        ///< "at2" or "csv"
  std::string unit = "g";    ///< CSV acceleration unit: "g" or "mps2"
  std::string axis = "y";
};

/// One ground-motion record of a suite: the component whose measure is scaled to the levels, and
/// up to two more (e.g. the vertical) scaled by the same factor.
struct SuiteRecord {
  std::string name;
  SuiteComponent primary;
  std::vector<SuiteComponent> also;
  double im_value = 0;       ///< the primary component's intensity measure (unit of Suite::measure)
  double t_end_s = 0;        ///< time of the last sample of any component [s]
};

/// A suite of records, each scaled to every level of one intensity measure (multiple stripes).
struct Suite {
  std::string measure = "pga";          ///< pga | pgv | housner_si | japanese_si
  std::string unit = "m/s^2";           ///< SI unit of the measure
  std::vector<double> levels;           ///< ascending, distinct, > 0 [unit]
  std::vector<SuiteRecord> records;
  std::string records_key = "excitation.records";  ///< case key that receives the scaled record
  int bootstrap = 500;                  ///< fragility bootstrap replicates
  std::uint64_t seed = 1;               ///< bootstrap seed
};

/// Which derailments count. An entry is `any`, a criterion name as reported by the solver
/// (`lateral_70mm`, `wheel_drop_50mm`), or `event:<element>` (the element's first event counts,
/// at the element's name as "wheel" — for generic cases without derailment monitors).
struct Criteria {
  bool any = false;
  std::vector<std::string> names;
  std::vector<std::string> event_elements;
};

/// End time of a run: start_s + periods / f + free_s, set through `key` (empty: keep the case's).
struct DurationRule {
  double periods = 5;         ///< excitation periods [-]
  double free_s = 5;          ///< free response after the excitation [s]
  double start_s = 0;         ///< when the excitation starts [s]
  std::string key = "time.end_s";
  std::string periods_key;    ///< if not empty, also set to `periods` (the sine's cycle count)
};

struct Study {
  std::string file;           ///< the study file
  std::string name;
  std::string description;
  std::string base_case;      ///< path of the base case (resolved against the study file's folder)
  std::vector<std::string> overrides;       ///< applied to every run, before the case's own
  std::vector<double> frequencies_hz;       ///< ascending, distinct [Hz]
  SearchOptions amplitude;                  ///< amplitude grid and search method [mm]
  std::vector<ExcitationCase> cases;        ///< sorted by name
  /// Excitation case (index into cases) whose limit at a frequency is the first guess of the
  /// other cases' searches there (amplitude.guess_from); -1: no guess.
  int guess_case = -1;
  std::string frequency_key = "excitation.sine.frequency_hz";
  std::string amplitude_key = "excitation.sine.amplitude_mm";
  double amplitude_key_per_mm = 1;          ///< value written per mm: 1 (`_mm` key) or 1e-3 (`_m`)
  DurationRule duration;
  Criteria criteria;
  bool stop_at_derailment = true;           ///< end each run at the first derailment
  std::string stop_at_derailment_key;       ///< if not empty, also forwarded as this case key
  bool save_timeseries = false;             ///< keep timeseries.csv + summary.json of every run
  /// A suite study (key `suite`): tasks are (case, record), each run at every level; no
  /// frequencies, no amplitude search.
  std::optional<Suite> suite;
};

/// The schema of a study file (root table).
const io::Schema& study_schema();

/// The study-file reference in Markdown, generated from the schema.
std::string study_reference_markdown();

/// Loads a study file, applying `--set KEY=VALUE` overrides to the study itself. Throws InputError
/// with every problem found (file:line:column, key, range and unit).
Study load_study(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same from text; `name` stands for the file in messages, base_case is relative to `base_dir`.
Study load_study_text(const std::string& text, const std::string& name, const std::string& base_dir,
                      const std::vector<std::string>& overrides = {});

/// A number as it appears in overrides, files and tables: the shortest text that reads back as
/// the same double ("0.8", "35", "0.035"); grid amplitudes and frequencies are rounded to 1e-9
/// when generated, so equal values always print alike.
std::string format_number(double v);

/// End time of a run at frequency f [s].
double run_end_time_s(const Study& s, double frequency_hz);

/// The complete override list of one run, in application order.
std::vector<std::string> run_overrides(const Study& s, const ExcitationCase& c, double frequency_hz,
                                       double amplitude_mm);

/// Suite: the factor on the record of `c` that brings its measure to `level`.
double suite_scale(const Study& s, const ExcitationCase& c, double level);

/// Suite: the complete override list of one run of `c` at `level` (the study's and the case's
/// overrides, the scaled record, the end time start_s + the record's end + free_s).
std::vector<std::string> suite_run_overrides(const Study& s, const ExcitationCase& c, double level);

/// True if the derailment stop is passed to the solver: stop_at_derailment with criteria `any`
/// (with a subset of criteria, stopping at another criterion could hide a counted one later).
bool effective_stop_at_derailment(const Study& s);

}  // namespace quakerail::study
