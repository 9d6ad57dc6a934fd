// The run-time guards (Simulation::check_guards): a NaN in a particle field, a particle outside
// the domain and a pressure beyond guards.max_pressure are each reported with the particle's id.
// The scene is the shipped hydrostatic column (800 water particles), built but barely stepped:
// the guards read the state, so no physics needs to happen first.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A phase particle in the middle of the column (index in the current order, and its id).
Index some_phase_particle(const Simulation<2>& sim, std::size_t skip) {
  std::size_t seen = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (!sim.particles().is_wall(i) && seen++ == skip) return static_cast<Index>(i);
  return -1;
}
}  // namespace

TEST_CASE("physics: guards report NaN - a particle out of the domain and max_pressure with the particle id") {
  const ThreadCount one_thread(1);  // five steps of 800 particles: threads are overhead only
  const Builtins b;
  const Json scene = with_overrides(config("hydrostatic.json"), {"guards.max_pressure=1e4"});
  auto sim = make_simulation<2>(scene, b, "guards.json");
  // The clean state has no fault, before and after a few steps (the column's pressure is
  // ~rho g H = 2 kPa, below the bound of 10 kPa).
  CHECK_FALSE(sim->check_guards().has_value());
  for (int k = 0; k < 5; ++k) sim->step(std::numeric_limits<Real>::infinity());
  REQUIRE_FALSE(sim->check_guards().has_value());

  SUBCASE("NaN in one particle's velocity") {
    const auto i = static_cast<std::size_t>(some_phase_particle(*sim, 300));
    const Index id = sim->particles().id()[i];
    sim->particles().velocity()[i][1] = std::numeric_limits<Real>::quiet_NaN();
    const auto f = sim->check_guards();
    REQUIRE(f.has_value());
    CHECK(contains(f->cause, "NaN"));
    CHECK(f->particle_id == id);
    CHECK(contains(f->detail, "nan"));  // the offending value is shown
  }
  SUBCASE("Inf in one particle's pressure") {
    const auto i = static_cast<std::size_t>(some_phase_particle(*sim, 17));
    const Index id = sim->particles().id()[i];
    sim->particles().pressure()[i] = std::numeric_limits<Real>::infinity();
    const auto f = sim->check_guards();
    REQUIRE(f.has_value());
    CHECK(contains(f->cause, "Inf"));
    CHECK(f->particle_id == id);
  }
  SUBCASE("a particle moved out of the domain") {
    const auto i = static_cast<std::size_t>(some_phase_particle(*sim, 411));
    const Index id = sim->particles().id()[i];
    sim->particles().position()[i][0] = sim->context().domain_max[0] + 0.01;
    const auto f = sim->check_guards();
    REQUIRE(f.has_value());
    CHECK(contains(f->cause, "left the domain"));
    CHECK(f->particle_id == id);
  }
  SUBCASE("below the domain") {
    const auto i = static_cast<std::size_t>(some_phase_particle(*sim, 5));
    const Index id = sim->particles().id()[i];
    sim->particles().position()[i][1] = sim->context().domain_min[1] - 1e-6;
    const auto f = sim->check_guards();
    REQUIRE(f.has_value());
    CHECK(contains(f->cause, "left the domain"));
    CHECK(f->particle_id == id);
  }
  SUBCASE("pressure beyond guards.max_pressure") {
    const auto i = static_cast<std::size_t>(some_phase_particle(*sim, 250));
    const Index id = sim->particles().id()[i];
    sim->particles().pressure()[i] = 2e4;
    const auto f = sim->check_guards();
    REQUIRE(f.has_value());
    CHECK(contains(f->cause, "max_pressure"));
    CHECK(f->particle_id == id);
    // Exactly at the bound is allowed.
    sim->particles().pressure()[i] = 1e4;
    CHECK_FALSE(sim->check_guards().has_value());
  }
}

TEST_CASE("physics: without guards.max_pressure a large pressure is no fault") {
  const Builtins b;
  auto sim = make_simulation<2>(config("hydrostatic.json"), b, "guards.json");
  const auto i = static_cast<std::size_t>(some_phase_particle(*sim, 100));
  sim->particles().pressure()[i] = 1e12;
  CHECK_FALSE(sim->check_guards().has_value());
}
