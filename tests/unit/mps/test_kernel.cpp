// Kernel values, names and validation.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "wcmps/mps/kernel.hpp"

using wcmps::Real;
using namespace wcmps::mps;

TEST_CASE("mps kernel: spiky values (1 - r/re)^3, zero from re on") {
  const Kernel w{KernelType::spiky, 2.0};
  CHECK(w(0.0) == 1.0);
  CHECK(w(1.0) == doctest::Approx(0.125).epsilon(1e-15));
  CHECK(w(0.5) == doctest::Approx(0.421875).epsilon(1e-15));  // (3/4)^3
  CHECK(w(1.9999) > 0.0);
  CHECK(w(2.0) == 0.0);
  CHECK(w(2.5) == 0.0);
  CHECK(w(-1.0) == 1.0);  // a negative distance is read as 0
  CHECK(w(std::numeric_limits<Real>::quiet_NaN()) == 0.0);
  CHECK(w(std::numeric_limits<Real>::infinity()) == 0.0);
}

TEST_CASE("mps kernel: koshizuka values re/r - 1, finite at r -> 0") {
  const Kernel w{KernelType::koshizuka, 2.0};
  CHECK(w(1.0) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(w(0.5) == doctest::Approx(3.0).epsilon(1e-15));
  CHECK(w(2.0) == 0.0);
  CHECK(w(3.0) == 0.0);
  // Below koshizuka_floor * re the kernel is evaluated at the floor: 1/0.01 - 1 = 99.
  const Real cap = 1 / koshizuka_floor - 1;
  CHECK(w(0.0) == doctest::Approx(cap).epsilon(1e-14));
  CHECK(w(1e-12) == doctest::Approx(cap).epsilon(1e-14));
  CHECK(w(koshizuka_floor * 2.0) == doctest::Approx(cap).epsilon(1e-14));
  CHECK(std::isfinite(w(0.0)));
  // Monotone decreasing on (0, re).
  Real prev = w(0.0);
  for (int k = 1; k <= 200; ++k) {
    const Real v = w(2.0 * k / 200.0);
    CHECK(v <= prev);
    prev = v;
  }
}

TEST_CASE("mps kernel: names round-trip and unknown names list the valid ones") {
  CHECK(kernel_type_from_name("spiky") == KernelType::spiky);
  CHECK(kernel_type_from_name("koshizuka") == KernelType::koshizuka);
  CHECK(kernel_name(KernelType::spiky) == "spiky");
  CHECK(kernel_name(KernelType::koshizuka) == "koshizuka");
  for (auto t : {KernelType::spiky, KernelType::koshizuka}) {
    CHECK(kernel_type_from_name(kernel_name(t)) == t);
  }
  try {
    (void)kernel_type_from_name("wendland");
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("wendland") != std::string::npos);
    CHECK(what.find("spiky") != std::string::npos);
    CHECK(what.find("koshizuka") != std::string::npos);
  }
  CHECK_THROWS_AS((void)kernel_type_from_name("Spiky"), std::invalid_argument);
  CHECK_THROWS_AS((void)kernel_type_from_name(""), std::invalid_argument);
}

TEST_CASE("mps kernel: validate rejects a bad radius") {
  CHECK_NOTHROW(validate(Kernel{KernelType::spiky, 0.1}));
  CHECK_THROWS_AS(validate(Kernel{KernelType::spiky, 0.0}), std::invalid_argument);
  CHECK_THROWS_AS(validate(Kernel{KernelType::koshizuka, -1.0}), std::invalid_argument);
  CHECK_THROWS_AS(validate(Kernel{KernelType::spiky, std::numeric_limits<Real>::quiet_NaN()}), std::invalid_argument);
  CHECK_THROWS_AS(validate(Kernel{KernelType::spiky, std::numeric_limits<Real>::infinity()}), std::invalid_argument);
}
