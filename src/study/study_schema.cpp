// The schema of a study file. Units are part of the key names (see io/schema.hpp).
#include "quakerail/study/study_file.hpp"

namespace quakerail::study {

namespace {

using namespace quakerail::io;

const Schema kStudyInfoSchema{
    "study",
    "What the study is.",
    {
        string("name").def("study").doc("short name (figure titles)"),
        string("description").def("\"\"").doc("what it sweeps and why"),
    }};

const Schema kAmplitudeSchema{
    "amplitude",
    "The amplitude grid a_k = from_mm + k resolution_mm (<= to_mm) and how the limit is searched on "
    "it. `stepping` is the seed paper's procedure (raise the amplitude one step at a time until the "
    "first derailment); `bisection` brackets the limit and halves the bracket down to one step. "
    "Both check `check_steps` grid points on each side of the limit afterwards.",
    {
        number("from_mm", "mm").min(0).def("5").doc("first amplitude"),
        number("to_mm", "mm").min_exclusive(0).required().doc("largest amplitude tried"),
        number("resolution_mm", "mm").min_exclusive(0).def("5").doc("grid step (the paper: 5 mm)"),
        enumeration("method", {"stepping", "bisection"}).def("stepping").doc("limit search"),
        enumeration("bracket", {"range", "doubling"}).def("range").doc("first bracket of bisection: the whole range, or steps 1, 2, 4, 8, ... from from_mm"),
        integer("check_steps").min(0).max(100).def("1").doc("grid points checked below the limit and above the first derailing amplitude"),
        string("guess_from").def("\"\"").doc("bisection only: an excitation case whose limit at the same frequency is the other cases' first guess (bracketed by steps 1, 2, 4, ... from it); its own searches run first and use `bracket`. Empty: no guess"),
    }};

const Schema kDurationSchema{
    "duration",
    "End time of each run: start_s + periods / f + free_s (the paper: 5 periods, then about 5 s of "
    "free response), written to the case key `key`.",
    {
        number("periods").min_exclusive(0).max(1e4).def("5").doc("excitation periods"),
        number("free_s", "s").min(0).def("5").doc("free response after the excitation (suite: after the record's last sample)"),
        number("start_s", "s").min(0).def("0").doc("when the excitation starts in the case (suite: simulation time of record time 0)"),
        string("key").def("time.end_s").doc("case key of the end time; empty: keep the case's end time"),
        string("periods_key").def("\"\"").doc("case key that also receives `periods` (e.g. the sine's cycle count); empty: not set"),
    }};

const Schema kSuiteComponentSchema{
    "also",
    "A further component of the same record, scaled by the record's factor.",
    {
        string("file").required().doc("record file, relative to the study file"),
        enumeration("format", {"at2", "csv"}).doc("default from the extension (.at2 -> at2, else csv)"),
        enumeration("unit", {"g", "mps2"}).def("g").doc("acceleration unit of a CSV file"),
        enumeration("axis", {"x", "y", "z"}).required().doc("track-frame axis it drives (distinct from the record's)"),
    }};

const Schema kSuiteRecordSchema{
    "records",
    "One ground-motion record of the suite: the component whose intensity measure is scaled to the "
    "levels (its axis in the track frame), and up to two more under `also`.",
    {
        string("name").required().doc("short name (letters, digits, '_', '-', '.'): runs are named `<case>.<name>`"),
        string("file").required().doc("record file, relative to the study file (PEER .AT2 or two-column CSV, e.g. from `quakerail synth`)"),
        enumeration("format", {"at2", "csv"}).doc("default from the extension (.at2 -> at2, else csv)"),
        enumeration("unit", {"g", "mps2"}).def("g").doc("acceleration unit of a CSV file"),
        enumeration("axis", {"x", "y", "z"}).def("y").doc("track-frame axis the record drives"),
        map_list("also", &kSuiteComponentSchema).doc("up to two further components of the record (e.g. the vertical), scaled by the same factor"),
    }};

const Schema kSuiteSchema{
    "suite",
    "A suite of records (multiple-stripe analysis): every record is scaled to every level of the "
    "intensity measure and run once; the sweep then writes fragility.csv and fragility_fit.json "
    "(docs/studies.md). Replaces frequencies_hz and amplitude.",
    {
        map_list("records", &kSuiteRecordSchema).required().doc("the records"),
        enumeration("measure", {"pga", "pgv", "housner_si", "japanese_si"}).def("pga")
            .doc("intensity measure the records are scaled to (docs/ground_motions.md): pga [m/s^2], pgv [m/s], housner_si [m], japanese_si [m/s]"),
        number_list("levels").required().doc("target levels of the measure, in its SI unit (m/s^2 for pga)"),
        string("records_key").def("excitation.records").doc("case key that receives the scaled record (a list of one record map)"),
        integer("bootstrap").min(0).max(100000).def("500").doc("bootstrap replicates of the fragility fit (resampling records)"),
        integer("seed").min(0).def("1").doc("seed of the bootstrap"),
    }};

const Schema kStudySchema{
    "study file",
    "A derailment-limit study: for each excitation case and frequency, the amplitude just before "
    "derailment; or, with `suite`, every record of a suite at every intensity level. Every run is "
    "the base case with `--set` overrides.",
    {
        map("study", &kStudyInfoSchema).doc("name and description"),
        string("base_case").required().doc("case file swept (path relative to the study file)"),
        string_list("overrides").doc("`KEY=VALUE` overrides applied to every run before the excitation case's"),
        any("frequencies_hz").doc("required without `suite`: frequencies [Hz]: a list `[0.5, 1.0]` or a range `{from: 0.5, step: 0.1, to: 3.0}` (both ends included)"),
        map("amplitude", &kAmplitudeSchema).doc("required without `suite`: amplitude grid and limit search"),
        map("suite", &kSuiteSchema).doc("a suite of records scaled to intensity levels instead of the sine sweep"),
        any("excitation_cases").def("{base: []}").doc("named excitation cases, each a list of `KEY=VALUE` overrides: `{single_car: [], car1_only: [\"train.excited_cars=[1]\", \"excitation.sine.start=tapered\"]}`"),
        string("frequency_key").def("excitation.sine.frequency_hz").doc("case key the sweep sets to the frequency in Hz"),
        string("amplitude_key").def("excitation.sine.amplitude_mm").doc("case key the sweep sets to the amplitude; in mm if it ends in `_mm`, in m if it ends in `_m`"),
        map("duration", &kDurationSchema).doc("end time of each run"),
        string_list("criteria").def("[any]").doc("derailment criteria that count: `any`, criterion names (`lateral_70mm`, `wheel_drop_50mm`), or `event:<element>` (the element's first event)"),
        boolean("stop_at_derailment").def("true").doc("end each run at the first derailment (only with criteria `any`; otherwise runs go to their end time)"),
        string("stop_at_derailment_key").def("\"\"").doc("case key that also receives stop_at_derailment; empty: set on the run options directly"),
        boolean("save_timeseries").def("false").doc("keep timeseries.csv and summary.json of every run under OUTDIR/runs/"),
    }};

}  // namespace

const io::Schema& study_schema() { return kStudySchema; }

std::string study_reference_markdown() {
  return "<!-- Generated from src/study/study_schema.cpp (`quakerail sweep --schema`); do not edit. -->\n" +
         io::schema_markdown(kStudySchema, 3);
}

}  // namespace quakerail::study
