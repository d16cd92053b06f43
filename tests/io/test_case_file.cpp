// Case files: the bundled cases load; bad files give messages with file, line, key and range.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "case_text.hpp"
#include "quakerail/io/case_file.hpp"

using namespace quakerail;

namespace {

using test::error_of;
using test::replace;
const char* kGood = test::kMassOnSpring;

}  // namespace

TEST(CaseFile, BundledCasesLoad) {
  for (const char* name : {"oscillator_base_excitation", "two_body_stopper_damper"}) {
    const io::Case c = io::load_case(std::string(QUAKERAIL_SOURCE_DIR) + "/cases/" + name + ".yaml");
    EXPECT_EQ(c.name, name);
    EXPECT_GT(c.model.n_state(), 0);
  }
}

TEST(CaseFile, ValuesAndDefaultsReachTheModel) {
  const io::Case c = io::load_case_text(kGood, "good.yaml");
  EXPECT_EQ(c.model.bodies.size(), 2u);
  EXPECT_DOUBLE_EQ(c.model.bodies[1].mass_kg, 10);
  EXPECT_EQ(c.solver.scheme, solve::Scheme::Imex);
  EXPECT_DOUBLE_EQ(c.solver.rtol, 1e-6);
  EXPECT_DOUBLE_EQ(c.run.output_dt_s, 0.01);
  EXPECT_TRUE(c.start_from_equilibrium);
  EXPECT_NEAR(c.model.gravity_W.z(), -9.80665, 1e-12);
}

TEST(CaseFile, SetOverridesWithTheSameValidation) {
  const io::Case c = io::load_case_text(kGood, "good.yaml", {"solver.rtol=1e-9", "bodies.mass.mass_kg=20"});
  EXPECT_DOUBLE_EQ(c.solver.rtol, 1e-9);
  EXPECT_DOUBLE_EQ(c.model.bodies[1].mass_kg, 20);
  const std::string e = error_of(kGood, {"solver.rtol=fast"});
  EXPECT_NE(e.find("--set solver.rtol=fast"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(CaseFile, UnknownKeyNamesLineAndSuggestion) {
  const std::string e = error_of(replace(kGood, "    mass_kg: 10", "    mas_kg: 10"));
  EXPECT_NE(e.find("bad.yaml:9:5"), std::string::npos) << e;
  EXPECT_NE(e.find("bodies[1].mas_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean `mass_kg`"), std::string::npos) << e;
}

TEST(CaseFile, WrongTypeNamesLine) {
  const std::string e = error_of(replace(kGood, "end_s: 1.0", "end_s: soon"));
  EXPECT_NE(e.find("bad.yaml:4:10"), std::string::npos) << e;
  EXPECT_NE(e.find("time.end_s"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(CaseFile, NegativeMassNamesRangeAndUnit) {
  const std::string e = error_of(replace(kGood, "mass_kg: 10", "mass_kg: -10"));
  EXPECT_NE(e.find("bad.yaml:9:14"), std::string::npos) << e;
  EXPECT_NE(e.find("bodies[1].mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0 kg"), std::string::npos) << e;
}

TEST(CaseFile, NonPhysicalInertiaIsRejected) {
  const std::string e = error_of(replace(kGood, "inertia_kgm2: [1, 1, 1]", "inertia_kgm2: [1, 1, 5]"));
  EXPECT_NE(e.find("bad.yaml:10"), std::string::npos) << e;
  EXPECT_NE(e.find("not physical"), std::string::npos) << e;
}

TEST(CaseFile, UnknownBodyReferenceIsReported) {
  const std::string e = error_of(replace(kGood, "body_b: mass", "body_b: mas"));
  EXPECT_NE(e.find("bad.yaml:14"), std::string::npos) << e;
  EXPECT_NE(e.find("no body named 'mas'"), std::string::npos) << e;
}

TEST(CaseFile, AllErrorsAreCollected) {
  std::string text = replace(kGood, "mass_kg: 10", "mass_kg: -10");
  text = replace(text, "end_s: 1.0", "end_s: soon");
  text = replace(text, "    kind: prescribed", "    kind: prescribed\n    colour: red");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("mass_kg"), std::string::npos) << e;
  EXPECT_NE(e.find("end_s"), std::string::npos) << e;
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
}

TEST(CaseFile, ReferenceDocIsGeneratedFromTheSchema) {
  std::ifstream in(std::string(QUAKERAIL_SOURCE_DIR) + "/docs/case_file.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), io::case_reference_markdown())
      << "docs/case_file.md is stale: regenerate with `build/quakerail schema > docs/case_file.md`";
}

TEST(CaseFile, MissingFileIsNamed) {
  try {
    io::load_case("/nonexistent/case.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/case.yaml"), std::string::npos) << e.what();
  }
}

// A sine's amplitude is accepted as amplitude_m or amplitude_mm, in motions and in the excitation
// (the two levels used different units); exactly one of them.
TEST(CaseFile, SineAmplitudeInMetresOrMillimetres) {
  const std::string with_m = std::string(kGood) + "motions:\n  - name: shake\n    sines:\n      - {axis: y, amplitude_m: 0.03, frequency_hz: 1}\n";
  const io::Case in_m = io::load_case_text(with_m, "m.yaml");
  const io::Case in_mm = io::load_case_text(replace(with_m, "amplitude_m: 0.03", "amplitude_mm: 30"), "mm.yaml");
  ASSERT_EQ(in_m.model.motions.size(), 1u);
  ASSERT_EQ(in_mm.model.motions.size(), 1u);
  EXPECT_DOUBLE_EQ(in_m.model.motions[0].sines[0].amplitude_m, 0.03);
  EXPECT_DOUBLE_EQ(in_mm.model.motions[0].sines[0].amplitude_m, 0.03);
  const std::string both = error_of(replace(with_m, "amplitude_m: 0.03", "amplitude_m: 0.03, amplitude_mm: 30"));
  EXPECT_NE(both.find("motions[0].sines[0].amplitude_mm"), std::string::npos) << both;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string none = error_of(replace(with_m, "amplitude_m: 0.03, ", ""));
  EXPECT_NE(none.find("bad.yaml:19:9: error: motions[0].sines[0].amplitude_m"), std::string::npos) << none;
  EXPECT_NE(none.find("amplitude_m [m] or amplitude_mm [mm]"), std::string::npos) << none;

  // The railway excitation: amplitude_mm: 80 and amplitude_m: 0.08 give the same section motion.
  const std::string car = std::string(QUAKERAIL_SOURCE_DIR) + "/cases/single_car_sine_2Hz.yaml";
  std::ifstream in(car);
  std::stringstream text;
  text << in.rdbuf();
  const io::Case car_mm = io::load_case_text(text.str(), car);
  const io::Case car_m = io::load_case_text(replace(text.str(), "amplitude_mm: 80", "amplitude_m: 0.08"), car);
  int sines = 0;
  ASSERT_EQ(car_m.model.motions.size(), car_mm.model.motions.size());
  for (size_t k = 0; k < car_m.model.motions.size(); ++k)
    for (size_t j = 0; j < car_m.model.motions[k].sines.size(); ++j, ++sines)
      EXPECT_DOUBLE_EQ(car_m.model.motions[k].sines[j].amplitude_m, car_mm.model.motions[k].sines[j].amplitude_m);
  EXPECT_GT(sines, 0);
  std::string e;
  try {
    io::load_case_text(text.str(), car, {"excitation.sine.amplitude_m=0.08"});
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("excitation.sine.amplitude_mm"), std::string::npos) << e;
  EXPECT_NE(e.find("not both"), std::string::npos) << e;
}
