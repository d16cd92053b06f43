// The program's own folder and its shared files, found relative to the program.
#include "quakerail/common/share_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef QUAKERAIL_SHARE_RELATIVE
#define QUAKERAIL_SHARE_RELATIVE "../share/quakerail"
#endif

namespace quakerail {

namespace fs = std::filesystem;

std::string program_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string share_dir() {
  std::error_code ec;
  auto holds_scripts = [&](const fs::path& p) { return fs::is_directory(p / "scripts", ec); };
  if (const char* env = std::getenv("QUAKERAIL_SHARE_DIR"); env && *env && holds_scripts(env)) return env;
  const fs::path dir = program_dir();
  if (dir.empty()) return QUAKERAIL_SHARE_RELATIVE;
  const fs::path build_tree = dir / "share" / "quakerail";
  if (holds_scripts(build_tree)) return build_tree.string();
  return (dir / QUAKERAIL_SHARE_RELATIVE).lexically_normal().string();
}

}  // namespace quakerail
