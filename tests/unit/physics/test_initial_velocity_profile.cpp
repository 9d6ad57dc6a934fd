// A body's initial velocity_profile (scene.hpp, VelocityProfile): the parabolic shape and the
// reference shape, the steady Herschel-Bulkley Poiseuille flow of output.profile.reference
// (measure/herschel_bulkley_poiseuille.hpp), which lets a run start at the steady state it should keep
// (docs/validation.md section 8, "The viscoplastic Poiseuille family").
#include <doctest/doctest.h>

#include <cmath>

#include "support/physics_support.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/measure/herschel_bulkley_poiseuille.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;
using wcmps::testing::input_error_of;

namespace {

// The paper's channel at 20 particles across with a shear-thinning law (the family's case 14).
Json channel(const char* profile) {
  return with_overrides(
      config("poiseuille_bingham.json"),
      {"particle_spacing=0.05", "domain.max=[0.35,0.6]", "bodies[0].max=[0.35,0.5]", "boundaries[1].max=[0.35,-0.5]",
       "boundaries[2].max=[0.35,0.6]", "output.formats=[]", "output.profile.reference.beta=0.5",
       "bodies[0].velocity=[2.5,0]", std::string("bodies[0].velocity_profile=") + profile});
}

}  // namespace

TEST_CASE("initial velocity: the reference shape is the steady Herschel-Bulkley profile with its peak at velocity") {
  Builtins b;
  const Json raw = channel(R"({"shape": "reference"})");
  const auto sim = make_simulation<2>(raw, b);
  const Scene& scene = sim->scene();
  REQUIRE(scene.bodies[0].velocity_profile.has_value());
  CHECK(scene.bodies[0].velocity_profile->shape == VelocityProfileShape::reference);
  const HerschelBulkleyPoiseuille flow{*scene.output.profile->reference};
  REQUIRE(flow.beta == 0.5);
  const PhaseState<2> s = phase_state(*sim);
  REQUIRE(s.u.size() == 140);  // 7 columns of 20
  Real largest = 0;
  for (std::size_t k = 0; k < s.u.size(); ++k) {
    CHECK(s.u[k][1] == 0.0);
    CHECK(s.u[k][0] == doctest::Approx(2.5 * flow.velocity(s.x[k][1]) / flow.plug_velocity()).epsilon(1e-12));
    largest = std::max(largest, s.u[k][0]);
  }
  // The rows next to the centre line lie inside the plug (y0 = 1 / 6.667 = 0.15): the peak itself.
  CHECK(largest == doctest::Approx(2.5).epsilon(1e-12));
}

TEST_CASE("initial velocity: the parabolic shape is velocity (1 - d^2)") {
  Builtins b;
  const auto sim = make_simulation<2>(channel(R"({"axis": "y", "centre": 0.0, "half_width": 0.5})"), b);
  const PhaseState<2> s = phase_state(*sim);
  REQUIRE(!s.u.empty());
  for (std::size_t k = 0; k < s.u.size(); ++k) {
    const Real d = s.x[k][1] / 0.5;
    CHECK(s.u[k][0] == doctest::Approx(2.5 * (1 - d * d)).epsilon(1e-12));
  }
}

TEST_CASE("initial velocity: the reference shape needs output.profile.reference and takes no geometry of its own") {
  Builtins b;
  Json raw = channel(R"({"shape": "reference"})");
  raw["output"]["profile"].erase("reference");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)make_simulation<2>(raw, b); }),
                       "bodies[0].velocity_profile.shape: \"reference\" needs output.profile.reference");
  WCMPS_CHECK_CONTAINS(
      input_error_of([&] { (void)make_simulation<2>(channel(R"({"shape": "reference", "centre": 0})"), b); }),
      "bodies[0].velocity_profile.centre");
  WCMPS_CHECK_CONTAINS(
      input_error_of([&] { (void)make_simulation<2>(channel(R"({"half_width": 0.5, "centre": 0})"), b); }),
      "bodies[0].velocity_profile.axis");
}
