#pragma once
// The model registry: every model of every kind, registered by name by the plugins the loader
// opened, each with its parameter table. A run-time selection table in OpenFOAM's sense: a bad
// name fails with the sorted list of the valid ones.
#include "wcmps/models/boundary_model.hpp"
#include "wcmps/models/effective_pressure_model.hpp"
#include "wcmps/models/rheology_model.hpp"
#include "wcmps/plugin/parameters.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace wcmps {

enum class ModelKind { rheology, effective_pressure, boundary };
/// "rheology", "effective_pressure", "boundary".
const char* kind_name(ModelKind kind);

/// The plugin a model came from (recorded in the run's output).
struct PluginInfo {
  std::string name;
  std::string version;
  std::string path;
};

template <int D>
using RheologyFactory = std::function<std::unique_ptr<RheologyModel>(const ParameterValues&, const SceneContext<D>&)>;
template <int D>
using EffectivePressureFactory =
    std::function<std::unique_ptr<EffectivePressureModel<D>>(const ParameterValues&, const SceneContext<D>&)>;
template <int D>
using BoundaryFactory = std::function<std::unique_ptr<BoundaryModel<D>>(const ParameterValues&, const SceneContext<D>&)>;

/// One registered model: its description, parameter table and a factory for each dimension.
struct ModelEntry {
  ModelKind kind;
  std::string name;
  std::string summary;   // one line
  ParameterTable parameters;
  PluginInfo plugin;
  RheologyFactory<2> rheology2;
  RheologyFactory<3> rheology3;
  EffectivePressureFactory<2> effective_pressure2;
  EffectivePressureFactory<3> effective_pressure3;
  BoundaryFactory<2> boundary2;
  BoundaryFactory<3> boundary3;
};

class Registry {
 public:
  /// Registers a model. A name already registered for the same kind is kept (plugins found
  /// earlier in the search order take precedence) and false is returned.
  bool add(ModelEntry entry);

  /// Convenience for plugins: registers model class M for both dimensions. M<D> must be
  /// constructible from (const ParameterValues&, const SceneContext<D>&).
  template <template <int> class M>
  bool add_boundary(std::string name, std::string summary, ParameterTable table);
  template <template <int> class M>
  bool add_effective_pressure(std::string name, std::string summary, ParameterTable table);
  /// M is constructible from (const ParameterValues&) (rheology is dimension-free).
  template <class M>
  bool add_rheology(std::string name, std::string summary, ParameterTable table);

  /// The model of that kind and name; throws InputError with the sorted list of known names.
  const ModelEntry& find(ModelKind kind, const std::string& name, const std::string& where = "") const;
  const ModelEntry* try_find(ModelKind kind, const std::string& name) const;
  /// Names of the models of a kind, sorted.
  std::vector<std::string> names(ModelKind kind) const;
  /// Every model, by kind then name.
  std::vector<const ModelEntry*> all() const;

  /// Set by the loader while a plugin registers, so entries record where they came from.
  void set_current_plugin(PluginInfo info) { current_plugin_ = std::move(info); }
  /// Models rejected because the name was already taken: "kind/name (plugin path)".
  const std::vector<std::string>& shadowed() const { return shadowed_; }

 private:
  std::map<std::pair<ModelKind, std::string>, ModelEntry> entries_;
  PluginInfo current_plugin_;
  std::vector<std::string> shadowed_;
};

template <template <int> class M>
bool Registry::add_boundary(std::string name, std::string summary, ParameterTable table) {
  ModelEntry e{ModelKind::boundary, std::move(name), std::move(summary), std::move(table), {}, {}, {}, {}, {}, {}, {}};
  e.boundary2 = [](const ParameterValues& p, const SceneContext<2>& s) { return std::make_unique<M<2>>(p, s); };
  e.boundary3 = [](const ParameterValues& p, const SceneContext<3>& s) { return std::make_unique<M<3>>(p, s); };
  return add(std::move(e));
}

template <template <int> class M>
bool Registry::add_effective_pressure(std::string name, std::string summary, ParameterTable table) {
  ModelEntry e{ModelKind::effective_pressure, std::move(name), std::move(summary), std::move(table), {}, {}, {}, {}, {}, {}, {}};
  e.effective_pressure2 = [](const ParameterValues& p, const SceneContext<2>& s) { return std::make_unique<M<2>>(p, s); };
  e.effective_pressure3 = [](const ParameterValues& p, const SceneContext<3>& s) { return std::make_unique<M<3>>(p, s); };
  return add(std::move(e));
}

template <class M>
bool Registry::add_rheology(std::string name, std::string summary, ParameterTable table) {
  ModelEntry e{ModelKind::rheology, std::move(name), std::move(summary), std::move(table), {}, {}, {}, {}, {}, {}, {}};
  e.rheology2 = [](const ParameterValues& p, const SceneContext<2>&) { return std::make_unique<M>(p); };
  e.rheology3 = [](const ParameterValues& p, const SceneContext<3>&) { return std::make_unique<M>(p); };
  return add(std::move(e));
}

}  // namespace wcmps
