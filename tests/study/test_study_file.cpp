// Study files: reading, defaults, the two frequency forms, errors with file:line, run overrides.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "quakerail/study/study_file.hpp"

namespace quakerail::study {
namespace {

const std::string kData = std::string(QUAKERAIL_TEST_DATA_DIR) + "/data";

Study load(const std::string& text, const std::vector<std::string>& sets = {}) {
  return load_study_text(text, "s.yaml", kData, sets);
}

// The issues of a rejected study, one per line, formatted as the user sees them.
std::string errors(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    load(text, sets);
  } catch (const InputError& e) {
    std::string out;
    for (const auto& i : e.issues()) out += i.format() + "\n";
    return out;
  }
  return "";
}

const char* kMinimal = R"(base_case: two_body_study.yaml
frequencies_hz: [2.0, 0.5]
amplitude: {to_mm: 100}
)";

TEST(StudyFile, MinimalWithDefaults) {
  const Study s = load(kMinimal);
  EXPECT_EQ(s.base_case, kData + "/two_body_study.yaml");
  EXPECT_EQ(s.frequencies_hz, (std::vector<double>{0.5, 2.0}));  // sorted
  EXPECT_EQ(s.amplitude.from_mm, 5);
  EXPECT_EQ(s.amplitude.resolution_mm, 5);
  EXPECT_EQ(s.amplitude.method, SearchMethod::Stepping);
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_EQ(s.cases[0].name, "base");
  EXPECT_EQ(s.frequency_key, "excitation.sine.frequency_hz");
  EXPECT_EQ(s.amplitude_key, "excitation.sine.amplitude_mm");
  EXPECT_EQ(s.amplitude_key_per_mm, 1);
  EXPECT_EQ(s.duration.periods, 5);
  EXPECT_EQ(s.duration.free_s, 5);
  EXPECT_TRUE(s.criteria.any);
  EXPECT_TRUE(s.stop_at_derailment);
  // The paper: 5 periods at 0.5 Hz + 5 s free = 15 s.
  EXPECT_DOUBLE_EQ(run_end_time_s(s, 0.5), 15.0);
}

TEST(StudyFile, FrequencyRangeIncludesBothEnds) {
  const Study s = load(R"(base_case: two_body_study.yaml
frequencies_hz: {from: 0.5, step: 0.1, to: 3.0}
amplitude: {to_mm: 100}
)");
  ASSERT_EQ(s.frequencies_hz.size(), 26u);
  EXPECT_EQ(format_number(s.frequencies_hz[2]), "0.7");  // not 0.7000000000000001
  EXPECT_EQ(format_number(s.frequencies_hz.back()), "3");
}

TEST(StudyFile, ExcitationCasesSortedAndOverridesInOrder) {
  const Study s = load(R"(base_case: two_body_study.yaml
frequencies_hz: [1.2]
amplitude: {from_mm: 10, to_mm: 100}
overrides: ["solver.rtol=1e-7"]
excitation_cases:
  single_car: []
  car1_only: ["excitation.sections=[1]"]
frequency_key: motions.base_motion.sines[0].frequency_hz
amplitude_key: motions.base_motion.sines[0].amplitude_m
duration:
  periods: 5
  free_s: 2
  start_s: 0.5
  periods_key: motions.base_motion.sines[0].cycles
stop_at_derailment_key: time.stop
)");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "car1_only");
  EXPECT_EQ(s.cases[1].name, "single_car");
  EXPECT_EQ(s.amplitude_key_per_mm, 1e-3);
  const auto o = run_overrides(s, s.cases[0], 1.2, 35);
  const std::vector<std::string> expected = {
      "solver.rtol=1e-7",
      "excitation.sections=[1]",
      "motions.base_motion.sines[0].frequency_hz=1.2",
      "motions.base_motion.sines[0].amplitude_m=0.035",   // mm at the study level, m in the case
      "time.end_s=6.666666667",                           // 0.5 + 5 / 1.2 + 2, rounded to 1e-9
      "motions.base_motion.sines[0].cycles=5",
      "time.stop=true"};
  EXPECT_EQ(o, expected);
}

TEST(StudyFile, UnknownKeyNamesFileLineAndSuggestion) {
  const std::string e = errors(R"(base_case: two_body_study.yaml
frequencies_hz: [1.0]
amplitude: {to_mm: 100, resolution: 5}
critera: [any]
)");
  EXPECT_NE(e.find("s.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("amplitude.resolution"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean `resolution_mm`"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean `criteria`"), std::string::npos) << e;
}

TEST(StudyFile, FreeFormKeysAreChecked) {
  const std::string e = errors(R"(base_case: nowhere.yaml
frequencies_hz: {from: 0.5, stride: 0.1, to: 3.0}
amplitude: {from_mm: 50, to_mm: 10}
excitation_cases:
  "bad name": []
  fine: [42]
amplitude_key: excitation.amplitude
criteria: ["event:", "lateral 70"]
)");
  EXPECT_NE(e.find("s.yaml:1:"), std::string::npos) << e;                       // base case missing
  EXPECT_NE(e.find("frequencies_hz.stride"), std::string::npos) << e;           // unknown range key
  EXPECT_NE(e.find("missing `step`"), std::string::npos) << e;
  EXPECT_NE(e.find("amplitude.to_mm: must be >= from_mm"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:5:"), std::string::npos) << e;                       // case name
  EXPECT_NE(e.find("s.yaml:6:"), std::string::npos) << e;                       // override not KEY=VALUE
  EXPECT_NE(e.find("must end in _mm or _m"), std::string::npos) << e;
  EXPECT_NE(e.find("'event:' is not"), std::string::npos) << e;
  EXPECT_NE(e.find("'lateral 70' is not"), std::string::npos) << e;
}

TEST(StudyFile, BadFrequencies) {
  EXPECT_NE(errors("base_case: two_body_study.yaml\nfrequencies_hz: [1, -2, x]\namplitude: {to_mm: 10}\n")
                .find("frequencies_hz[1]: must be > 0"),
            std::string::npos);
  EXPECT_NE(errors("base_case: two_body_study.yaml\nfrequencies_hz: [1, 1.0]\namplitude: {to_mm: 10}\n")
                .find("distinct"),
            std::string::npos);
  EXPECT_NE(errors("base_case: two_body_study.yaml\nfrequencies_hz: 3\namplitude: {to_mm: 10}\n")
                .find("s.yaml:2:"),
            std::string::npos);
}

// guess_from must name an excitation case and needs bisection.
TEST(StudyFile, GuessFromNamesACaseAndNeedsBisection) {
  const std::string head = "base_case: two_body_study.yaml\nfrequencies_hz: [1]\nexcitation_cases: {a: [], b: []}\n";
  const std::string unknown = errors(head + "amplitude: {to_mm: 10, method: bisection, guess_from: c}\n");
  EXPECT_NE(unknown.find("amplitude.guess_from: 'c' is not an excitation case (cases: a, b)"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find(":4:"), std::string::npos) << unknown;
  const std::string stepping = errors(head + "amplitude: {to_mm: 10, guess_from: a}\n");
  EXPECT_NE(stepping.find("needs method: bisection"), std::string::npos) << stepping;
}

TEST(StudyFile, SetOverridesTheStudy) {
  const Study s = load(kMinimal, {"amplitude.method=bisection", "criteria=[lateral_70mm, event:stopper]"});
  EXPECT_EQ(s.amplitude.method, SearchMethod::Bisection);
  EXPECT_FALSE(s.criteria.any);
  EXPECT_EQ(s.criteria.names, std::vector<std::string>{"lateral_70mm"});
  EXPECT_EQ(s.criteria.event_elements, std::vector<std::string>{"stopper"});
  // A subset of criteria: the run must not stop at another criterion first.
  EXPECT_FALSE(effective_stop_at_derailment(s));
  EXPECT_NE(errors(kMinimal, {"amplitude.method=bisect"}).find("--set amplitude.method=bisect"), std::string::npos);
}

TEST(StudyFile, LoadsFromFileRelativeToIt) {
  const Study s = load_study(kData + "/two_body.study.yaml");
  EXPECT_EQ(s.base_case, kData + "/two_body_study.yaml");
  EXPECT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.criteria.event_elements, std::vector<std::string>{"stopper"});
}

TEST(StudyFile, ReferenceIsGeneratedFromTheSchema) {
  const std::string md = study_reference_markdown();
  for (const char* key : {"`base_case`", "`frequencies_hz`", "`resolution_mm`", "`check_steps`", "`periods_key`",
                          "`criteria`", "`stop_at_derailment`"})
    EXPECT_NE(md.find(key), std::string::npos) << key;
}

TEST(StudyFile, DocsHoldTheGeneratedReference) {
  std::ifstream in(std::string(QUAKERAIL_SOURCE_DIR) + "/docs/studies.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_NE(doc.str().find(study_reference_markdown()), std::string::npos)
      << "docs/studies.md is stale: replace its \"Study-file reference\" section with the output of "
         "`build/quakerail sweep --schema`";
}

TEST(FormatNumber, ShortestRoundTrip) {
  EXPECT_EQ(format_number(35), "35");
  EXPECT_EQ(format_number(35.0 / 1000), "0.035");
  EXPECT_EQ(format_number(0.8), "0.8");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1e-7), "1e-07");
}

}  // namespace
}  // namespace quakerail::study
