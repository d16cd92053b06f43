// Paths of files named in a case file (inside the io layer).
#pragma once

#include <filesystem>
#include <string>

namespace quakerail::io {

/// Path of a file named in the case, relative to the case file's folder (absolute and empty
/// names are returned as they are).
inline std::string case_relative(const std::string& case_dir, const std::string& file) {
  if (file.empty() || std::filesystem::path(file).is_absolute()) return file;
  return (std::filesystem::path(case_dir) / file).string();
}

}  // namespace quakerail::io
