#pragma once
// Helpers of the plugin, scene and driver tests: where the built-in and the test plugins are,
// an environment-variable guard, and a check that a call throws InputError (returning its text).
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>

#include "wcmps/base/errors.hpp"

/// CHECK that `part` occurs in the string `text`, printing both when it does not. Each argument
/// is evaluated once, outside the check (it may itself run checks, e.g. input_error_of).
#define WCMPS_CHECK_CONTAINS(text, part)                                                  \
  do {                                                                                    \
    const std::string wcmps_text_ = (text);                                               \
    const std::string wcmps_part_ = (part);                                               \
    CHECK_MESSAGE(wcmps_text_.find(wcmps_part_) != std::string::npos,                     \
                  "expected to find <" << wcmps_part_ << "> in <" << wcmps_text_ << ">"); \
  } while (false)
/// CHECK that `part` does not occur in the string `text`.
#define WCMPS_CHECK_NOT_CONTAINS(text, part)                                                  \
  do {                                                                                        \
    const std::string wcmps_text_ = (text);                                                   \
    const std::string wcmps_part_ = (part);                                                   \
    CHECK_MESSAGE(wcmps_text_.find(wcmps_part_) == std::string::npos,                         \
                  "expected not to find <" << wcmps_part_ << "> in <" << wcmps_text_ << ">"); \
  } while (false)

namespace wcmps::testing {

/// The built-in plugin file of model plugin `name` (newtonian, wall, periodic).
inline std::filesystem::path builtin_plugin(const std::string& name) {
  return std::filesystem::path(WCMPS_PLUGIN_DIR) / ("libwcmps_" + name + ".so");
}
/// The folder of test plugin `stem` (tests/plugins/<stem>.cpp); it holds that plugin only.
inline std::filesystem::path test_plugin_dir(const std::string& stem) {
  return std::filesystem::path(WCMPS_TEST_PLUGIN_DIR) / stem;
}
/// The shared object of test plugin `stem`.
inline std::filesystem::path test_plugin(const std::string& stem) {
  return test_plugin_dir(stem) / ("lib" + stem + ".so");
}
/// The canonical path of a file, as the loader records it.
inline std::string canonical_string(const std::filesystem::path& p) { return std::filesystem::canonical(p).string(); }

/// Sets (or, with nullopt, unsets) an environment variable for the lifetime of the guard.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = std::string(old);
    if (value)
      ::setenv(name_.c_str(), value->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

/// Runs f, which must throw wcmps::InputError; returns its message ("" and a failed check otherwise).
template <class F>
std::string input_error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL_CHECK("expected an InputError, but nothing was thrown");
  return {};
}

/// Writes `text` to `path` (binary), creating the parent folder.
inline void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  REQUIRE(out.good());
}

/// Bytes that are not an ELF shared object (a text line, then every byte value).
inline std::string garbage_bytes() {
  std::string s = "this is not a shared object\n";
  for (int i = 0; i < 256; ++i) s.push_back(static_cast<char>(i));
  return s;
}

}  // namespace wcmps::testing
