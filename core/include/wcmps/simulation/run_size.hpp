#pragma once
// What a scene will need, estimated from the scene and its boundary models before anything is
// generated or allocated: particle count, neighbour-grid cells, memory; and the refusal of a scene
// that cannot fit (docs/robustness.md, "Estimate before allocating").
#include "wcmps/scene/scene.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wcmps {

class Registry;

/// The size of a run, from the scene (upper bounds where the exact figure needs the particles).
struct RunSize {
  double phase_particles = 0;            // lattice points of the bodies inside the domain (overlaps counted twice)
  double wall_particles = 0;             // at most: each boundary model's ghost_estimate
  std::vector<std::string> unestimated;  // the boundaries that cannot tell ("boundaries[1] (name)")
  double cells = 0;                      // cells of the neighbour grid (cell size r_e over the domain)
  double lattice_per_axis = 0;           // the largest number of lattice points along one axis of the domain
  double bytes = 0;                      // memory the run will need

  double particles() const { return phase_particles + wall_particles; }
};

/// The limits a scene must keep whatever the machine (docs/robustness.md).
struct RunSizeLimits {
  static constexpr double max_particles = 2147483647.0;      // 2^31 - 1
  static constexpr double max_lattice_per_axis = 1048576.0;  // 2^20: the generator's lattice key
  static constexpr double max_cells = 2147483648.0;          // 2^31: mps::CellGrid::max_cells
};

/// The memory this process may use, and what sets it ("MemAvailable of /proc/meminfo", "ulimit -v",
/// the cgroup's memory.max); nullopt where none can be read.
struct MemoryLimit {
  double bytes = 0;
  std::string source;
};
std::optional<MemoryLimit> available_memory();

/// The run's size, estimated from the validated scene; the boundaries' ghosts as their models
/// reckon them (BoundaryModel::ghost_estimate; the models are built for it, from the registry).
RunSize estimate_run_size(const Scene& scene, const Registry& registry);

/// InputError, naming particle_spacing, the count, the estimate and the limit, when the scene
/// passes a limit of RunSizeLimits or needs more memory than `memory` (nullopt: not checked).
void check_run_size(const RunSize& size, const Scene& scene, const std::optional<MemoryLimit>& memory);

/// A size such as 8G, 512M or 1000000 (bytes; K, M, G, T are powers of 1024); nullopt if malformed.
std::optional<double> parse_memory_size(const std::string& text);

/// Bytes shown for a person: "1.2 GiB".
std::string format_bytes(double bytes);

}  // namespace wcmps
