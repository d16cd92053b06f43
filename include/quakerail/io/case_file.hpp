// Case files: YAML -> validated schema view -> Model + solver and run options, in SI.
//
// The generic level describes bodies, elements and prescribed motions directly; the railway level
// (vehicle, track, train; added by later layers) expands into it. The reference of every key is
// generated from the schema: `quakerail schema` prints it, docs/case_file.md holds it.
#pragma once

#include <string>
#include <vector>

#include "quakerail/io/channels.hpp"
#include "quakerail/io/schema.hpp"
#include "quakerail/model/model.hpp"
#include "quakerail/solve/simulation.hpp"

namespace quakerail::io {

/// What a run writes (the case's `outputs` map).
struct OutputOptions {
  std::vector<ChannelGroup> groups{ChannelGroup::Bodies, ChannelGroup::Section, ChannelGroup::Floor, ChannelGroup::Elements,
                                   ChannelGroup::Couplers, ChannelGroup::Wheels, ChannelGroup::Safety};
  double floor_height_m = 1.3;   // height of the carbody floor points above rail top [m]
  bool csv = true;               // write timeseries.csv
  bool hdf5 = false;             // write timeseries.h5
};

/// Everything a run needs, compiled from one case file.
struct Case {
  std::string file;
  std::string name;
  std::string description;
  model::Model model;
  solve::SolverOptions solver;
  solve::RunOptions run;
  bool start_from_equilibrium = true;   // initial_state: equilibrium | reference
  std::vector<std::string> case_parts;  // names of the `parts` track and vehicle parts (the devices)
  OutputOptions outputs;
  ChannelSites sites;                   // railway level: floor points, static wheel loads
};

/// The schema of a whole case file (root table).
const Schema& case_schema();

/// The case-file reference (docs/case_file.md), generated from the schema.
std::string case_reference_markdown();

/// The case file as a Document, before validation: parsed, `--set KEY=VALUE` overrides applied,
/// then the vehicle file named by `vehicle.file` (relative to the case file's folder) merged
/// under `vehicle` as defaults, so that a key in the case's `vehicle` map overrides the file and
/// `--set` overrides both. Nodes from the vehicle file keep its file:line:column. Throws
/// InputError for an unreadable vehicle file or one that names another (`file` inside the file),
/// naming the vehicle file and then the case key.
Document load_case_document(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text; `name` stands for the file in messages (and its folder for relative files).
Document load_case_document_text(const std::string& text, const std::string& name,
                                 const std::vector<std::string>& overrides = {});

/// load_case_document(), then validates and compiles the case. Throws
/// InputError with every problem found (file:line:column, key, expected range and unit).
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text (tests, embedded cases); `name` stands for the file in messages.
Case load_case_text(const std::string& text, const std::string& name,
                    const std::vector<std::string>& overrides = {});

}  // namespace quakerail::io
