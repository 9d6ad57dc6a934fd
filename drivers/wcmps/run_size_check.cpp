// The driver's size check before a scene is built (see cli.hpp; docs/robustness.md, "Estimate
// before allocating").
#include "cli.hpp"

#include <fmt/format.h>

namespace wcmps::cli {

std::optional<MemoryLimit> memory_limit(const Options& o) {
  if (o.max_memory) return MemoryLimit{*o.max_memory, "--max-memory"};
  return available_memory();
}

CheckedRunSize check_run_size(const Options& o, const Scene& scene, const Registry& registry) {
  CheckedRunSize c;
  c.size = estimate_run_size(scene, registry);
  c.limit = memory_limit(o);
  wcmps::check_run_size(c.size, scene, c.limit);
  return c;
}

std::string CheckedRunSize::describe() const {
  return fmt::format(
      "estimated before generating: {:.0f} phase particles, at most {:.0f} wall particles{}, {:.0f} "
      "cells, about {} of memory (limit {}{})",
      size.phase_particles, size.wall_particles,
      size.unestimated.empty() ? ""
                               : fmt::format(" (not counting the ghosts of {}, whose model gives no estimate)",
                                             fmt::join(size.unestimated, ", ")),
      size.cells, format_bytes(size.bytes), limit ? format_bytes(limit->bytes) : "none known",
      limit ? ": " + limit->source : "");
}

}  // namespace wcmps::cli
