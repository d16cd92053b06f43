// Document: a parsed case file, the files merged into it (vehicle files) and the `--set`
// overrides applied to it, with the source location of every node.
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "quakerail/io/schema.hpp"
#include "yaml_helpers.hpp"

namespace quakerail::io {

using detail::find_value;
using detail::join_path;

// ---- Document: loading and --set overrides ----

// Throws one InputError. The issue is built field by field: brace-initialising it inside a throw
// expression trips a GCC 12 -Wmaybe-uninitialized false positive at -O3.
[[noreturn]] static void throw_issue(const std::string& file, int line, int column, std::string key,
                                     std::string message) {
  InputIssue issue;
  issue.where = {file, line, column};
  issue.key = std::move(key);
  issue.message = std::move(message);
  throw InputError(std::move(issue));
}

Document Document::load_string(const std::string& text, const std::string& name) {
  Document d;
  d.file_ = name;
  try {
    d.root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw_issue(name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg);
  }
  return d;
}

Document Document::load_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw_issue(path, 0, 0, "",
                what + " not found (working directory: " +
                    std::filesystem::current_path(ec).string() + ")");
  if (std::filesystem::is_directory(path, ec))
    throw_issue(path, 0, 0, "", "expected a " + what + ", got a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw_issue(path, 0, 0, "", "cannot read " + what + ": " + std::string(std::strerror(errno)));
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), path);
}

// True if `node` is `tree` or one of its descendants (map keys included).
static bool contains(const YAML::Node& tree, const YAML::Node& node) {
  if (tree.is(node)) return true;
  if (tree.IsSequence())
    for (const auto& e : tree)
      if (contains(e, node)) return true;
  if (tree.IsMap())
    for (const auto& kv : tree)
      if (kv.first.is(node) || contains(kv.second, node)) return true;
  return false;
}

const Document::Override* Document::find_override(const YAML::Node& node) const {
  if (!node.IsDefined()) return nullptr;
  for (auto o = overrides_.rbegin(); o != overrides_.rend(); ++o) {
    if (contains(o->value, node)) return &*o;
    for (const auto& c : o->created)
      if (c.is(node)) return &*o;
  }
  return nullptr;
}

bool Document::overridden(const YAML::Node& node) const { return find_override(node) != nullptr; }

const Document::Included* Document::find_included(const YAML::Node& node) const {
  if (!node.IsDefined()) return nullptr;
  for (const Included& i : included_)
    if (contains(i.root, node)) return &i;
  return nullptr;
}

SourceLocation Document::location(const YAML::Node& node) const {
  // Included files first: an override's value may hold merged nodes (merge after --set), but a
  // merged node is never part of an override.
  const Included* inc = find_included(node);
  if (!inc)
    if (const Override* o = find_override(node)) return {o->text, 0, 0};
  const std::string& file = inc ? inc->file : file_;
  if (!node.IsDefined() || node.Mark().is_null()) return {file, 0, 0};
  return {file, node.Mark().line + 1, node.Mark().column + 1};
}

// Adds to map `into` every key of map `from` that it lacks; maps in both are merged likewise.
static void merge_defaults(YAML::Node into, const YAML::Node& from) {
  for (const auto& kv : from) {
    // The key node itself is inserted (not a copy of its text), so that it keeps its file and
    // mark; a key that is not a plain name is kept too, for validation to report.
    const auto here = kv.first.IsScalar() ? find_value(into, kv.first.Scalar()) : std::nullopt;
    if (!here)
      into[kv.first] = kv.second;
    else if (here->IsMap() && kv.second.IsMap())
      merge_defaults(*here, kv.second);
  }
}

void Document::merge_under(const std::string& key, Document&& included) {
  const YAML::Node& from = included.root_;
  if (!from.IsMap() && !from.IsNull())
    throw_issue(included.file_, from.Mark().is_null() ? 0 : from.Mark().line + 1,
                from.Mark().is_null() ? 0 : from.Mark().column + 1, "",
                "expected a map of " + key + " keys at the top level of the file");
  if (!root_.IsMap() && !root_.IsNull()) throw_issue(file_, 0, 0, key, "the document is not a map");
  if (root_.IsNull()) root_.reset(YAML::Node(YAML::NodeType::Map));
  std::optional<YAML::Node> target = find_value(root_, key);
  if (target && !target->IsMap() && !target->IsNull()) {
    const SourceLocation at = location(*target);
    throw_issue(at.file, at.line, at.column, key, "expected a map");
  }
  if (!target || target->IsNull()) {
    YAML::Node created(YAML::NodeType::Map);
    root_[key] = created;
    target = created;
  }
  if (from.IsMap()) merge_defaults(*target, from);
  included_.push_back({included.file_, from});
  for (Override& o : included.overrides_) overrides_.push_back(std::move(o));
}

// One step of an override path: a map key / element name, or a list index.
struct Step {
  std::string name;
  bool is_index = false;
  std::size_t index = 0;
};

// "bodies[1].mass_kg" -> bodies, [1], mass_kg. Returns false on malformed paths.
static bool parse_path(std::string_view key, std::vector<Step>* steps) {
  std::size_t i = 0;
  while (i <= key.size()) {
    std::size_t end = key.find_first_of(".[", i);
    if (end == std::string_view::npos) end = key.size();
    if (end == i) return false;
    steps->push_back({std::string(key.substr(i, end - i))});
    i = end;
    while (i < key.size() && key[i] == '[') {
      std::size_t close = key.find(']', i);
      if (close == std::string_view::npos) return false;
      Step s{"", true, 0};
      auto r = std::from_chars(key.data() + i + 1, key.data() + close, s.index);
      if (close == i + 1 || r.ptr != key.data() + close) return false;
      steps->push_back(s);
      i = close + 1;
    }
    if (i == key.size()) return true;
    if (key[i] != '.') return false;
    ++i;
  }
  return false;
}

// The element of a list whose `name` is `name`; lists the names present if there is none.
static std::optional<YAML::Node> find_named(YAML::Node list, const std::string& name,
                                            std::string* names) {
  for (auto e : list) {
    auto n = find_value(e, "name");
    if (!n || !n->IsScalar()) continue;
    if (n->Scalar() == name) return e;
    *names += (names->empty() ? "`" : ", `") + n->Scalar() + "`";
  }
  return std::nullopt;
}

void Document::apply_override(const std::string& assignment) {
  const std::string text = "--set " + assignment;
  auto fail = [&](const std::string& key, const std::string& message) {
    throw_issue(text, 0, 0, key, message);
  };

  // Split KEY=VALUE and parse both parts.
  std::size_t eq = assignment.find('=');
  std::string key = eq == std::string::npos ? assignment : assignment.substr(0, eq);
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  std::vector<Step> steps;
  if (eq == std::string::npos || key.empty() || !parse_path(key, &steps))
    fail("", "expected KEY=VALUE with KEY a dotted path such as solver.rtol or bodies[1].mass_kg");
  Override o{text, {}, {}};
  try {
    o.value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    fail(key, "VALUE is not valid YAML: " + e.msg);
  }

  // Walk the path, creating maps for absent keys; `cur` is rebound with reset(), never assigned.
  if (!root_.IsMap() && !root_.IsNull()) fail(key, "the document is not a map");
  if (root_.IsNull()) root_.reset(YAML::Node(YAML::NodeType::Map));
  YAML::Node cur;
  cur.reset(root_);
  std::string path;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    const bool last = i + 1 == steps.size();
    std::optional<YAML::Node> next;
    if (s.is_index) {
      if (!cur.IsSequence()) fail(key, "`" + path + "` is not a list, so it cannot be indexed");
      if (s.index >= cur.size())
        fail(key, "index " + std::to_string(s.index) + " out of range: `" + path + "` has " +
                      std::to_string(cur.size()) + " elements");
      next = cur[s.index];
      path += "[" + std::to_string(s.index) + "]";
    } else if (cur.IsSequence()) {
      std::string names;
      next = find_named(cur, s.name, &names);
      if (!next)
        fail(key, "no element of `" + path + "` has name `" + s.name + "`" +
                      (names.empty() ? "" : " (names: " + names + ")"));
      path = join_path(path, s.name);
    } else if (cur.IsMap() || cur.IsNull()) {
      next = find_value(cur, s.name);
      path = join_path(path, s.name);
      if (!next && last) {
        cur[s.name] = o.value;
        break;
      }
      if (!next && steps[i + 1].is_index)
        fail(key, "`" + path + "` is not in the document, so it cannot be indexed");
      if (!next) {
        YAML::Node created(YAML::NodeType::Map);
        cur[s.name] = created;
        o.created.push_back(created);
        next = created;
      }
    } else {
      fail(key, "`" + path + "` is a value, not a map");
    }
    if (last) {
      *next = o.value;  // Node::operator= rebinds the entry in its parent to the new value
      break;
    }
    cur.reset(*next);
  }
  overrides_.push_back(std::move(o));
}

void Document::apply_overrides(const std::vector<std::string>& assignments) {
  std::vector<InputIssue> issues;
  for (const auto& a : assignments) {
    try {
      apply_override(a);
    } catch (const InputError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    }
  }
  if (!issues.empty()) throw InputError(std::move(issues));
}

}  // namespace quakerail::io
