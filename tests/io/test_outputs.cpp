// Compact outputs (issue 18, item 5): the `outputs` block (groups, format, rate) with its
// errors, and HDF5 against CSV: the same run written both ways gives the same values (each HDF5
// double printed as the CSV prints it is the CSV's text), the units as attributes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "quakerail/io/case_file.hpp"
#include "quakerail/io/hdf5_writer.hpp"
#include "quakerail/io/run_output.hpp"
#include "quakerail/solve/simulation.hpp"

using namespace quakerail;
namespace fs = std::filesystem;

namespace {

std::string flagship() { return std::string(QUAKERAIL_SOURCE_DIR) + "/cases/single_car_sine_0p5Hz_520mm.yaml"; }

// A generic two-body case with an outputs block appended.
std::string generic_case(const std::string& outputs) {
  return R"(case: {name: outputs_test}
time: {end_s: 0.5}
motions:
  - name: shake
    sines: [{axis: y, amplitude_m: 0.01, frequency_hz: 2}]
bodies:
  - {name: base, kind: prescribed, motion: shake}
  - {name: mass, mass_kg: 100, inertia_kgm2: [1, 1, 1]}
spring_dampers:
  - {name: spring, body_a: base, body_b: mass, stiffness_N_per_m: [1e4, 1e4, 1e4], damping_Ns_per_m: [10, 10, 10]}
initial_state: reference
gravity_mps2: [0, 0, 0]
)" + outputs;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

TEST(Outputs, DefaultsAreEveryGroupAsCsv) {
  const io::Case c = io::load_case_text(generic_case(""), "inline.yaml");
  EXPECT_EQ(c.outputs.groups.size(), static_cast<size_t>(io::kChannelGroupCount));
  EXPECT_TRUE(c.outputs.csv);
  EXPECT_FALSE(c.outputs.hdf5);
  EXPECT_DOUBLE_EQ(c.run.output_dt_s, 0.01);
}

TEST(Outputs, BlockSelectsGroupsFormatAndRate) {
  const io::Case c = io::load_case_text(generic_case("outputs: {groups: [section, bodies], format: both, dt_s: 0.005}\n"), "inline.yaml");
  ASSERT_EQ(c.outputs.groups.size(), 2u);
  EXPECT_EQ(c.outputs.groups[0], io::ChannelGroup::Bodies);  // written in group order
  EXPECT_EQ(c.outputs.groups[1], io::ChannelGroup::Section);
  EXPECT_TRUE(c.outputs.csv);
  EXPECT_TRUE(c.outputs.hdf5);
  EXPECT_DOUBLE_EQ(c.run.output_dt_s, 0.005);
}

TEST(Outputs, BadBlockNamesFileLineKeyAndAllowedValues) {
  // Lines 14-15: groups, dt_s (line 13 is `outputs:`).
  const std::string text = generic_case("outputs:\n  groups: [bodies, wheel, bodies]\n  dt_s: 2\n");
  try {
    io::load_case_text(text, "inline.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("inline.yaml:14:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outputs.groups[1]: unknown channel group 'wheel'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("allowed: bodies, section, floor, elements, couplers, wheels, safety"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outputs.groups[2]: channel group 'bodies' is listed twice"), std::string::npos) << msg;
    EXPECT_NE(msg.find("inline.yaml:15:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outputs.dt_s"), std::string::npos) << msg;
    EXPECT_NE(msg.find("time.end_s"), std::string::npos) << msg;
  }
  try {
    io::load_case_text(generic_case("outputs: {format: netcdf}\n"), "inline.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("inline.yaml:13:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("outputs.format"), std::string::npos) << msg;
    EXPECT_NE(msg.find("`csv`, `hdf5`, `both`"), std::string::npos) << msg;
  }
  try {
    io::load_case_text(generic_case("outputs: {groups: []}\n"), "inline.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least one channel group"), std::string::npos) << e.what();
  }
}

TEST(Outputs, RateReplacesTimeOutputInterval) {
  std::string text = generic_case("outputs: {dt_s: 0.02}\n");
  text.replace(text.find("time: {end_s: 0.5}"), 18, "time: {end_s: 0.5, output_dt_s: 0.01}");
  EXPECT_DOUBLE_EQ(io::load_case_text(text, "inline.yaml").run.output_dt_s, 0.02);
}

// Runs a case through the writer into a fresh folder.
void run_into(const io::Case& c, const std::string& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<double> y0 = model::reference_state(c.model);
  if (c.start_from_equilibrium) {
    const auto eq = solve::solve_static_equilibrium(c.model, 0.0, y0);
    ASSERT_TRUE(eq.converged) << eq.message;
  }
  io::TimeseriesWriter w(c, dir);
  const auto r = solve::simulate(c.model, c.solver, c.run, y0, &w);
  ASSERT_TRUE(r.ok) << r.failure;
  w.flush();
}

// The flagship car (every group, more rows than one HDF5 chunk) written as CSV and HDF5.
TEST(Outputs, Hdf5AndCsvHoldTheSameValues) {
  const std::string dir = (fs::temp_directory_path() / ("quakerail_outputs_" + std::to_string(::getpid()))).string();
  const io::Case c = io::load_case(flagship(), {"time.end_s=0.4", "outputs.format=both", "outputs.dt_s=0.002",
                                                "excitation.sine.amplitude_mm=20", "excitation.sine.frequency_hz=2"});
  run_into(c, dir);
  std::ifstream csv(dir + "/timeseries.csv");
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(split(line));
  ASSERT_EQ(rows.size(), 201u);

  long n = 0, one = 0;
  const std::vector<double> t = io::Hdf5Series::read(dir + "/timeseries.h5", "t_s", &n, &one);
  ASSERT_EQ(n, static_cast<long>(rows.size()));
  for (long i = 0; i < n; ++i) ASSERT_EQ(fmt::format("{:.10g}", t[i]), rows[i][0]) << i;

  // Every column of the CSV is in exactly one group dataset, with the same values and a unit.
  size_t matched = 1;
  const auto all = io::all_channels(c.model, c.sites);
  for (const std::string& g : io::group_names()) {
    const auto group = static_cast<io::ChannelGroup>(&g - io::group_names().data());
    if (io::select_channels(all, {group}).empty()) continue;  // e.g. no couplers on one car
    long r = 0, k = 0;
    std::vector<std::string> columns, units;
    const std::vector<double> v = io::Hdf5Series::read(dir + "/timeseries.h5", g, &r, &k, &columns, &units);
    ASSERT_EQ(r, n) << g;
    ASSERT_EQ(static_cast<long>(columns.size()), k) << g;
    ASSERT_EQ(units.size(), columns.size()) << g;
    for (long j = 0; j < k; ++j) {
      const auto at = std::find(header.begin(), header.end(), columns[j]);
      ASSERT_NE(at, header.end()) << columns[j];
      const size_t col = at - header.begin();
      EXPECT_FALSE(units[j].empty()) << columns[j];
      for (long i = 0; i < n; ++i) ASSERT_EQ(fmt::format("{:.10g}", v[i * k + j]), rows[i][col]) << columns[j] << " row " << i;
      ++matched;
    }
  }
  EXPECT_EQ(matched, header.size());
  std::printf("  %zu columns x %ld rows: CSV %ju bytes, HDF5 %ju bytes\n", header.size(), n,
              static_cast<uintmax_t>(fs::file_size(dir + "/timeseries.csv")), static_cast<uintmax_t>(fs::file_size(dir + "/timeseries.h5")));
  fs::remove_all(dir);
}

// Only the selected groups are written, HDF5 alone writes no CSV.
TEST(Outputs, SelectedGroupsOnly) {
  const std::string dir = (fs::temp_directory_path() / ("quakerail_outputs_sel_" + std::to_string(::getpid()))).string();
  const io::Case c = io::load_case_text(generic_case("outputs: {groups: [section], format: hdf5}\n"), "inline.yaml");
  run_into(c, dir);
  EXPECT_FALSE(fs::exists(dir + "/timeseries.csv"));
  long r = 0, k = 0;
  std::vector<std::string> columns, units;
  const auto v = io::Hdf5Series::read(dir + "/timeseries.h5", "section", &r, &k, &columns, &units);
  EXPECT_EQ(r, 51);
  ASSERT_EQ(k, 9);
  EXPECT_EQ(columns[4], "base.vy_mps");
  EXPECT_EQ(units[7], "m/s^2");
  EXPECT_THROW(io::Hdf5Series::read(dir + "/timeseries.h5", "bodies", &r, &k), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
