#pragma once
// What a folder holds, to show that a command changed nothing in it: every entry below it
// (links not followed), each with its kind and, for a file, its size, modification time and
// content. Two manifests compare equal when nothing was created, removed or rewritten.
#include "support/driver_test_support.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>

namespace wcmps::testing {

using FolderManifest = std::map<std::string, std::string>;

/// The manifest of `dir`, keyed by the path relative to it; paths under `skip` (relative) are left out.
inline FolderManifest folder_manifest(const std::filesystem::path& dir, const std::string& skip = "") {
  namespace fs = std::filesystem;
  FolderManifest m;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::none, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), dir, ec);
    const std::string key = rel.string();
    if (!skip.empty() && (key == skip || key.rfind(skip + "/", 0) == 0)) {
      if (it->is_directory(ec) && !it->is_symlink(ec)) it.disable_recursion_pending();
      continue;
    }
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0) continue;
    if (S_ISLNK(st.st_mode)) {
      m[key] = "link -> " + fs::read_symlink(it->path(), ec).string();
    } else if (S_ISDIR(st.st_mode)) {
      m[key] = "folder";
    } else {
      m[key] = "file " + std::to_string(st.st_size) + " bytes, mtime " + std::to_string(st.st_mtim.tv_sec) + "." +
               std::to_string(st.st_mtim.tv_nsec) + ", hash " +
               std::to_string(std::hash<std::string>{}(st.st_size < (64 << 20) ? slurp(it->path()) : std::string()));
    }
  }
  return m;
}

/// The entries in which two manifests differ, one line each ("+ x", "- x", "~ x"), for a message.
inline std::string manifest_difference(const FolderManifest& before, const FolderManifest& after) {
  std::string d;
  for (const auto& [k, v] : before) {
    const auto it = after.find(k);
    if (it == after.end())
      d += "- " + k + "\n";
    else if (it->second != v)
      d += "~ " + k + " (" + v + " -> " + it->second + ")\n";
  }
  for (const auto& [k, v] : after)
    if (!before.contains(k)) d += "+ " + k + "\n";
  return d;
}

}  // namespace wcmps::testing
