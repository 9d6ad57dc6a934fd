// Parameter tables: declaration, validation of a JSON object, description (see parameters.hpp).
#include "wcmps/plugin/parameters.hpp"

#include "wcmps/base/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace wcmps {

bool Range::contains(Real v) const {
  if (std::isnan(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

namespace {
std::string num(Real v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}
}  // namespace

std::string Range::describe() const {
  return fmt::format("{}{}, {}{}", lo_open || std::isinf(lo) ? "(" : "[", num(lo), num(hi),
                     hi_open || std::isinf(hi) ? ")" : "]");
}

namespace {
const char* type_name(ParameterType t) {
  switch (t) {
    case ParameterType::real: return "real";
    case ParameterType::integer: return "integer";
    case ParameterType::boolean: return "boolean";
    case ParameterType::string: return "string";
    case ParameterType::choice: return "choice";
    case ParameterType::vector: return "vector";
    case ParameterType::string_list: return "string list";
    case ParameterType::object: return "object";
    case ParameterType::array: return "array";
  }
  return "?";
}

bool unbounded(const Range& r) { return std::isinf(r.lo) && std::isinf(r.hi); }

std::string unit_suffix(const std::string& unit) { return unit.empty() ? "" : fmt::format(" [{}]", unit); }
}  // namespace

std::string ParameterSpec::expected() const {
  const std::string range_text = unbounded(range) ? "" : " in " + range.describe();
  switch (type) {
    case ParameterType::real: return fmt::format("a real number{}{}", range_text, unit_suffix(unit));
    case ParameterType::integer: return fmt::format("an integer{}", range_text);
    case ParameterType::boolean: return "true or false";
    case ParameterType::string: return "a string";
    case ParameterType::choice: return fmt::format("one of: {}", join(choices));
    case ParameterType::vector: {
      const std::string n = length > 0 ? fmt::format("{} ", length) : length < 0 ? "D " : "";
      return fmt::format("an array of {}real numbers{}{}", n, range_text, unit_suffix(unit));
    }
    case ParameterType::string_list: return "an array of strings";
    case ParameterType::object: return "an object";
    case ParameterType::array: return "an array";
  }
  return "?";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Plausible typo: at most a third of the word's letters differ (and at least one allowed).
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string{};
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += sep;
    out += items[i];
  }
  return out;
}

std::string show_value(const Json& value) {
  std::string s = value.dump();
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

// ---------------------------------------------------------------------------------------------
ParameterTable& ParameterTable::add(ParameterSpec spec) {
  specs_.push_back(std::move(spec));
  return *this;
}

ParameterTable& ParameterTable::real(std::string name, std::string unit, std::optional<Real> def, Range range,
                                     std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::real, std::move(unit), std::nullopt, range, {}, 0, std::move(doc)};
  if (def) s.default_value = Json(*def);
  return add(std::move(s));
}

ParameterTable& ParameterTable::optional_real(std::string name, std::string unit, Range range, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::real, std::move(unit), Json(), range, {}, 0, std::move(doc)};
  return add(std::move(s));
}

ParameterTable& ParameterTable::integer(std::string name, std::optional<Index> def, Range range, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::integer, "-", std::nullopt, range, {}, 0, std::move(doc)};
  if (def) s.default_value = Json(*def);
  return add(std::move(s));
}

ParameterTable& ParameterTable::boolean(std::string name, std::optional<bool> def, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::boolean, "", std::nullopt, {}, {}, 0, std::move(doc)};
  if (def) s.default_value = Json(*def);
  return add(std::move(s));
}

ParameterTable& ParameterTable::string(std::string name, std::optional<std::string> def, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::string, "", std::nullopt, {}, {}, 0, std::move(doc)};
  if (def) s.default_value = Json(*def);
  return add(std::move(s));
}

ParameterTable& ParameterTable::choice(std::string name, std::vector<std::string> choices,
                                       std::optional<std::string> def, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::choice, "", std::nullopt, {}, std::move(choices), 0, std::move(doc)};
  if (def) s.default_value = Json(*def);
  return add(std::move(s));
}

ParameterTable& ParameterTable::optional_string(std::string name, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::string, "", Json(), {}, {}, 0, std::move(doc)};
  return add(std::move(s));
}

ParameterTable& ParameterTable::optional_choice(std::string name, std::vector<std::string> choices, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::choice, "", Json(), {}, std::move(choices), 0, std::move(doc)};
  return add(std::move(s));
}

ParameterTable& ParameterTable::vector(std::string name, std::string unit, int length,
                                       std::optional<std::vector<Real>> def, Range range, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::vector, std::move(unit), std::nullopt, range, {},
                  length,          std::move(doc)};
  if (def) s.default_value = Json(*def);
  return add(std::move(s));
}

ParameterTable& ParameterTable::optional_vector(std::string name, std::string unit, int length, Range range,
                                                std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::vector, std::move(unit), Json(), range, {}, length, std::move(doc)};
  return add(std::move(s));
}

ParameterTable& ParameterTable::string_list(std::string name, std::optional<std::vector<std::string>> def,
                                            std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::string_list, "", std::nullopt, {}, {}, 0, std::move(doc)};
  if (def) s.default_value = Json(*def);
  return add(std::move(s));
}

ParameterTable& ParameterTable::object(std::string name, bool required, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::object, "", std::nullopt, {}, {}, 0, std::move(doc)};
  if (!required) s.default_value = Json::object();
  return add(std::move(s));
}

ParameterTable& ParameterTable::array(std::string name, bool required, std::string doc) {
  ParameterSpec s{std::move(name), ParameterType::array, "", std::nullopt, {}, {}, 0, std::move(doc)};
  if (!required) s.default_value = Json::array();
  return add(std::move(s));
}

const ParameterSpec* ParameterTable::find(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> ParameterTable::names() const {
  std::vector<std::string> out;
  for (const auto& s : specs_) out.push_back(s.name);
  std::sort(out.begin(), out.end());
  return out;
}

namespace {
std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& what) {
  throw InputError(fmt::format("{}: {}: {}", source, path.empty() ? "(top level)" : path, what));
}

// Checks one value against its spec; returns the value to record in the resolved scene.
Json check_value(const ParameterSpec& s, const Json& v, const std::string& path, const std::string& source,
                 int dimension) {
  auto wrong = [&]() { fail(source, path, fmt::format("expected {}, found {}", s.expected(), show_value(v))); };
  auto check_number = [&](const Json& x) -> Real {
    if (!x.is_number()) wrong();
    const Real r = x.get<Real>();
    if (!std::isfinite(r) || !s.range.contains(r)) wrong();
    return r;
  };
  switch (s.type) {
    case ParameterType::real: check_number(v); return v;
    case ParameterType::integer: {
      check_number(v);
      if (v.is_number_unsigned()) {
        if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<Index>::max())) wrong();
        return Json(static_cast<Index>(v.get<std::uint64_t>()));
      }
      if (v.is_number_integer()) return Json(v.get<Index>());
      // Accept 3.0 for 3; nothing fractional and nothing beyond a 64-bit integer.
      const Real r = v.get<Real>();
      if (std::floor(r) != r || r < -9223372036854775808.0 || r >= 9223372036854775808.0) wrong();
      return Json(static_cast<Index>(r));
    }
    case ParameterType::boolean:
      if (!v.is_boolean()) wrong();
      return v;
    case ParameterType::string:
      if (!v.is_string()) wrong();
      return v;
    case ParameterType::choice: {
      if (!v.is_string()) wrong();
      const auto str = v.get<std::string>();
      if (std::find(s.choices.begin(), s.choices.end(), str) == s.choices.end()) {
        const std::string guess = closest_match(str, s.choices);
        fail(source, path,
             fmt::format("expected {}, found {}{}", s.expected(), show_value(v),
                         guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess)));
      }
      return v;
    }
    case ParameterType::vector: {
      if (!v.is_array()) wrong();
      const int want = s.length < 0 ? dimension : s.length;
      if (want > 0 && static_cast<int>(v.size()) != want)
        fail(source, path,
             fmt::format("expected an array of {} real numbers{}, found {} ({} values)", want, unit_suffix(s.unit),
                         show_value(v), v.size()));
      for (const auto& x : v) check_number(x);
      return v;
    }
    case ParameterType::string_list:
      if (!v.is_array()) wrong();
      for (const auto& x : v)
        if (!x.is_string()) wrong();
      return v;
    case ParameterType::object:
      if (!v.is_object()) wrong();
      return v;
    case ParameterType::array:
      if (!v.is_array()) wrong();
      return v;
  }
  return v;
}
}  // namespace

ParameterValues ParameterTable::validate(const Json& object, const std::string& path, const std::string& source,
                                         int dimension, const std::vector<std::string>& ignored) const {
  if (!object.is_object()) fail(source, path, fmt::format("expected an object, found {}", show_value(object)));
  // Unknown keys first: a typo must be reported as a typo, not as a missing required key.
  std::vector<std::string> known = names();
  known.insert(known.end(), ignored.begin(), ignored.end());
  std::sort(known.begin(), known.end());
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    const std::string guess = closest_match(it.key(), known);
    fail(source, child_path(path, it.key()),
         fmt::format("unknown key{}; the keys allowed here are: {}",
                     guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess), join(known)));
  }
  Json resolved = Json::object();
  for (const auto& s : specs_) {
    const std::string p = child_path(path, s.name);
    auto it = object.find(s.name);
    if (it == object.end()) {
      if (s.required()) fail(source, p, fmt::format("missing required key: expected {} ({})", s.expected(), s.doc));
      resolved[s.name] = *s.default_value;
      continue;
    }
    if (it->is_null() && s.default_value && s.default_value->is_null()) {
      resolved[s.name] = nullptr;  // an optional value left unset ("derive it")
      continue;
    }
    resolved[s.name] = check_value(s, *it, p, source, dimension);
  }
  for (const auto& key : ignored) {
    auto it = object.find(key);
    if (it != object.end()) resolved[key] = *it;
  }
  check_rules(resolved, path, source, dimension);
  return ParameterValues(std::move(resolved), path);
}

ParameterTable& ParameterTable::add_rule(ParameterRule rule) {
  for (const auto& k : rule.keys)
    if (!find(k)) throw std::logic_error(fmt::format("parameter rule names '{}', which the table does not declare", k));
  if (!rule.other.empty() && !find(rule.other))
    throw std::logic_error(fmt::format("parameter rule names '{}', which the table does not declare", rule.other));
  rules_.push_back(std::move(rule));
  return *this;
}

ParameterTable& ParameterTable::one_of(std::vector<std::string> keys, bool required, std::string why) {
  ParameterRule r;
  r.kind = ParameterRule::Kind::one_of;
  r.keys = std::move(keys);
  r.required = required;
  r.why = std::move(why);
  return add_rule(std::move(r));
}

ParameterTable& ParameterTable::required_if(std::string key, std::string other, std::vector<std::string> values,
                                            std::string why) {
  return add_rule(
      {ParameterRule::Kind::required_if, {std::move(key)}, std::move(other), std::move(values), false, std::move(why)});
}

ParameterTable& ParameterTable::only_if(std::string key, std::string other, std::vector<std::string> values,
                                        std::string why) {
  return add_rule(
      {ParameterRule::Kind::only_if, {std::move(key)}, std::move(other), std::move(values), false, std::move(why)});
}

ParameterTable& ParameterTable::needs(std::string key, std::string other, std::string why) {
  return add_rule({ParameterRule::Kind::needs, {std::move(key)}, std::move(other), {}, false, std::move(why)});
}

namespace {
// A key counts as given when present, not null and not an empty list.
bool given(const Json& resolved, const std::string& key) {
  auto it = resolved.find(key);
  return it != resolved.end() && !it->is_null() && !(it->is_array() && it->empty());
}
std::string quoted_list(const std::vector<std::string>& values) {
  std::vector<std::string> q;
  for (const auto& v : values) q.push_back("\"" + v + "\"");
  return join(q, " or ");
}
std::string why_suffix(const std::string& why) { return why.empty() ? "" : fmt::format(" ({})", why); }
}  // namespace

std::string ParameterRule::describe() const {
  switch (kind) {
    case Kind::one_of: return fmt::format("{} of {}", required ? "exactly one" : "at most one", join(keys, ", "));
    case Kind::required_if: return fmt::format("{} is required when {} is {}", keys[0], other, quoted_list(values));
    case Kind::only_if: return fmt::format("{} is used only when {} is {}", keys[0], other, quoted_list(values));
    case Kind::needs: return fmt::format("{} needs {}", keys[0], other);
  }
  return "?";
}

void ParameterTable::check_rules(const Json& resolved, const std::string& path, const std::string& source,
                                 int dimension) const {
  auto value_of = [&](const std::string& key) -> std::string {
    const Json& v = resolved.at(key);
    return v.is_string() ? v.get<std::string>() : show_value(v);
  };
  auto matches = [&](const ParameterRule& r) {
    const std::string v = value_of(r.other);
    return std::find(r.values.begin(), r.values.end(), v) != r.values.end();
  };
  for (const auto& r : rules_) {
    const std::string& key = r.keys.front();
    switch (r.kind) {
      case ParameterRule::Kind::one_of: {
        std::vector<std::string> present;
        for (const auto& k : r.keys)
          if (given(resolved, k)) present.push_back(k);
        if (present.size() > 1) {
          std::vector<std::string> found;
          for (const auto& k : present) found.push_back(fmt::format("{} = {}", k, show_value(resolved.at(k))));
          const std::string either = r.keys.size() == 2 ? fmt::format("either {} or {}", r.keys[0], r.keys[1])
                                                        : fmt::format("only one of {}", join(r.keys));
          fail(source, child_path(path, present[1]),
               fmt::format("give {}, not both{} (found {})", either, why_suffix(r.why), join(found)));
        }
        if (present.empty() && r.required)
          fail(source, path, fmt::format("missing required key: give one of {}{}", join(r.keys), why_suffix(r.why)));
        break;
      }
      case ParameterRule::Kind::required_if:
        if (!given(resolved, key) && matches(r)) {
          const ParameterSpec& spec = *find(key);
          std::string expected = spec.expected();
          if (spec.type == ParameterType::vector && spec.length < 0)
            expected = fmt::format("an array of {} real numbers{}", dimension, unit_suffix(spec.unit));
          fail(source, child_path(path, key),
               fmt::format("missing required key for {} \"{}\": expected {}{}", r.other, value_of(r.other), expected,
                           why_suffix(r.why)));
        }
        break;
      case ParameterRule::Kind::only_if:
        if (given(resolved, key) && !matches(r))
          fail(source, child_path(path, key),
               fmt::format("not used by {} \"{}\" (only by {}){}; remove it (found {})", r.other, value_of(r.other),
                           quoted_list(r.values), why_suffix(r.why), show_value(resolved.at(key))));
        break;
      case ParameterRule::Kind::needs:
        if (given(resolved, key) && !given(resolved, r.other))
          fail(source, child_path(path, key), fmt::format("given without {}{}", r.other, why_suffix(r.why)));
        break;
    }
  }
}

std::string ParameterTable::describe() const {
  std::string out = fmt::format("  {:<26} {:<10} {:<10} {:<14} {:<16} {}\n", "parameter", "type", "unit", "default",
                                "range", "description");
  for (const auto& s : specs_) {
    const std::string def = s.default_value ? show_value(*s.default_value) : "(required)";
    std::string range = "-";
    if (s.type == ParameterType::choice)
      range = join(s.choices, "|");
    else if ((s.type == ParameterType::real || s.type == ParameterType::integer || s.type == ParameterType::vector) &&
             !unbounded(s.range))
      range = s.range.describe();
    out += fmt::format("  {:<26} {:<10} {:<10} {:<14} {:<16} {}\n", s.name, type_name(s.type),
                       s.unit.empty() ? "-" : s.unit, def, range, s.doc);
  }
  if (!rules_.empty()) {
    out += "  rules:\n";
    for (const auto& r : rules_) out += fmt::format("    {}{}\n", r.describe(), why_suffix(r.why));
  }
  return out;
}

Json ParameterTable::to_json() const {
  Json out = Json::array();
  for (const auto& s : specs_) {
    Json j = {{"name", s.name}, {"type", type_name(s.type)}, {"unit", s.unit}, {"doc", s.doc}};
    j["default"] = s.default_value ? *s.default_value : Json();
    j["required"] = s.required();
    if (s.type == ParameterType::choice) j["choices"] = s.choices;
    if (!unbounded(s.range)) j["range"] = s.range.describe();
    out.push_back(std::move(j));
  }
  for (const auto& r : rules_) out.push_back({{"rule", r.describe()}, {"why", r.why}});
  return out;
}

// ---------------------------------------------------------------------------------------------
const Json& ParameterValues::at(const std::string& name) const {
  auto it = resolved_.find(name);
  if (it == resolved_.end()) throw std::logic_error(fmt::format("parameter '{}' is not declared at '{}'", name, path_));
  return *it;
}
Real ParameterValues::real(const std::string& name) const { return at(name).get<Real>(); }
std::optional<Real> ParameterValues::optional_real(const std::string& name) const {
  const Json& v = at(name);
  if (v.is_null()) return std::nullopt;
  return v.get<Real>();
}
Index ParameterValues::integer(const std::string& name) const { return at(name).get<Index>(); }
bool ParameterValues::boolean(const std::string& name) const { return at(name).get<bool>(); }
std::string ParameterValues::string(const std::string& name) const { return at(name).get<std::string>(); }
std::vector<Real> ParameterValues::vector(const std::string& name) const { return at(name).get<std::vector<Real>>(); }
std::vector<std::string> ParameterValues::string_list(const std::string& name) const {
  return at(name).get<std::vector<std::string>>();
}
const Json& ParameterValues::json(const std::string& name) const { return at(name); }
bool ParameterValues::has(const std::string& name) const { return resolved_.contains(name); }

}  // namespace wcmps
