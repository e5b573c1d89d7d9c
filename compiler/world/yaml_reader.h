// Reading YAML with located diagnostics: the typed readers the map loader
// (and later YAML formats such as scenario files) build on. Every reader
// reports its own error at the offending node, in vrpc's diagnostic style,
// and returns nullopt, so a loader reads on and reports every problem.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/common/diagnostic.h"
#include "compiler/common/source.h"
#include "compiler/world/geometry.h"

namespace vrpc::world {

/// A number in `%g` form, for messages.
std::string format_number(double v);
/// "a, b, c".
std::string join_names(const std::vector<std::string>& xs);

/// One `key: value` entry of a YAML mapping.
struct Field {
  std::string key;      ///< the key text
  YAML::Node key_node;  ///< the key (for its location)
  YAML::Node value;     ///< the value
};

/// The entries of a mapping in file order, looked up by key without
/// yaml-cpp's insert-on-access.
struct Fields {
  YAML::Node node;             ///< the mapping itself
  std::vector<Field> entries;  ///< its entries, unknown and duplicate keys removed
  /// The entry for `key`, or null.
  const Field* get(const std::string& key) const {
    for (const Field& f : entries)
      if (f.key == key) return &f;
    return nullptr;
  }
};

/// Typed, located reading of one YAML source file into a Diagnostics list.
class YamlReader {
 public:
  /// Reads nodes parsed from `file`'s text.
  explicit YamlReader(std::shared_ptr<const SourceFile> file) : file_(std::move(file)) {}

  /// Byte offset of a yaml-cpp mark in the file (0 for a null mark).
  std::uint32_t offset(const YAML::Mark& m) const;
  /// The span of a node: a scalar's token, a flow collection's brackets, one
  /// character for a block collection.
  Span span(const YAML::Node& n) const;
  /// Adds an error at node n.
  Diagnostic& error(const YAML::Node& n, std::string msg);
  /// Attaches a note located at `where` to d.
  void note(Diagnostic& d, const Span& where, std::string msg);

  /// Parses the file as one YAML document of a vrpc `kind` ("map",
  /// "scenario") whose `format:` must be `format_name`. Invalid YAML, an
  /// empty file (the message says it `needs` ...) and another format are
  /// errors and give nullopt; another format is the only error then (a map
  /// given as a scenario is one message, not a list of unknown keys). A
  /// missing or non-scalar `format` is left to the caller's header checks.
  std::optional<YAML::Node> load_document(const std::string& kind, const std::string& format_name,
                                          const std::string& needs);
  /// The entries of mapping n; unknown keys (not in `allowed`) are errors
  /// with "did you mean" or the list of keys, duplicate keys are errors.
  std::optional<Fields> fields(const YAML::Node& n, const std::string& what,
                               const std::vector<std::string>& allowed);
  /// The entry `key` of fs, or an error "<what> needs a '<key>'" and null.
  const Field* require(const Fields& fs, const std::string& key, const std::string& what);
  /// A finite number.
  std::optional<double> number(const YAML::Node& n, const std::string& what);
  /// A number > 0.
  std::optional<double> positive(const YAML::Node& n, const std::string& what);
  /// A decimal integer.
  std::optional<long> integer(const YAML::Node& n, const std::string& what);
  /// true or false.
  std::optional<bool> boolean(const YAML::Node& n, const std::string& what);
  /// A non-empty scalar.
  std::optional<std::string> string(const YAML::Node& n, const std::string& what);
  /// Whether n is a list; false without an error for a
  /// null value (`objects:` with nothing after it), an error otherwise.
  bool sequence(const YAML::Node& n, const std::string& what);
  /// A list of exactly `count` numbers; `shape` describes it in the error.
  std::optional<std::vector<double>> numbers(const YAML::Node& n, const std::string& what,
                                             std::size_t count, const std::string& shape);
  /// A point [x, y].
  std::optional<Point> point(const YAML::Node& n, const std::string& what);
  /// A simple polygon of at least 3 vertices with non-zero area (a repeated
  /// closing vertex is dropped), returned counterclockwise. Errors name the
  /// vertex count, a repeated vertex, or the two edges that meet.
  std::optional<Polygon> polygon(const YAML::Node& n, const std::string& what);

  /// The file being read.
  const std::shared_ptr<const SourceFile>& file() const { return file_; }
  /// Everything reported so far.
  Diagnostics& diags() { return diags_; }

 protected:
  std::shared_ptr<const SourceFile> file_;  ///< the text nodes point into
  Diagnostics diags_;                       ///< everything reported so far
};

}  // namespace vrpc::world
