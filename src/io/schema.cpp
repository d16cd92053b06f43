// Declarative case-file schema: builders, Document (load + --set), validate, View, Markdown.
#include "quakerail/io/schema.hpp"
#include "yaml_helpers.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace quakerail::io {

using detail::find_value;
using detail::join_path;

// ---- Schema and field builders ----

const Field* Schema::find(std::string_view key) const {
  for (const Field& f : fields)
    if (f.key == key) return &f;
  return nullptr;
}

static FieldBuilder make(const std::string& key, Kind kind, const std::string& unit = {},
                         std::vector<std::string> values = {}, const Schema* sub = nullptr) {
  Field f;
  f.key = key;
  f.kind = kind;
  f.unit = unit;
  f.enum_values = std::move(values);
  f.sub = sub;
  return FieldBuilder(std::move(f));
}

FieldBuilder number(std::string key, std::string unit) { return make(key, Kind::Number, unit); }
FieldBuilder integer(std::string key, std::string unit) { return make(key, Kind::Integer, unit); }
FieldBuilder boolean(std::string key) { return make(key, Kind::Bool); }
FieldBuilder string(std::string key) { return make(key, Kind::String); }
FieldBuilder vec3(std::string key, std::string unit) { return make(key, Kind::Vec3, unit); }
FieldBuilder number_list(std::string key, std::string u) { return make(key, Kind::NumberList, u); }
FieldBuilder string_list(std::string key) { return make(key, Kind::StringList); }
FieldBuilder any(std::string key) { return make(key, Kind::Any); }
FieldBuilder map(std::string key, const Schema* sub) { return make(key, Kind::Map, {}, {}, sub); }
FieldBuilder map_list(std::string key, const Schema* s) {
  return make(key, Kind::MapList, {}, {}, s);
}
FieldBuilder enumeration(std::string key, std::vector<std::string> values) {
  return make(key, Kind::Enum, {}, std::move(values));
}

// ---- Text helpers: numbers, descriptions, ranges, suggestions ----

static std::string num(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

static std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// What a node is, for "got ..." in messages.
static std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  return "nothing";
}

static std::string unit_in(const Field& f) { return f.unit.empty() ? "" : " in [" + f.unit + "]"; }

// "> 0", ">= 0 and < 6.28", "" when unbounded; the unit is appended by the caller.
static std::string range_text(const Field& f) {
  std::string lo = std::isfinite(f.min) ? (f.min_exclusive ? "> " : ">= ") + num(f.min) : "";
  std::string hi = std::isfinite(f.max) ? (f.max_exclusive ? "< " : "<= ") + num(f.max) : "";
  if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
  return lo + hi;
}

static std::string quoted_list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "`" : ", `") + x + "`";
  return s;
}

static std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The candidate nearest to `word` (case-insensitive), or "" if none is plausibly meant.
static std::string nearest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(lower(word), lower(c));
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

// Human label of a field's type ("number in kg", "list of body maps"), for messages and docs.
static std::string type_label(const Field& f) {
  std::string u = f.unit.empty() ? "" : " in " + f.unit;
  switch (f.kind) {
    case Kind::Number:
      return "number" + u;
    case Kind::Integer:
      return "integer" + u;
    case Kind::Bool:
      return "true|false";
    case Kind::String:
      return "string";
    case Kind::Enum:
      return "one of " + quoted_list(f.enum_values);
    case Kind::Vec3:
      return "[x, y, z]" + u;
    case Kind::NumberList:
      return "list of numbers" + u;
    case Kind::Map:
      return "map of " + (f.sub ? f.sub->name : "?") + " keys";
    case Kind::MapList:
      return "list of " + (f.sub ? f.sub->name : "?") + " maps";
    case Kind::StringList:
      return "list of strings";
    case Kind::Any:
      return "any YAML";
  }
  return "?";
}

// ---- Scalar parsing (strict: the whole scalar must be the value) ----

enum class Parse { Ok, NotANumber, NonFinite };

static Parse parse_double(const YAML::Node& n, double* out) {
  if (!n.IsScalar()) return Parse::NotANumber;
  std::string_view s = n.Scalar();
  std::string l = lower(s);
  if (l == ".nan" || l == ".inf" || l == "+.inf" || l == "-.inf") return Parse::NonFinite;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  double v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ptr != s.data() + s.size()) return Parse::NotANumber;
  if (r.ec == std::errc::result_out_of_range || !std::isfinite(v)) return Parse::NonFinite;
  if (r.ec != std::errc()) return Parse::NotANumber;
  *out = v;
  return Parse::Ok;
}

static bool parse_int(const YAML::Node& n, int* out) {
  if (!n.IsScalar()) return false;
  std::string_view s = n.Scalar();
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  int v = 0;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
  *out = v;
  return true;
}

static bool parse_bool(const YAML::Node& n, bool* out) {
  if (!n.IsScalar()) return false;
  std::string l = lower(n.Scalar());
  if (l != "true" && l != "false") return false;
  *out = l == "true";
  return true;
}

// ---- Validation: one recursive walk that records every issue ----

namespace {

// A value's dotted key path and where it is written.
struct At {
  std::string path;
  SourceLocation where;
};

class Walker {
 public:
  Walker(const Document& doc, std::vector<InputIssue>& out) : doc_(doc), out_(out) {}

  // A map described by `s` (null reads as empty).
  void map(const YAML::Node& node, const Schema& s, const At& a) {
    std::map<std::string, SourceLocation> seen;
    if (!node.IsMap()) return missing(s, seen, a);  // null: an empty map
    for (const auto& kv : node) {
      const YAML::Node& k = kv.first;
      const YAML::Node& v = kv.second;
      At key{join_path(a.path, k.IsScalar() ? k.Scalar() : "?"),
             doc_.overridden(v) ? doc_.location(v) : doc_.location(k)};
      if (!k.IsScalar()) {
        add(key, "keys must be plain names, got " + describe(k));
        continue;
      }
      if (auto first = seen.find(k.Scalar()); first != seen.end()) {
        add(key, "duplicate key" + first_at(first->second.line));
        continue;
      }
      seen.emplace(k.Scalar(), key.where);
      if (const Field* f = s.find(k.Scalar()))
        value(v, *f, {key.path, v.IsNull() && !doc_.overridden(v) ? key.where : doc_.location(v)});
      else
        add(key, unknown_key(k.Scalar(), s));
    }
    missing(s, seen, a);
  }

  // Required keys of `s` not in `seen`, reported at the map itself.
  void missing(const Schema& s, const std::map<std::string, SourceLocation>& seen, const At& a) {
    for (const Field& f : s.fields) {
      if (!f.required || seen.count(f.key)) continue;
      std::string fix = "add `" + f.key + ": <" + type_label(f) + ">`";
      add({join_path(a.path, f.key), a.where},
          "missing required key; " + fix + (f.doc.empty() ? "" : " (" + f.doc + ")"));
    }
  }

  // One value described by `f`.
  void value(const YAML::Node& n, const Field& f, const At& a) {
    bool b = false;
    switch (f.kind) {
      case Kind::Number:
        return number(n, f, a);
      case Kind::Integer:
        return integer(n, f, a);
      case Kind::Bool:
        if (!parse_bool(n, &b)) add(a, "expected true or false, got " + describe(n));
        return;
      case Kind::String:
        if (!n.IsScalar()) add(a, "expected a string, got " + describe(n));
        return;
      case Kind::Enum:
        return enumeration(n, f, a);
      case Kind::Vec3:
        if (n.IsSequence() && n.size() == 3) return elements(n, f, a);
        return add(a, "expected 3 numbers [x, y, z]" + unit_in(f) + ", got " + describe(n));
      case Kind::NumberList:
        if (n.IsSequence()) return elements(n, f, a);
        return add(a, "expected a list of numbers" + unit_in(f) + ", got " + describe(n));
      case Kind::StringList:
        if (!n.IsSequence()) return add(a, "expected a list of strings, got " + describe(n));
        for (std::size_t i = 0; i < n.size(); ++i)
          if (!n[i].IsScalar()) add(element(n, i, a), "expected a string, got " + describe(n[i]));
        return;
      case Kind::Map:
        if (n.IsMap() || n.IsNull()) return map(n, *f.sub, a);
        return add(a, "expected a map of " + f.sub->name + " keys, got " + describe(n));
      case Kind::MapList:
        return map_list(n, f, a);
      case Kind::Any:
        return;
    }
  }

 private:
  void add(const At& a, std::string message) {
    out_.push_back(InputIssue{a.where, a.path, std::move(message)});
  }

  static std::string first_at(int line) {
    return line > 0 ? " (first at line " + std::to_string(line) + ")" : "";
  }

  // Element i of a list; a null element has no useful mark, so it is located at the list.
  At element(const YAML::Node& list, std::size_t i, const At& a) const {
    const YAML::Node& e = list[i];
    return {a.path + "[" + std::to_string(i) + "]",
            e.IsNull() && !doc_.overridden(e) ? a.where : doc_.location(e)};
  }

  static std::string unknown_key(const std::string& key, const Schema& s) {
    std::vector<std::string> keys;
    for (const Field& f : s.fields) keys.push_back(f.key);
    std::string best = nearest(key, keys);
    if (!best.empty()) return "unknown key in " + s.name + "; did you mean `" + best + "`?";
    return "unknown key in " + s.name + "; valid keys: " + quoted_list(keys);
  }

  // Number, Integer and list elements: parse, then check the range.
  void range(double v, const YAML::Node& n, const Field& f, const At& a) {
    bool low = f.min_exclusive ? v <= f.min : v < f.min;
    bool high = f.max_exclusive ? v >= f.max : v > f.max;
    std::string unit = f.unit.empty() ? "" : " " + f.unit;
    if (low || high) add(a, "must be " + range_text(f) + unit + ", got " + n.Scalar());
  }

  void number(const YAML::Node& n, const Field& f, const At& a) {
    double v = 0;
    Parse p = parse_double(n, &v);
    if (p == Parse::Ok) return range(v, n, f, a);
    if (p == Parse::NonFinite)
      return add(a, "expected a finite number" + unit_in(f) + ", got " + n.Scalar());
    add(a, "expected a number" + unit_in(f) + ", got " + describe(n));
  }

  void integer(const YAML::Node& n, const Field& f, const At& a) {
    int v = 0;
    if (parse_int(n, &v)) return range(v, n, f, a);
    add(a, "expected an integer" + unit_in(f) + ", got " + describe(n));
  }

  void elements(const YAML::Node& list, const Field& f, const At& a) {
    for (std::size_t i = 0; i < list.size(); ++i) number(list[i], f, element(list, i, a));
  }

  void enumeration(const YAML::Node& n, const Field& f, const At& a) {
    const auto& ev = f.enum_values;
    if (n.IsScalar() && std::find(ev.begin(), ev.end(), n.Scalar()) != ev.end()) return;
    std::string best = n.IsScalar() ? nearest(n.Scalar(), ev) : "";
    add(a, "must be one of " + quoted_list(ev) + ", got " + describe(n) +
               (best.empty() ? "" : "; did you mean `" + best + "`?"));
  }

  // A list of maps; element names (if the sub-schema has `name`) must be unique.
  void map_list(const YAML::Node& n, const Field& f, const At& a) {
    if (!n.IsSequence())
      return add(a, "expected a list of " + f.sub->name + " maps, got " + describe(n));
    std::map<std::string, int> names;  // name -> line of first use
    for (std::size_t i = 0; i < n.size(); ++i) {
      At e = element(n, i, a);
      if (!n[i].IsMap()) {
        add(e, "expected a map of " + f.sub->name + " keys, got " + describe(n[i]));
        continue;
      }
      map(n[i], *f.sub, e);
      auto name = find_value(n[i], "name");
      if (!f.sub->find("name") || !name || !name->IsScalar()) continue;
      At at_name{e.path + ".name", doc_.location(*name)};
      auto [first, fresh] = names.emplace(name->Scalar(), at_name.where.line);
      if (!fresh)
        add(at_name,
            "duplicate name '" + name->Scalar() + "' in " + a.path + first_at(first->second));
    }
  }

  const Document& doc_;
  std::vector<InputIssue>& out_;
};

// Schema consistency, once per schema table.
void check(const Schema& s, std::set<const Schema*>& done) {
  if (!done.insert(&s).second) return;
  auto bad = [&](const Field& f, const std::string& why) {
    throw std::logic_error("schema '" + s.name + "', key '" + f.key + "': " + why);
  };
  std::set<std::string> keys;
  for (const Field& f : s.fields) {
    if (!keys.insert(f.key).second) bad(f, "key defined twice");
    if ((f.kind == Kind::Map || f.kind == Kind::MapList) && !f.sub)
      bad(f, "Map/MapList needs a sub-schema");
    if (f.kind == Kind::Enum && f.enum_values.empty()) bad(f, "Enum needs enum_values");
    if (f.required && !f.default_yaml.empty()) bad(f, "a required key cannot have a default");
    if (f.sub) check(*f.sub, done);
    if (f.default_yaml.empty()) continue;
    std::vector<InputIssue> issues;
    try {
      Document d = Document::load_string(f.default_yaml, "default");
      Walker(d, issues).value(d.root(), f, {f.key, {}});
    } catch (const InputError& e) {
      issues = e.issues();
    }
    if (!issues.empty())
      bad(f, "default '" + f.default_yaml + "' is invalid: " + issues.front().message);
  }
}

}  // namespace

void check_schema(const Schema& schema) {
  std::set<const Schema*> done;
  check(schema, done);
}

std::vector<InputIssue> validate(const Document& doc, const Schema& schema) {
  check_schema(schema);
  std::vector<InputIssue> issues;
  Walker w(doc, issues);
  const YAML::Node& root = doc.root();
  if (!root.IsMap() && !root.IsNull())
    issues.push_back({doc.location(root), "",
                      "expected a map of " + schema.name + " keys, got " + describe(root)});
  else
    w.map(root, schema, {"", doc.location(root)});
  return issues;
}

// ---- View: typed access with defaults ----

View::View(const Document& doc, const Schema& schema)
    : View(&doc, &schema, doc.root(), "", doc.location(doc.root())) {
  std::vector<InputIssue> issues = validate(doc, schema);
  if (!issues.empty()) throw InputError(std::move(issues));
}

View::View(const Document* doc, const Schema* schema, YAML::Node node, std::string path,
           SourceLocation where)
    : doc_(doc),
      schema_(schema),
      node_(std::move(node)),
      path_(std::move(path)),
      where_(std::move(where)) {}

const Field& View::field(std::string_view key, const char* accessor,
                         std::initializer_list<Kind> kinds) const {
  const Field* f = schema_->find(key);
  if (!f)
    throw std::logic_error(std::string("View::") + accessor + ": key '" + std::string(key) +
                           "' is not in schema '" + schema_->name + "'");
  if (kinds.size() && std::find(kinds.begin(), kinds.end(), f->kind) == kinds.end())
    throw std::logic_error(std::string("View::") + accessor + ": key '" + f->key + "' in schema '" +
                           schema_->name + "' is a " + type_label(*f) + ", use another accessor");
  return *f;
}

std::optional<YAML::Node> View::value_or_default(const Field& f, bool* from_default) const {
  if (from_default) *from_default = false;
  if (auto v = find_value(node_, f.key)) return v;
  if (f.default_yaml.empty()) return std::nullopt;
  if (from_default) *from_default = true;
  return YAML::Load(f.default_yaml);
}

// Scalar accessors: the value must exist or have a default.
static YAML::Node need(std::optional<YAML::Node> v, const char* accessor, const std::string& path) {
  if (!v)
    throw std::logic_error(std::string("View::") + accessor + ": optional key '" + path +
                           "' is absent and has no default; check has() first");
  return *v;
}

double View::number(std::string_view key) const {
  const Field& f = field(key, "number", {Kind::Number, Kind::Integer});
  double v = 0;
  parse_double(need(value_or_default(f), "number", path(key)), &v);
  return v;
}

int View::integer(std::string_view key) const {
  const Field& f = field(key, "integer", {Kind::Integer});
  int v = 0;
  parse_int(need(value_or_default(f), "integer", path(key)), &v);
  return v;
}

bool View::boolean(std::string_view key) const {
  const Field& f = field(key, "boolean", {Kind::Bool});
  bool v = false;
  parse_bool(need(value_or_default(f), "boolean", path(key)), &v);
  return v;
}

std::string View::string(std::string_view key) const {
  const Field& f = field(key, "string", {Kind::String, Kind::Enum});
  return need(value_or_default(f), "string", path(key)).Scalar();
}

Eigen::Vector3d View::vec3(std::string_view key) const {
  const Field& f = field(key, "vec3", {Kind::Vec3});
  YAML::Node n = need(value_or_default(f), "vec3", path(key));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) parse_double(n[i], &v[i]);
  return v;
}

std::vector<double> View::numbers(std::string_view key) const {
  const Field& f = field(key, "numbers", {Kind::NumberList, Kind::Vec3});
  auto n = value_or_default(f);
  if (!n && f.kind == Kind::Vec3) need(n, "numbers", path(key));
  std::vector<double> out(n ? n->size() : 0);
  for (std::size_t i = 0; i < out.size(); ++i) parse_double((*n)[i], &out[i]);
  return out;
}

std::vector<std::string> View::strings(std::string_view key) const {
  const Field& f = field(key, "strings", {Kind::StringList});
  std::vector<std::string> out;
  if (auto n = value_or_default(f))
    for (const auto& e : *n) out.push_back(e.Scalar());
  return out;
}

View View::map(std::string_view key) const {
  const Field& f = field(key, "map", {Kind::Map});
  bool from_default = false;
  auto n = value_or_default(f, &from_default);
  SourceLocation at = from_default || !n ? where_ : location(key);
  return View(doc_, f.sub, n ? *n : YAML::Node(YAML::NodeType::Map), path(key), at);
}

std::vector<View> View::list(std::string_view key) const {
  const Field& f = field(key, "list", {Kind::MapList});
  bool from_default = false;
  std::vector<View> out;
  auto n = value_or_default(f, &from_default);
  if (!n) return out;
  for (std::size_t i = 0; i < n->size(); ++i) {
    YAML::Node e = (*n)[i];
    out.push_back(View(doc_, f.sub, e, path(key) + "[" + std::to_string(i) + "]",
                       from_default ? where_ : doc_->location(e)));
  }
  return out;
}

YAML::Node View::raw(std::string_view key) const {
  auto n = value_or_default(field(key, "raw", {}));
  return n ? *n : YAML::Node();
}

bool View::has(std::string_view key) const {
  return find_value(node_, field(key, "has", {}).key).has_value();
}

SourceLocation View::location(std::string_view key) const {
  const Field& f = field(key, "location", {});
  if (!node_.IsMap()) return where_;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar() || kv.first.Scalar() != f.key) continue;
    bool use_key = kv.second.IsNull() && !doc_->overridden(kv.second);
    return doc_->location(use_key ? kv.first : kv.second);
  }
  return where_;
}

std::string View::path(std::string_view key) const {
  return join_path(path_, field(key, "path", {}).key);
}

InputIssue View::issue(std::string_view key, std::string message) const {
  return InputIssue{location(key), path(key), std::move(message)};
}

InputIssue View::issue(std::string message) const {
  return InputIssue{where_, path_, std::move(message)};
}

// ---- Markdown reference ----

static std::string cell(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

static std::string anchor(const std::string& name) {
  std::string a;
  for (char c : lower(name)) a += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return "#" + a;
}

static void emit(const Schema& s, int level, std::set<const Schema*>& done, std::string& out) {
  done.insert(&s);
  out += std::string(std::clamp(level, 1, 6), '#') + " " + s.name + "\n\n";
  if (!s.doc.empty()) out += s.doc + "\n\n";
  out += "| key | type | unit | default | range | description |\n|---|---|---|---|---|---|\n";
  for (const Field& f : s.fields) {
    static const char* const kNames[] = {
        "number",          "integer", "bool",    "string",          "enum", "vec3",
        "list of numbers", "map",     "list of", "list of strings", "any"};
    static_assert(std::size(kNames) == static_cast<std::size_t>(Kind::Any) + 1);
    std::string type = kNames[static_cast<int>(f.kind)];
    if (f.sub) type += " [" + f.sub->name + "](" + anchor(f.sub->name) + ")";
    std::string range = f.kind == Kind::Enum ? quoted_list(f.enum_values) : range_text(f);
    if (!range.empty() && (f.kind == Kind::Vec3 || f.kind == Kind::NumberList))
      range = "each " + range;
    std::string def = f.required               ? "**required**"
                      : f.default_yaml.empty() ? ""
                                               : "`" + f.default_yaml + "`";
    out += "| `" + f.key + "` | " + type + " | " + cell(f.unit) + " | " + cell(def) + " | " +
           cell(range) + " | " + cell(f.doc) + " |\n";
  }
  out += "\n";
  for (const Field& f : s.fields)
    if (f.sub && !done.count(f.sub)) emit(*f.sub, level + 1, done, out);
}

std::string schema_markdown(const Schema& schema, int heading_level) {
  check_schema(schema);
  std::set<const Schema*> done;
  std::string out;
  emit(schema, heading_level, done, out);
  return out;
}

}  // namespace quakerail::io
