// Bad-input catalogue: each wrong input is rejected with a message that names the file, the line,
// the key and the allowed range or unit (issue 8). One test per kind of mistake, small inline cases.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "case_text.hpp"
#include "quakerail/io/case_file.hpp"

using namespace quakerail;

namespace {

using test::error_of;
using test::replace;
const char* kGeneric = test::kMassOnSpring;

// Every part must appear in the message.
void expect_parts(const std::string& e, const std::vector<std::string>& parts) {
  EXPECT_FALSE(e.empty()) << "the input was accepted";
  for (const std::string& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "missing '" << p << "' in:\n" << e;
}

// A file under the test temp dir with the given text; returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;  // TempDir() ends with a separator
  std::ofstream(path) << text;
  return path;
}

// A rail-head profile, two columns y z in mm (z up), points in increasing y: a rounded crown.
const char* kRailRows[] = {"-36 -14", "-35 -8", "-32 -3", "-25 -0.8", "-15 -0.2", "0 0",
                           "15 -0.2", "25 -0.8", "32 -3",  "35 -8",   "36 -14"};

}  // namespace

// --- generic level: bodies and elements ------------------------------------------------------

TEST(BadInput, NegativeMass) {
  const std::string e = error_of(replace(kGeneric, "mass_kg: 10", "mass_kg: -10"));
  expect_parts(e, {"bad.yaml:9:14", "bodies[1].mass_kg", "must be > 0 kg", "got -10"});
}

TEST(BadInput, ZeroMass) {
  const std::string e = error_of(replace(kGeneric, "mass_kg: 10", "mass_kg: 0"));
  expect_parts(e, {"bad.yaml:9:14", "bodies[1].mass_kg", "must be > 0 kg", "got 0"});
}

TEST(BadInput, ZeroInertia) {
  const std::string e = error_of(replace(kGeneric, "inertia_kgm2: [1, 1, 1]", "inertia_kgm2: [1, 0, 1]"));
  expect_parts(e, {"bad.yaml:10:", "bodies[1].inertia_kgm2[1]", "> 0 kg*m^2", "got 0"});
}

TEST(BadInput, NonPhysicalInertia) {
  // Izz = 5 > Ixx + Iyy = 2: violates the triangle inequality of principal moments.
  const std::string e = error_of(replace(kGeneric, "inertia_kgm2: [1, 1, 1]", "inertia_kgm2: [1, 1, 5]"));
  expect_parts(e, {"bad.yaml:10:", "bodies[1].inertia_kgm2", "not physical", "kg*m^2",
                   "each <= the sum of the others"});
}

TEST(BadInput, NotPositiveDefiniteInertia) {
  // Positive moments but products that make the tensor indefinite.
  const std::string e = error_of(replace(kGeneric, "inertia_kgm2: [1, 1, 1]",
                                         "inertia_kgm2: [1, 1, 1]\n    inertia_products_kgm2: [2, 0, 0]"));
  expect_parts(e, {"bad.yaml:10:", "bodies[1].inertia_kgm2", "not physical", "must be > 0"});
}

TEST(BadInput, NegativeInertia) {
  const std::string e = error_of(replace(kGeneric, "inertia_kgm2: [1, 1, 1]", "inertia_kgm2: [1, -2, 1]"));
  expect_parts(e, {"bad.yaml:10:", "bodies[1].inertia_kgm2[1]", "> 0 kg*m^2", "got -2"});
}

TEST(BadInput, NegativeSpringStiffness) {
  const std::string e =
      error_of(replace(kGeneric, "stiffness_N_per_m: [1, 1, 1]", "stiffness_N_per_m: [1, -5, 1]"));
  expect_parts(e, {"bad.yaml:15:", "spring_dampers[0].stiffness_N_per_m[1]", ">= 0 N/m", "got -5"});
}

// --- railway level ---------------------------------------------------------------------------

// A one-car railway case; `extra` is appended at the root.
std::string railway(const std::string& extra) {
  return "case:\n  name: railway\ntime:\n  end_s: 1.0\nvehicle: {}\n" + extra;
}

TEST(BadInput, CarbodyMassOutOfRange) {
  const std::string e = error_of(
      "case:\n  name: railway\ntime:\n  end_s: 1.0\nvehicle:\n  carbody:\n    mass_kg: -1\n");
  expect_parts(e, {"bad.yaml:7:14", "vehicle.carbody.mass_kg", "must be > 0 kg", "got -1"});
}

TEST(BadInput, CarbodyInertiaNotPhysical) {
  const std::string e = error_of(
      "case:\n  name: railway\ntime:\n  end_s: 1.0\nvehicle:\n  carbody:\n    inertia_kgm2: [1, 1, 5]\n");
  expect_parts(e, {"bad.yaml:7:", "vehicle.carbody.inertia_kgm2", "sum of the other two"});
}

TEST(BadInput, NegativePrimaryStiffness) {
  const std::string e = error_of(
      "case:\n  name: railway\ntime:\n  end_s: 1.0\nvehicle:\n  primary:\n    stiffness_N_per_m: [85e6, -1, 1.1e6]\n");
  expect_parts(e, {"bad.yaml:7:", "vehicle.primary.stiffness_N_per_m[1]", ">= 0 N/m", "got -1"});
}

TEST(BadInput, RailProfileNotMonotonic) {
  // Two rows swapped: y goes back from 15 mm to 0 mm on line 7 of the profile file.
  std::string text;
  for (const char* row : kRailRows) text += std::string(row) + "\n";
  text = replace(text, "0 0\n15 -0.2\n", "15 -0.2\n0 0\n");
  const std::string file = write_temp("bad_rail_swapped.txt", text);
  const std::string e = error_of(railway("contact:\n  rail_profile: " + file + "\n"));
  expect_parts(e, {file + ":7", "not monotonic", "mm", "line 6"});
}

TEST(BadInput, RailProfileLoop) {
  // The outline runs to the field side, comes back across itself and ends on the gauge side.
  const std::string text =
      "-36 -14\n-30 -2\n0 0\n30 -2\n36 -14\n10 -1\n5 3\n20 5\n";
  const std::string file = write_temp("bad_rail_loop.txt", text);
  const std::string e = error_of(railway("contact:\n  rail_profile: " + file + "\n"));
  // The loop goes back in y, so the monotonicity check catches it first (line 6: 36 -> 10 mm).
  expect_parts(e, {file + ":6", "not monotonic", "36 mm (line 5)", "10 mm"});
}

// Missing context: a profile error names the profile file and line but not the case-file key
// `contact.rail_profile` or its line in bad.yaml (records get both; build_contact_setup is not wrapped).
TEST(BadInput, RailProfileErrorNamesCaseKey) {
  std::string text;
  for (const char* row : kRailRows) text += std::string(row) + "\n";
  text = replace(text, "0 0\n15 -0.2\n", "15 -0.2\n0 0\n");
  const std::string file = write_temp("bad_rail_swapped_key.txt", text);
  const std::string e = error_of(railway("contact:\n  rail_profile: " + file + "\n"));
  expect_parts(e, {file + ":7", "bad.yaml:7:", "contact.rail_profile"});
}

TEST(BadInput, RailProfileReversedIsAccepted) {
  // A fully reversed point order is a valid orientation (the reader turns it round), not an error.
  std::string text;
  for (int i = static_cast<int>(std::size(kRailRows)) - 1; i >= 0; --i) text += std::string(kRailRows[i]) + "\n";
  const std::string file = write_temp("rail_reversed.txt", text);
  EXPECT_EQ(error_of(railway("contact:\n  rail_profile: " + file + "\n")), "");
}

TEST(BadInput, RecordMissingColumn) {
  const std::string file = write_temp("bad_record_column.csv", "time,acc\n0,0\n0.01,0.1\n0.02\n0.03,0\n");
  const std::string e = error_of(railway("excitation:\n  records: [{file: " + file + ", format: csv}]\n"));
  expect_parts(e, {file + ":4:", "missing column", "time [s]", "acceleration [g]",
                   "bad.yaml:7:", "excitation.records[0].file"});
}

TEST(BadInput, RecordTextInNumbers) {
  const std::string file = write_temp("bad_record_text.csv", "time,acc\n0,0\n0.01,abc\n0.02,0\n");
  const std::string e = error_of(railway("excitation:\n  records: [{file: " + file + ", format: csv}]\n"));
  expect_parts(e, {file + ":3:6", "'abc' is not a number", "acceleration [g]", "excitation.records[0].file"});
}

TEST(BadInput, SineFrequencyZero) {
  const std::string e = error_of(railway("excitation:\n  sine: {frequency_hz: 0, amplitude_mm: 10}\n"));
  expect_parts(e, {"bad.yaml:7:", "excitation.sine.frequency_hz", "> 0 and <= 100 Hz", "got 0"});
}

TEST(BadInput, SineFrequencyNegative) {
  const std::string e = error_of(railway("excitation:\n  sine: {frequency_hz: -1, amplitude_mm: 10}\n"));
  expect_parts(e, {"bad.yaml:7:", "excitation.sine.frequency_hz", "> 0 and <= 100 Hz", "got -1"});
}

TEST(BadInput, SineFrequencyTooHigh) {
  const std::string e = error_of(railway("excitation:\n  sine: {frequency_hz: 1000, amplitude_mm: 10}\n"));
  expect_parts(e, {"bad.yaml:7:", "excitation.sine.frequency_hz", "<= 100 Hz", "got 1000"});
}

TEST(BadInput, SineAmplitudeTooLarge) {
  const std::string e = error_of(railway("excitation:\n  sine: {frequency_hz: 1, amplitude_mm: 20000}\n"));
  expect_parts(e, {"bad.yaml:7:41", "excitation.sine.amplitude_mm", ">= -10000 and <= 10000 mm", "got 20000"});
}

TEST(BadInput, SineAmplitudeNotANumber) {
  const std::string e = error_of(railway("excitation:\n  sine: {frequency_hz: 1, amplitude_mm: .nan}\n"));
  expect_parts(e, {"bad.yaml:7:41", "excitation.sine.amplitude_mm", "expected a finite number", "mm", "got .nan"});
}

TEST(BadInput, WheelsDoNotTouchTheRailsAtRest) {
  // Gauge 1.7 m with a 1.36 m back-to-back distance: the centred wheels miss the rail heads.
  const std::string e = error_of(railway("track:\n  gauge_m: 1.7\n"));
  expect_parts(e, {"bad.yaml:7:12", "track.gauge_m", "does not touch both rails at rest", "gauge 1.700000 m",
                   "back-to-back 1.360000 m"});
}

TEST(BadInput, WheelsDoNotTouchTheRailsAtRestNamesTheKeySet) {
  // Only the back-to-back distance is set: the message points at it, not at the default gauge.
  const std::string e = error_of(railway("contact:\n  flange_back_mm: 1000\n"));
  expect_parts(e, {"bad.yaml:7:19", "contact.flange_back_mm", "does not touch both rails at rest",
                   "back-to-back 1.000000 m"});
  EXPECT_EQ(e.find("track.gauge_m:"), std::string::npos) << e;
}

TEST(BadInput, MisspelledVehicleKey) {
  const std::string e = error_of(
      "case:\n  name: railway\ntime:\n  end_s: 1.0\nvehicle:\n  carbdy:\n    mass_kg: 37200\n");
  expect_parts(e, {"bad.yaml:6:3", "vehicle.carbdy", "unknown key", "did you mean `carbody`"});
}

TEST(BadInput, MisspelledRailwayRootKey) {
  const std::string e = error_of(railway("excitaton:\n  sine: {frequency_hz: 1, amplitude_mm: 10}\n"));
  expect_parts(e, {"bad.yaml:6:1", "excitaton", "unknown key", "did you mean `excitation`"});
}

TEST(BadInput, SetWithWrongType) {
  const std::string e = error_of(railway(""), {"train.cars=three"});
  expect_parts(e, {"--set train.cars=three", "train.cars", "expected an integer", "got"});
}

TEST(BadInput, SetOutOfRange) {
  const std::string e = error_of(railway(""), {"train.cars=0"});
  expect_parts(e, {"--set train.cars=0", "train.cars", ">= 1 and <= 32"});
}
