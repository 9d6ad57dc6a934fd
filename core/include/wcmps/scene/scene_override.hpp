#pragma once
// `--set PATH=VALUE`: one change to the raw scene before validation, parsed by hand (no regular
// expressions: their matcher recurses once per character) within the limits of docs/robustness.md.
#include "wcmps/plugin/parameters.hpp"

#include <cstddef>
#include <string>

namespace wcmps {

/// The limits of one --set (docs/robustness.md, "Limits of the input").
struct OverrideLimits {
  static constexpr std::size_t max_path_chars = 256;
  static constexpr std::size_t max_value_chars = std::size_t{1} << 16;
};

/// Applies one `--set PATH=VALUE` override (PATH like `time.t_end` or `phases[0].density`; VALUE
/// is JSON, or a bare word taken as a string). InputError on a bad path or value.
void apply_override(Json& scene, const std::string& assignment);

}  // namespace wcmps
