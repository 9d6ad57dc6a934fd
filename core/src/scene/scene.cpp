// Scene reading and validation (see scene.hpp). Each section of the scene is declared once as a
// ParameterTable; model sections are validated against the model's own table from the registry.
#include "wcmps/scene/scene.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/geometry/stl_file.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/body_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

namespace wcmps {

namespace fs = std::filesystem;

namespace {

std::map<std::string, ParameterTable> make_tables() {
  std::map<std::string, ParameterTable> t;
  t["scene"]
      .string("description", "", "free text describing the scene")
      .integer("dimension", std::nullopt, Range::closed(2, 3), "number of space dimensions D (2 or 3)")
      .real("particle_spacing", "m", std::nullopt, Range::positive(), "initial particle spacing dl (lattice step)")
      .object("domain", true, "the box particles must stay in: {min, max}")
      .optional_vector("gravity", "m/s^2", -1, Range::any(),
                       "gravity vector g (unset: -9.81 m/s^2 along the last axis)")
      .object("time", true, "end time, CFL number, time-step bounds")
      .array("phases", true, "the materials: name, kind, density, rheology")
      .array("bodies", true, "regions filled with particles of a phase on the lattice")
      .array("boundaries", false, "walls and other boundaries, each {model, ...parameters}")
      .object("effective_pressure", false, "effective-pressure model {model, ...parameters} (granular phases)")
      .array("hooks", false,
             "step hooks, optional physics run at named points of the step, in this order: each {model, "
             "...parameters} (`wcmps plugins` lists the step_hook models)")
      .object("numerics", false, "kernel, r_e, relaxation alpha, EOS, viscous operator")
      .object("output", false, "output interval, fields and formats")
      .object("guards", false, "run-time fault bounds")
      .string_list("plugin_paths", std::vector<std::string>{}, "extra plugin folders, relative to the scene file");
  t["domain"]
      .vector("min", "m", -1, std::nullopt, Range::any(), "lower corner of the domain")
      .vector("max", "m", -1, std::nullopt, Range::any(), "upper corner of the domain");
  t["time"]
      .real("t_end", "s", std::nullopt, Range::positive(), "end time T_final")
      .real("cfl", "-", 0.2, Range::open_closed(0, 1), "CFL number C_r of the time-step limit")
      .optional_real("dt_max", "s", Range::positive(), "upper bound of the time step (unset: none)");
  t["numerics"]
      .choice("kernel", {"spiky", "koshizuka"}, "spiky", "weight function W: spiky (1-r/r_e)^3 or Koshizuka r_e/r-1")
      .real("re_over_spacing", "-", 3.1, Range::closed(1.5, 6.0), "kernel radius r_e as a multiple of dl")
      .real("alpha", "-", 0.5, Range::closed(0, 1), "relaxation factor alpha of the fractional step")
      .choice("viscous_operator", {"target_viscosity", "harmonic_mean", "stress_divergence"}, "harmonic_mean",
              "divergence of the shear stress: I target_viscosity (Eq. SS1), II harmonic_mean (Eq. SS2), "
              "III stress_divergence (Eq. SS3)")
      .choice("strain_rate", {"paper", "corrected"}, "paper",
              "strain-rate operator: paper, Eq. (srt) normalised by n0 (on a sheared lattice, rows sliding past each "
              "other, it reads up to 12 % low at r_e = 2.1 dl); corrected, normalised by the particle's own moment "
              "matrix, exact for a linear velocity field on any complete neighbourhood (free-surface particles, "
              "n_i < 0.9 n0, and a near-singular matrix keep paper)")
      .choice("viscous_laplacian", {"paper", "corrected"}, "paper",
              "pair weighting of operator II: paper, W_ij normalised by lambda n0 (on a sheared lattice it reads "
              "1.3 % low on average at r_e = 2.1 dl); corrected, W_ij (e_ij . A_i e_ij) with each particle's "
              "tensor A_i, exact for a quadratic velocity field on a sheared lattice (free-surface particles, "
              "n_i < 0.9 n0, keep paper); needs viscous_operator harmonic_mean")
      .choice("pressure_gradient", {"paper", "corrected"}, "paper",
              "pressure gradient: paper, Eq. (p_grad) with p_hat (repulsive; on a sheared lattice it pushes the rows "
              "along each other, back and forth with their offset); corrected, normalised by the particle's own "
              "moment matrix, exact for a linear pressure field on any complete neighbourhood (free-surface "
              "particles, n_i < 0.9 n0, keep paper); not repulsive: use it with particle shifting")
      .choice("viscous_integration", {"auto", "explicit", "implicit"}, "auto",
              "viscous part of the predictor: explicit (the paper), implicit (backward Euler, operator II), or auto: "
              "implicit where the viscous time-step limit would bind")
      .object("implicit", false, "settings of the implicit viscous solve")
      .integer("sort_interval", 10, Range::closed(1, 1e9), "steps between reorderings of particles by cell")
      .integer("cells_per_re", 0, Range::closed(0, 4),
               "cells of the neighbour grid per r_e along each axis, 1 to 4, or 0: 2 in 3-D with r_e >= 3 dl, else 1 "
               "(the faster on this project's benchmarks: docs/benchmarks.md, \"Narrower cells\"); narrower cells "
               "scan fewer candidates per neighbour, at more cells to visit; the results differ only in the order "
               "of the neighbour sums")
      .boolean("keep_pairs", true,
               "keep the pairs of the number-density walk at r* (12 bytes each: about 340 B per particle in 2-D, "
               "1.5 kB in 3-D) for the pressure gradient at r*, which then needs no walk of its own (paper "
               "pressure_gradient only); false: walk again, less memory")
      .object("eos", false, "equation of state (Tait)");
  t["implicit"]
      .real("tolerance", "-", 1e-8, Range::open_closed(0, 1e-2), "relative residual at which conjugate gradients stop")
      .integer("max_iterations", 1000, Range::closed(1, 1e7), "iteration limit; not converging is a run-time fault")
      .integer(
          "picard_iterations", 0, Range::closed(0, 100),
          "extra solves with the viscosity re-evaluated from the predicted velocity (0: lagged from the last step)")
      .choice("initial_guess", {"extrapolated", "last_velocity"}, "extrapolated",
              "where conjugate gradients start: extrapolated, u^t + dt a with a = (u* - u^t)/dt of the last step "
              "(fewer iterations where the flow changes smoothly); last_velocity, u^t")
      .choice(
          "preconditioner", {"jacobi", "block_sgs"}, "jacobi",
          "the preconditioner of conjugate gradients: jacobi, the diagonal; block_sgs, symmetric Gauss-Seidel within "
          "fixed blocks of 1024 rows by Eisenstat's trick (half the iterations, each about 1.7 times dearer: 7-17 % "
          "faster on a single solve, no faster over a whole D1 run)");
  t["eos"]
      .real("gamma", "-", 7.0, Range::closed(1, 20), "Tait exponent gamma")
      .optional_real("sound_speed", "m/s", Range::positive(),
                     "numerical sound speed c0 (unset: 10 sqrt(2 g H), H the highest body top above the lowest bottom)")
      .boolean("clamp_negative_pressure", true, "clamp p at 0 where n < n0 (free surface)");
  t["output"]
      .optional_real("interval", "s", Range::positive(), "simulated time between outputs (unset: t_end / 100)")
      .string_list("fields", std::vector<std::string>{"all"},
                   "extra particle fields to write besides id, phase, velocity, pressure, number_density "
                   "(\"all\": every field the active models provide)")
      .string_list("formats", std::vector<std::string>{"vtu"}, "particle output formats: vtu, csv")
      .real("progress_interval_s", "s", 5.0, Range::positive(), "wall-clock seconds between progress lines")
      .object("front", false, "measure the flow front of a phase into front.csv: {phase, axis, link_over_spacing}")
      .object("spread", false,
              "3-D: the axisymmetric spread of a phase around a vertical axis into spread.csv, "
              "spread_azimuths.csv, profiles/radial_NNNNNN.csv and, at the end, spread_deposit.csv and "
              "deposit_height.csv: {phase, centre, base, r0, h0, azimuths, cell, map_origin, link_over_spacing, "
              "stop_fraction}")
      .object("profile", false,
              "the velocity profile of a phase across a channel, at every output into profile_history.csv and at "
              "the end into profile.csv: {phase, along, across, bin, reference}")
      .object("checkpoint", false,
              "when the run writes a checkpoint into checkpoints/ (always on SIGINT, SIGTERM, SIGHUP): {interval, "
              "wall_interval_s, keep, at_end}");
  t["checkpoint"]
      .optional_real("interval", "s", Range::positive(), "simulated time between checkpoints (unset: none by time)")
      .real("wall_interval_s", "s", 1800.0, Range::non_negative(),
            "wall-clock seconds between checkpoints (0: none by wall time)")
      .integer("keep", 2, Range::closed(1, 1000), "the newest checkpoints kept; older ones are removed")
      .boolean("at_end", false, "also write one when the run ends (t_end or --max-steps), to continue it later");
  t["profile"]
      .string("phase", std::nullopt, "the phase whose velocity is binned")
      .choice("along", {"x", "y", "z"}, "x", "the flow direction (the velocity component averaged)")
      .choice("across", {"x", "y", "z"}, "y", "the axis across the channel (the bins)")
      .optional_real("bin", "m", Range::positive(), "bin width (unset: one particle spacing)")
      .object("reference", false,
              "analytic Herschel-Bulkley Poiseuille profile to compare with (docs/paper_notes.md, erratum 5): {force, "
              "eta_0, yield_stress, half_width, centre, beta}; profile_error.csv then holds the RMSE of u/u0 at every "
              "output, profile_summary.json its value at the end and its largest over the last half of the run");
  t["profile_reference"]
      .real("force", "N/m^3", std::nullopt, Range::positive(), "driving force per unit volume f_p")
      .real("eta_0", "Pa s^beta", std::nullopt, Range::positive(),
            "consistency eta_0 of Eq. (H-B) (the plastic viscosity for beta = 1)")
      .real("yield_stress", "Pa", 0.0, Range::non_negative(), "yield stress tau_y (0: Newtonian)")
      .real("beta", "-", 1.0, Range::open_closed(0, 2), "flow index beta of Eq. (H-B) (1: Bingham)")
      .real("half_width", "m", std::nullopt, Range::positive(), "channel half-width h (walls at centre +- h)")
      .real("centre", "m", 0.0, Range::any(), "the centre line, along the across axis");
  t["front"]
      .string("phase", std::nullopt, "the phase whose front is tracked")
      .choice("axis", {"x", "y", "z"}, "x", "direction of the front")
      .real("link_over_spacing", "-", 1.5, Range::closed(1.0, 3.0),
            "particles closer than this many spacings belong to one body (the front is that of the largest body)")
      .optional_real("origin", "m", Range::any(), "the back of the column along axis (unset: from the initial body)")
      .optional_real("base", "m", Range::any(), "the bed along the last axis (unset: from the initial body)")
      .optional_real("l0", "m", Range::positive(), "initial column length l0 (unset: from the initial body)")
      .optional_real("h0", "m", Range::positive(), "initial column height h0 (unset: from the initial body)")
      .real("stop_fraction", "-", 0.01, Range::open_closed(0, 1),
            "the flow has stopped once the phase's kinetic energy stays below this share of its peak (deposit.csv)")
      .optional_real("section", "m", Range::any(),
                     "3-D: a vertical plane along the flow at this coordinate of the horizontal axis across it; each "
                     "output also writes the surface profile of the main body in the slice section_width wide around "
                     "the plane (profiles/section_NNNNNN.csv)")
      .optional_real("section_width", "m", Range::positive(),
                     "the width of the slice around the section's plane (unset: one particle spacing)")
      .needs("section_width", "section", "it is the width of the slice around output.front.section");
  t["spread"]
      .string("phase", std::nullopt, "the phase whose spread is measured")
      .optional_vector("centre", "m", 2, Range::any(),
                       "the vertical axis of the spread, (x, y) (unset: the centroid of the initial main body)")
      .optional_real("base", "m", Range::any(), "the bed along z (unset: the bottom of the initial body)")
      .optional_real("r0", "m", Range::positive(),
                     "initial radius r0 (unset: the initial body's mean front radius, measured as later ones)")
      .optional_real("h0", "m", Range::positive(), "initial height h0 (unset: the initial body's top above the base)")
      .integer("azimuths", 36, Range::closed(4, 3600), "equal sectors around the axis, each with its own front radius")
      .optional_real("cell", "m", Range::positive(), "the height map's column width (unset: the particle spacing)")
      .optional_vector("map_origin", "m", 2, Range::any(),
                       "the centre (x, y) of one column of the height map (unset: the initial particle nearest the "
                       "axis, so that each column holds one column of the lattice)")
      .real("link_over_spacing", "-", 1.5, Range::closed(1.0, 3.0),
            "particles closer than this many spacings belong to one body (the spread is that of the largest body)")
      .real("stop_fraction", "-", 0.01, Range::open_closed(0, 1),
            "the flow has stopped once the phase's kinetic energy stays below this share of its peak "
            "(spread_deposit.csv)");
  t["guards"]
      .optional_real("max_pressure", "Pa", Range::positive(), "stop when |p| exceeds this (unset: no bound)")
      .real("dt_min", "s", 1e-12, Range::positive(), "stop when the time step falls below this (time-step collapse)")
      .choice("wall_crossing", {"push_back", "stop"}, "push_back",
              "a particle that reaches into a wall: push it back to the wall surface (counted in diagnostics) or stop "
              "the run")
      .real("max_mach", "-", 0.3, Range::positive(),
            "stop when a phase particle's speed passes this share of the sound speed c0 (the weakly compressible "
            "scheme holds for Mach << 1)")
      .real("warn_mach", "-", 0.1, Range::positive(), "warn when the Mach number passes this (below max_mach)")
      .real("max_density_error", "-", 0.1, Range::positive(),
            "stop when a phase particle's compression n*/n0 - 1 passes this (the density error of the scheme)")
      .real("warn_density_error", "-", 0.03, Range::positive(),
            "warn when the density error passes this (below max_density_error)");
  t["phase"]
      .string("name", std::nullopt, "phase name (used by bodies and in the output)")
      .choice("kind", {"fluid", "granular"}, "fluid", "fluid or granular phase")
      .optional_real("density", "kg/m^3", Range::positive(),
                     "density rho_f (fluid); for a granular phase the bulk density rho_b, or leave it unset and give "
                     "grain_density and phi0")
      .optional_real("grain_density", "kg/m^3", Range::positive(), "granular: density of the grains rho_g")
      .optional_real("phi0", "-", Range::open_closed(0, 1), "granular: initial (uniform) grain volume fraction phi_0")
      .string("pore_fluid", "",
              "granular: name of the fluid phase that fills the pores (rho_b = phi0 rho_g + (1 - phi0) rho_f); "
              "empty: dry, rho_b = phi0 rho_g")
      .string("colour", "", "colour of the phase in plots (e.g. \"#c8a165\"; empty: the plotting default)")
      .object("rheology", true, "rheology model {model, ...parameters}");
  t["body"]
      .string("phase", std::nullopt, "name of the phase the body is made of")
      .choice("shape", {"box", "polygon", "sphere", "cylinder", "extruded_polygon", "stl"}, std::nullopt,
              "box {min, max}; polygon {vertices} (2-D); sphere {centre, radius} (a disc in 2-D); cylinder {centre, "
              "axis, radius, height} (3-D); extruded_polygon {vertices, extrude_axis, extrude} (3-D); stl {file, "
              "scale, shift}: a closed triangulated surface (3-D) (docs/geometry.md)")
      .optional_vector("min", "m", -1, Range::any(), "box: lower corner")
      .optional_vector("max", "m", -1, Range::any(), "box: upper corner")
      .array("vertices", false,
             "polygon: vertices [[x, y], ...] in order; extruded_polygon: the same in the plane of the two other "
             "axes, in their order (extrude_axis y: [[x, z], ...])")
      .optional_vector("centre", "m", -1, Range::any(), "sphere: the centre; cylinder: the centre of its base")
      .optional_real("radius", "m", Range::positive(), "sphere, cylinder: the radius")
      .optional_real("height", "m", Range::positive(), "cylinder: its length along axis from the base")
      .optional_vector("axis", "-", 3, Range::any(), "cylinder: the direction from its base to its top (unset: up, +z)")
      .optional_choice("extrude_axis", {"x", "y", "z"}, "extruded_polygon: the axis the polygon is extruded along")
      .optional_vector("extrude", "m", 2, Range::any(), "extruded_polygon: [from, to] along extrude_axis")
      .optional_string("file",
                       "stl: the STL file (binary or ASCII; relative to the scene's folder), a closed surface with "
                       "outward normals")
      .optional_real("scale", "-", Range::positive(),
                     "stl: the file's coordinates times this are metres (0.001 for mm; unset: 1)")
      .optional_vector("shift", "m", 3, Range::any(), "stl: added to the scaled coordinates (unset: none)")
      .required_if("centre", "shape", {"sphere", "cylinder"})
      .only_if("centre", "shape", {"sphere", "cylinder"})
      .required_if("radius", "shape", {"sphere", "cylinder"})
      .only_if("radius", "shape", {"sphere", "cylinder"})
      .required_if("height", "shape", {"cylinder"})
      .only_if("height", "shape", {"cylinder"})
      .only_if("axis", "shape", {"cylinder"})
      .required_if("extrude_axis", "shape", {"extruded_polygon"})
      .only_if("extrude_axis", "shape", {"extruded_polygon"})
      .required_if("extrude", "shape", {"extruded_polygon"})
      .only_if("extrude", "shape", {"extruded_polygon"})
      .only_if("min", "shape", {"box"})
      .only_if("max", "shape", {"box"})
      .only_if("vertices", "shape", {"polygon", "extruded_polygon"})
      .required_if("file", "shape", {"stl"})
      .only_if("file", "shape", {"stl"})
      .only_if("scale", "shape", {"stl"})
      .only_if("shift", "shape", {"stl"})
      .optional_vector("velocity", "m/s", -1, Range::any(), "initial velocity (unset: at rest)")
      .object("velocity_profile", false,
              "shape the initial velocity across the body: {shape: parabolic, axis, centre, half_width}, the "
              "velocity at distance d from the centre velocity (1 - (d / half_width)^2); or {shape: reference}, "
              "the steady profile of output.profile.reference with its peak at velocity");
  t["velocity_profile"]
      .choice("shape", {"parabolic", "reference"}, "parabolic",
              "the profile's shape: parabolic (the Newtonian Poiseuille profile) or reference (the steady "
              "Herschel-Bulkley profile of output.profile.reference, across output.profile.across, its centre "
              "and half-width)")
      .optional_choice("axis", {"x", "y", "z"}, "parabolic: the axis across which the velocity varies")
      .optional_real("centre", "m", Range::any(), "parabolic: where the profile peaks, along axis")
      .optional_real("half_width", "m", Range::positive(),
                     "parabolic: distance from the centre where the velocity is 0")
      .required_if("axis", "shape", {"parabolic"})
      .required_if("centre", "shape", {"parabolic"})
      .required_if("half_width", "shape", {"parabolic"})
      .only_if("axis", "shape", {"parabolic"}, "the reference shape lies across output.profile.across")
      .only_if("centre", "shape", {"parabolic"}, "the reference shape has output.profile.reference's centre")
      .only_if("half_width", "shape", {"parabolic"}, "the reference shape has output.profile.reference's half-width");
  return t;
}

const std::map<std::string, ParameterTable>& tables() {
  static const std::map<std::string, ParameterTable> t = make_tables();
  return t;
}

std::string child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string item(const std::string& path, std::size_t i) { return fmt::format("{}[{}]", path, i); }

// A model section {model: NAME, ...parameters}: finds the model and validates its parameters.
ModelChoice read_model(const Json& obj, const std::string& path, const std::string& src, ModelKind kind,
                       const Registry& registry, int dim) {
  if (!obj.is_object())
    throw InputError(
        fmt::format("{}: {}: expected an object {{\"model\": NAME, ...}}, found {}", src, path, show_value(obj)));
  auto it = obj.find("model");
  if (it == obj.end())
    throw InputError(fmt::format("{}: {}: missing required key: expected a string naming a {} model; known: {}", src,
                                 child(path, "model"), kind_name(kind), join(registry.names(kind))));
  if (!it->is_string())
    throw InputError(fmt::format("{}: {}: expected a string naming a {} model, found {}", src, child(path, "model"),
                                 kind_name(kind), show_value(*it)));
  const std::string name = it->get<std::string>();
  const ModelEntry& entry = registry.find(kind, name, fmt::format("{}: {}", src, child(path, "model")));
  ParameterValues values = entry.parameters.validate(obj, path, src, dim, {"model"});
  Json resolved = Json::object();
  resolved["model"] = name;
  for (auto& [k, v] : values.resolved().items())
    if (k != "model") resolved[k] = v;
  return ModelChoice{name, ParameterValues(std::move(resolved), path)};
}

// The option whose scene name is `name` (the table has already checked it is one of them).
template <class E>
E option_of(const std::string& name, std::initializer_list<E> options) {
  for (E e : options)
    if (option_name(e) == name) return e;
  throw std::logic_error("option '" + name + "' passed validation but names no option");
}

// Keys that became step hooks: refused with where they went.
void refuse_moved_keys(const Json& numerics, const std::string& src) {
  if (!numerics.is_object()) return;
  if (numerics.contains("artificial_viscosity"))
    throw InputError(
        fmt::format("{}: numerics.artificial_viscosity: the artificial viscosity is a step hook now; "
                    "remove this key and add {{\"model\": \"artificial_viscosity\", \"alpha\": {}}} "
                    "to the scene's \"hooks\"",
                    src, show_value(numerics["artificial_viscosity"])));
  if (numerics.contains("collision_distance"))
    throw InputError(
        fmt::format("{}: numerics.collision_distance: the DPC collision term is a step hook now; remove "
                    "this key and add {{\"model\": \"particle_collision\", \"distance\": {}}} to the "
                    "scene's \"hooks\"",
                    src, show_value(numerics["collision_distance"])));
}

std::vector<Real> vec_or(const ParameterValues& v, const std::string& key, std::vector<Real> fallback) {
  return v.json(key).is_null() ? fallback : v.vector(key);
}

// Rule: a phase has a non-empty name, the name bodies[i].phase (and pore_fluid, output.profile.phase,
// output.front.phase) give it by. The second key named is the first body that names the phase "".
void check_phase_name(const std::string& name, const std::string& path, const Json& bodies, const std::string& src) {
  if (!name.empty()) return;
  std::string user = "bodies[i].phase";
  for (std::size_t k = 0; bodies.is_array() && k < bodies.size(); ++k)
    if (bodies[k].is_object() && bodies[k].contains("phase") && bodies[k]["phase"] == "") {
      user = fmt::format("bodies[{}].phase", k);
      break;
    }
  throw InputError(
      fmt::format("{}: {}.name: expected a non-empty phase name, found \"\"; {} (and pore_fluid, output.profile.phase, "
                  "output.front.phase) name a phase by it: give the phase a name, e.g. \"water\", and {} the same",
                  src, path, user, user));
}

// Where the closed segments [a, b] and [c, d] of the plane meet: a crossing (each passes through the
// other's interior), or a touching (an end on the other, or a collinear overlap); found by the
// signs of the orientations.
struct SegmentContact {
  std::array<Real, 2> at{};
  bool crossing = false;
  int end = -1;  // a touching: the end (0 a, 1 b, 2 c, 3 d) that lies on the other segment
};
std::optional<SegmentContact> segments_meet(const std::vector<Real>& a, const std::vector<Real>& b,
                                            const std::vector<Real>& c, const std::vector<Real>& d) {
  for (std::size_t k = 0; k < 2; ++k)  // bounding boxes apart: no common point
    if (std::max(a[k], b[k]) < std::min(c[k], d[k]) || std::max(c[k], d[k]) < std::min(a[k], b[k])) return {};
  auto orient = [](const std::vector<Real>& p, const std::vector<Real>& q, const std::vector<Real>& r) {
    const Real o = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    return o > 0 ? 1 : o < 0 ? -1 : 0;
  };
  // r on the segment [p, q], given that the three are collinear.
  auto on = [](const std::vector<Real>& p, const std::vector<Real>& q, const std::vector<Real>& r) {
    return std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) && std::min(p[1], q[1]) <= r[1] &&
           r[1] <= std::max(p[1], q[1]);
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    const Real ux = b[0] - a[0], uy = b[1] - a[1], vx = d[0] - c[0], vy = d[1] - c[1];
    const Real t = ((c[0] - a[0]) * vy - (c[1] - a[1]) * vx) / (ux * vy - uy * vx);
    return SegmentContact{{a[0] + t * ux, a[1] + t * uy}, true, -1};
  }
  if (o1 == 0 && on(a, b, c)) return SegmentContact{{c[0], c[1]}, false, 2};
  if (o2 == 0 && on(a, b, d)) return SegmentContact{{d[0], d[1]}, false, 3};
  if (o3 == 0 && on(c, d, a)) return SegmentContact{{a[0], a[1]}, false, 0};
  if (o4 == 0 && on(c, d, b)) return SegmentContact{{b[0], b[1]}, false, 1};
  return {};
}

// Rule: a polygon body is simple: no two non-adjacent edges (vertices[i] -> vertices[i + 1], the
// last closing to vertices[0]) cross or touch. Every pair is tested, O(n^2) (12.5 million
// bounding-box tests at 5000 vertices); the first pair (i, j), i < j, is reported.
void check_simple_polygon(const std::vector<std::vector<Real>>& v, const std::string& path, const std::string& src) {
  const std::size_t n = v.size();
  auto edge = [&](std::size_t i) {
    return fmt::format("{0}.vertices[{1}] -> {0}.vertices[{2}]", path, i, (i + 1) % n);
  };
  for (std::size_t i = 0; i + 2 < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertices[0]
      const auto c = segments_meet(v[i], v[i + 1], v[j], v[(j + 1) % n]);
      if (!c) continue;
      const std::size_t ends[] = {i, i + 1, j, (j + 1) % n};
      const std::string fix =
          c->crossing
              ? fmt::format("listing {0}.vertices[{1}] to {0}.vertices[{2}] in reverse order removes this crossing",
                            path, i + 1, j)
              : fmt::format("move {}.vertices[{}] off the edge {} (or drop it where it repeats a vertex)", path,
                            ends[c->end], c->end < 2 ? edge(j) : edge(i));
      throw InputError(fmt::format(
          "{}: {}.vertices: the polygon {} itself: its edge {} and its edge {} meet at ({:.6g}, {:.6g}); expected a "
          "simple polygon, its vertices in order along its outline and no two non-adjacent edges crossing or "
          "touching: {}",
          src, path, c->crossing ? "crosses" : "touches", edge(i), edge(j), c->at[0], c->at[1], fix));
    }
}

// The polygon of a polygon or extruded_polygon body: at least 3 vertices [a, b], simple.
std::vector<std::vector<Real>> read_vertices(const ParameterValues& b, const std::string& p, const std::string& src) {
  const Json& v = b.json("vertices");
  if (!v.is_array() || v.size() < 3)
    throw InputError(
        fmt::format("{}: {}.vertices: expected at least 3 vertices [[a, b], ...], found {}", src, p, show_value(v)));
  std::vector<std::vector<Real>> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].is_array() || v[k].size() != 2 || !v[k][0].is_number() || !v[k][1].is_number() ||
        !std::isfinite(v[k][0].get<Real>()) || !std::isfinite(v[k][1].get<Real>()))
      throw InputError(fmt::format("{}: {}.vertices[{}]: expected [a, b] (2 real numbers) [m], found {}", src, p, k,
                                   show_value(v[k])));
    out.push_back(v[k].get<std::vector<Real>>());
  }
  check_simple_polygon(out, p, src);
  return out;
}

// The shape keys of one body (docs/geometry.md, "Bodies"); the table has checked which are given.
void read_body_shape(const ParameterValues& b, BodySpec& body, const std::string& p, const std::string& src, int D,
                     const fs::path& base_folder) {
  auto three_d = [&](const char* what) {
    if (D != 3)
      throw InputError(
          fmt::format("{}: {}.shape: {} bodies are 3-D; in 2-D use {}", src, p, option_name(body.shape), what));
  };
  switch (body.shape) {
    case BodyShape::box:
      for (const char* key : {"min", "max"})
        if (b.json(key).is_null())
          throw InputError(
              fmt::format("{}: {}.{}: missing required key for shape \"box\": expected an array of {} real numbers [m]",
                          src, p, key, D));
      body.min = b.vector("min");
      body.max = b.vector("max");
      for (int k = 0; k < D; ++k)
        if (!(body.max[k] > body.min[k]))
          throw InputError(fmt::format("{}: {}: expected max > min on every axis, found min {} and max {} on axis {}",
                                       src, p, body.min[k], body.max[k], k));
      return;
    case BodyShape::polygon:
      if (D != 2)
        throw InputError(
            fmt::format("{}: {}.shape: polygon bodies are 2-D; in 3-D use extruded_polygon (the polygon extruded "
                        "along an axis)",
                        src, p));
      body.vertices = read_vertices(b, p, src);
      return;
    case BodyShape::sphere:
      body.centre = b.vector("centre");
      body.radius = *b.optional_real("radius");
      return;
    case BodyShape::cylinder: {
      three_d("a box or a polygon");
      body.centre = b.vector("centre");
      body.radius = *b.optional_real("radius");
      body.height = *b.optional_real("height");
      body.axis = b.json("axis").is_null() ? std::vector<Real>{0, 0, 1} : b.vector("axis");
      const Real n = std::sqrt(body.axis[0] * body.axis[0] + body.axis[1] * body.axis[1] + body.axis[2] * body.axis[2]);
      if (!(n > 0) || !std::isfinite(n))
        throw InputError(fmt::format("{}: {}.axis: expected a direction (a vector of non-zero length), found ({})", src,
                                     p, fmt::join(body.axis, ", ")));
      for (Real& c : body.axis) c /= n;
      return;
    }
    case BodyShape::extruded_polygon: {
      three_d("polygon");
      const std::string axis = b.json("extrude_axis").get<std::string>();
      body.extrude_axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      const std::vector<Real> range = b.vector("extrude");
      body.extrude_from = range[0];
      body.extrude_to = range[1];
      if (!(body.extrude_to > body.extrude_from))
        throw InputError(fmt::format("{}: {}.extrude: expected [from, to] with to > from, found [{}, {}]", src, p,
                                     range[0], range[1]));
      body.vertices = read_vertices(b, p, src);
      return;
    }
    case BodyShape::stl: {
      three_d("polygon");
      const std::string key = p + ".file";
      fs::path file(b.json("file").get<std::string>());
      if (file.empty()) throw InputError(fmt::format("{}: {}: expected the path of an STL file, found \"\"", src, key));
      if (file.is_relative()) file = base_folder / file;
      geometry::TriangleMesh mesh = geometry::read_stl(file.lexically_normal(), fmt::format("{}: {}", src, key));
      const Real scale = b.optional_real("scale").value_or(1);
      const std::vector<Real> shift = b.json("shift").is_null() ? std::vector<Real>{0, 0, 0} : b.vector("shift");
      mesh.transform(scale, Vec<3>(shift[0], shift[1], shift[2]));
      geometry::check_closed_surface(mesh, fmt::format("{}: {}", src, key));
      body.mesh = std::make_shared<const geometry::TriangleMesh>(std::move(mesh));
      return;
    }
  }
}

}  // namespace

const ParameterTable& scene_table(const std::string& section) { return tables().at(section); }

std::vector<fs::path> scene_plugin_paths(const Json& scene, const fs::path& source) {
  std::vector<fs::path> out;
  if (!scene.is_object() || !scene.contains("plugin_paths")) return out;
  const Json& list = scene["plugin_paths"];
  const std::string src = source.string();
  if (!list.is_array())
    throw InputError(fmt::format("{}: plugin_paths: expected an array of strings, found {}", src, show_value(list)));
  const fs::path base = fs::absolute(source).parent_path();
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].is_string())
      throw InputError(fmt::format("{}: plugin_paths[{}]: expected a string, found {}", src, i, show_value(list[i])));
    fs::path p(list[i].get<std::string>());
    p = p.is_absolute() ? p : base / p;
    std::error_code ec;
    if (!fs::exists(p, ec))
      throw InputError(
          fmt::format("{}: plugin_paths[{}]: folder {} does not exist", src, i, p.lexically_normal().string()));
    if (!fs::is_directory(p, ec))
      throw InputError(fmt::format("{}: plugin_paths[{}]: {} is not a folder; expected a folder of plugins", src, i,
                                   p.lexically_normal().string()));
    out.push_back(p.lexically_normal());
  }
  return out;
}

Scene validate_scene(const Json& raw, const fs::path& source, const Registry& registry) {
  const std::string src = source.string();
  Scene s;
  s.source = source;
  if (!raw.is_object())
    throw InputError(fmt::format("{}: expected a JSON object at the top level, found {}", src, show_value(raw)));
  // The dimension first: vectors are checked against it.
  ParameterValues top = scene_table("scene").validate(raw, "", src, 0);
  s.dimension = static_cast<int>(top.integer("dimension"));
  const int D = s.dimension;
  top = scene_table("scene").validate(raw, "", src, D);
  s.spacing = top.real("particle_spacing");
  Json resolved = top.resolved();

  ParameterValues dom = scene_table("domain").validate(top.json("domain"), "domain", src, D);
  s.domain_min = dom.vector("min");
  s.domain_max = dom.vector("max");
  for (int k = 0; k < D; ++k)
    if (!(s.domain_max[k] > s.domain_min[k]))
      throw InputError(fmt::format("{}: domain: expected max > min on every axis, found min {} and max {} on axis {}",
                                   src, s.domain_min[k], s.domain_max[k], k));
  resolved["domain"] = dom.resolved();

  std::vector<Real> g(D, 0.0);
  g[D - 1] = -9.81;
  s.gravity = vec_or(top, "gravity", g);
  resolved["gravity"] = s.gravity;

  ParameterValues time = scene_table("time").validate(top.json("time"), "time", src, D);
  s.time = {time.real("t_end"), time.real("cfl"), time.optional_real("dt_max")};
  resolved["time"] = time.resolved();

  refuse_moved_keys(top.json("numerics"), src);
  ParameterValues num = scene_table("numerics").validate(top.json("numerics"), "numerics", src, D);
  ParameterValues eos = scene_table("eos").validate(num.json("eos"), "numerics.eos", src, D);
  ParameterValues imp = scene_table("implicit").validate(num.json("implicit"), "numerics.implicit", src, D);
  s.numerics.kernel = mps::kernel_type_from_name(num.string("kernel"));
  s.numerics.re_over_spacing = num.real("re_over_spacing");
  s.numerics.alpha = num.real("alpha");
  s.numerics.viscous_operator = option_of(
      num.string("viscous_operator"),
      {ViscousOperator::target_viscosity, ViscousOperator::harmonic_mean, ViscousOperator::stress_divergence});
  s.numerics.strain_rate =
      option_of(num.string("strain_rate"), {StrainRateOperator::paper, StrainRateOperator::corrected});
  s.numerics.viscous_laplacian =
      option_of(num.string("viscous_laplacian"), {ViscousLaplacian::paper, ViscousLaplacian::corrected});
  s.numerics.pressure_gradient =
      option_of(num.string("pressure_gradient"), {PressureGradient::paper, PressureGradient::corrected});
  s.numerics.sort_interval = num.integer("sort_interval");
  s.numerics.cells_per_re = static_cast<int>(num.integer("cells_per_re"));
  if (s.numerics.cells_per_re == 0)  // docs/benchmarks.md, "Narrower cells"
    s.numerics.cells_per_re = s.dimension == 3 && s.numerics.re_over_spacing >= 3 ? 2 : 1;
  s.numerics.keep_pairs = num.boolean("keep_pairs");
  s.numerics.eos = {eos.real("gamma"), eos.optional_real("sound_speed"), eos.boolean("clamp_negative_pressure")};
  s.numerics.viscous_integration =
      option_of(num.string("viscous_integration"),
                {ViscousIntegration::automatic, ViscousIntegration::explicit_step, ViscousIntegration::implicit_step});
  s.numerics.implicit = {
      imp.real("tolerance"), imp.integer("max_iterations"), imp.integer("picard_iterations"),
      option_of(imp.string("initial_guess"), {InitialGuess::extrapolated, InitialGuess::last_velocity}),
      option_of(imp.string("preconditioner"), {ImplicitPreconditioner::jacobi, ImplicitPreconditioner::block_sgs})};
  resolved["numerics"] = num.resolved();
  resolved["numerics"]["eos"] = eos.resolved();
  resolved["numerics"]["implicit"] = imp.resolved();
  // What only operator II (harmonic_mean) has: the implicit solve and the corrected pair weights.
  const auto needs_operator_ii = [&](bool asked, const char* key_and_why) {
    if (asked && s.numerics.viscous_operator != ViscousOperator::harmonic_mean)
      throw InputError(
          fmt::format("{}: numerics.{}, found \"{}\"", src, key_and_why, option_name(s.numerics.viscous_operator)));
  };
  needs_operator_ii(s.numerics.viscous_integration == ViscousIntegration::implicit_step,
                    "viscous_integration: implicit needs viscous_operator \"harmonic_mean\" (operator II); "
                    "operators I and III are explicit only");
  needs_operator_ii(s.numerics.viscous_laplacian == ViscousLaplacian::corrected,
                    "viscous_laplacian: corrected weighs the pairs of operator II; it needs viscous_operator "
                    "\"harmonic_mean\"");
  // The cell grid needs at least 3 cells of r_e along every axis.
  const Real re = s.numerics.re_over_spacing * s.spacing;
  for (int k = 0; k < D; ++k)
    if (s.domain_max[k] - s.domain_min[k] < 3 * re)
      throw InputError(fmt::format("{}: domain: every side must be at least 3 r_e = {} m long; found {}", src, 3 * re,
                                   s.domain_max[k] - s.domain_min[k]));
  // c0 = 10 sqrt(2 g H) needs gravity (docs/paper_notes.md, "Sound speed").
  Real g2 = 0;
  for (Real gk : s.gravity) g2 += gk * gk;
  if (!s.numerics.eos.sound_speed && !(g2 > 0))
    throw InputError(
        fmt::format("{}: numerics.eos.sound_speed: required when gravity is zero (it cannot be derived)", src));

  ParameterValues out = scene_table("output").validate(top.json("output"), "output", src, D);
  Json out_checkpoint_resolved;
  s.output = {out.optional_real("interval"),
              out.string_list("fields"),
              out.string_list("formats"),
              out.real("progress_interval_s"),
              std::nullopt,
              std::nullopt,
              std::nullopt,
              {}};
  {
    ParameterValues ck = scene_table("checkpoint").validate(out.json("checkpoint"), "output.checkpoint", src, D);
    s.output.checkpoint = {ck.optional_real("interval"), ck.real("wall_interval_s"), ck.integer("keep"),
                           ck.boolean("at_end")};
    out_checkpoint_resolved = ck.resolved();
  }
  for (std::size_t i = 0; i < s.output.formats.size(); ++i) {
    const auto& f = s.output.formats[i];
    if (f != "vtu" && f != "csv")
      throw InputError(fmt::format("{}: output.formats[{}]: expected one of: vtu, csv, found \"{}\"", src, i, f));
  }
  resolved["output"] = out.resolved();
  resolved["output"]["checkpoint"] = out_checkpoint_resolved;
  if (!out.json("front").empty()) {
    ParameterValues fr = scene_table("front").validate(out.json("front"), "output.front", src, D);
    const std::string axis = fr.string("axis");
    FrontSpec f{fr.string("phase"),
                axis == "x"   ? 0
                : axis == "y" ? 1
                              : 2,
                fr.real("link_over_spacing"),
                0,
                fr.optional_real("origin"),
                fr.optional_real("base"),
                fr.optional_real("l0"),
                fr.optional_real("h0"),
                fr.real("stop_fraction"),
                fr.optional_real("section"),
                fr.optional_real("section_width")};
    if (f.axis >= D) throw InputError(fmt::format("{}: output.front.axis: '{}' does not exist in {}-D", src, axis, D));
    if (f.section && D != 3)
      throw InputError(fmt::format(
          "{}: output.front.section: a vertical plane across the flow exists in 3-D only (dimension {}); in 2-D the "
          "profile is already that of the plane",
          src, D));
    if (f.section && f.axis == D - 1)
      throw InputError(fmt::format(
          "{}: output.front.section: the front's axis is the vertical one ({}); a section needs a horizontal flow axis",
          src, axis));
    if (f.section) {
      const auto across = static_cast<std::size_t>(1 - f.axis);
      if (!(*f.section >= s.domain_min[across] && *f.section <= s.domain_max[across]))
        throw InputError(fmt::format("{}: output.front.section: {} m lies outside the domain's {} [{}, {}]", src,
                                     *f.section, across == 0 ? "x" : "y", s.domain_min[across], s.domain_max[across]));
    }
    s.output.front = f;
    resolved["output"]["front"] = fr.resolved();
  } else {
    resolved["output"].erase("front");
  }
  if (!out.json("spread").empty()) {
    if (D != 3)
      throw InputError(fmt::format(
          "{}: output.spread: the axisymmetric spread is measured in 3-D only (dimension {}); output.front measures "
          "a 2-D front",
          src, D));
    ParameterValues sp = scene_table("spread").validate(out.json("spread"), "output.spread", src, D);
    SpreadSpec spread;
    spread.phase = sp.string("phase");
    spread.link_over_spacing = sp.real("link_over_spacing");
    if (!sp.json("centre").is_null()) spread.centre = sp.vector("centre");
    spread.base = sp.optional_real("base");
    spread.r0 = sp.optional_real("r0");
    spread.h0 = sp.optional_real("h0");
    spread.azimuths = static_cast<int>(sp.integer("azimuths"));
    spread.cell = sp.optional_real("cell");
    if (!sp.json("map_origin").is_null()) spread.map_origin = sp.vector("map_origin");
    spread.stop_fraction = sp.real("stop_fraction");
    s.output.spread = spread;
    resolved["output"]["spread"] = sp.resolved();
  } else {
    resolved["output"].erase("spread");
  }
  if (!out.json("profile").empty()) {
    ParameterValues pr = scene_table("profile").validate(out.json("profile"), "output.profile", src, D);
    auto axis_of = [](const std::string& a) { return a == "x" ? 0 : a == "y" ? 1 : 2; };
    ProfileOutputSpec prof;
    prof.phase = pr.string("phase");
    prof.along = axis_of(pr.string("along"));
    prof.across = axis_of(pr.string("across"));
    prof.bin = pr.optional_real("bin");
    for (const char* key : {"along", "across"})
      if (axis_of(pr.string(key)) >= D)
        throw InputError(
            fmt::format("{}: output.profile.{}: '{}' does not exist in {}-D", src, key, pr.string(key), D));
    if (prof.along == prof.across)
      throw InputError(fmt::format("{}: output.profile: along and across must be different axes, found '{}' twice", src,
                                   pr.string("along")));
    Json r = pr.resolved();
    if (!pr.json("reference").empty()) {
      ParameterValues ref =
          scene_table("profile_reference").validate(pr.json("reference"), "output.profile.reference", src, D);
      prof.reference = PoiseuilleReference{ref.real("force"),      ref.real("eta_0"),  ref.real("yield_stress"),
                                           ref.real("half_width"), ref.real("centre"), ref.real("beta")};
      if (prof.reference->yield_stress >= prof.reference->force * prof.reference->half_width)
        throw InputError(
            fmt::format("{}: output.profile.reference.yield_stress: expected tau_y < f_p h = {} (else "
                        "nothing flows), found {}",
                        src, prof.reference->force * prof.reference->half_width, prof.reference->yield_stress));
      r["reference"] = ref.resolved();
    } else {
      r.erase("reference");
    }
    s.output.profile = prof;
    resolved["output"]["profile"] = r;
  } else {
    resolved["output"].erase("profile");
  }

  ParameterValues guards = scene_table("guards").validate(top.json("guards"), "guards", src, D);
  s.guards = {guards.optional_real("max_pressure"),
              guards.real("dt_min"),
              guards.string("wall_crossing") == "stop",
              guards.real("max_mach"),
              guards.real("warn_mach"),
              guards.real("max_density_error"),
              guards.real("warn_density_error")};
  for (const auto& [warn, stop] :
       {std::pair{"warn_mach", "max_mach"}, std::pair{"warn_density_error", "max_density_error"}})
    if (!(guards.real(warn) < guards.real(stop)))
      throw InputError(fmt::format("{}: guards.{}: expected a level below guards.{} = {}, found {}", src, warn, stop,
                                   guards.real(stop), guards.real(warn)));
  resolved["guards"] = guards.resolved();

  // Phases.
  const Json& phases = top.json("phases");
  if (phases.empty()) throw InputError(fmt::format("{}: phases: expected at least one phase, found []", src));
  resolved["phases"] = Json::array();
  for (std::size_t i = 0; i < phases.size(); ++i) {
    const std::string p = item("phases", i);
    ParameterValues ph = scene_table("phase").validate(phases[i], p, src, D);
    PhaseSpec spec;
    spec.name = ph.string("name");
    check_phase_name(spec.name, p, top.json("bodies"), src);
    spec.kind = option_of(ph.string("kind"), {PhaseKind::fluid, PhaseKind::granular});
    spec.colour = ph.string("colour");
    spec.grain_density = ph.optional_real("grain_density").value_or(0);
    spec.phi0 = ph.optional_real("phi0").value_or(0);
    spec.pore_fluid = ph.string("pore_fluid");
    spec.density = ph.optional_real("density").value_or(0);
    spec.rheology = read_model(ph.json("rheology"), child(p, "rheology"), src, ModelKind::rheology, registry, D);
    for (const auto& other : s.phases)
      if (other.name == spec.name)
        throw InputError(fmt::format("{}: {}.name: phase name \"{}\" is used twice", src, p, spec.name));
    if (spec.kind == PhaseKind::fluid) {
      if (!ph.optional_real("density"))
        throw InputError(
            fmt::format("{}: {}.density: missing required key: expected a real number in (0, inf) [kg/m^3] "
                        "(the fluid's density)",
                        src, p));
      for (const char* key : {"grain_density", "phi0"})
        if (ph.optional_real(key))
          throw InputError(fmt::format("{}: {}.{}: only a granular phase has a {}; this phase's kind is \"fluid\"", src,
                                       p, key, key));
      if (!spec.pore_fluid.empty())
        throw InputError(
            fmt::format("{}: {}.pore_fluid: only a granular phase has a pore fluid; this phase's kind is "
                        "\"fluid\"",
                        src, p));
    } else if (ph.optional_real("density") && (spec.grain_density > 0 || spec.phi0 > 0)) {
      throw InputError(
          fmt::format("{}: {}: give either density (the bulk density rho_b) or grain_density and phi0 "
                      "(rho_b is then derived), not both",
                      src, p));
    } else if (!ph.optional_real("density") && !(spec.grain_density > 0 && spec.phi0 > 0)) {
      throw InputError(
          fmt::format("{}: {}: a granular phase needs grain_density and phi0 (or its bulk density "
                      "`density`); found {}",
                      src, p, spec.grain_density > 0 ? "no phi0" : "no grain_density"));
    }
    Json r = ph.resolved();
    r["rheology"] = spec.rheology.parameters.resolved();
    resolved["phases"].push_back(r);
    s.phases.push_back(std::move(spec));
  }
  // Pore fluids, then the granular bulk densities rho_b = phi0 rho_g + (1 - phi0) rho_f (Sec. 3.2).
  for (std::size_t i = 0; i < s.phases.size(); ++i) {
    PhaseSpec& ph = s.phases[i];
    if (!ph.pore_fluid.empty()) {
      const PhaseSpec* fluid = nullptr;
      std::size_t fluid_index = 0;
      std::vector<std::string> fluids;
      for (std::size_t k = 0; k < s.phases.size(); ++k)
        if (s.phases[k].kind == PhaseKind::fluid) {
          fluids.push_back(s.phases[k].name);
          if (s.phases[k].name == ph.pore_fluid) fluid = &s.phases[k], fluid_index = k;
        }
      if (!fluid) {
        const std::string guess = closest_match(ph.pore_fluid, fluids);
        throw InputError(fmt::format("{}: {}.pore_fluid: no fluid phase named \"{}\"{}; fluid phases: {}", src,
                                     item("phases", i), ph.pore_fluid,
                                     guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                                     fluids.empty() ? std::string("none") : join(fluids)));
      }
      ph.pore_fluid_density = fluid->density;
      // Grains lighter than their pore fluid float: the submerged weight, and with it p' and the
      // granular friction, would be negative. Equal densities (neutral buoyancy) are allowed.
      const bool bulk = ph.grain_density == 0;  // the bulk density given, rho_g not
      const Real grains = bulk ? ph.density : ph.grain_density;
      if (grains < fluid->density)
        throw InputError(fmt::format(
            "{}: {}.{}: {} kg/m^3 is less than the density of its pore fluid \"{}\" ({}.density = {} kg/m^3); "
            "expected a {} density at least the pore fluid's (lighter grains would float, not settle)",
            src, item("phases", i), bulk ? "density" : "grain_density", grains, fluid->name,
            item("phases", fluid_index), fluid->density, bulk ? "bulk" : "grain"));
    }
    if (ph.kind == PhaseKind::granular && ph.density == 0)
      ph.density = ph.phi0 * ph.grain_density + (1 - ph.phi0) * ph.pore_fluid_density;
    resolved["phases"][i]["density"] = ph.density;
  }

  if (s.output.profile) {
    bool found = false;
    for (std::size_t k = 0; k < s.phases.size(); ++k)
      if (s.phases[k].name == s.output.profile->phase)
        s.output.profile->phase_index = static_cast<int>(k), found = true;
    if (!found)
      throw InputError(fmt::format("{}: output.profile.phase: no phase named \"{}\"", src, s.output.profile->phase));
  }
  if (s.output.spread) {
    bool found = false;
    for (std::size_t k = 0; k < s.phases.size(); ++k)
      if (s.phases[k].name == s.output.spread->phase) s.output.spread->phase_index = static_cast<int>(k), found = true;
    if (!found)
      throw InputError(fmt::format("{}: output.spread.phase: no phase named \"{}\"", src, s.output.spread->phase));
  }
  if (s.output.front) {
    bool found = false;
    for (std::size_t k = 0; k < s.phases.size(); ++k)
      if (s.phases[k].name == s.output.front->phase) s.output.front->phase_index = static_cast<int>(k), found = true;
    if (!found)
      throw InputError(fmt::format("{}: output.front.phase: no phase named \"{}\"", src, s.output.front->phase));
  }

  // Bodies.
  const Json& bodies = top.json("bodies");
  if (bodies.empty())
    throw InputError(fmt::format("{}: bodies: expected at least one body of particles, found []", src));
  resolved["bodies"] = Json::array();
  const fs::path base_folder = fs::absolute(source).parent_path();  // a body's file is relative to the scene's folder
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string p = item("bodies", i);
    ParameterValues b = scene_table("body").validate(bodies[i], p, src, D);
    BodySpec body;
    body.phase = b.string("phase");
    body.shape = option_of(b.string("shape"), {BodyShape::box, BodyShape::polygon, BodyShape::sphere,
                                               BodyShape::cylinder, BodyShape::extruded_polygon, BodyShape::stl});
    bool found = false;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < s.phases.size(); ++k) {
      names.push_back(s.phases[k].name);
      if (s.phases[k].name == body.phase) {
        body.phase_index = static_cast<int>(k);
        found = true;
      }
    }
    if (!found) {
      const std::string guess = closest_match(body.phase, names);
      throw InputError(fmt::format("{}: {}.phase: no phase named \"{}\"{}; phases: {}", src, p, body.phase,
                                   guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess), join(names)));
    }
    body.velocity = vec_or(b, "velocity", std::vector<Real>(D, 0.0));
    Json profile_resolved;
    if (!b.json("velocity_profile").empty()) {
      ParameterValues vp =
          scene_table("velocity_profile").validate(b.json("velocity_profile"), child(p, "velocity_profile"), src, D);
      VelocityProfile prof;
      if (vp.string("shape") == "reference") {
        if (!s.output.profile || !s.output.profile->reference)
          throw InputError(
              fmt::format("{}: {}.velocity_profile.shape: \"reference\" needs output.profile.reference "
                          "(the flow whose steady profile the body starts with); found none",
                          src, p));
        prof.shape = VelocityProfileShape::reference;
        prof.axis = s.output.profile->across;
        prof.reference = *s.output.profile->reference;
        prof.centre = prof.reference.centre;
        prof.half_width = prof.reference.half_width;
      } else {
        const std::string axis = vp.json("axis").get<std::string>();
        prof.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
        prof.centre = *vp.optional_real("centre");
        prof.half_width = *vp.optional_real("half_width");
        if (prof.axis >= D)
          throw InputError(fmt::format("{}: {}.velocity_profile.axis: '{}' does not exist in {}-D", src, p, axis, D));
      }
      body.velocity_profile = prof;
      profile_resolved = vp.resolved();
    }
    read_body_shape(b, body, p, src, D, base_folder);
    // The body must lie inside the domain (particles outside it would be faults at step 0).
    const BodyExtent extent = body_extent(body, D);
    for (int k = 0; k < D; ++k) {
      const auto a = static_cast<std::size_t>(k);
      if (extent.lower[a] < s.domain_min[a] || extent.upper[a] > s.domain_max[a])
        throw InputError(fmt::format(
            "{}: {}: expected the body inside the domain, min ({}) max ({}) [m], found it spanning [{:.6g}, {:.6g}] "
            "along {}",
            src, p, fmt::join(s.domain_min, ", "), fmt::join(s.domain_max, ", "), extent.lower[a], extent.upper[a],
            "xyz"[k]));
    }
    Json r = b.resolved();
    r["velocity"] = body.velocity;
    if (body.mesh) r["file"] = body.mesh->source;  // the path read, so that the resolved scene stands anywhere
    if (body.velocity_profile)
      r["velocity_profile"] = profile_resolved;
    else
      r.erase("velocity_profile");
    resolved["bodies"].push_back(r);
    s.bodies.push_back(std::move(body));
  }

  // Boundaries and the effective-pressure model.
  const Json& bnds = top.json("boundaries");
  resolved["boundaries"] = Json::array();
  for (std::size_t i = 0; i < bnds.size(); ++i) {
    s.boundaries.push_back(read_model(bnds[i], item("boundaries", i), src, ModelKind::boundary, registry, D));
    resolved["boundaries"].push_back(s.boundaries.back().parameters.resolved());
  }
  const Json& hooks = top.json("hooks");
  resolved["hooks"] = Json::array();
  for (std::size_t i = 0; i < hooks.size(); ++i) {
    s.hooks.push_back(read_model(hooks[i], item("hooks", i), src, ModelKind::step_hook, registry, D));
    resolved["hooks"].push_back(s.hooks.back().parameters.resolved());
  }
  if (raw.contains("effective_pressure")) {
    s.effective_pressure =
        read_model(raw["effective_pressure"], "effective_pressure", src, ModelKind::effective_pressure, registry, D);
    resolved["effective_pressure"] = s.effective_pressure->parameters.resolved();
  } else {
    resolved.erase("effective_pressure");
  }

  s.plugin_paths = scene_plugin_paths(raw, source);
  s.resolved = std::move(resolved);
  return s;
}

}  // namespace wcmps
