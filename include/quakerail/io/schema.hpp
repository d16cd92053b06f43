// Declarative case-file schema: one table per YAML map says which keys exist, their type, unit,
// default and allowed range. The same table drives validation (every problem reported with
// file:line:column and the dotted key path), typed access with defaults filled in, `--set`
// command-line overrides, and the generated case-file reference (schema_markdown).
//
// Units. A value in a case file is a plain number; its unit is part of the key name, so a file
// reads unambiguously without a units parser: `mass_kg: 1200`, `stiffness_N_per_m: 2.0e6`,
// `amplitude_mm: 3`. Field::unit repeats the unit ("kg", "N/m", "mm"; "" = dimensionless) for
// messages and docs. Loaders convert to SI once, right after reading (STYLE.md points 4 and 7).
//
// Typical use:
//
//   const Schema kBodySchema{"body", "A rigid body.", {
//       string("name").required().doc("unique body name"),
//       number("mass_kg", "kg").min_exclusive(0).required().doc("body mass"),
//       vec3("position_m", "m").def("[0, 0, 0]").doc("initial position in world"),
//   }};
//   const Schema kCaseSchema{"case", "A simulation case.", {
//       map_list("bodies", &kBodySchema).required().doc("rigid bodies"),
//   }};
//
//   Document doc = Document::load_file(path);
//   for (const auto& s : cli_sets) doc.apply_override(s);   // --set KEY=VALUE
//   View root(doc, kCaseSchema);                            // throws InputError with every issue
//   for (const View& b : root.list("bodies")) use(b.string("name"), b.number("mass_kg"));
#pragma once

#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "quakerail/common/error.hpp"

namespace quakerail::io {

/// What a key holds.
enum class Kind {
  Number,      ///< finite floating-point number
  Integer,     ///< integer that fits in an int
  Bool,        ///< true / false
  String,      ///< any scalar, kept as text
  Enum,        ///< one of Field::enum_values
  Vec3,        ///< list of exactly 3 numbers, e.g. [0, 0, 1]
  NumberList,  ///< list of numbers of any length
  Map,         ///< nested map described by Field::sub
  MapList,     ///< list of maps, each described by Field::sub
  StringList,  ///< list of scalars
  Any,         ///< any YAML, not checked here; kept for a sub-loader (see View::raw)
};

struct Schema;

/// One key of a map. Build with the helpers below (number(), vec3(), ...) rather than by hand.
///
/// The range [min, max] (each end inclusive unless *_exclusive) applies to Number and Integer
/// values and to each element of a Vec3 or NumberList. Non-finite numbers (.nan, .inf) are always
/// rejected. default_yaml is YAML text ("0.5", "[0, 0, 0]", "imex"); empty means no default.
struct Field {
  std::string key;
  Kind kind = Kind::Any;
  std::string unit;  ///< "kg", "m", "N/m", "N*s/m", "rad", "Hz"; "" for dimensionless
  bool required = false;
  std::string default_yaml;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> enum_values;  ///< for Enum
  const Schema* sub = nullptr;           ///< for Map and MapList
  std::string doc;
};

/// The keys allowed in one YAML map. `name` titles the generated docs and error messages.
/// Schemas are constant tables; a Field::sub points at another such table.
struct Schema {
  std::string name;
  std::string doc;
  std::vector<Field> fields;

  /// The field with this key, or nullptr.
  const Field* find(std::string_view key) const;
};

/// Fluent builder so schema tables read like tables; converts implicitly to Field.
class FieldBuilder {
 public:
  explicit FieldBuilder(Field field) : f_(std::move(field)) {}
  /// Setters. min()/max() bound inclusively, min_exclusive()/max_exclusive() strictly;
  /// def() takes the default as YAML text ("0.5", "[0, 0, 0]", "imex").
  FieldBuilder& required() { f_.required = true; return *this; }
  FieldBuilder& def(std::string yaml) { f_.default_yaml = std::move(yaml); return *this; }
  FieldBuilder& min(double v) { f_.min = v; f_.min_exclusive = false; return *this; }
  FieldBuilder& max(double v) { f_.max = v; f_.max_exclusive = false; return *this; }
  FieldBuilder& min_exclusive(double v) { f_.min = v; f_.min_exclusive = true; return *this; }
  FieldBuilder& max_exclusive(double v) { f_.max = v; f_.max_exclusive = true; return *this; }
  FieldBuilder& doc(std::string text) { f_.doc = std::move(text); return *this; }
  operator Field() const { return f_; }  // implicit on purpose: table syntax

 private:
  Field f_;
};

FieldBuilder number(std::string key, std::string unit = {});
FieldBuilder integer(std::string key, std::string unit = {});
FieldBuilder boolean(std::string key);
FieldBuilder string(std::string key);
FieldBuilder enumeration(std::string key, std::vector<std::string> values);
FieldBuilder vec3(std::string key, std::string unit = {});
FieldBuilder number_list(std::string key, std::string unit = {});
FieldBuilder string_list(std::string key);
FieldBuilder map(std::string key, const Schema* sub);
FieldBuilder map_list(std::string key, const Schema* sub);
FieldBuilder any(std::string key);

/// A parsed case file plus the `--set` overrides applied to it. Movable, not copyable (YAML nodes
/// share storage, so a copy would alias the tree).
class Document {
 public:
  /// Reads and parses a YAML file. Throws InputError naming the file if it is missing or
  /// unreadable, or with file:line:column if the YAML is malformed. `what` names the kind of
  /// file in those messages ("case file", "vehicle file").
  static Document load_file(const std::string& path, const std::string& what = "case file");

  /// Parses YAML text; `name` stands in for the file name in messages.
  static Document load_string(const std::string& text, const std::string& name);

  Document(Document&&) = default;
  Document& operator=(Document&&) = default;
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  /// Applies one command-line override "KEY=VALUE". KEY is a dotted path; a list element is
  /// addressed by index (`bodies[1].mass_kg`) or by the value of its `name` key
  /// (`bodies.front.mass_kg`). VALUE is parsed as YAML (`1e-8`, `imex`, `[0, 0, 1]`). Missing
  /// map keys along the path are created, so an optional key absent from the file can be set;
  /// whether the key is allowed is checked by validate(), which reports issues in overridden
  /// values with the source "--set KEY=VALUE". Throws InputError (source "--set ...") if the text
  /// is not KEY=VALUE, VALUE is not YAML, or the path cannot be followed (index out of range, no
  /// element with that name, a path through a scalar).
  void apply_override(const std::string& assignment);

  /// Applies every override, then throws one InputError listing all that failed, if any.
  void apply_overrides(const std::vector<std::string>& assignments);

  /// Merges the root map of `included` (a document parsed from another file, e.g. a vehicle
  /// file) under the map at the top-level key `key` of this document, as defaults: a key this
  /// document already has wins, maps present in both are merged key by key (recursively), and
  /// every other node of `included` is added. location() names `included`'s file for the merged
  /// nodes, so validation reports them at that file's line and column. Apply the `--set`
  /// overrides before merging (they then win over the included file too). Throws InputError at
  /// `included`'s root if it is neither a map nor empty, or at `key` if that is not a map here.
  void merge_under(const std::string& key, Document&& included);

  const YAML::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  /// Where a node came from: file:line:column (1-based) for parsed nodes (of the included file
  /// for nodes merged by merge_under), or {"--set KEY=VALUE", 0, 0} for nodes written by
  /// apply_override. {file(), 0, 0} if unknown.
  SourceLocation location(const YAML::Node& node) const;

  /// True if apply_override wrote the node: a VALUE, a part of one, or a map created on a path.
  bool overridden(const YAML::Node& node) const;

 private:
  Document() = default;
  struct Override {
    std::string text;                 ///< "--set KEY=VALUE"
    YAML::Node value;                 ///< the parsed VALUE (searched with its children)
    std::vector<YAML::Node> created;  ///< maps created along the path
  };
  const Override* find_override(const YAML::Node& node) const;

  struct Included {
    std::string file;  ///< the included file, for locations
    YAML::Node root;   ///< its parsed root (searched with its children)
  };
  const Included* find_included(const YAML::Node& node) const;

  std::string file_;
  YAML::Node root_;
  std::vector<Override> overrides_;
  std::vector<Included> included_;
};

/// Checks the whole document against the schema and returns every problem found (empty = valid):
/// unknown keys (with the nearest valid key as a suggestion), missing required keys (located at
/// the parent map), wrong types, non-finite numbers, values out of range (range and unit stated),
/// enum values not in the list, Vec3 of the wrong length, duplicate keys, and duplicate `name`s
/// within a MapList. Each issue has the dotted key path (`bodies[2].mass_kg`).
/// Throws std::logic_error if the schema itself is inconsistent (see check_schema).
std::vector<InputIssue> validate(const Document& doc, const Schema& schema);

/// Throws std::logic_error if a schema (or a sub-schema) is inconsistent: duplicate keys, a Map
/// or MapList without sub-schema, an Enum without values, a default that fails its own field.
void check_schema(const Schema& schema);

/// Typed, read-only access to one validated map, with schema defaults filled in. Holds pointers to
/// the Document and Schema, which must outlive it.
///
/// Asking for a key that is not in the schema, with the wrong accessor for its Kind, or for an
/// absent optional key without default (check has() first) is a programming error and throws
/// std::logic_error. An absent optional Map reads as an empty map (its defaults apply); an absent
/// optional list reads as empty.
class View {
 public:
  /// Validates `doc` against `schema`; throws InputError with every issue found.
  View(const Document& doc, const Schema& schema);

  double number(std::string_view key) const;                     ///< Number or Integer
  int integer(std::string_view key) const;                       ///< Integer
  bool boolean(std::string_view key) const;                      ///< Bool
  std::string string(std::string_view key) const;                ///< String or Enum
  Eigen::Vector3d vec3(std::string_view key) const;              ///< Vec3
  std::vector<double> numbers(std::string_view key) const;       ///< NumberList or Vec3
  std::vector<std::string> strings(std::string_view key) const;  ///< StringList
  View map(std::string_view key) const;                          ///< Map
  std::vector<View> list(std::string_view key) const;            ///< MapList
  YAML::Node raw(std::string_view key) const;  ///< any kind: the node, else the parsed default

  /// True if the key is written in the document or by --set (a default does not count).
  bool has(std::string_view key) const;

  /// Where the key's value is written (or, if absent, where this map is) and its dotted path,
  /// for errors raised by later semantic checks (e.g. "body 'x' not found").
  SourceLocation location(std::string_view key) const;
  std::string path(std::string_view key) const;
  InputIssue issue(std::string_view key, std::string message) const;

  /// The same for this map itself (e.g. one element of a MapList).
  SourceLocation location() const { return where_; }
  const std::string& path() const { return path_; }
  InputIssue issue(std::string message) const;

  const Schema& schema() const { return *schema_; }

 private:
  View(const Document* doc, const Schema* schema, YAML::Node node, std::string path,
       SourceLocation where);
  const Field& field(std::string_view key, const char* accessor,
                     std::initializer_list<Kind> kinds) const;
  /// The written value, else the parsed default (from_default set), else nullopt.
  std::optional<YAML::Node> value_or_default(const Field& f, bool* from_default = nullptr) const;

  const Document* doc_;
  const Schema* schema_;
  YAML::Node node_;
  std::string path_;
  SourceLocation where_;
};

/// The case-file reference for `schema` in Markdown: a heading (at `heading_level`, 1 = "#"), the
/// schema doc, and a table (key, type, unit, default, range, description), followed by each
/// sub-schema once, one heading level deeper.
std::string schema_markdown(const Schema& schema, int heading_level = 2);

}  // namespace quakerail::io
