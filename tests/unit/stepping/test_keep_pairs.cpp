// numerics.keep_pairs through a scene: the correction's pressure gradient over the number
// density's kept pairs (mps/pair_list.hpp) against a walk of its own. The two differ by rounding
// in each step (the unit test of the pair list: 1e-16), so the dam break's flow after 100 steps
// agrees to far better than any figure the validation reads; and a scene with the corrected
// pressure gradient keeps no pairs.
#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

TEST_CASE("keep_pairs: the dam break with and without the kept pairs is the same flow") {
  const ThreadCount one_thread(1);
  Builtins b;
  std::vector<std::vector<Vec<2>>> u, x;
  std::vector<bool> holds_pairs;
  for (const char* keep : {"true", "false"}) {
    auto sim =
        make_simulation<2>(with_overrides(config("dam_break.json"),
                                          {"particle_spacing=0.004", std::string("numerics.keep_pairs=") + keep}),
                           b, "dam_break.json");
    for (int k = 0; k < 100; ++k) sim->step(1.0);
    u.push_back(phase_state<2>(*sim).u);
    x.push_back(phase_state<2>(*sim).x);
    bool pairs = false;
    for (const auto& a : sim->memory_use()) pairs = pairs || a.name == "scratch: pairs kept at r*";
    holds_pairs.push_back(pairs);
  }
  CHECK(holds_pairs[0]);
  CHECK_FALSE(holds_pairs[1]);
  Real du = 0, umax = 0, dx = 0;
  for (std::size_t i = 0; i < u[0].size(); ++i) {
    du = std::max(du, (u[0][i] - u[1][i]).norm());
    dx = std::max(dx, (x[0][i] - x[1][i]).norm());
    umax = std::max(umax, u[1][i].norm());
  }
  MESSAGE("after 100 steps: max |du| / max |u| = " << du / umax << ", max |dx| = " << dx << " m");
  REQUIRE(umax > 0);
  CHECK(du / umax < 1e-9);
  CHECK(dx < 1e-12);
}

TEST_CASE("keep_pairs: the corrected pressure gradient walks, and keeps no pairs") {
  Builtins b;
  auto sim = make_simulation<2>(
      with_overrides(config("dam_break.json"), {"particle_spacing=0.004", "numerics.pressure_gradient=corrected"}), b,
      "dam_break.json");
  sim->step(1.0);
  for (const auto& a : sim->memory_use()) CHECK(a.name != "scratch: pairs kept at r*");
}
