// Suite studies: records scaled to the levels of an intensity measure (checked against the PGA
// read from the CSV text here), the run overrides, and bad suites named by key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "quakerail/study/study_file.hpp"

namespace quakerail::study {
namespace {

const std::string kData = std::string(QUAKERAIL_TEST_DATA_DIR) + "/data";

std::string errors(const std::string& text) {
  try {
    load_study_text(text, "s.yaml", kData);
  } catch (const InputError& e) {
    std::string out;
    for (const auto& i : e.issues()) out += i.format() + "\n";
    return out;
  }
  return "";
}

// Largest |acceleration| of a `time,acc (g)` CSV, in m/s^2.
double csv_pga(const std::string& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  double pga = 0;
  while (std::getline(in, line)) pga = std::max(pga, std::abs(std::stod(line.substr(line.find(',') + 1))));
  return pga * 9.80665;
}

const char* kSuite = R"(base_case: ../../../cases/single_car_elcentro.yaml
suite:
  records:
    - {name: a, file: suite/rec_a.csv, also: [{file: suite/rec_b.csv, axis: z}]}
    - {name: b, file: suite/rec_b.csv, axis: z}
  measure: pga
  levels: [6, 2]
excitation_cases: {stiff: ["vehicle.mass_kg=1"], soft: []}
duration: {free_s: 0.5, start_s: 1}
)";

TEST(SuiteStudy, CasesLevelsScalesAndOverrides) {
  const Study s = load_study_text(kSuite, "s.yaml", kData);
  ASSERT_TRUE(s.suite);
  EXPECT_EQ(s.suite->levels, (std::vector<double>{2, 6}));
  ASSERT_EQ(s.cases.size(), 4u);
  EXPECT_EQ(s.cases[0].name, "soft.a");
  EXPECT_EQ(s.cases[3].name, "stiff.b");
  EXPECT_EQ(s.cases[3].group, "stiff");
  EXPECT_EQ(s.frequencies_hz, std::vector<double>{0});
  const std::string a = std::filesystem::absolute(kData + "/suite/rec_a.csv").lexically_normal().string();
  EXPECT_NEAR(s.suite->records[0].im_value / csv_pga(a), 1, 1e-8);
  EXPECT_NEAR(suite_scale(s, s.cases[0], 6) * csv_pga(a), 6, 1e-7);

  const auto o = suite_run_overrides(s, s.cases[2], 2);  // stiff.a
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0], "vehicle.mass_kg=1");
  EXPECT_EQ(o[1].rfind("excitation.records=[{file: \"" + a + "\", format: csv, unit: g, axis: y, scale: ", 0), 0u) << o[1];
  const std::string b = std::filesystem::absolute(kData + "/suite/rec_b.csv").lexically_normal().string();
  EXPECT_NE(o[1].find("start_s: 1}, {file: \"" + b + "\", format: csv, unit: g, axis: z, scale: "), std::string::npos) << o[1];
  EXPECT_NE(o[1].find("start_s: 1}]"), std::string::npos) << o[1];
  EXPECT_EQ(o[2], "time.end_s=2.7");  // start 1 + last sample 1.2 s + free 0.5
}

TEST(SuiteStudy, BadSuitesNameTheKey) {
  const std::string base = "base_case: ../../../cases/single_car_elcentro.yaml\n";
  EXPECT_NE(errors(base + "suite: {records: [{name: a, file: suite/rec_a.csv}], levels: [0, 1]}\n")
                .find("suite.levels: every level must be > 0 m/s^2, got 0"), std::string::npos);
  EXPECT_NE(errors(base + "suite: {records: [{name: a, file: suite/none.csv}], levels: [1]}\n")
                .find("(suite record 'a' of s.yaml) cannot open the file"), std::string::npos);
  EXPECT_NE(errors(base + "frequencies_hz: [1]\nsuite: {records: [{name: a, file: suite/rec_a.csv}], levels: [1]}\n")
                .find("frequencies_hz: not used in a suite study"), std::string::npos);
  EXPECT_NE(errors(base).find("frequencies_hz: required (or give `suite`"), std::string::npos);
  EXPECT_NE(errors(base + "suite: {records: [{name: a, file: suite/rec_a.csv}, {name: a, file: suite/rec_b.csv}], levels: [1]}\n")
                .find("suite.records[1].name: duplicate name 'a'"), std::string::npos);
  EXPECT_NE(errors(base + "suite: {records: [{name: a, file: suite/rec_a.csv, also: [{file: suite/rec_b.csv, axis: y}]}], levels: [1]}\n")
                .find("two components of record 'a' drive axis y"), std::string::npos);
  EXPECT_NE(errors(base + "suite: {records: [{name: a, file: suite/rec_a.csv}], levels: [1], measure: pgx}\n")
                .find("suite.measure"), std::string::npos);
}

}  // namespace
}  // namespace quakerail::study
