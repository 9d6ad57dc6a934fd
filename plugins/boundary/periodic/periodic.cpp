// Periodic boundary along one axis: the domain's extent along the axis is the period; the cell
// grid wraps neighbour search and positions across it (Poiseuille flow is periodic in x).
#include "wcmps/sdk.hpp"

namespace {

using namespace wcmps;

template <int D>
class Periodic final : public BoundaryModel<D> {
 public:
  Periodic(const ParameterValues& p, const SceneContext<D>& scene) {
    const std::string a = p.string("axis");
    axis_ = a == "x" ? 0 : a == "y" ? 1 : 2;
    if (axis_ >= D)
      throw InputError(p.path() + ".axis: axis '" + a + "' does not exist in " + std::to_string(D) + "-D");
    (void)scene;
  }
  std::optional<int> periodic_axis() const override { return axis_; }
  std::optional<double> ghost_estimate(const SceneContext<D>&) const override { return 0.0; }  // it lays none

 private:
  int axis_ = 0;
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.choice("axis", {"x", "y", "z"}, std::nullopt, "the periodic axis; its period is the domain's extent along it");
  registry.add<Periodic>("periodic", "periodic boundary along one axis of the domain", std::move(t));
}

}  // namespace

WCMPS_PLUGIN("periodic", "1.0.0", register_models)
