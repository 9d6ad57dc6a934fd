// Kernel names and validation (the kernel values are inline in kernel.hpp: they sit in every
// hot loop).
#include "wcmps/mps/kernel.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace wcmps::mps {

namespace {
constexpr std::string_view spiky_name = "spiky";
constexpr std::string_view koshizuka_name = "koshizuka";
}  // namespace

void validate(const Kernel& kernel) {
  if (kernel.type != KernelType::spiky && kernel.type != KernelType::koshizuka) {
    throw std::invalid_argument(fmt::format("unknown kernel type {}", static_cast<int>(kernel.type)));
  }
  if (!std::isfinite(kernel.re) || !(kernel.re > 0)) {
    throw std::invalid_argument(fmt::format("kernel radius r_e must be finite and > 0, got {}", kernel.re));
  }
}

KernelType kernel_type_from_name(std::string_view name) {
  if (name == spiky_name) return KernelType::spiky;
  if (name == koshizuka_name) return KernelType::koshizuka;
  throw std::invalid_argument(
      fmt::format("unknown kernel '{}'; valid names: {}, {}", name, spiky_name, koshizuka_name));
}

std::string_view kernel_name(KernelType type) noexcept {
  switch (type) {
    case KernelType::spiky: return spiky_name;
    case KernelType::koshizuka: return koshizuka_name;
  }
  return "unknown";
}

}  // namespace wcmps::mps
