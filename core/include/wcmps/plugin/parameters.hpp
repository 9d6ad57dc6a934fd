#pragma once
// Parameter tables: every model (and every scene section) declares its parameters once, with
// name, type, unit, default, allowed range and a one-line doc. The same table validates the scene,
// fills defaults into the resolved scene, prints `wcmps plugins NAME` and feeds the docs.
#include "wcmps/base/real.hpp"

#include <nlohmann/json.hpp>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace wcmps {

using Json = nlohmann::ordered_json;

enum class ParameterType { real, integer, boolean, string, choice, vector, string_list, object, array };

/// An interval of allowed values, each end open or closed (infinite ends mean unbounded).
struct Range {
  Real lo = -std::numeric_limits<Real>::infinity();
  Real hi = std::numeric_limits<Real>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range positive() { return {0.0, std::numeric_limits<Real>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<Real>::infinity(), false, false}; }
  static Range closed(Real a, Real b) { return {a, b, false, false}; }
  static Range open_closed(Real a, Real b) { return {a, b, true, false}; }
  static Range any() { return {}; }

  /// True when v lies inside the interval.
  bool contains(Real v) const;
  /// Interval in mathematical notation, e.g. "(0, 1]".
  std::string describe() const;
};

/// One declared parameter.
struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::real;
  std::string unit;                   // SI unit, "-" for dimensionless, "" for non-numeric
  std::optional<Json> default_value;  // empty: required
  Range range;                        // numeric types, and each element of a vector
  std::vector<std::string> choices;   // ParameterType::choice
  int length = 0;                     // vector: required length (0 = any, -1 = the scene's dimension)
  std::string doc;

  bool required() const { return !default_value.has_value(); }
  /// Human description of what the value must be, e.g. "a real number in (0, 1] [s]".
  std::string expected() const;
};

/// A rule across the keys of one table, checked after every key's own check (what a table cannot
/// say key by key). A key counts as given when it is present and neither null nor an empty list.
struct ParameterRule {
  enum class Kind {
    one_of,       // keys: alternatives; at most one given (exactly one when `required`)
    required_if,  // keys[0] must be given when `other` has one of `values`
    only_if,      // keys[0] may be given only when `other` has one of `values`
    needs,        // keys[0] given needs `other` given
  };
  Kind kind = Kind::one_of;
  std::vector<std::string> keys;
  std::string other;
  std::vector<std::string> values;
  bool required = false;  // one_of
  std::string why;        // appended to the message, e.g. what the key is for
  /// The rule in words, for `wcmps plugins NAME` and the docs.
  std::string describe() const;
};

/// The validated values of one JSON object against a table, with every default filled in.
class ParameterValues {
 public:
  ParameterValues() = default;
  explicit ParameterValues(Json resolved, std::string path) : resolved_(std::move(resolved)), path_(std::move(path)) {}

  Real real(const std::string& name) const;
  std::optional<Real> optional_real(const std::string& name) const;
  Index integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::string string(const std::string& name) const;
  std::vector<Real> vector(const std::string& name) const;
  std::vector<std::string> string_list(const std::string& name) const;
  const Json& json(const std::string& name) const;
  bool has(const std::string& name) const;

  /// The object with every default filled in (what the resolved scene records).
  const Json& resolved() const { return resolved_; }
  /// JSON path of the object in the scene, e.g. "phases[0].rheology".
  const std::string& path() const { return path_; }

 private:
  const Json& at(const std::string& name) const;
  Json resolved_ = Json::object();
  std::string path_;
};

/// The declared parameters of one model or scene section.
class ParameterTable {
 public:
  ParameterTable& add(ParameterSpec spec);
  ParameterTable& real(std::string name, std::string unit, std::optional<Real> def, Range range, std::string doc);
  /// A real number that may be left unset (null): the model derives it.
  ParameterTable& optional_real(std::string name, std::string unit, Range range, std::string doc);
  ParameterTable& integer(std::string name, std::optional<Index> def, Range range, std::string doc);
  ParameterTable& boolean(std::string name, std::optional<bool> def, std::string doc);
  ParameterTable& string(std::string name, std::optional<std::string> def, std::string doc);
  /// A string that may be left unset (null), e.g. a file only some shapes read.
  ParameterTable& optional_string(std::string name, std::string doc);
  ParameterTable& choice(std::string name, std::vector<std::string> choices, std::optional<std::string> def,
                         std::string doc);
  /// A choice that may be left unset (null): its meaning depends on other keys.
  ParameterTable& optional_choice(std::string name, std::vector<std::string> choices, std::string doc);
  ParameterTable& vector(std::string name, std::string unit, int length, std::optional<std::vector<Real>> def,
                         Range range, std::string doc);
  /// A vector that may be left unset (null): its meaning depends on other keys or is derived.
  ParameterTable& optional_vector(std::string name, std::string unit, int length, Range range, std::string doc);
  ParameterTable& string_list(std::string name, std::optional<std::vector<std::string>> def, std::string doc);
  ParameterTable& object(std::string name, bool required, std::string doc);
  ParameterTable& array(std::string name, bool required, std::string doc);

  /// Rules across keys (ParameterRule), checked by validate() in the order they are added.
  /// one_of: at most one of the keys (exactly one when required) may be given.
  ParameterTable& one_of(std::vector<std::string> keys, bool required, std::string why = "");
  /// required_if: `key` must be given when `other` (a choice or string) has one of `values`.
  ParameterTable& required_if(std::string key, std::string other, std::vector<std::string> values,
                              std::string why = "");
  /// only_if: `key` may be given only when `other` has one of `values`.
  ParameterTable& only_if(std::string key, std::string other, std::vector<std::string> values, std::string why = "");
  /// needs: `key` may be given only together with `other`.
  ParameterTable& needs(std::string key, std::string other, std::string why = "");

  /// Validates `object` (at JSON path `path`, in file `source`) against the table: unknown keys
  /// (with a did-you-mean), wrong types, out-of-range values and missing required keys throw
  /// InputError naming the path, the expected type/range/unit and the value found.
  /// `dimension` resolves vectors declared with length -1. Keys in `ignored` are passed through.
  ParameterValues validate(const Json& object, const std::string& path, const std::string& source, int dimension = 0,
                           const std::vector<std::string>& ignored = {}) const;

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const std::vector<ParameterRule>& rules() const { return rules_; }
  const ParameterSpec* find(const std::string& name) const;
  /// Names of all parameters, sorted.
  std::vector<std::string> names() const;
  /// A plain-text table (name, type, unit, default, range, doc) and the rules, for `wcmps plugins NAME`.
  std::string describe() const;
  /// The table as JSON, for generated docs.
  Json to_json() const;

 private:
  ParameterTable& add_rule(ParameterRule rule);
  void check_rules(const Json& resolved, const std::string& path, const std::string& source, int dimension) const;

  std::vector<ParameterSpec> specs_;
  std::vector<ParameterRule> rules_;
};

/// Levenshtein distance, for did-you-mean suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);
/// "a, b, c" from a list.
std::string join(const std::vector<std::string>& items, const std::string& sep = ", ");
/// A JSON value as the message shows it: compact, truncated if long.
std::string show_value(const Json& value);

}  // namespace wcmps
