// Scene loading (see scene_loader.hpp).
#include "wcmps/scene/scene_loader.hpp"

#include "wcmps/scene/json_text.hpp"
#include "wcmps/scene/scene_override.hpp"

namespace wcmps {

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides, Registry& registry,
                 PluginLoader& loader) {
  Json raw = read_json_file(file);
  for (const auto& o : overrides) apply_override(raw, o);
  // The models of the search path are listed; a plugin is opened when the scene names one of its
  // models (the registry opens it on the first look-up).
  loader.index_search_path(plugin_search_path(scene_plugin_paths(raw, file)));
  return validate_scene(raw, file, registry);
}

}  // namespace wcmps
