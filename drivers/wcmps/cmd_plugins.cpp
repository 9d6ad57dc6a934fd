// `wcmps plugins [NAME]`: the models of every kind, or one model's parameter table.
#include "cli.hpp"

#include "logging.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/models/rheology_contract.hpp"
#include "wcmps/output/atomic_file.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/manifest.hpp"
#include "wcmps/scene/json_text.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace wcmps::cli {

namespace {

// `wcmps plugins NAME --contract JSON`: builds rheology NAME from the parameters (validated by
// its table, as a scene would) and runs the rheology contract (models/rheology_contract.hpp) on
// it. Exit 0: kept; 3: broken, each violation printed.
int contract(const Registry& registry, const std::string& name, const std::string& text) {
  const ModelEntry& e = registry.find(ModelKind::rheology, name, "plugins --contract");
  const Json parameters = parse_json_text(text, "plugins --contract");
  const ParameterValues values = e.parameters.validate(parameters, "rheology", "--contract", 2);
  const auto model = e.create<ModelKind::rheology, 2>(values, SceneContext<2>{});
  const std::vector<std::string> violations = check_rheology_contract(*model);
  fmt::print("rheology model '{}' from {} with {}:\n", name, e.plugin.path, values.resolved().dump());
  for (const auto& v : violations) fmt::print("  BROKEN: {}\n", v);
  fmt::print("  {}\n", violations.empty() ? "keeps the rheology contract (models/rheology_contract.hpp)"
                                          : fmt::format("{} part(s) of the contract broken", violations.size()));
  return violations.empty() ? exit_ok : exit_numerical;
}

}  // namespace

int plugins_command(const Options& o) {
  setup_console_logging(o.log_level, o.quiet);
  Registry registry;
  PluginLoader loader(registry);
  if (!o.manifest_for.empty()) {
    // Opens the plugin (refused on an API or fingerprint mismatch, like any load) and writes what
    // it registered beside it, so that scenes open it only when they name one of its models.
    const PluginInfo info = loader.load_file(o.manifest_for);
    const PluginManifest m = make_manifest(info.path, info, registry);
    output::write_file_atomically(manifest_path(info.path), manifest_text(info.path, m));
    if (!o.quiet)
      fmt::print("{}: {} models, manifest {}\n", info.path, m.models.size(), manifest_path(info.path).string());
    return 0;
  }
  // Manifests first: a model is looked up as a scene would, so a plugin without a manifest is
  // opened only for a name no manifest lists, or for the full list.
  loader.index_search_path(plugin_search_path({}));
  if (o.contract) return contract(registry, o.plugin_name, *o.contract);
  if (o.plugin_name.empty()) {
    loader.open_unindexed();
    for (ModelKind kind : all_model_kinds) {
      fmt::print("{} models:\n", kind_name(kind));
      for (const auto& name : registry.names(kind)) {
        const ModelEntry& e = registry.find(kind, name);
        fmt::print("  {:<22} {}  [{} {}]\n", name, e.summary, e.plugin.name, e.plugin.version);
      }
    }
    fmt::print("plugins loaded:\n");
    for (const auto& p : loader.loaded()) fmt::print("  {} {}  {}\n", p.name, p.version, p.path);
    return 0;
  }
  bool found = false;
  // The kinds that know the name already first: looking it up in another kind would open the
  // plugins without a manifest, which a name that is known needs no more than a scene does.
  for (const bool known_only : {true, false}) {
    for (ModelKind kind : all_model_kinds) {
      const auto names = registry.names(kind);
      if (known_only && std::find(names.begin(), names.end(), o.plugin_name) == names.end()) continue;
      const ModelEntry* e = registry.try_find(kind, o.plugin_name);
      if (!e) continue;
      found = true;
      fmt::print("{} model '{}': {}\n  from plugin {} {} ({})\n\n{}", kind_name(kind), e->name, e->summary,
                 e->plugin.name, e->plugin.version, e->plugin.path, e->parameters.describe());
    }
    if (found) break;
  }
  if (!found) {
    std::vector<std::string> all;
    for (ModelKind kind : all_model_kinds)
      for (const auto& name : registry.names(kind)) all.push_back(name);
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    const std::string guess = closest_match(o.plugin_name, all);
    throw InputError(fmt::format("no model named '{}'{}; known models: {}", o.plugin_name,
                                 guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess), join(all)));
  }
  return 0;
}

}  // namespace wcmps::cli
