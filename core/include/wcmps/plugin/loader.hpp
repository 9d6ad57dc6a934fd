#pragma once
// The plugin loader: opens shared objects with dlopen(RTLD_NOW | RTLD_LOCAL), checks the API
// version and build fingerprint before calling anything else, and lets the plugin register its
// models into the host's registry. Plugins are never unloaded (their code backs live objects).
#include "wcmps/plugin/registry.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcmps {

class PluginLoader {
 public:
  explicit PluginLoader(Registry& registry) : registry_(registry) {}

  /// Opens one plugin. Throws InputError naming the file on: unreadable file, dlopen failure,
  /// missing entry symbol, API version mismatch, fingerprint mismatch (both values named).
  /// A file already loaded (same canonical path) is not loaded again.
  PluginInfo load_file(const std::filesystem::path& file);
  /// Opens every lib*.so in the folder, in name order.
  std::vector<PluginInfo> load_directory(const std::filesystem::path& folder);
  /// Opens the folders of a search path in order (earlier folders take precedence for a name).
  void load_search_path(const std::vector<std::filesystem::path>& folders);

  /// Lists the models of every lib*.so of the folders that has a manifest matching it, in the
  /// same order and with the same precedence, without opening it (the registry opens it when one
  /// of its models is looked up). A plugin without a manifest is not opened now either: only when
  /// a name is looked up that no manifest lists (then one at a time, in search order, until one
  /// registers it), or by open_unindexed. So its models never shadow those a manifest lists.
  /// What `wcmps run` and `wcmps check` do: a scene opens only the plugins it names.
  void index_search_path(const std::vector<std::filesystem::path>& folders);
  /// Opens every plugin index_search_path found without a manifest (`wcmps plugins` lists all).
  void open_unindexed();

  /// The plugins opened so far, in the order they were opened.
  const std::vector<PluginInfo>& loaded() const { return loaded_; }

 private:
  /// The lib*.so files of a folder in name order; InputError if it cannot be listed.
  static std::vector<std::filesystem::path> plugin_files(const std::filesystem::path& folder);
  /// Opens the next plugin without a manifest, naming it on stderr first; false if none is left.
  bool open_next_unindexed();

  Registry& registry_;
  std::vector<PluginInfo> loaded_;
  std::vector<std::string> unindexed_;  // plugins without a manifest, not yet opened, in search order
};

/// The folder of the running executable (from /proc/self/exe).
std::filesystem::path executable_dir();
/// The built-in plugin folder: <executable dir>/../lib/wcmps/plugins.
std::filesystem::path builtin_plugin_dir();

/// The plugin search path: the scene's plugin_paths (already made absolute), then the folders of
/// WCMPS_PLUGIN_PATH (colon-separated, empty entries ignored), then the built-in folder.
/// Scene folders must exist (InputError naming the entry); missing environment folders are skipped,
/// but an environment entry that exists and is not a folder is an InputError.
std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::filesystem::path>& scene_paths);

}  // namespace wcmps
