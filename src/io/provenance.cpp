// The resolved case (defaults filled in by walking the schema) and the provenance record.
#include "quakerail/io/provenance.hpp"

#include <openssl/evp.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "quakerail/io/case_file.hpp"
#include "yaml_helpers.hpp"

namespace quakerail::io {

namespace {

// Maps left absent when absent: their presence switches something on.
bool presence_matters(const std::string& path) {
  return path == "vehicle" || path == "train" || path == "excitation" || path == "excitation.sine" ||
         path == "track.overturning_device" ||
         path == "viaduct_response";
}

// File-name keys, relative to the case file's folder when read.
bool is_file_key(const std::string& path) {
  return path == "contact.wheel_profile" || path == "contact.rail_profile" || path == "excitation.records[].file";
}

std::string absolute_from(const std::filesystem::path& dir, const std::string& file) {
  std::filesystem::path p(file);
  if (p.is_relative()) p = dir / p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

struct Resolver {
  std::filesystem::path case_dir;
  std::vector<std::string> files;

  YAML::Node map(const YAML::Node& in, const Schema& schema, const std::string& path) {
    YAML::Node out(YAML::NodeType::Map);
    for (const Field& f : schema.fields) {
      const std::string sub_path = path.empty() ? f.key : path + "." + f.key;
      const std::optional<YAML::Node> v = detail::find_value(in, f.key);
      if (sub_path == "vehicle.file") {
        if (v && v->IsScalar()) files.push_back(absolute_from(case_dir, v->Scalar()));
        continue;
      }
      if (f.kind == Kind::Map) {
        if (v || !presence_matters(sub_path)) out[f.key] = map(v ? *v : YAML::Node(), *f.sub, sub_path);
      } else if (f.kind == Kind::MapList) {
        if (!v) continue;
        YAML::Node list(YAML::NodeType::Sequence);
        for (const auto& e : *v) list.push_back(map(e, *f.sub, sub_path + "[]"));
        out[f.key] = list;
      } else if (v) {
        out[f.key] = YAML::Clone(*v);
      } else if (!f.default_yaml.empty()) {
        out[f.key] = YAML::Load(f.default_yaml);
      }
      if (is_file_key(sub_path) && out[f.key].IsScalar() && !out[f.key].Scalar().empty()) {
        const std::string abs = absolute_from(case_dir, out[f.key].Scalar());
        out[f.key] = abs;
        files.push_back(abs);
      }
    }
    return out;
  }
};

}  // namespace

ResolvedCase resolve_case_document(const Document& doc) {
  Resolver r;
  r.case_dir = std::filesystem::absolute(doc.file()).parent_path();
  r.files.push_back(std::filesystem::absolute(doc.file()).lexically_normal().string());
  ResolvedCase rc;
  rc.root = r.map(doc.root(), case_schema(), "");
  rc.input_files = std::move(r.files);
  return rc;
}

std::string resolved_case_yaml(const ResolvedCase& rc) {
  YAML::Emitter e;
  e << rc.root;
  return "# Resolved by quakerail: every default written out, --set overrides applied, the vehicle\n"
         "# file merged and file names absolute. `quakerail run` on this file reproduces the run.\n" +
         std::string(e.c_str()) + "\n";
}

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " for its checksum");
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 unavailable (OpenSSL)");
  std::array<char, 1 << 16> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    if (in.gcount() > 0) EVP_DigestUpdate(ctx.get(), buf.data(), static_cast<size_t>(in.gcount()));
  }
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int n = 0;
  EVP_DigestFinal_ex(ctx.get(), md.data(), &n);
  std::string hex;
  for (unsigned int i = 0; i < n; ++i) hex += fmt::format("{:02x}", md[i]);
  return hex;
}

nlohmann::json provenance_json(const BuildInfo& build, const std::vector<std::string>& command_line,
                               const std::vector<std::string>& overrides, const std::vector<std::string>& input_files) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> when{};
  std::strftime(when.data(), when.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0) host[0] = '\0';
  nlohmann::json files = nlohmann::json::array();
  for (const std::string& f : input_files) files.push_back({{"path", f}, {"sha256", sha256_file(f)}});
  return {{"program", "quakerail"},
          {"version", build.version},
          {"git_commit", build.git_commit},
          {"build_type", build.build_type},
          {"date_utc", when.data()},
          {"host", host.data()},
          {"command_line", command_line},
          {"overrides", overrides},
          {"input_files", files}};
}

}  // namespace quakerail::io
