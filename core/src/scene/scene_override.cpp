// `--set PATH=VALUE` (see scene_override.hpp).
#include "wcmps/scene/scene_override.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/scene/json_text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <string_view>
#include <utility>
#include <vector>

namespace wcmps {

namespace {

bool word_start(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool word_char(char c) { return word_start(c) || (c >= '0' && c <= '9'); }

// A bare word taken as a string: [A-Za-z_][A-Za-z0-9_.-]*
bool bare_word(std::string_view text) {
  if (text.empty() || !word_start(text[0])) return false;
  for (char c : text)
    if (!word_char(c) && c != '.' && c != '-') return false;
  return true;
}

struct PathPart {
  std::string key;
  std::vector<std::size_t> indices;
};

// One element of the path: key, or key[i][j]...; InputError naming it otherwise.
PathPart parse_part(std::string_view part, const std::string& path) {
  auto bad = [&]() -> InputError {
    return InputError(
        fmt::format("--set {}: '{}' is not a valid path element (use key, key[i])", path, shorten(part, 60)));
  };
  std::size_t i = 0;
  if (part.empty() || !word_start(part[0])) throw bad();
  while (i < part.size() && word_char(part[i])) ++i;
  PathPart p{std::string(part.substr(0, i)), {}};
  while (i < part.size()) {
    if (part[i] != '[') throw bad();
    const std::size_t close = part.find(']', i);
    if (close == std::string_view::npos || close == i + 1) throw bad();
    const std::string_view digits = part.substr(i + 1, close - i - 1);
    std::size_t index = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (ec == std::errc::result_out_of_range)
      throw InputError(fmt::format("--set {}: index [{}] of '{}' is too large", path, shorten(digits, 30), p.key));
    if (ec != std::errc() || ptr != digits.data() + digits.size()) throw bad();
    p.indices.push_back(index);
    i = close + 1;
  }
  return p;
}

std::string child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

}  // namespace

void apply_override(Json& scene, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set {}: expected PATH=VALUE, e.g. time.t_end=0.2", shorten(assignment)));
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  if (path.size() > OverrideLimits::max_path_chars)
    throw InputError(fmt::format("--set {}: the path has {} characters, more than the {} allowed", shorten(path, 60),
                                 path.size(), OverrideLimits::max_path_chars));
  if (text.size() > OverrideLimits::max_value_chars)
    throw InputError(fmt::format("--set {}: the value has {} characters, more than the {} allowed", path, text.size(),
                                 OverrideLimits::max_value_chars));
  Json value;
  if (bare_word(text) && text != "true" && text != "false" && text != "null") {
    value = text;
  } else {
    try {
      value = parse_json_text(text, "--set " + path);
    } catch (const InputError& e) {
      const std::string what = e.what(), tag = "malformed JSON: ";
      const auto m = what.find(tag);
      if (m == std::string::npos) throw;  // too deep, a NUL, a key twice: the reader's own message
      throw InputError(fmt::format("--set {}: value '{}' is neither JSON nor a bare word (as JSON: {})", path,
                                   shorten(text), what.substr(m + tag.size())));
    }
  }
  // Walk the path: keys separated by '.', array indices as [i].
  std::vector<PathPart> parts;
  for (std::size_t start = 0; start <= path.size();) {
    const std::size_t end = std::min(path.find('.', start), path.size());
    parts.push_back(parse_part(std::string_view(path).substr(start, end - start), path));
    start = end + 1;
  }
  Json* node = &scene;
  std::string walked;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const auto& [key, indices] = parts[p];
    const bool last = p + 1 == parts.size() && indices.empty();
    if (!node->is_object())
      throw InputError(fmt::format("--set {}: '{}' is not an object", path, walked.empty() ? "(top level)" : walked));
    walked = child(walked, key);
    if (last) {
      (*node)[key] = std::move(value);  // a new key is checked by validation like any other (unknown key, did-you-mean)
      return;
    }
    if (!node->contains(key)) {
      if (!indices.empty()) throw InputError(fmt::format("--set {}: '{}' does not exist in the scene", path, walked));
      (*node)[key] = Json::object();  // an optional section absent from the file
    }
    node = &(*node)[key];
    for (std::size_t k = 0; k < indices.size(); ++k) {
      if (!node->is_array() || indices[k] >= node->size())
        throw InputError(fmt::format("--set {}: '{}' has no element [{}]", path, walked, indices[k]));
      walked = fmt::format("{}[{}]", walked, indices[k]);
      node = &(*node)[indices[k]];
      if (p + 1 == parts.size() && k + 1 == indices.size()) {
        *node = std::move(value);
        return;
      }
    }
  }
}

}  // namespace wcmps
