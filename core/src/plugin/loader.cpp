// The plugin loader (see loader.hpp).
#include "wcmps/plugin/loader.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/plugin/manifest.hpp"
#include "wcmps/plugin/plugin_api.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace wcmps {

namespace fs = std::filesystem;

PluginInfo PluginLoader::load_file(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(fmt::format("plugin {}: not found or not a regular file", file.string()));
  {
    std::ifstream probe(file, std::ios::binary);
    if (!probe) throw InputError(fmt::format("plugin {}: cannot be read: {}", file.string(), std::strerror(errno)));
  }
  const fs::path canonical = fs::canonical(file, ec);
  const std::string path = ec ? file.string() : canonical.string();
  for (const auto& p : loaded_)
    if (p.path == path) return p;

  // RTLD_LOCAL: a plugin's symbols do not leak into other plugins. Never dlclose'd.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError(fmt::format("plugin {}: cannot be loaded: {}", path, dlerror()));
  dlerror();
  void* sym = dlsym(handle, WCMPS_PLUGIN_ENTRY_SYMBOL);
  if (!sym)
    throw InputError(
        fmt::format("plugin {}: is not a wcmps plugin (no '{}' entry point)", path, WCMPS_PLUGIN_ENTRY_SYMBOL));
  auto entry = reinterpret_cast<wcmps_plugin_entry_fn>(sym);
  const wcmps_plugin_descriptor* d = entry();
  if (!d) throw InputError(fmt::format("plugin {}: entry point returned no descriptor", path));
  if (d->api_version != WCMPS_PLUGIN_API_VERSION)
    throw InputError(
        fmt::format("plugin {}: built for plugin API version {}, but this wcmps has API version {}; "
                    "rebuild the plugin against this wcmps",
                    path, d->api_version, WCMPS_PLUGIN_API_VERSION));
  const char* host_fp = host_build_fingerprint();
  if (!d->fingerprint || std::strcmp(d->fingerprint, host_fp) != 0)
    throw InputError(
        fmt::format("plugin {}: build fingerprint '{}' does not match this wcmps's '{}'; "
                    "rebuild the plugin with the same compiler and libraries",
                    path, d->fingerprint ? d->fingerprint : "(none)", host_fp));
  if (!d->name || !d->version || !d->register_models)
    throw InputError(fmt::format("plugin {}: descriptor lacks a name, version or register function", path));

  PluginInfo info{d->name, d->version, path};
  registry_.set_current_plugin(info);
  try {
    d->register_models(registry_);
  } catch (const std::exception& e) {
    registry_.set_current_plugin({});
    throw InputError(fmt::format("plugin {}: registering its models failed: {}", path, e.what()));
  } catch (...) {
    registry_.set_current_plugin({});
    throw InputError(fmt::format("plugin {}: registering its models failed (unknown exception)", path));
  }
  registry_.set_current_plugin({});
  loaded_.push_back(info);
  spdlog::debug("loaded plugin {} {} from {}", info.name, info.version, info.path);
  return info;
}

std::vector<fs::path> PluginLoader::plugin_files(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("lib", 0) == 0 && e.path().extension() == ".so") files.push_back(e.path());
  }
  if (ec) throw InputError(fmt::format("plugin folder {}: cannot be listed: {}", folder.string(), ec.message()));
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<PluginInfo> PluginLoader::load_directory(const fs::path& folder) {
  std::vector<PluginInfo> out;
  for (const auto& f : plugin_files(folder)) out.push_back(load_file(f));
  return out;
}

void PluginLoader::load_search_path(const std::vector<fs::path>& folders) {
  for (const auto& f : folders) load_directory(f);
}

void PluginLoader::index_search_path(const std::vector<fs::path>& folders) {
  registry_.set_opener([this](const std::string& path) { load_file(path); });
  registry_.set_fallback([this] { return open_next_unindexed(); });
  for (const auto& folder : folders)
    for (const auto& file : plugin_files(folder)) {
      std::error_code ec;
      const fs::path canonical = fs::canonical(file, ec);
      const std::string path = ec ? file.string() : canonical.string();
      bool open = false;
      for (const auto& p : loaded_) open = open || p.path == path;
      if (open) continue;  // its models are registered
      const auto manifest = read_matching_manifest(file);
      if (!manifest) {
        // Not opened now: a plugin's constructors run at dlopen, and one that crashes must not
        // take down a scene that never names its models.
        if (std::find(unindexed_.begin(), unindexed_.end(), path) == unindexed_.end()) unindexed_.push_back(path);
        continue;
      }
      const PluginInfo info{manifest->plugin, manifest->version, path};
      for (const auto& m : manifest->models) registry_.add_available(m.kind, m.name, m.summary, info);
    }
}

bool PluginLoader::open_next_unindexed() {
  if (unindexed_.empty()) return false;
  const std::string path = unindexed_.front();
  unindexed_.erase(unindexed_.begin());
  // On stderr, whatever the log level, and before dlopen: if the plugin's own code crashes the
  // process, the last line names the file.
  std::fprintf(stderr, "wcmps: opening plugin %s (no manifest)\n", path.c_str());
  std::fflush(stderr);
  load_file(path);
  return true;
}

void PluginLoader::open_unindexed() {
  while (open_next_unindexed()) {}
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

fs::path builtin_plugin_dir() { return (executable_dir() / ".." / WCMPS_PLUGIN_SUBDIR).lexically_normal(); }

std::vector<fs::path> plugin_search_path(const std::vector<fs::path>& scene_paths) {
  std::vector<fs::path> out;
  for (const auto& p : scene_paths) {
    std::error_code ec;
    if (!fs::is_directory(p, ec))
      throw InputError(fmt::format("plugin_paths: {} is not a folder (or does not exist)", p.string()));
    out.push_back(p);
  }
  if (const char* env = std::getenv("WCMPS_PLUGIN_PATH")) {
    std::string all(env);
    std::size_t start = 0;
    while (start <= all.size()) {
      const std::size_t end = std::min(all.find(':', start), all.size());
      const std::string item = all.substr(start, end - start);
      if (!item.empty()) {
        std::error_code ec;
        const fs::file_status status = fs::status(item, ec);
        if (fs::is_directory(status))
          out.emplace_back(item);
        else if (!ec && fs::exists(status))  // likely the plugin file itself: a mistake, not a stale entry
          throw InputError(fmt::format(
              "WCMPS_PLUGIN_PATH: {} exists and is not a folder; expected folders (of lib*.so plugins) separated "
              "by ':'",
              item));
        else
          spdlog::warn("WCMPS_PLUGIN_PATH: folder {} does not exist; skipped", item);
      }
      start = end + 1;
    }
  }
  out.push_back(builtin_plugin_dir());
  return out;
}

}  // namespace wcmps
