#pragma once
// The MPS kernel (weight function) W(r, r_e) of the paper's Sec. 3.1: every MPS operator is a
// W-weighted sum over the neighbours j of a particle i with r_ij < r_e.
#include <string_view>

#include "wcmps/base/real.hpp"

namespace wcmps::mps {

/// The kernels on offer (docs/paper_notes.md, "Kernel"):
/// - spiky: the third-order polynomial spiky kernel of Shakibaeinia & Jin, W = (1 - r/r_e)^3,
///   the paper's choice;
/// - koshizuka: Koshizuka & Oka's W = r_e/r - 1.
/// Both are zero for r >= r_e and continuous at r = r_e.
enum class KernelType { spiky, koshizuka };

/// Koshizuka's kernel diverges as r -> 0. It is evaluated at max(r, koshizuka_floor * r_e), so
/// W(r) <= 1/koshizuka_floor - 1 = 99 for any r >= 0, coincident particles included. The floor is
/// far below any distance a working simulation reaches (r_e >= 2 l0 puts it at <= 0.02 l0 or so);
/// it only keeps the sums finite when particles (nearly) coincide.
inline constexpr Real koshizuka_floor = 0.01;

/// A kernel: its shape and its radius of influence r_e (> 0, same length unit as positions).
struct Kernel {
  KernelType type = KernelType::spiky;
  Real re = 0;

  /// W(r, r_e) for a distance r >= 0 (a negative r is read as 0); zero for r >= r_e and for NaN.
  Real operator()(Real r) const noexcept {
    if (!(r < re)) return 0;  // also catches NaN
    if (r < 0) r = 0;
    switch (type) {
      case KernelType::spiky: {
        const Real s = 1 - r / re;
        return s * s * s;
      }
      case KernelType::koshizuka: {
        const Real floor = koshizuka_floor * re;
        return re / (r > floor ? r : floor) - 1;
      }
    }
    return 0;
  }
};

/// Throws std::invalid_argument unless r_e is finite and > 0 and the type is a known one.
void validate(const Kernel& kernel);

/// "spiky" -> spiky, "koshizuka" -> koshizuka (exact, lower case). Throws std::invalid_argument
/// that lists the valid names for anything else.
KernelType kernel_type_from_name(std::string_view name);

/// The name kernel_type_from_name reads back.
std::string_view kernel_name(KernelType type) noexcept;

}  // namespace wcmps::mps
