// Sec. 3.2: one particle set, phases of their own densities. A heavy layer (rho = 2500) under a
// light one (rho = 1), the 2500:1 ratio of grains to air, in a closed tank: the run stays free of
// faults for 0.3 s, the heavy layer stays where it is and the phases do not interpenetrate.
#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

Json stratified(Real heavy_density, Real light_density) {
  Json s = Json::parse(R"({
    "dimension": 2, "particle_spacing": 0.01,
    "domain": {"min": [0.0, 0.0], "max": [0.2, 0.3]},
    "time": {"t_end": 0.3},
    "phases": [
      {"name": "heavy", "density": 2500.0, "rheology": {"model": "newtonian", "viscosity": 1.0}},
      {"name": "light", "density": 1.0, "rheology": {"model": "newtonian", "viscosity": 0.001}}],
    "bodies": [
      {"phase": "heavy", "shape": "box", "min": [0.0, 0.0], "max": [0.2, 0.1]},
      {"phase": "light", "shape": "box", "min": [0.0, 0.1], "max": [0.2, 0.2]}],
    "boundaries": [{"model": "wall", "shape": "tank", "min": [0.0, 0.0], "max": [0.2, 0.3]}],
    "output": {"fields": ["viscosity"]}})");
  s["phases"][0]["density"] = heavy_density;
  s["phases"][1]["density"] = light_density;
  return s;
}

}  // namespace

TEST_CASE("physics: a 2500 to 1 density ratio runs, the heavy layer stays put and the phases stay apart") {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  Builtins b;
  auto sim = make_simulation<2>(stratified(2500, 1), b, "density_ratio.json");
  const auto start = phase_state<2>(*sim);
  const Real t_end = sim->scene().time.t_end, dl = sim->scene().spacing;
  while (sim->time() < t_end - 1e-12) {
    sim->step(t_end - sim->time());
    const auto fault = sim->check_guards();
    REQUIRE_MESSAGE(!fault.has_value(), (fault ? fault->cause + ": " + fault->detail : ""));
  }
  const auto end = phase_state<2>(*sim);
  Real heavy_top = 0, light_bottom = 1, heavy_shift = 0;
  for (std::size_t k = 0; k < end.id.size(); ++k) {
    const bool heavy = start.x[k][1] < 0.1;  // bodies are laid out heavy below 0.1 m
    if (heavy) {
      heavy_top = std::max(heavy_top, end.x[k][1]);
      heavy_shift = std::max(heavy_shift, (end.x[k] - start.x[k]).norm());
    } else {
      light_bottom = std::min(light_bottom, end.x[k][1]);
    }
  }
  MESSAGE("heavy top " << heavy_top << " m, light bottom " << light_bottom << " m, largest heavy displacement "
                       << heavy_shift / dl << " dl");
  // No heavy particle moves by a spacing or more (the compression under its own weight is
  // n/n0 - 1 = 2.5e-3, a fortieth of a spacing over ten rows; measured 0.49 dl, the acoustic
  // jitter the light layer's agitation drives), and no light particle ends up below the top of
  // the heavy layer.
  CHECK(heavy_shift < dl);
  CHECK(light_bottom > heavy_top);
}
