// Plugin manifests (see manifest.hpp).
#include "wcmps/plugin/manifest.hpp"

#include "wcmps/plugin/plugin_api.hpp"

#include <fstream>
#include <sstream>

namespace wcmps {

namespace fs = std::filesystem;

namespace {

constexpr int manifest_format = 1;

std::optional<ModelKind> kind_from_name(const std::string& name) {
  for (ModelKind k : all_model_kinds)
    if (name == kind_name(k)) return k;
  return std::nullopt;
}

// The file's size and modification time, or nothing if it cannot be read.
bool file_stamp(const fs::path& file, std::uintmax_t& size, std::int64_t& mtime) {
  std::error_code ec;
  size = fs::file_size(file, ec);
  if (ec) return false;
  const auto t = fs::last_write_time(file, ec);
  if (ec) return false;
  mtime = static_cast<std::int64_t>(t.time_since_epoch().count());
  return true;
}

}  // namespace

fs::path manifest_path(const fs::path& plugin_file) {
  fs::path p = plugin_file;
  p.replace_extension(".manifest.json");
  return p;
}

PluginManifest make_manifest(const fs::path& plugin_file, const PluginInfo& info, const Registry& registry) {
  PluginManifest m;
  m.plugin = info.name;
  m.version = info.version;
  m.api_version = WCMPS_PLUGIN_API_VERSION;  // the loader refused it otherwise
  m.fingerprint = host_build_fingerprint();
  file_stamp(plugin_file, m.file_size, m.file_mtime);
  for (const ModelEntry* e : registry.all())
    if (e->plugin.path == info.path) m.models.push_back({e->kind, e->name, e->summary});
  return m;
}

std::string manifest_text(const fs::path& plugin_file, const PluginManifest& m) {
  Json j = Json::object();
  j["wcmps_plugin_manifest"] = manifest_format;
  j["plugin"] = m.plugin;
  j["version"] = m.version;
  j["api_version"] = m.api_version;
  j["fingerprint"] = m.fingerprint;
  j["file"] = plugin_file.filename().string();
  j["file_size"] = m.file_size;
  j["file_mtime"] = m.file_mtime;
  j["models"] = Json::array();
  for (const auto& model : m.models)
    j["models"].push_back({{"kind", kind_name(model.kind)}, {"name", model.name}, {"summary", model.summary}});
  return j.dump(2) + "\n";
}

std::optional<PluginManifest> read_matching_manifest(const fs::path& plugin_file) {
  const fs::path path = manifest_path(plugin_file);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const Json j = Json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  try {
    if (!j.is_object() || j.value("wcmps_plugin_manifest", 0) != manifest_format) return std::nullopt;
    PluginManifest m;
    m.plugin = j.at("plugin").get<std::string>();
    m.version = j.at("version").get<std::string>();
    m.api_version = j.at("api_version").get<std::uint32_t>();
    m.fingerprint = j.at("fingerprint").get<std::string>();
    m.file_size = j.at("file_size").get<std::uintmax_t>();
    m.file_mtime = j.at("file_mtime").get<std::int64_t>();
    for (const Json& model : j.at("models")) {
      const auto kind = kind_from_name(model.at("kind").get<std::string>());
      if (!kind) return std::nullopt;
      m.models.push_back({*kind, model.at("name").get<std::string>(), model.value("summary", std::string())});
    }
    // Trusted only for the very file it was made from, and for this wcmps.
    std::uintmax_t size = 0;
    std::int64_t mtime = 0;
    if (!file_stamp(plugin_file, size, mtime) || size != m.file_size || mtime != m.file_mtime) return std::nullopt;
    if (m.api_version != WCMPS_PLUGIN_API_VERSION || m.fingerprint != host_build_fingerprint()) return std::nullopt;
    return m;
  } catch (const Json::exception&) {
    return std::nullopt;
  }
}

}  // namespace wcmps
