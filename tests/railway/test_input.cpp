// Case-file readers of the railway level: defaults, overrides, errors with file:line, the
// excitation mapped into the model's motions, and the generated key reference in the docs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "quakerail/excitation/ground_motion_record.hpp"
#include "quakerail/excitation/record_processing.hpp"
#include "quakerail/railway/input.hpp"

#include "input_error_message.hpp"

using namespace quakerail;

namespace {

const std::string kCaseDir = std::string(QUAKERAIL_SOURCE_DIR) + "/cases";

railway::VehicleParameters vehicle_from(const std::string& text, const std::vector<std::string>& sets = {}) {
  io::Document doc = io::Document::load_string(text, "vehicle.yaml");
  doc.apply_overrides(sets);
  return railway::read_vehicle(io::View(doc, railway::vehicle_schema()));
}
railway::TrackParameters track_from(const std::string& text) {
  const io::Document doc = io::Document::load_string(text, "track.yaml");
  return railway::read_track(io::View(doc, railway::track_schema()));
}
model::Motion excitation_from(const std::string& text) {
  const io::Document doc = io::Document::load_string(text, "case.yaml");
  return railway::read_excitation(io::View(doc, railway::excitation_schema()), kCaseDir);
}

}  // namespace

TEST(RailwayInput, SchemasAreConsistent) {
  EXPECT_NO_THROW(io::check_schema(railway::vehicle_schema()));
  EXPECT_NO_THROW(io::check_schema(railway::track_schema()));
  EXPECT_NO_THROW(io::check_schema(railway::excitation_schema()));
}

TEST(RailwayInput, DefaultsRoundTrip) {
  EXPECT_EQ(vehicle_from("{}"), railway::VehicleParameters{});
  EXPECT_EQ(track_from("{}"), railway::TrackParameters{});
  // Empty groups read as their defaults too.
  EXPECT_EQ(vehicle_from("carbody: {}\nstoppers: {}\n"), railway::VehicleParameters{});
  const model::Motion none = excitation_from("{}");
  EXPECT_TRUE(none.sines.empty());
  EXPECT_TRUE(none.tables.empty());
}

TEST(RailwayInput, OverridesChangeOnlyTheirValue) {
  const auto v = vehicle_from(R"(carbody:
  mass_kg: 41750
secondary:
  anti_roll_Nm_per_rad: 0
stoppers:
  carbody_bogie_lateral_damping_Ns_per_m: 0
)",
                              {"geometry.wheelbase_m=2.6"});
  railway::VehicleParameters expected;
  expected.carbody.mass_kg = 41750;
  expected.secondary.anti_roll_Nm_per_rad = 0;
  expected.stoppers.carbody_bogie_lateral.damping_Ns_per_m = 0;
  expected.geometry.wheelbase_m = 2.6;
  EXPECT_EQ(v, expected);

  // The rail origin follows the gauge unless it is given.
  EXPECT_DOUBLE_EQ(track_from("gauge_m: 1.067\n").rail_origin_y_m, 1.067 / 2 + 0.0365);
  EXPECT_DOUBLE_EQ(track_from("gauge_m: 1.067\nrail_origin_y_m: 0.56\n").rail_origin_y_m, 0.56);
  EXPECT_EQ(track_from("fastener_stiffness_N_per_m: [1e7, 4e7, 3e7]\n").fastener_stiffness_N_per_m, Vec3(1e7, 4e7, 3e7));
}

TEST(RailwayInput, BadValuesNameFileLineAndKey) {
  const std::string neg = test::input_error_message([] { vehicle_from("wheelset:\n  mass_kg: 1935\nbogie:\n  mass_kg: -2700\n"); });
  EXPECT_NE(neg.find("vehicle.yaml:4:"), std::string::npos) << neg;
  EXPECT_NE(neg.find("bogie.mass_kg"), std::string::npos) << neg;
  EXPECT_NE(neg.find("kg"), std::string::npos) << neg;

  const std::string unknown = test::input_error_message([] { vehicle_from("carbdy:\n  mass_kg: 37200\n"); });
  EXPECT_NE(unknown.find("vehicle.yaml:1:1"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean `carbody`"), std::string::npos) << unknown;

  const std::string nested = test::input_error_message([] { vehicle_from("primary:\n  stifness_N_per_m: [1, 2, 3]\n"); });
  EXPECT_NE(nested.find("vehicle.yaml:2:3"), std::string::npos) << nested;
  EXPECT_NE(nested.find("primary.stifness_N_per_m"), std::string::npos) << nested;

  // Checks beyond the schema are located as well.
  const std::string overlap = test::input_error_message([] { vehicle_from("geometry:\n  wheelbase_m: 18\n"); });
  EXPECT_NE(overlap.find("vehicle.yaml:2:"), std::string::npos) << overlap;
  EXPECT_NE(overlap.find("geometry.wheelbase_m"), std::string::npos) << overlap;
  const std::string inertia = test::input_error_message([] { vehicle_from("bogie:\n  inertia_kgm2: [1, 1, 5]\n"); });
  EXPECT_NE(inertia.find("vehicle.yaml:2:"), std::string::npos) << inertia;

  const std::string piece = test::input_error_message([] { track_from("rail_piece_length_m: 0.2\n"); });
  EXPECT_NE(piece.find("track.yaml:1:"), std::string::npos) << piece;
  EXPECT_NE(piece.find("rail_piece_length_m"), std::string::npos) << piece;

  // Fasteners that fail and the overturning prevention device.
  const std::string strength = test::input_error_message([] { track_from("fastener_strength_N: [0, -5, 0]\n"); });
  EXPECT_NE(strength.find("track.yaml:1:"), std::string::npos) << strength;
  EXPECT_NE(strength.find("fastener_strength_N"), std::string::npos) << strength;
  const std::string gap = test::input_error_message([] { track_from("overturning_device:\n  gap_m: -0.002\n"); });
  EXPECT_NE(gap.find("track.yaml:2:"), std::string::npos) << gap;
  EXPECT_NE(gap.find("overturning_device.gap_m"), std::string::npos) << gap;
  const std::string high = test::input_error_message([] { track_from("overturning_device:\n  height_m: 0.3\n"); });
  EXPECT_NE(high.find("track.yaml:2:"), std::string::npos) << high;
  EXPECT_NE(high.find("below the rail top"), std::string::npos) << high;
}

TEST(RailwayInput, FastenerStrengthAndOverturningDeviceAreRead) {
  const auto t = track_from("fastener_strength_N: [0, 12000, 20000]\noverturning_device:\n  count: 3\n");
  EXPECT_EQ(t.fastener_strength_N, Vec3(0, 12000, 20000));
  EXPECT_TRUE(t.overturning_device.present);
  EXPECT_EQ(t.overturning_device.count, 3);
  EXPECT_FALSE(track_from("{}").overturning_device.present) << "absent unless given";
}

TEST(RailwayInput, SineInMillimetresBecomesASineMotionInMetres) {
  const model::Motion m = excitation_from("sine:\n  frequency_hz: 0.5\n  amplitude_mm: 520\n");
  ASSERT_EQ(m.sines.size(), 1u);
  EXPECT_EQ(m.sines[0].axis, 1);  // lateral by default
  EXPECT_DOUBLE_EQ(m.sines[0].amplitude_m, 0.520);
  EXPECT_DOUBLE_EQ(m.sines[0].frequency_hz, 0.5);
  EXPECT_DOUBLE_EQ(m.sines[0].cycles, 5);
  EXPECT_DOUBLE_EQ(m.sines[0].start_s, 0);
  const model::Motion z = excitation_from("sine: {axis: z, frequency_hz: 2, amplitude_mm: 5, cycles: 2, start_s: 1}\n");
  EXPECT_EQ(z.sines[0].axis, 2);
  EXPECT_DOUBLE_EQ(z.sines[0].cycles, 2);
  EXPECT_DOUBLE_EQ(z.sines[0].start_s, 1);
  const std::string missing = test::input_error_message([] { excitation_from("sine:\n  amplitude_mm: 5\n"); });
  EXPECT_NE(missing.find("case.yaml:2:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("frequency_hz"), std::string::npos) << missing;
}

TEST(RailwayInput, RecordsRelativeToTheCaseFolderBecomeTableMotions) {
  const model::Motion m = excitation_from(R"(sine: {frequency_hz: 1, amplitude_mm: 10}
records:
  - file: data/ground_motions/RSN6_IMPVALL.I_I-ELC180.AT2
    scale: 0.5
    start_s: 2
  - file: data/ground_motions/elcentro1940_NS_chopra_g_dt0.02.csv
    axis: z
    baseline: linear
)");
  ASSERT_EQ(m.sines.size(), 1u);
  ASSERT_EQ(m.tables.size(), 2u);
  EXPECT_EQ(m.tables[0].axis, 1);
  EXPECT_EQ(m.tables[1].axis, 2);
  // Same table as the excitation layer builds directly.
  const auto rec = excitation::read_peer_at2(kCaseDir + "/data/ground_motions/RSN6_IMPVALL.I_I-ELC180.AT2");
  excitation::ProcessingOptions opt;
  opt.scale = 0.5;
  opt.time_offset = 2;
  const excitation::MotionTable ref = excitation::build_motion_table(rec, opt);
  EXPECT_EQ(m.tables[0].table.size(), ref.size());
  EXPECT_DOUBLE_EQ(m.tables[0].table.t_begin(), ref.t_begin());
  for (double t : {3.0, 5.5, 10.0})
    EXPECT_DOUBLE_EQ(m.tables[0].table.evaluate(t).d, ref.evaluate(t).d);
  EXPECT_GT(m.tables[0].table.t_begin(), 1.9);  // shifted by start_s
}

TEST(RailwayInput, BadRecordsNameTheCaseFileLine) {
  const std::string missing = test::input_error_message([] { excitation_from("records:\n  - file: no/such/record.AT2\n"); });
  EXPECT_NE(missing.find("record.AT2"), std::string::npos) << missing;
  EXPECT_NE(missing.find("case.yaml:2:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("records[0].file"), std::string::npos) << missing;
  const std::string unit = test::input_error_message(
      [] { excitation_from("records:\n  - file: data/ground_motions/RSN6_IMPVALL.I_I-ELC180.AT2\n    unit: mps2\n"); });
  EXPECT_NE(unit.find("case.yaml:3:"), std::string::npos) << unit;
  EXPECT_NE(unit.find("always in g"), std::string::npos) << unit;
}

TEST(RailwayInput, VehicleModelDocHoldsTheGeneratedKeyReference) {
  std::ifstream in(std::string(QUAKERAIL_SOURCE_DIR) + "/docs/vehicle_model.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string reference = railway::railway_reference_markdown();
  if (text.str().find(reference) == std::string::npos) {
    std::ofstream("railway_reference.md") << reference;
    ADD_FAILURE() << "docs/vehicle_model.md is stale: replace its key reference (between the markers) with "
                  << (std::filesystem::current_path() / "railway_reference.md").string();
  }
}
