// Provenance of a run: what produced it (program, build, host, command line) and from which
// inputs (the resolved case and the SHA-256 of every file the case read), so that a result folder
// can be traced and rerun: `quakerail run OUTDIR/resolved_case.yaml` gives the same time series.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "quakerail/io/schema.hpp"

namespace quakerail::io {

/// A case document with every schema default written out and file names made absolute.
struct ResolvedCase {
  YAML::Node root;
  std::vector<std::string> input_files;  ///< the case file first, then vehicle, profile and record files
};

/// Walks a loaded (overrides applied, vehicle file merged) and valid case document against the
/// case schema: written values are kept, absent keys with a default get it, absent maps get their
/// defaults except those whose presence means something (`vehicle`, `train`, `excitation`,
/// `excitation.sine`). `vehicle.file` is dropped (its keys are merged already); profile and record
/// file names become absolute paths, so the result can be read from any folder.
ResolvedCase resolve_case_document(const Document& doc);

/// The resolved case as YAML text, in schema order.
std::string resolved_case_yaml(const ResolvedCase& rc);

/// Lowercase hex SHA-256 of a file's bytes (OpenSSL). Throws std::runtime_error if unreadable.
std::string sha256_file(const std::string& path);

/// What the program was built from (baked in at configure time).
struct BuildInfo {
  std::string version;
  std::string git_commit;  ///< `git describe --always --dirty`, or "unknown"
  std::string build_type;
};

/// The `provenance` object of summary.json: program, build, UTC time, host, command line, the
/// `--set` overrides and the SHA-256 of every input file.
nlohmann::json provenance_json(const BuildInfo& build, const std::vector<std::string>& command_line,
                               const std::vector<std::string>& overrides, const std::vector<std::string>& input_files);

}  // namespace quakerail::io
