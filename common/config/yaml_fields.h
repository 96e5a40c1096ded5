#pragma once

// Checked reading and writing of one YAML map of options, shared by the loaders of common/config
// (segmenter_options_yaml.h, fit_options_yaml.h, plan_options_yaml.h, stage_config.h).
//
// Each loader lists its fields once, in a function template over the visitor (FieldReader or
// FieldWriter) and the options struct (const for the writer):
//
//   template <class Visitor, class Options> void zhang_fields(Visitor& v, Options& o) {
//     v.number("curvature_threshold", o.curvature_threshold, NumberRange::at_least(0.0));
//     v.integer("boundary_dilation", o.boundary_dilation, 0, 16);
//   }
//
// so that the keys a file may hold, the keys the dump writes and the checks cannot drift apart.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gbc::config_yaml {

/// The values a number field accepts, and their description in messages ("a number in (0, 1]").
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();  ///< lower bound
  double hi = std::numeric_limits<double>::infinity();   ///< upper bound
  bool lo_open = false;         ///< lo itself excluded
  bool hi_open = false;         ///< hi itself excluded
  bool allow_infinite = false;  ///< .inf / -.inf accepted (NaN never is)

  /// Any finite number.
  static NumberRange finite();
  /// Finite and >= lo.
  static NumberRange at_least(double lo);
  /// Finite and > lo.
  static NumberRange above(double lo);
  /// Finite, between lo and hi, each end included unless open.
  static NumberRange between(double lo, bool lo_open, double hi, bool hi_open);
  /// Any number but NaN, infinities included.
  static NumberRange not_nan();

  /// True when v is accepted.
  bool contains(double v) const;
  /// "a number in (0, 1]", "a finite number >= 0", ...
  std::string describe() const;
};

/// Names of an enum's values in a file, e.g. {{"new", ForceClosureMethod::kNew}, ...}.
template <class E>
using EnumNames = std::vector<std::pair<std::string, E>>;

/// One-line flow rendering of a node for messages ("abc", "[1, 2]", "~").
std::string show(const YAML::Node& node);

/// Shortest decimal text that reads back as exactly v (".inf", "-.inf", ".nan" for those).
std::string format_number(double v);

/// `path` resolved against `base_dir` when relative and base_dir is not empty; lexically normal.
std::string resolve_path(const std::string& path, const std::string& base_dir);

/// Reads the fields of one YAML map into an options struct. A field whose key is absent keeps
/// the value it had (the struct's documented default); a present one must have the right type
/// and be in range. finish() then refuses any key that no field declared (a typo).
class FieldReader {
 public:
  /// @param node     the section: a map, or undefined / null (an absent or empty section: every
  ///                 field keeps its value).
  /// @param section  dotted path of the section quoted in messages ("planner.wrenches"); empty
  ///                 for the top level of a document.
  /// @param base_dir directory against which relative paths (path()) are resolved; empty: none.
  /// @throws std::invalid_argument naming the section when node is neither a map nor null.
  FieldReader(const YAML::Node& node, std::string section, std::string base_dir = "");

  /// A number field. @throws std::invalid_argument naming the key and the value when the value
  /// is not a number or out of `range`.
  void number(const std::string& key, double& value, const NumberRange& range);
  /// A number or the word `auto` (then is_auto is set and value left alone).
  /// @throws std::invalid_argument as number().
  void number_or_auto(const std::string& key, double& value, bool& is_auto, const NumberRange& range);
  /// An integer field in [lo, hi]. @throws std::invalid_argument naming the key and the value
  /// when the value is not an integer or out of range.
  void integer(const std::string& key, int& value, long long lo = std::numeric_limits<int>::min(),
               long long hi = std::numeric_limits<int>::max());
  /// A 64-bit integer field in [lo, hi]. @throws std::invalid_argument as integer().
  void integer(const std::string& key, std::int64_t& value, long long lo = std::numeric_limits<long long>::min(),
               long long hi = std::numeric_limits<long long>::max());
  /// An unsigned 32-bit integer field (a seed). @throws std::invalid_argument as integer().
  void integer(const std::string& key, std::uint32_t& value);
  /// An unsigned 64-bit integer field (a seed). @throws std::invalid_argument as integer().
  void integer(const std::string& key, std::uint64_t& value);
  /// A boolean field (true / false). @throws std::invalid_argument naming the key and the value
  /// for anything else.
  void boolean(const std::string& key, bool& value);
  /// A file path: relative paths are resolved against the base directory; null or "" give "".
  /// @throws std::invalid_argument naming the key and the value when it is not text.
  void path(const std::string& key, std::string& value);

  /// An enum field given by name. @throws std::invalid_argument naming the key and the value and
  /// listing the names.
  template <class E>
  void enumeration(const std::string& key, E& value, const EnumNames<E>& names) {
    const YAML::Node node = lookup(key);
    if (!node) return;
    std::string list;
    for (const auto& [name, e] : names) list += (list.empty() ? "" : ", ") + name;
    if (node.IsScalar()) {
      for (const auto& [name, e] : names) {
        if (node.Scalar() == name) {
          value = e;
          return;
        }
      }
    }
    fail_value(key, "one of " + list, node);
  }

  /// Reader of the sub-map `key` (e.g. "wrenches" inside "planner"); call finish() on it.
  /// @throws std::invalid_argument when the value is neither a map nor null.
  FieldReader child(const std::string& key);

  /// True when the map holds `key` (which is declared, as by any field).
  bool has(const std::string& key);

  /// @throws std::invalid_argument naming the first key no field declared, the section, and
  ///         listing the valid keys.
  void finish() const;

  /// Dotted path of a key of this section ("planner.wrenches.mu").
  std::string where(const std::string& key) const;

  /// @throws std::invalid_argument "<where(key)> must be <expected>, got <value>".
  [[noreturn]] void fail_value(const std::string& key, const std::string& expected, const YAML::Node& value) const;

 private:
  YAML::Node lookup(const std::string& key);  // declares key; undefined node when absent
  bool read_integer(const std::string& key, long long lo, long long hi, long long type_lo, long long type_hi,
                    long long& out);
  bool read_unsigned(const std::string& key, unsigned long long max, unsigned long long& out);

  YAML::Node node_;
  std::string section_;
  std::string base_dir_;
  std::vector<std::string> known_;
};

/// Writes the fields of an options struct into a YAML map (the same calls as FieldReader, on a
/// const struct; ranges are ignored). Numbers are written in their shortest exact form.
class FieldWriter {
 public:
  /// @param node the map written into (a fresh YAML::Node(YAML::NodeType::Map)).
  explicit FieldWriter(YAML::Node node);

  /// Writes format_number(value) (the range is FieldReader's).
  void number(const std::string& key, const double& value, const NumberRange& range);
  /// Writes `auto` when is_auto, otherwise format_number(value).
  void number_or_auto(const std::string& key, const double& value, const bool& is_auto, const NumberRange& range);
  /// Writes the integer in decimal (lo, hi are FieldReader's).
  void integer(const std::string& key, const int& value, long long lo = 0, long long hi = 0);
  /// Writes the integer in decimal (lo, hi are FieldReader's).
  void integer(const std::string& key, const std::int64_t& value, long long lo = 0, long long hi = 0);
  /// Writes the integer in decimal.
  void integer(const std::string& key, const std::uint32_t& value);
  /// Writes the integer in decimal.
  void integer(const std::string& key, const std::uint64_t& value);
  /// Writes true or false.
  void boolean(const std::string& key, const bool& value);
  /// Writes the path as it is ("" for none).
  void path(const std::string& key, const std::string& value);

  /// Writes the name of `value`. @throws std::logic_error when `names` lacks it (a bug).
  template <class E>
  void enumeration(const std::string& key, const E& value, const EnumNames<E>& names) {
    for (const auto& [name, e] : names) {
      if (e == value) {
        node_[key] = name;
        return;
      }
    }
    throw std::logic_error("config dump: no name for the value of " + key);
  }

  /// Writer of a new sub-map `key`.
  FieldWriter child(const std::string& key);
  /// Nothing to check (symmetry with FieldReader::finish).
  void finish() const {}

  /// The map written.
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
};

}  // namespace gbc::config_yaml
