#pragma once
// The scene: everything one simulation needs, read from one JSON file, validated strictly, with
// every default filled in. Dimension-free: vectors are std::vector<Real> of length D.
#include "wcmps/base/options.hpp"
#include "wcmps/geometry/triangle_mesh.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/plugin/parameters.hpp"
#include "wcmps/scene/poiseuille_reference.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wcmps {

class Registry;

/// A model chosen in the scene by name, with its validated parameters.
struct ModelChoice {
  std::string model;
  ParameterValues parameters;
};

struct PhaseSpec {
  std::string name;
  PhaseKind kind = PhaseKind::fluid;
  Real density = 0;             // rho_f, or the bulk rho_b of a granular phase (given or derived) [kg/m^3]
  Real grain_density = 0;       // rho_g (granular; 0 when not given) [kg/m^3]
  Real phi0 = 0;                // initial grain volume fraction (granular; 0 when not given)
  std::string pore_fluid;       // fluid phase in the pores (granular; empty: dry)
  Real pore_fluid_density = 0;  // its density rho_f (0: dry) [kg/m^3]
  std::string colour;           // for plots; empty: default
  ModelChoice rheology;
};

/// A body's initial velocity shaped across one axis. parabolic: u = velocity (1 - ((x_axis - centre) /
/// half_width)^2); reference: u = velocity u_ref(x_axis) / u_ref(centre), the steady closed form of
/// output.profile.reference (measure/herschel_bulkley_poiseuille.hpp), so a run can start at its steady state.
enum class VelocityProfileShape { parabolic, reference };
struct VelocityProfile {
  VelocityProfileShape shape = VelocityProfileShape::parabolic;
  int axis = 1;
  Real centre = 0;                  // [m]
  Real half_width = 1;              // [m]
  PoiseuilleReference reference{};  // shape reference: the flow (its centre and half-width)
};

struct BodySpec {
  std::string phase;
  int phase_index = 0;
  BodyShape shape = BodyShape::box;
  std::vector<Real> min, max;               // box
  std::vector<std::vector<Real>> vertices;  // polygon (2-D), extruded_polygon (in the plane of the other two axes)
  std::vector<Real> centre;                 // sphere: centre; cylinder: centre of the base [m]
  std::vector<Real> axis;                   // cylinder: unit vector from base to top
  Real radius = 0, height = 0;              // sphere, cylinder [m]
  int extrude_axis = 1;                     // extruded_polygon
  Real extrude_from = 0, extrude_to = 0;    // extruded_polygon, along extrude_axis [m]
  std::shared_ptr<const geometry::TriangleMesh> mesh;  // stl: the checked, closed surface in metres
  std::vector<Real> velocity;                          // initial velocity [m/s]
  std::optional<VelocityProfile> velocity_profile;     // unset: uniform
};

struct TimeSpec {
  Real t_end = 0;              // [s]
  Real cfl = 0;                // C_r
  std::optional<Real> dt_max;  // [s]
};

struct EosSpec {
  Real gamma = 7;
  std::optional<Real> sound_speed;  // c0 [m/s]; derived when unset
  bool clamp_negative_pressure = true;
};

struct ImplicitSpec {
  Real tolerance = 1e-8;
  Index max_iterations = 1000;
  Index picard_iterations = 0;
  InitialGuess initial_guess = InitialGuess::extrapolated;
  ImplicitPreconditioner preconditioner = ImplicitPreconditioner::jacobi;
};

struct NumericsSpec {
  mps::KernelType kernel = mps::KernelType::spiky;
  Real re_over_spacing = 0;  // r_e / dl
  Real alpha = 0;            // relaxation factor of Algorithm 1
  ViscousOperator viscous_operator = ViscousOperator::harmonic_mean;
  StrainRateOperator strain_rate = StrainRateOperator::paper;
  ViscousLaplacian viscous_laplacian = ViscousLaplacian::paper;
  PressureGradient pressure_gradient = PressureGradient::paper;
  Index sort_interval = 0;  // steps between reorderings of particles by cell
  int cells_per_re = 1;     // cells of the neighbour grid per r_e along each axis (mps/cell_grid.hpp)
  bool keep_pairs = true;   // the number density's pairs at r* kept for the pressure gradient (mps/pair_list.hpp)
  EosSpec eos;
  ViscousIntegration viscous_integration = ViscousIntegration::automatic;
  ImplicitSpec implicit;
};

/// output.front, the collapse recorder (measure/collapse_recorder.hpp): the front, height, surface
/// profile and deposit of a phase's main body (front.csv, profiles/, deposit.csv). origin, base,
/// l0 and h0 are derived from the initial body when unset (the set-up stage fills them in).
struct FrontSpec {
  std::string phase;
  int axis = 0;
  Real link_over_spacing = 1.5;
  int phase_index = 0;
  std::optional<Real> origin;  // back of the column along axis [m]
  std::optional<Real> base;    // the bed, along the last axis [m]
  std::optional<Real> l0;      // initial column length [m]
  std::optional<Real> h0;      // initial column height [m]
  Real stop_fraction = 0.01;  // the flow has stopped once the phase's kinetic energy stays below this share of its peak
  // 3-D: a vertical plane across the flow, at this coordinate of the horizontal axis across it; each
  // output also writes the profile of the main body's particles in the slice section_width wide around it [m]
  std::optional<Real> section;
  std::optional<Real> section_width;  // unset: one particle spacing
};

/// output.spread (3-D): the axisymmetric spread of a phase around a vertical axis (measure/
/// spread_recorder.hpp): the front's radius at each azimuth, the deposit's height map, the height on
/// the axis and the surface averaged over azimuths.
struct SpreadSpec {
  std::string phase;
  Real link_over_spacing = 1.5;
  int phase_index = 0;
  std::vector<Real> centre;  // the axis (x, y) [m]; empty: the initial main body's centroid
  std::optional<Real> base;  // the bed, along the last axis [m]
  std::optional<Real> r0;    // initial radius [m]
  std::optional<Real> h0;    // initial height [m]
  int azimuths = 36;         // sectors of the front
  std::optional<Real> cell;  // the height map's column width [m]; unset: the particle spacing
  std::vector<Real>
      map_origin;  // a column centre of the height map (x, y) [m]; empty: the initial particle nearest the axis
  Real stop_fraction = 0.01;
};

/// output.profile: the velocity profile of a phase across a channel, written at the end of the run.
struct ProfileOutputSpec {
  std::string phase;
  int along = 0;
  int across = 1;
  std::optional<Real> bin;                       // [m]; unset: the particle spacing
  std::optional<PoiseuilleReference> reference;  // analytic profile to compare with
  int phase_index = 0;
};

/// output.checkpoint: when a run writes a checkpoint (docs/robustness.md, "Checkpoints"); always
/// on a graceful stop (SIGINT, SIGTERM, SIGHUP).
struct CheckpointSpec {
  std::optional<Real> interval;  // simulated time between checkpoints [s]; unset: none by simulated time
  Real wall_interval = 1800;     // wall-clock seconds between checkpoints (0: none by wall time)
  Index keep = 2;                // the last K kept
  bool at_end = false;           // one when the run ends (t_end or --max-steps)
};

struct OutputSpec {
  std::optional<Real> interval;      // [s]; derived: t_end / 100
  std::vector<std::string> fields;   // extra fields to write ("all": every field the models provide)
  std::vector<std::string> formats;  // "vtu", "csv"
  Real progress_interval = 5;        // wall seconds between progress lines
  std::optional<FrontSpec> front;
  std::optional<SpreadSpec> spread;
  std::optional<ProfileOutputSpec> profile;
  CheckpointSpec checkpoint;
};

struct GuardSpec {
  std::optional<Real> max_pressure;    // [Pa]
  Real dt_min = 0;                     // [s]: a time step below this is a time-step collapse
  bool stop_on_wall_crossing = false;  // else particles are pushed back to the wall surface
  // The weakly compressible scheme's own limits (docs/validation.md, "Guards"): the Mach number
  // |u| / c0 and the density error (largest compression n*/n0 - 1) of any phase particle in a
  // step. Above max_* the run stops (exit 3); above warn_* a warning, each time the value has
  // grown by a quarter since the last one.
  Real max_mach = 0.3, warn_mach = 0.1;
  Real max_density_error = 0.1, warn_density_error = 0.03;
};

struct Scene {
  std::filesystem::path source;  // the scene file
  int dimension = 2;
  Real spacing = 0;  // dl [m]
  std::vector<Real> domain_min, domain_max;
  std::vector<Real> gravity;  // [m/s^2]
  TimeSpec time;
  std::vector<PhaseSpec> phases;
  std::vector<BodySpec> bodies;
  std::vector<ModelChoice> boundaries;
  std::optional<ModelChoice> effective_pressure;
  std::vector<ModelChoice> hooks;  // step hooks, run in this order at their points of the step
  NumericsSpec numerics;
  OutputSpec output;
  GuardSpec guards;
  std::vector<std::filesystem::path> plugin_paths;  // absolute
  Json resolved;                                    // the whole scene with every default filled in
};

/// The scene's plugin_paths made absolute (relative to the scene file's folder), before validation.
std::vector<std::filesystem::path> scene_plugin_paths(const Json& scene, const std::filesystem::path& source);

/// Validates the raw scene against the scene tables and the models' tables in the registry.
Scene validate_scene(const Json& raw, const std::filesystem::path& source, const Registry& registry);

/// The tables of the scene's sections (for docs and `wcmps check`).
const ParameterTable& scene_table(const std::string& section);

}  // namespace wcmps
