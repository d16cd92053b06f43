// The build facts: version and build type from the configure, the commit from the build
// (generated/git_commit.hpp; only this file is recompiled when they change).
#include <string>
#include <vector>

#include "git_commit.hpp"
#include "run_support.hpp"

#ifndef QUAKERAIL_VERSION
#define QUAKERAIL_VERSION "unknown"
#endif
#ifndef QUAKERAIL_BUILD_TYPE
#define QUAKERAIL_BUILD_TYPE "unknown"
#endif

namespace quakerail::cli {

namespace {
std::vector<std::string>& stored_command_line() {
  static std::vector<std::string> argv;
  return argv;
}
}  // namespace

io::BuildInfo build_info() { return {QUAKERAIL_VERSION, QUAKERAIL_GIT_COMMIT, QUAKERAIL_BUILD_TYPE}; }

void set_command_line(int argc, char** argv) { stored_command_line().assign(argv, argv + argc); }

const std::vector<std::string>& command_line() { return stored_command_line(); }

}  // namespace quakerail::cli
