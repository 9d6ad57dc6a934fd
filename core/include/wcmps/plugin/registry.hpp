#pragma once
// The model registry: every model of every kind, registered by name by the plugins the loader
// opened, each with its parameter table. A run-time selection table in OpenFOAM's sense: a bad
// name fails with the sorted list of the valid ones. Every kind is registered and built the same
// way: one `add` for a model class, whose constructor takes (const ParameterValues&,
// const SceneContext<D>&) (a rheology, which is dimension-free, may take the parameters alone),
// and one `create` that builds it for the scene's dimension.
#include "wcmps/models/boundary_model.hpp"
#include "wcmps/models/effective_pressure_model.hpp"
#include "wcmps/models/rheology_model.hpp"
#include "wcmps/models/step_hook.hpp"
#include "wcmps/plugin/parameters.hpp"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace wcmps {

enum class ModelKind { rheology, effective_pressure, boundary, step_hook };
inline constexpr ModelKind all_model_kinds[] = {ModelKind::rheology, ModelKind::effective_pressure, ModelKind::boundary,
                                                ModelKind::step_hook};
/// "rheology", "effective_pressure", "boundary", "step_hook".
const char* kind_name(ModelKind kind);

/// The interface a model of kind K implements in D dimensions.
template <ModelKind K, int D>
struct ModelInterface;
template <int D>
struct ModelInterface<ModelKind::rheology, D> {
  using type = RheologyModel;
};
template <int D>
struct ModelInterface<ModelKind::effective_pressure, D> {
  using type = EffectivePressureModel<D>;
};
template <int D>
struct ModelInterface<ModelKind::boundary, D> {
  using type = BoundaryModel<D>;
};
template <int D>
struct ModelInterface<ModelKind::step_hook, D> {
  using type = StepHook<D>;
};
template <ModelKind K, int D>
using ModelInterfaceOf = typename ModelInterface<K, D>::type;

/// The factory of a model of kind K in D dimensions.
template <ModelKind K, int D>
using ModelFactory =
    std::function<std::unique_ptr<ModelInterfaceOf<K, D>>(const ParameterValues&, const SceneContext<D>&)>;

/// The kind whose interface model class M (instantiated for D = 2) implements.
template <class M>
constexpr ModelKind model_kind_of() {
  if constexpr (std::is_base_of_v<RheologyModel, M>)
    return ModelKind::rheology;
  else if constexpr (std::is_base_of_v<EffectivePressureModel<2>, M>)
    return ModelKind::effective_pressure;
  else if constexpr (std::is_base_of_v<BoundaryModel<2>, M>)
    return ModelKind::boundary;
  else if constexpr (std::is_base_of_v<StepHook<2>, M>)
    return ModelKind::step_hook;
  else
    static_assert(sizeof(M) == 0, "a model class derives from one of the model interfaces");
}

/// The plugin a model came from (recorded in the run's output).
struct PluginInfo {
  std::string name;
  std::string version;
  std::string path;
};

/// One registered model: its description, parameter table and factories.
struct ModelEntry {
  ModelKind kind = ModelKind::rheology;
  std::string name;
  std::string summary;  // one line
  ParameterTable parameters;
  PluginInfo plugin;

  /// The factories of one kind, for both dimensions.
  struct FactoriesBase {
    virtual ~FactoriesBase() = default;
  };
  template <ModelKind K>
  struct Factories final : FactoriesBase {
    ModelFactory<K, 2> make2;
    ModelFactory<K, 3> make3;
  };
  std::shared_ptr<const FactoriesBase> factories;

  /// Builds the model for a scene of dimension D; std::logic_error if the entry is of another kind.
  template <ModelKind K, int D>
  std::unique_ptr<ModelInterfaceOf<K, D>> create(const ParameterValues& p, const SceneContext<D>& scene) const {
    if (kind != K || !factories) throw std::logic_error("model '" + name + "' is not of the kind asked for");
    const auto& f = static_cast<const Factories<K>&>(*factories);  // the kind is checked above
    if constexpr (D == 2)
      return f.make2(p, scene);
    else
      return f.make3(p, scene);
  }
};

/// The registry knows every model of the plugin search path, but opens a plugin only when one of
/// its models is looked up (find, try_find): the loader lists the models of a plugin from its
/// manifest (plugin/manifest.hpp) as available, and the registry asks the loader to open the
/// plugin the first time one of them is needed. So a scene pays only for the plugins it names.
/// A plugin without a manifest is opened only for a name that no manifest lists.
class Registry {
 public:
  /// Registers a model. A name already registered for the same kind, or already available from
  /// another plugin, is kept (plugins found earlier in the search order take precedence) and
  /// false is returned.
  bool add(ModelEntry entry);
  /// Lists a model that a plugin not yet opened provides (from its manifest); the name is taken
  /// by that plugin as if it were registered. False (and recorded as shadowed) if taken already.
  bool add_available(ModelKind kind, std::string name, std::string summary, PluginInfo plugin);
  /// How a plugin that provides an available model is opened (the loader sets it); it must
  /// register the plugin's models here.
  void set_opener(std::function<void(const std::string& plugin_path)> open) { open_ = std::move(open); }
  /// How the plugins no manifest describes are opened, one at a time in search order, while a
  /// looked-up name is neither registered nor available (the loader sets it); it returns false
  /// once none is left. So such a plugin is opened only when a scene needs what it may provide.
  void set_fallback(std::function<bool()> open_next) { open_next_ = std::move(open_next); }

  /// Registers model class template M (M<2>, M<3>), of the kind its interface says.
  template <template <int> class M>
  bool add(std::string name, std::string summary, ParameterTable table);
  /// Registers a dimension-free model class M (a rheology).
  template <class M>
  bool add(std::string name, std::string summary, ParameterTable table);

  /// The model of that kind and name, its plugin opened if it was only available (or, if no
  /// manifest lists it, the plugins without one until one registers it); throws InputError with
  /// the sorted list of known names (or the plugin's failure to open).
  const ModelEntry& find(ModelKind kind, const std::string& name, const std::string& where = "") const;
  const ModelEntry* try_find(ModelKind kind, const std::string& name) const;
  /// Names of the models of a kind, registered or available, sorted (a plugin without a manifest
  /// is not opened for this: its models are named once it is open).
  std::vector<std::string> names(ModelKind kind) const;
  /// Every registered model, by kind then name (available ones are not opened for this).
  std::vector<const ModelEntry*> all() const;
  /// The plugin of a model that is available but not yet opened, or null.
  const PluginInfo* available(ModelKind kind, const std::string& name) const;

  /// Set by the loader while a plugin registers, so entries record where they came from.
  void set_current_plugin(PluginInfo info) { current_plugin_ = std::move(info); }
  /// Models rejected because the name was already taken: "kind/name (plugin path)".
  const std::vector<std::string>& shadowed() const { return shadowed_; }

 private:
  template <ModelKind K, class M2, class M3>
  bool add_entry(std::string name, std::string summary, ParameterTable table);

  struct Available {
    std::string summary;
    PluginInfo plugin;
  };
  std::map<std::pair<ModelKind, std::string>, ModelEntry> entries_;
  std::map<std::pair<ModelKind, std::string>, Available> available_;
  std::function<void(const std::string&)> open_;
  std::function<bool()> open_next_;
  PluginInfo current_plugin_;
  std::vector<std::string> shadowed_;
};

namespace detail {
template <class M, int D>
std::unique_ptr<M> make_model(const ParameterValues& p, const SceneContext<D>& s) {
  if constexpr (std::is_constructible_v<M, const ParameterValues&, const SceneContext<D>&>)
    return std::make_unique<M>(p, s);
  else
    return std::make_unique<M>(p);
}
}  // namespace detail

template <ModelKind K, class M2, class M3>
bool Registry::add_entry(std::string name, std::string summary, ParameterTable table) {
  auto f = std::make_shared<ModelEntry::Factories<K>>();
  f->make2 = [](const ParameterValues& p, const SceneContext<2>& s) -> std::unique_ptr<ModelInterfaceOf<K, 2>> {
    return detail::make_model<M2, 2>(p, s);
  };
  f->make3 = [](const ParameterValues& p, const SceneContext<3>& s) -> std::unique_ptr<ModelInterfaceOf<K, 3>> {
    return detail::make_model<M3, 3>(p, s);
  };
  ModelEntry e;
  e.kind = K;
  e.name = std::move(name);
  e.summary = std::move(summary);
  e.parameters = std::move(table);
  e.factories = std::move(f);
  return add(std::move(e));
}

template <template <int> class M>
bool Registry::add(std::string name, std::string summary, ParameterTable table) {
  return add_entry<model_kind_of<M<2>>(), M<2>, M<3>>(std::move(name), std::move(summary), std::move(table));
}

template <class M>
bool Registry::add(std::string name, std::string summary, ParameterTable table) {
  static_assert(model_kind_of<M>() == ModelKind::rheology,
                "only a rheology is dimension-free; register a class template");
  return add_entry<ModelKind::rheology, M, M>(std::move(name), std::move(summary), std::move(table));
}

}  // namespace wcmps
