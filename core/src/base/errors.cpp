// The messages of the error classes (see errors.hpp).
#include "wcmps/base/errors.hpp"

#include <algorithm>
#include <cstdio>

namespace wcmps {

std::string printable(std::string_view message) {
  constexpr std::size_t max_chars = 4000;
  std::string out;
  out.reserve(std::min(message.size(), max_chars));
  for (const char c : message.substr(0, max_chars)) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n' && c != '\t') || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  if (message.size() > max_chars) out += "... (message cut short)";
  return out;
}

}  // namespace wcmps
