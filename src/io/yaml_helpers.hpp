// Internal to quakerail_schema: small YAML helpers shared by document.cpp and schema.cpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

namespace quakerail::io::detail {

// "parent.key", or "key" at the root.
inline std::string join_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// The value node of `key` in a map, if present (first occurrence).
inline std::optional<YAML::Node> find_value(YAML::Node map, std::string_view key) {
  if (!map.IsMap()) return std::nullopt;
  for (auto kv : map)
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
  return std::nullopt;
}

}  // namespace quakerail::io::detail
