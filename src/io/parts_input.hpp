// Case-file key `parts` (inside the io layer): the user's track and vehicle parts and material
// pairs for the part contact (docs/contact.md, "Parts in the case file").
#pragma once

#include <string>
#include <vector>

#include "quakerail/io/schema.hpp"
#include "quakerail/railway/part_setup.hpp"

namespace quakerail::io {

const Schema& parts_schema();

/// Reads `parts` (a validated view) into the railway's UserParts: cross-sections checked, meshes
/// read (relative to `case_dir`) and checked, names unique. `structure_half_length_m`: the default
/// extent of a track part along X. Problems are appended to `issues`, located at their key.
railway::UserParts read_parts(const View& parts, const std::string& case_dir, double structure_half_length_m,
                              std::vector<InputIssue>& issues);

/// Every material pair the parts bring together has a law (steel/steel and steel/concrete from
/// `viaduct`, the others from `parts.materials`); otherwise an issue at the part's `material`.
void check_part_materials(const View& parts, const railway::PartSetup& setup, std::vector<InputIssue>& issues);

/// The issue for two parts that overlap at the reference pose (the message of model::compile),
/// located at the case-file part that is one of them, else at `viaduct`.
InputIssue part_overlap_issue(const View& root, const std::string& vehicle_part, const std::string& track_part,
                              const std::string& message);

}  // namespace quakerail::io
