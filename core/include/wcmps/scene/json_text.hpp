#pragma once
// Bounded JSON reading. Every JSON text a user hands wcmps (the scene file, a --set value, the
// parameters of `plugins --contract`) is read here, so that no input nests without bound (the JSON
// library's printer recurses), no file is read without bound, and no key given twice in one object
// passes unnoticed (the library keeps the last one silently). Limits: docs/robustness.md.
#include "wcmps/plugin/parameters.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace wcmps {

/// The limits of what wcmps reads as JSON (docs/robustness.md, "Limits of the input").
struct JsonLimits {
  static constexpr std::size_t max_file_bytes = std::size_t{16} << 20;  // a scene file: 16 MiB
  static constexpr int max_depth = 64;                                  // nested arrays and objects
};

/// Parses `text`, named `source` in messages. InputError, with line and column where it applies,
/// on malformed JSON, a NUL byte, nesting deeper than JsonLimits::max_depth, or a key given twice
/// in one object (naming the key's path and both lines).
Json parse_json_text(std::string_view text, const std::string& source);

/// Reads a regular file of at most JsonLimits::max_file_bytes and parses it (parse_json_text).
/// InputError naming the file when it is missing, a folder, not a regular file (a FIFO, a device),
/// too large or unreadable.
Json read_json_file(const std::filesystem::path& path);

/// `text` cut to at most `max_chars` characters for a message ("..." and the count left out).
std::string shorten(std::string_view text, std::size_t max_chars = 80);

}  // namespace wcmps
