// The run's size from the scene (see run_size.hpp; docs/robustness.md, "Estimate before allocating").
#include "wcmps/simulation/run_size.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/models/boundary_model.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/body_geometry.hpp"
#include "wcmps/simulation/scene_context.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

namespace wcmps {

namespace {

// Memory per particle, measured as the growth of the peak resident size with the particle count on
// shipped scenes (docs/robustness.md): about 340 B for a phase particle or a ghost with explicit
// viscosity, 880 B for a phase particle with implicit viscosity (its solver's vectors); with margins.
constexpr double bytes_per_wall_particle = 512;
constexpr double bytes_per_explicit_particle = 512;
constexpr double bytes_per_implicit_particle = 1536;
// numerics.keep_pairs (mps/pair_list.hpp): 12 B per pair within r_e, about pi (r_e/dl)^2 pairs per
// phase particle in 2-D and 4/3 pi (r_e/dl)^3 in 3-D; twice that, for the buffers' growth.
constexpr double bytes_per_kept_pair = 2 * 12;
constexpr double bytes_per_cell = 32;  // the grid's and the flow grid's cell starts, their copies while sorting
constexpr double base_bytes = double(32 << 20);  // the program and its plugins (7-15 MiB measured), with a margin

// Lattice points x = (k + 1/2) dl with lo <= x <= hi (the generator's lattice).
double lattice_count(double lo, double hi, double dl) {
  if (!(hi >= lo)) return 0;
  return std::max(0.0, std::floor(hi / dl - 0.5) - std::ceil(lo / dl - 0.5) + 1);
}

double box_points(const std::vector<Real>& lo, const std::vector<Real>& hi, const Scene& s) {
  double n = 1;
  for (int a = 0; a < s.dimension; ++a) {
    const auto k = static_cast<std::size_t>(a);
    n *= lattice_count(std::max(lo[k], s.domain_min[k]), std::min(hi[k], s.domain_max[k]), s.spacing);
  }
  return n;
}

// A body's lattice points: its volume over dl^D, and one point per dl^(D-1) of its surface (the
// lattice points on the surface's near side).
double body_points(const BodySpec& b, const Scene& s) {
  const int dim = s.dimension;
  return body_volume(b, dim) / std::pow(s.spacing, dim) + body_surface(b, dim) / std::pow(s.spacing, dim - 1);
}

// Each boundary model's own count of its ghosts (BoundaryModel::ghost_estimate), the models built as
// the set-up builds them, with the periodic axes of those before them (a seam has no ghosts).
template <int D>
double boundary_ghosts(const Scene& s, const Registry& registry, std::vector<std::string>& unestimated) {
  SceneContext<D> ctx = make_scene_context<D>(s);
  const std::string src = s.source.string();
  std::vector<std::unique_ptr<BoundaryModel<D>>> models;
  for (const ModelChoice& choice : s.boundaries) {
    const ModelEntry& e = registry.find(ModelKind::boundary, choice.model);
    models.push_back(with_scene_source(src, [&] { return e.create<ModelKind::boundary, D>(choice.parameters, ctx); }));
    if (const auto axis = models.back()->periodic_axis()) ctx.periodic[static_cast<std::size_t>(*axis)] = true;
  }
  double n = 0;
  for (std::size_t b = 0; b < models.size(); ++b) {
    const auto count = with_scene_source(src, [&] { return models[b]->ghost_estimate(ctx); });
    if (count && std::isfinite(*count) && *count >= 0)
      n += *count;
    else if (count)
      return std::numeric_limits<double>::infinity();  // a box without bound: refused
    else
      unestimated.push_back(fmt::format("boundaries[{}] ({})", b, s.boundaries[b].model));
  }
  return n;
}

std::optional<double> read_number_file(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return std::nullopt;
  try {
    return std::stod(word);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

RunSize estimate_run_size(const Scene& s, const Registry& registry) {
  RunSize r;
  const double dl = s.spacing;
  for (const BodySpec& b : s.bodies)
    r.phase_particles += b.shape == BodyShape::box ? box_points(b.min, b.max, s) : body_points(b, s);
  r.wall_particles = s.dimension == 2 ? boundary_ghosts<2>(s, registry, r.unestimated)
                                      : boundary_ghosts<3>(s, registry, r.unestimated);
  const double re = s.numerics.re_over_spacing * dl;
  r.cells = 1;
  for (int a = 0; a < s.dimension; ++a) {
    const auto k = static_cast<std::size_t>(a);
    const double extent = s.domain_max[k] - s.domain_min[k];
    r.cells *= std::max(1.0, std::floor(extent / re * s.numerics.cells_per_re));
    r.lattice_per_axis = std::max(r.lattice_per_axis, extent / dl);
  }
  // Implicit viscosity when the scene asks for it, or leaves it to `auto` with a granular phase (whose
  // viscosity, up to eta_max, binds the explicit limit); `auto` with fluids alone counts as explicit.
  bool granular = false;
  for (const PhaseSpec& ph : s.phases) granular = granular || ph.kind == PhaseKind::granular;
  const ViscousIntegration vi = s.numerics.viscous_integration;
  const bool implicit = vi == ViscousIntegration::implicit_step || (vi == ViscousIntegration::automatic && granular);
  double per_phase = implicit ? bytes_per_implicit_particle : bytes_per_explicit_particle;
  if (s.numerics.keep_pairs && s.numerics.pressure_gradient == PressureGradient::paper) {
    const double q = s.numerics.re_over_spacing;
    per_phase +=
        bytes_per_kept_pair * (s.dimension == 2 ? std::numbers::pi * q * q : 4.0 / 3.0 * std::numbers::pi * q * q * q);
  }
  r.bytes = base_bytes + r.phase_particles * per_phase + r.wall_particles * bytes_per_wall_particle +
            std::min(r.cells, RunSizeLimits::max_cells) * bytes_per_cell;
  return r;
}

void check_run_size(const RunSize& r, const Scene& s, const std::optional<MemoryLimit>& memory) {
  const std::string src = s.source.string();
  if (r.lattice_per_axis > RunSizeLimits::max_lattice_per_axis)
    throw InputError(fmt::format(
        "{}: particle_spacing {} m: the domain is {:.3g} spacings long on one axis, more than the {:.0f} the lattice "
        "allows; raise particle_spacing or shrink the domain",
        src, s.spacing, r.lattice_per_axis, RunSizeLimits::max_lattice_per_axis));
  if (r.cells > RunSizeLimits::max_cells)
    throw InputError(fmt::format(
        "{}: particle_spacing {} m: the neighbour grid would have {:.3g} cells (cell size r_e / "
        "numerics.cells_per_re = {:.4g} m over the domain), more than the {:.0f} allowed; raise particle_spacing, "
        "lower numerics.cells_per_re or shrink the domain",
        src, s.spacing, r.cells, s.numerics.re_over_spacing * s.spacing / s.numerics.cells_per_re,
        RunSizeLimits::max_cells));
  if (r.particles() > RunSizeLimits::max_particles)
    throw InputError(
        fmt::format("{}: particle_spacing {} m: {:.3g} particles ({:.3g} in the bodies, at most {:.3g} "
                    "in the walls), more than the {:.0f} a run may have; raise particle_spacing",
                    src, s.spacing, r.particles(), r.phase_particles, r.wall_particles, RunSizeLimits::max_particles));
  if (memory && r.bytes > memory->bytes)
    throw InputError(fmt::format(
        "{}: particle_spacing {} m: {:.3g} particles ({:.3g} in the bodies, at most {:.3g} in the walls) need about "
        "{}, more than the {} this process may use ({}); raise particle_spacing, or give --max-memory SIZE if the "
        "estimate is wrong for this scene",
        src, s.spacing, r.particles(), r.phase_particles, r.wall_particles, format_bytes(r.bytes),
        format_bytes(memory->bytes), memory->source));
}

std::optional<MemoryLimit> available_memory() {
  std::optional<MemoryLimit> best;
  auto consider = [&](double bytes, std::string source) {
    if (bytes > 0 && (!best || bytes < best->bytes)) best = MemoryLimit{bytes, std::move(source)};
  };
  {
    std::ifstream in("/proc/meminfo");
    std::string key;
    double kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
      if (key == "MemAvailable:") consider(kib * 1024, "MemAvailable of /proc/meminfo");
  }
  for (const auto& [resource, name] : {std::pair{RLIMIT_AS, "ulimit -v"}, std::pair{RLIMIT_DATA, "ulimit -d"}}) {
    rlimit l{};
    if (::getrlimit(resource, &l) == 0 && l.rlim_cur != RLIM_INFINITY) consider(static_cast<double>(l.rlim_cur), name);
  }
  // cgroup v2: what the process's group may still take.
  std::ifstream cg("/proc/self/cgroup");
  std::string line;
  while (std::getline(cg, line)) {
    if (line.rfind("0::", 0) != 0) continue;
    const std::string dir = "/sys/fs/cgroup" + line.substr(3);
    const auto max = read_number_file(dir + "/memory.max");
    const auto current = read_number_file(dir + "/memory.current");
    if (max) consider(*max - current.value_or(0), "the cgroup's memory.max less memory.current");
  }
  return best;
}

std::optional<double> parse_memory_size(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = text.substr(used);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  if (!unit.empty() && unit.back() == 'i') unit.pop_back();
  double scale = 1;
  if (unit == "K" || unit == "k")
    scale = 1024.0;
  else if (unit == "M" || unit == "m")
    scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "g")
    scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "t")
    scale = 1024.0 * 1024 * 1024 * 1024;
  else if (!unit.empty())
    return std::nullopt;
  if (!std::isfinite(value) || !(value > 0)) return std::nullopt;
  return value * scale;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB"};
  int k = 0;
  while (bytes >= 1024 && k < 5) bytes /= 1024, ++k;
  return fmt::format("{:.3g} {}", bytes, units[k]);
}

}  // namespace wcmps
