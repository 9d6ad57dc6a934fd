#pragma once
// Plugin manifests: what a plugin shared object provides, written beside it when it is built
// (`wcmps plugins --write-manifest FILE.so`, run by wcmps_add_plugin), so that the loader can
// list every model of a plugin folder without opening the plugins, and opens only those whose
// models a scene names. A manifest is trusted only while it matches its file (size and
// modification time); otherwise the loader opens the plugin to learn what it provides.
#include "wcmps/plugin/registry.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wcmps {

struct PluginManifest {
  struct Model {
    ModelKind kind = ModelKind::rheology;
    std::string name;
    std::string summary;
  };
  std::string plugin;             // the plugin's name, from its descriptor
  std::string version;            // the plugin's version
  std::uint32_t api_version = 0;  // the plugin API version it was built for
  std::string fingerprint;        // its build fingerprint
  std::uintmax_t file_size = 0;   // of the shared object the manifest describes
  std::int64_t file_mtime = 0;    // its modification time (file_clock ticks)
  std::vector<Model> models;
};

/// The manifest's place beside a plugin: libNAME.so -> libNAME.manifest.json.
std::filesystem::path manifest_path(const std::filesystem::path& plugin_file);

/// The manifest of a plugin that has been loaded into `registry`: its descriptor's fields and the
/// models it registered there, with the file's size and time as they are now.
PluginManifest make_manifest(const std::filesystem::path& plugin_file, const PluginInfo& info,
                             const Registry& registry);

/// The manifest as the JSON text written beside the plugin (at manifest_path; the driver writes it).
std::string manifest_text(const std::filesystem::path& plugin_file, const PluginManifest& manifest);

/// The plugin's manifest if one exists beside it, is well formed, and matches the file (its size
/// and time); empty otherwise (the loader then opens the plugin).
std::optional<PluginManifest> read_matching_manifest(const std::filesystem::path& plugin_file);

}  // namespace wcmps
