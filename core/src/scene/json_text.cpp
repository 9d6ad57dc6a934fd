// Bounded JSON reading (see json_text.hpp; limits in docs/robustness.md).
#include "wcmps/scene/json_text.hpp"

#include "wcmps/base/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <vector>

namespace wcmps {

namespace fs = std::filesystem;

namespace {

struct Place {
  std::size_t line = 1, column = 1;
};

Place place_of(std::string_view text, std::size_t pos) {
  Place p;
  const std::size_t end = std::min(pos, text.size());
  p.line =
      1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n'));
  const auto nl = text.rfind('\n', end == 0 ? 0 : end - 1);
  p.column = end - (nl == std::string_view::npos || nl >= end ? 0 : nl + 1) + 1;
  return p;
}

// One open array or object of the structural scan.
struct Frame {
  bool object = false;
  bool expect_key = true;  // object: the next string is a key
  std::string key;         // object: the key whose value is being read
  std::size_t index = 0;   // array: the element being read
  std::map<std::string, std::size_t> key_lines;
};

std::string frame_path(const std::vector<Frame>& stack, const std::string& last_key) {
  std::string path;
  for (std::size_t k = 0; k + 1 < stack.size(); ++k) {
    const Frame& f = stack[k];
    if (f.object)
      path += (path.empty() ? "" : ".") + f.key;
    else
      path += fmt::format("[{}]", f.index);
  }
  return path + (path.empty() ? "" : ".") + last_key;
}

// The structural checks the JSON library does not make, in one pass over the text: NUL bytes,
// nesting depth, keys given twice. Malformed text is left for the library to locate.
void scan_structure(std::string_view text, const std::string& source) {
  std::vector<Frame> stack;
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\0') {
      const Place p = place_of(text, i);
      throw InputError(fmt::format("{}: a NUL byte at line {}, column {}: not a JSON text", source, p.line, p.column));
    }
    if (c == '\n') ++line;
    if (c == '"') {
      const std::size_t start = i;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
        if (i < text.size() && text[i] == '\0') {
          const Place p = place_of(text, i);
          throw InputError(
              fmt::format("{}: a NUL byte at line {}, column {}: not a JSON text", source, p.line, p.column));
        }
      }
      if (i >= text.size()) return;  // unterminated: the library says where
      if (stack.empty() || !stack.back().object || !stack.back().expect_key) continue;
      Frame& f = stack.back();
      std::string key;
      try {
        key = Json::parse(text.substr(start, i - start + 1)).get<std::string>();  // the key with escapes decoded
      } catch (const Json::exception&) {
        return;  // a bad escape: the library says where
      }
      const auto [it, fresh] = f.key_lines.emplace(key, line);
      if (!fresh)
        throw InputError(fmt::format("{}: key '{}' is given twice, at lines {} and {} (remove one)", source,
                                     shorten(frame_path(stack, key)), it->second, line));
      f.key = std::move(key);
      f.expect_key = false;
    } else if (c == '{' || c == '[') {
      if (static_cast<int>(stack.size()) >= JsonLimits::max_depth) {
        const Place p = place_of(text, i);
        throw InputError(fmt::format("{}: arrays and objects nested deeper than {} levels at line {}, column {}",
                                     source, JsonLimits::max_depth, p.line, p.column));
      }
      Frame f;
      f.object = c == '{';
      stack.push_back(std::move(f));
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    } else if (c == ',' && !stack.empty()) {
      if (stack.back().object)
        stack.back().expect_key = true;
      else
        ++stack.back().index;
    }
  }
}

// Where a number token first occurs outside strings (to locate a number too large for a double).
std::size_t find_number_token(std::string_view text, std::string_view token) {
  auto number_char = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
  };
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      continue;
    }
    if (text.compare(i, token.size(), token) == 0 && (i == 0 || !number_char(text[i - 1])) &&
        (i + token.size() >= text.size() || !number_char(text[i + token.size()])))
      return i;
  }
  return std::string_view::npos;
}

}  // namespace

std::string shorten(std::string_view text, std::size_t max_chars) {
  if (text.size() <= max_chars) return std::string(text);
  const std::size_t keep = max_chars > 3 ? max_chars - 3 : 0;
  return fmt::format("{}... ({} characters in all)", text.substr(0, keep), text.size());
}

Json parse_json_text(std::string_view text, const std::string& source) {
  scan_structure(text, source);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // The library's message already says "at line L, column C"; keep it, prefixed by the source.
    const std::string what = e.what();
    const auto pos = what.find("parse error");
    throw InputError(fmt::format("{}: malformed JSON: {}", source,
                                 shorten(pos == std::string::npos ? what : what.substr(pos), 300)));
  } catch (const Json::out_of_range& e) {
    // A number too large for a double (1e400): locate the token for the message.
    const std::string what = e.what();
    std::string where;
    const auto q1 = what.find('\''), q2 = what.rfind('\'');
    if (q1 != std::string::npos && q2 > q1) {
      const auto pos = find_number_token(text, std::string_view(what).substr(q1 + 1, q2 - q1 - 1));
      if (pos != std::string_view::npos) {
        const Place p = place_of(text, pos);
        where = fmt::format(" at line {}, column {}", p.line, p.column);
      }
    }
    const auto bracket = what.find(']');
    throw InputError(fmt::format("{}: malformed JSON{}: {} (the value does not fit a double)", source, where,
                                 shorten(bracket == std::string::npos ? what : what.substr(bracket + 2), 300)));
  }
}

Json read_json_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(fmt::format("{}: file not found", path.string()));
  if (fs::is_directory(status))
    throw InputError(fmt::format("{}: is a folder; expected a scene file (JSON)", path.string()));
  if (!fs::is_regular_file(status))
    throw InputError(fmt::format(
        "{}: is not a regular file (a FIFO, a device or a socket); expected a scene file (JSON)", path.string()));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > JsonLimits::max_file_bytes)
    throw InputError(fmt::format("{}: {} bytes, more than the {} MiB a scene file may have", path.string(), size,
                                 JsonLimits::max_file_bytes >> 20));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot be read", path.string()));
  // Read in chunks, at most one byte past the limit: the file may have grown since its size was taken.
  std::string text;
  std::vector<char> chunk(std::size_t{1} << 16);
  while (in && text.size() <= JsonLimits::max_file_bytes) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError(fmt::format("{}: cannot be read", path.string()));
  if (text.size() > JsonLimits::max_file_bytes)
    throw InputError(
        fmt::format("{}: more than the {} MiB a scene file may have", path.string(), JsonLimits::max_file_bytes >> 20));
  return parse_json_text(text, path.string());
}

}  // namespace wcmps
