// Vehicle files (cases/data/vehicles/): the bundled files are exactly the parameter sets of the
// code, a case's `vehicle` keys override the file and `--set` overrides both, and every mistake in
// a vehicle file is reported at the vehicle file's line and column with its key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "quakerail/io/case_file.hpp"
#include "quakerail/railway/input.hpp"

#include "input_error_message.hpp"

using namespace quakerail;

namespace {

const std::string kVehicles = std::string(QUAKERAIL_SOURCE_DIR) + "/cases/data/vehicles/";

void expect_parts(const std::string& e, const std::vector<std::string>& parts) {
  EXPECT_FALSE(e.empty()) << "the input was accepted";
  for (const std::string& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "missing '" << p << "' in:\n" << e;
}

// A vehicle file read on its own (its top level is the vehicle map).
railway::VehicleParameters vehicle_file(const std::string& path) {
  const io::Document doc = io::Document::load_file(path, "vehicle file");
  return railway::read_vehicle(io::View(doc, railway::vehicle_schema()));
}

// The vehicle of a case file (vehicle file merged, overrides applied), as the loader reads it.
railway::VehicleParameters case_vehicle(const std::string& path, const std::vector<std::string>& sets = {}) {
  const io::Document doc = io::load_case_document(path, sets);
  return railway::read_vehicle(io::View(doc, io::case_schema()).map("vehicle"));
}

// A folder of its own under the test temp dir, with files written into it.
struct TempDir {
  std::filesystem::path dir;
  explicit TempDir(const std::string& name) : dir(std::filesystem::path(testing::TempDir()) / name) {
    std::filesystem::create_directories(dir);
  }
  ~TempDir() { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

// A railway case naming a vehicle file, with more `vehicle` keys after it.
std::string case_text(const std::string& file, const std::string& more_vehicle_keys = "") {
  return "case: {name: vehicle_file_test}\n"
         "time: {end_s: 0.1}\n"
         "vehicle:\n"
         "  file: " + file + "\n" + more_vehicle_keys +
         "track: {}\ncontact: {}\n";
}

}  // namespace

// --- the bundled files are the code's parameter sets -------------------------------------------

TEST(VehicleFiles, ShinkansenReferenceFileIsTheDefaultVehicle) {
  EXPECT_EQ(vehicle_file(kVehicles + "shinkansen_reference.yaml"), railway::VehicleParameters{});
}

TEST(VehicleFiles, Crh6TypeFileIsTheEarlierSet) {
  const railway::VehicleParameters v = vehicle_file(kVehicles + "crh6_type.yaml");
  EXPECT_EQ(v, railway::crh6_type_vehicle());
  EXPECT_NE(v, railway::VehicleParameters{});
  // The earlier defaults (before the Shinkansen-class car): spot values.
  EXPECT_EQ(v.carbody.mass_kg, 37.2e3);
  EXPECT_EQ(v.geometry.carbody_cg_height_m, 1.712);
  EXPECT_EQ(v.stoppers.carbody_bogie_lateral.stroke_m, (std::vector<double>{0.030, 1.030}));
  EXPECT_EQ(v.stoppers.carbody_bogie_lateral.damping_Ns_per_m, 0.0);
}

TEST(VehicleFiles, BundledCasesNameTheReferenceCar) {
  for (const char* name : {"single_car_sine_0p5Hz_520mm", "single_car_sine_2Hz", "single_car_elcentro",
                           "three_car_car1_only_0p5Hz_520mm", "three_car_car2_only_1Hz", "three_car_in_phase_1Hz"}) {
    const std::string path = std::string(QUAKERAIL_SOURCE_DIR) + "/cases/" + name + ".yaml";
    const io::Document doc = io::load_case_document(path);
    const io::View vehicle = io::View(doc, io::case_schema()).map("vehicle");
    EXPECT_EQ(vehicle.string("file"), "data/vehicles/shinkansen_reference.yaml") << name;
    EXPECT_EQ(railway::read_vehicle(vehicle), railway::VehicleParameters{}) << name;
  }
}

// --- precedence: file < case keys < --set -------------------------------------------------------

TEST(VehicleFiles, CaseKeysOverrideTheFileAndSetOverridesBoth) {
  const TempDir tmp("vehicle_precedence");
  // Relative to the case file's folder, like excitation.records[].file.
  tmp.write("car.yaml", "carbody: {mass_kg: 39000}\ngeometry:\n  carbody_cg_height_m: 1.50\n  wheelbase_m: 2.6\n");
  const std::string path = tmp.write("case.yaml", case_text("car.yaml", "  geometry: {carbody_cg_height_m: 1.55}\n"));

  railway::VehicleParameters expected;
  expected.carbody.mass_kg = 39000;             // from the file
  expected.geometry.wheelbase_m = 2.6;          // from the file (a map merged key by key)
  expected.geometry.carbody_cg_height_m = 1.55; // the case beats the file
  EXPECT_EQ(case_vehicle(path), expected);

  // --set beats both: a key the case and the file both have, and one only the file has.
  expected.geometry.carbody_cg_height_m = 1.6;
  expected.carbody.mass_kg = 40000;
  EXPECT_EQ(case_vehicle(path, {"vehicle.geometry.carbody_cg_height_m=1.6", "vehicle.carbody.mass_kg=40000"}),
            expected);

  // --set can choose another file (relative to the case folder too).
  std::filesystem::copy_file(kVehicles + "crh6_type.yaml", tmp.dir / "crh6.yaml");
  railway::VehicleParameters crh6 = railway::crh6_type_vehicle();
  crh6.geometry.carbody_cg_height_m = 1.55;
  EXPECT_EQ(case_vehicle(path, {"vehicle.file=crh6.yaml"}), crh6);

  // The built model follows: carbody mass and CG height of the merged vehicle.
  const io::Case c = io::load_case(path, {"vehicle.geometry.carbody_cg_height_m=1.6"});
  const model::Body& cb = c.model.bodies[c.model.body_index("car1.carbody")];
  EXPECT_EQ(cb.mass_kg, 39000);
  EXPECT_EQ(cb.position0_W.z(), 1.6);
}

TEST(VehicleFiles, WithoutAFileTheDefaultsApply) {
  const TempDir tmp("vehicle_nofile");
  const std::string path = tmp.write("case.yaml", "case: {name: t}\ntime: {end_s: 0.1}\nvehicle: {carbody: {mass_kg: 41000}}\n");
  railway::VehicleParameters expected;
  expected.carbody.mass_kg = 41000;
  EXPECT_EQ(case_vehicle(path), expected);
}

// --- bad vehicle files: the vehicle file's line and column, the key, the range ------------------

TEST(VehicleFiles, MissingFileNamesItAndTheCaseKey) {
  const TempDir tmp("vehicle_missing");
  const std::string path = tmp.write("case.yaml", case_text("no/such/car.yaml"));
  expect_parts(test::input_error_message([&] { io::load_case(path); }),
               {"no/such/car.yaml", "vehicle file not found", "case.yaml:4:9", "vehicle.file", "could not be used"});
}

TEST(VehicleFiles, UnknownKeyInTheFileIsReportedAtTheFileLine) {
  const TempDir tmp("vehicle_unknown");
  tmp.write("car.yaml", "# a car\ncarbody:\n  mass_kg: 40000\n  mas_kg: 1\n");
  const std::string path = tmp.write("case.yaml", case_text("car.yaml"));
  const std::string e = test::input_error_message([&] { io::load_case(path); });
  expect_parts(e, {"car.yaml:4:3", "vehicle.carbody.mas_kg", "unknown key", "did you mean `mass_kg`"});
  EXPECT_EQ(e.find("case.yaml:4"), std::string::npos) << e;  // not located in the case
}

TEST(VehicleFiles, OutOfRangeValueInTheFileStatesRangeAndUnit) {
  const TempDir tmp("vehicle_range");
  tmp.write("car.yaml", "bogie:\n  mass_kg: -2280\nprimary:\n  stiffness_N_per_m: [1, -2, 3]\n");
  const std::string path = tmp.write("case.yaml", case_text("car.yaml"));
  const std::string e = test::input_error_message([&] { io::load_case(path); });
  expect_parts(e, {"car.yaml:2:12", "vehicle.bogie.mass_kg", "must be > 0 kg", "got -2280"});
  expect_parts(e, {"car.yaml:4:26", "vehicle.primary.stiffness_N_per_m[1]", ">= 0 N/m"});
}

TEST(VehicleFiles, ChecksBeyondTheSchemaAreLocatedInTheFile) {
  const TempDir tmp("vehicle_semantic");
  tmp.write("car.yaml", "geometry:\n  wheelbase_m: 18\n");
  const std::string path = tmp.write("case.yaml", case_text("car.yaml"));
  expect_parts(test::input_error_message([&] { io::load_case(path); }), {"car.yaml:2:16", "vehicle.geometry.wheelbase_m", "shorter"});
}

TEST(VehicleFiles, FileKeyInsideAVehicleFileIsAnError) {
  const TempDir tmp("vehicle_nested");
  tmp.write("car.yaml", "carbody: {mass_kg: 40000}\nfile: other.yaml\n");
  const std::string path = tmp.write("case.yaml", case_text("car.yaml"));
  expect_parts(test::input_error_message([&] { io::load_case(path); }),
               {"car.yaml:2:1", "cannot name another vehicle file", "case.yaml:4:9", "vehicle.file"});
}

TEST(VehicleFiles, FileThatIsNotAMapOrNotYamlIsAnError) {
  const TempDir tmp("vehicle_notmap");
  tmp.write("list.yaml", "- carbody\n- bogie\n");
  tmp.write("broken.yaml", "carbody: {mass_kg: [1, 2\n");
  expect_parts(test::input_error_message([&] { io::load_case(tmp.write("a.yaml", case_text("list.yaml"))); }),
               {"list.yaml:1:1", "expected a map of vehicle keys", "a.yaml:4:9"});
  expect_parts(test::input_error_message([&] { io::load_case(tmp.write("b.yaml", case_text("broken.yaml"))); }),
               {"broken.yaml:", "YAML syntax", "b.yaml:4:9"});
  // An empty vehicle file is an empty map: the defaults.
  tmp.write("empty.yaml", "# nothing yet\n");
  EXPECT_EQ(case_vehicle(tmp.write("c.yaml", case_text("empty.yaml"))), railway::VehicleParameters{});
}

// --- progressive stopper tables -------------------------------------------------------------------

namespace {

std::string stopper_error(const std::string& stoppers_yaml) {
  return test::input_error_message([&] {
    const io::Document doc = io::Document::load_string("stoppers:\n" + stoppers_yaml, "car.yaml");
    railway::read_vehicle(io::View(doc, railway::vehicle_schema()));
  });
}

}  // namespace

TEST(VehicleFiles, StopperTablesAreValidated) {
  expect_parts(stopper_error("  carbody_bogie_lateral_stroke_m: [0.02, 0.03, 0.03]\n"
                             "  carbody_bogie_lateral_force_N: [0, 1, 2]\n"),
               {"car.yaml:2:", "stoppers.carbody_bogie_lateral_stroke_m", "increase strictly", "point 2"});
  expect_parts(stopper_error("  axle_box_lateral_stroke_m: [0.01, 0.02]\n  axle_box_lateral_force_N: [5, 10]\n"),
               {"car.yaml:3:", "stoppers.axle_box_lateral_force_N", "force at the gap", "must be 0 N"});
  expect_parts(stopper_error("  secondary_vertical_stroke_m: [0.02, 0.03, 0.04]\n"
                             "  secondary_vertical_force_N: [0, 2000, 1000]\n"),
               {"car.yaml:3:", "stoppers.secondary_vertical_force_N", "must not decrease", "point 2"});
  expect_parts(stopper_error("  secondary_vertical_stroke_m: [0, 0.03]\n  secondary_vertical_force_N: [0, 1000]\n"),
               {"car.yaml:2:", "free gap and must be > 0 m"});
  expect_parts(stopper_error("  carbody_bogie_lateral_stroke_m: [0.02, 0.03]\n"
                             "  carbody_bogie_lateral_force_N: [0, 1, 2]\n"),
               {"car.yaml:3:", "carbody_bogie_lateral_force_N", "as many values as", "(2), got 3"});
  expect_parts(stopper_error("  axle_box_lateral_stroke_m: [0.02]\n  axle_box_lateral_force_N: [0]\n"),
               {"car.yaml:2:", "at least 2 points"});
  expect_parts(stopper_error("  axle_box_lateral_force_N: [0, -1]\n"), {"car.yaml:2:", ">= 0 N", "got -1"});
  expect_parts(stopper_error("  axle_box_lateral_damping_Ns_per_m: -5\n"), {"car.yaml:2:", ">= 0 N*s/m"});
  // A linear gap stopper is a two-point table.
  const io::Document doc = io::Document::load_string(
      "stoppers: {axle_box_lateral_stroke_m: [0.012, 1.012], axle_box_lateral_force_N: [0, 8e6]}\n", "car.yaml");
  const railway::VehicleParameters v = railway::read_vehicle(io::View(doc, railway::vehicle_schema()));
  EXPECT_EQ(v.stoppers.axle_box_lateral.stroke_m, (std::vector<double>{0.012, 1.012}));
  EXPECT_EQ(v.stoppers.axle_box_lateral.force_N, (std::vector<double>{0, 8e6}));
}
