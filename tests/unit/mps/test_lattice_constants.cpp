// n0 and lambda on the initial lattice: the table of docs/paper_notes.md ("Lattice constants") (2-D) and an independent 3-D sum.
#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "wcmps/mps/lattice_constants.hpp"

using wcmps::Real;
using namespace wcmps::mps;

namespace {

struct Row {
  KernelType type;
  Real re_over_l0;
  Real n0;
  Real lambda_over_l0_sq;
};

/// An independent lattice sum: group the lattice points by squared integer distance s
/// (counting the representations of s as a sum of D squares), then sum over the shells.
template <int D>
LatticeConstants shell_sum(const Kernel& w, Real l0) {
  const int m = static_cast<int>(w.re / l0) + 1;
  std::map<int, int> shells;  // s -> number of lattice points at |k|^2 = s
  for (int a = -m; a <= m; ++a) {
    for (int b = -m; b <= m; ++b) {
      if constexpr (D == 2) {
        ++shells[a * a + b * b];
      } else {
        for (int c = -m; c <= m; ++c) ++shells[a * a + b * b + c * c];
      }
    }
  }
  Real sw = 0;
  Real swr2 = 0;
  for (const auto& [s, count] : shells) {
    if (s == 0) continue;
    const Real r = l0 * std::sqrt(Real(s));
    sw += count * w(r);
    swr2 += count * w(r) * r * r;
  }
  return {sw, swr2 / sw};
}

}  // namespace

TEST_CASE("mps lattice constants: 2-D square lattice matches the table of docs/paper_notes.md, Lattice constants") {
  const Row table[] = {
      {KernelType::spiky, 2.1, 0.7146, 1.1967},      {KernelType::spiky, 3.1, 2.2414, 1.8441},
      {KernelType::spiky, 4.0, 4.1983, 2.7345},      {KernelType::koshizuka, 2.1, 6.5397, 1.3884},
      {KernelType::koshizuka, 3.1, 18.9764, 2.4485},
  };
  for (const Row& row : table) {
    for (const Real l0 : {1.0, 0.0125}) {  // lambda scales with l0^2, n0 does not depend on l0
      CAPTURE(kernel_name(row.type));
      CAPTURE(row.re_over_l0);
      CAPTURE(l0);
      const LatticeConstants c = lattice_constants<2>(Kernel{row.type, row.re_over_l0 * l0}, l0);
      // The table prints 4 decimals: agree to half a unit of the last digit.
      CHECK(std::abs(c.n0 - row.n0) <= 0.5e-4);
      CHECK(std::abs(c.lambda / (l0 * l0) - row.lambda_over_l0_sq) <= 0.5e-4);
    }
  }
}

TEST_CASE("mps lattice constants: 3-D cubic lattice agrees with an independent shell sum") {
  for (const auto type : {KernelType::spiky, KernelType::koshizuka}) {
    for (const Real ratio : {2.1, 3.1, 4.0}) {
      const Real l0 = 0.01;
      const Kernel w{type, ratio * l0};
      const LatticeConstants c = lattice_constants<3>(w, l0);
      const LatticeConstants ref = shell_sum<3>(w, l0);
      CAPTURE(kernel_name(type));
      CAPTURE(ratio);
      CHECK(c.n0 == doctest::Approx(ref.n0).epsilon(1e-12));
      CHECK(c.lambda == doctest::Approx(ref.lambda).epsilon(1e-12));
      // 3-D has more neighbours than 2-D, and lambda lies between l0^2 and re^2.
      const LatticeConstants c2 = lattice_constants<2>(w, l0);
      CHECK(c.n0 > c2.n0);
      CHECK(c.lambda > l0 * l0);
      CHECK(c.lambda < w.re * w.re);
      // The 2-D shell sum reproduces the 2-D values too.
      const LatticeConstants ref2 = shell_sum<2>(w, l0);
      CHECK(c2.n0 == doctest::Approx(ref2.n0).epsilon(1e-12));
      CHECK(c2.lambda == doctest::Approx(ref2.lambda).epsilon(1e-12));
    }
  }
}

TEST_CASE("mps lattice constants: 3-D spiky values are close to the continuous integrals") {
  // For large re/l0 the lattice sum tends to the integral over a ball, with the self point
  // (W(0) = 1) removed: n0 ~ int W dV / l0^3 - 1 = pi (re/l0)^3 / 15 - 1 and
  // lambda ~ int W r^2 dV / (l0^3 n0) = (4 pi re^5 / 280) / (l0^3 n0).
  const Real l0 = 1.0;
  const Real re = 4.0;
  const LatticeConstants c = lattice_constants<3>(Kernel{KernelType::spiky, re}, l0);
  const Real n0_int = std::numbers::pi * re * re * re / 15 - 1;
  const Real lambda_int = 4 * std::numbers::pi * std::pow(re, 5) / 280 / n0_int;
  CHECK(c.n0 == doctest::Approx(n0_int).epsilon(0.03));
  CHECK(c.lambda == doctest::Approx(lambda_int).epsilon(0.03));
}

TEST_CASE("mps lattice constants: bad arguments throw") {
  CHECK_THROWS_AS(lattice_constants<2>(Kernel{KernelType::spiky, 2.1}, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(lattice_constants<2>(Kernel{KernelType::spiky, 2.1}, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(lattice_constants<3>(Kernel{KernelType::spiky, 0.0}, 1.0), std::invalid_argument);
  // re <= l0: no lattice neighbour.
  CHECK_THROWS_AS(lattice_constants<2>(Kernel{KernelType::spiky, 1.0}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(lattice_constants<3>(Kernel{KernelType::koshizuka, 0.5}, 1.0), std::invalid_argument);
}
