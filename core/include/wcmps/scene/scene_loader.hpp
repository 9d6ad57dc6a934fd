#pragma once
// From a scene file to a validated Scene: read the JSON, apply the --set overrides, index the
// plugins of the search path (the scene's plugin_paths first), validate against every table
// (which opens the plugins of the models the scene names, and no other).
#include "wcmps/plugin/loader.hpp"
#include "wcmps/scene/scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcmps {

/// Throws InputError (file, JSON, override, plugin or validation problem) naming what is wrong.
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides, Registry& registry,
                 PluginLoader& loader);

}  // namespace wcmps
