#pragma once
// A fresh, uniquely named folder under the system's temporary directory for one output test,
// removed with everything in it when the test ends.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace wcmps::testing {

class OutputTestFolder {
 public:
  /// Creates "<tmp>/wcmps_output_<tag>_<pid>_<n>".
  explicit OutputTestFolder(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("wcmps_output_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  /// Removes the folder and its contents (restoring write permission first).
  ~OutputTestFolder() {
    std::error_code ignored;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, std::filesystem::perm_options::add, ignored);
    std::filesystem::remove_all(path_, ignored);
  }
  OutputTestFolder(const OutputTestFolder&) = delete;
  OutputTestFolder& operator=(const OutputTestFolder&) = delete;

  /// The folder.
  const std::filesystem::path& path() const { return path_; }
  /// `name` inside the folder.
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// The names of the entries in the folder (files and folders), sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace wcmps::testing
