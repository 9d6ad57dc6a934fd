// The model registry (see registry.hpp).
#include "wcmps/plugin/registry.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/plugin/fingerprint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace wcmps {

const char* host_build_fingerprint() { return WCMPS_BUILD_FINGERPRINT; }

const char* kind_name(ModelKind kind) {
  switch (kind) {
    case ModelKind::rheology: return "rheology";
    case ModelKind::effective_pressure: return "effective_pressure";
    case ModelKind::boundary: return "boundary";
    case ModelKind::step_hook: return "step_hook";
  }
  return "?";
}

bool Registry::add(ModelEntry entry) {
  entry.plugin = current_plugin_;
  auto key = std::make_pair(entry.kind, entry.name);
  const auto avail = available_.find(key);
  if (entries_.count(key) || (avail != available_.end() && avail->second.plugin.path != current_plugin_.path)) {
    shadowed_.push_back(fmt::format("{}/{} ({})", kind_name(entry.kind), entry.name, current_plugin_.path));
    return false;
  }
  if (avail != available_.end()) available_.erase(avail);  // its plugin is open now
  entries_.emplace(std::move(key), std::move(entry));
  return true;
}

bool Registry::add_available(ModelKind kind, std::string name, std::string summary, PluginInfo plugin) {
  auto key = std::make_pair(kind, std::move(name));
  if (entries_.count(key) || available_.count(key)) {
    shadowed_.push_back(fmt::format("{}/{} ({})", kind_name(kind), key.second, plugin.path));
    return false;
  }
  available_.emplace(std::move(key), Available{std::move(summary), std::move(plugin)});
  return true;
}

const PluginInfo* Registry::available(ModelKind kind, const std::string& name) const {
  auto it = available_.find({kind, name});
  return it == available_.end() ? nullptr : &it->second.plugin;
}

const ModelEntry* Registry::try_find(ModelKind kind, const std::string& name) const {
  auto it = entries_.find({kind, name});
  if (it != entries_.end()) return &it->second;
  const PluginInfo* plugin = available(kind, name);
  if (!plugin) {
    // Known to no manifest: it may be in a plugin without one, each of which registers its
    // models here when opened.
    while (open_next_ && open_next_()) {
      it = entries_.find({kind, name});
      if (it != entries_.end()) return &it->second;
    }
    return nullptr;
  }
  if (!open_) return nullptr;
  const std::string path = plugin->path;
  open_(path);  // registers the plugin's models into this registry
  it = entries_.find({kind, name});
  if (it == entries_.end())
    throw InputError(
        fmt::format("plugin {}: its manifest lists the {} model '{}', but the plugin did not register "
                    "it; rebuild the plugin (its manifest is stale)",
                    path, kind_name(kind), name));
  return &it->second;
}

const ModelEntry& Registry::find(ModelKind kind, const std::string& name, const std::string& where) const {
  if (const ModelEntry* e = try_find(kind, name)) return *e;
  const auto known = names(kind);
  const std::string guess = closest_match(name, known);
  throw InputError(fmt::format("{}unknown {} model '{}'{}; known {} models: {}", where.empty() ? "" : where + ": ",
                               kind_name(kind), name, guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                               kind_name(kind), known.empty() ? "(none loaded)" : join(known)));
}

std::vector<std::string> Registry::names(ModelKind kind) const {
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (key.first == kind) out.push_back(key.second);
  for (const auto& [key, a] : available_)
    if (key.first == kind) out.push_back(key.second);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const ModelEntry*> Registry::all() const {
  std::vector<const ModelEntry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

}  // namespace wcmps
