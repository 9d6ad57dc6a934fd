#pragma once
// What a model sees of the simulation: the constants of the scene, and per step the particles, the
// cell grid and the time. Models are called once per block of particles, never once per particle.
#include "wcmps/base/options.hpp"
#include "wcmps/base/real.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace wcmps {

template <int D>
class ParticleSet;
namespace mps {
template <int D>
class CellGrid;
struct Kernel;
enum class KernelType;  // mps/kernel.hpp
}  // namespace mps

/// One phase as models see it (Sec. 3.2: each phase has its own density and rheology).
struct PhaseInfo {
  std::string name;
  PhaseKind kind = PhaseKind::fluid;
  Real density = 0;  // rho_f for a fluid phase, bulk rho_b for a granular phase [kg/m^3]
  // Granular phases (Sec. 3.2): rho_b = phi0 rho_g + (1 - phi0) rho_f.
  Real grain_density = 0;       // rho_g [kg/m^3]; 0 when the scene gives only the bulk density
  Real phi0 = 0;                // initial (uniform) grain volume fraction; 0 when not given
  Real pore_fluid_density = 0;  // rho_f of the fluid in the pores [kg/m^3]; 0 for a dry material
  bool granular() const { return kind == PhaseKind::granular; }
};

/// Constants fixed when the scene is built (spacing, kernel, lattice constants, gravity, phases).
template <int D>
struct SceneContext {
  Real spacing = 0;  // particle spacing dl [m]
  Real re = 0;       // kernel radius r_e [m]
  Real n0 = 0;       // lattice number density
  Real lambda = 0;   // Laplacian correction [m^2]
  Vec<D> gravity = Vec<D>::Zero();
  Vec<D> domain_min = Vec<D>::Zero();
  Vec<D> domain_max = Vec<D>::Zero();
  std::vector<PhaseInfo> phases;
  bool clamp_negative_pressure = true;  // numerics.eos.clamp_negative_pressure
  mps::KernelType kernel{};             // numerics.kernel (value 0: spiky, mps/kernel.hpp)
  ViscousOperator viscous_operator = ViscousOperator::harmonic_mean;  // numerics.viscous_operator
  /// Axes made periodic by a boundary model (set before any ghost is generated).
  std::array<bool, D> periodic{};
  /// The scene file's folder: a model's file parameters (a terrain's height map) are relative to it.
  std::filesystem::path scene_folder;
};

/// The state of one time step as a model sees it: the particles (read-only: a model writes only
/// through the field handles it declared, or the spans the core hands it), the neighbour grid,
/// the kernel, the time.
template <int D>
struct StepContext {
  const SceneContext<D>& scene;
  const ParticleSet<D>& particles;
  const mps::CellGrid<D>& grid;
  const mps::Kernel& kernel;
  Real time = 0;
  Real dt = 0;
  /// 1 for the phase (moving) particles, 0 for ghosts; one entry per particle (empty only in
  /// hand-made contexts of tests).
  std::span<const std::uint8_t> is_phase = {};
  /// 1 for each cell of the grid that holds a phase particle, or has one within the grid's
  /// subdivisions() cells of it (periodic axes wrapped), at the grid's last build: one entry per
  /// cell, empty where the core did not compute it. A ghost whose cell has 0 has no phase
  /// neighbour, and its update can skip the walk.
  std::span<const std::uint8_t> cells_near_flow = {};
  /// The grid's cells holding the phase particles alone (the same cells as `grid`, built at the
  /// same positions), for a walk that needs only the flow's particles (a ghost's extrapolation):
  /// it skips the ghosts among the candidates, and gives the phase neighbours in the order `grid`
  /// gives them. Null where the core did not build it.
  const mps::CellGrid<D>* flow_grid = nullptr;
};

}  // namespace wcmps
