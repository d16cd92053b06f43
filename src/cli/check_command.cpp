// `quakerail check FILE`: a case file, or a study file (recognised by its `study` map): the study
// itself, then its base case with the overrides of every excitation case (at the first frequency
// and the smallest amplitude, or at the first level of a suite), so that a study is known good
// before it is swept.
#include <fmt/core.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "quakerail/io/case_file.hpp"
#include "quakerail/study/study_file.hpp"

namespace quakerail::cli {

namespace {

bool is_study_file(const std::string& path) {
  const io::Document doc = io::Document::load_file(path);
  return doc.root().IsMap() && doc.root()["study"].IsDefined() && !doc.root()["case"].IsDefined();
}

// Where the text of an override stands in the study file (line, column; 0 if not found).
SourceLocation find_in_file(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (const size_t at = line.find(text); at != std::string::npos) {
      SourceLocation where;
      where.file = path;
      where.line = n;
      where.column = static_cast<int>(at) + 1;
      return where;
    }
  return SourceLocation();
}

void check_study(const std::string& path, const std::vector<std::string>& sets) {
  const study::Study s = study::load_study(path, sets);
  std::vector<InputIssue> issues;
  size_t runs = 0;
  for (const study::ExcitationCase& c : s.cases) {
    const std::vector<std::string> overrides =
        s.suite ? study::suite_run_overrides(s, c, s.suite->levels.front())
                : study::run_overrides(s, c, s.frequencies_hz.front(), s.amplitude.from_mm);
    try {
      io::load_case(s.base_case, overrides);
      ++runs;
    } catch (const InputError& e) {
      // An override's problem is reported at the study line that writes it.
      for (InputIssue i : e.issues()) {
        if (i.where.file.rfind("--set ", 0) == 0) {
          const SourceLocation at = find_in_file(s.file, i.where.file.substr(6));
          if (at.line > 0) i.where = at;
        }
        issues.push_back(std::move(i));
      }
      InputIssue named;
      named.where.file = s.file;
      named.key = "excitation_cases." + c.name;
      named.message = "the base case " + s.base_case + " with the overrides of this excitation case is not valid (above)";
      issues.push_back(std::move(named));
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
  fmt::print("{}: valid study ({} excitation cases, base case {} valid with each)\n", path, runs, s.base_case);
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "validate a case file or a study file (exit 0 if valid, 2 with every error)");
  auto file = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  cmd->add_option("file", *file, "case file or study file (YAML)")->required();
  cmd->add_option("--set", *sets, "override a key: KEY=VALUE (repeatable)");
  cmd->callback([file, sets] {
    if (is_study_file(*file)) return check_study(*file, *sets);
    const io::Case c = io::load_case(*file, *sets);
    fmt::print("{}: valid ({} bodies, {} states, {} event functions)\n", *file, c.model.bodies.size(),
               c.model.n_state(), c.model.n_roots);
  });
}

}  // namespace quakerail::cli
