#pragma once
// The plugin SDK: the one header a plugin author includes. It brings the four model interfaces
// (rheology, effective pressure, boundary, step hook), the registry and parameter tables, the
// plugin entry point, the typed field names and handles, the set-up and step contexts, the MPS
// kernel, cell grid and operators, and the helpers shared by boundary plugins (ghost
// extrapolation, the ghost layout and push-out of a solid box, lattice points).
// docs/plugins.md describes each kind's interface, the threading and noexcept contract, and how to
// build and test a plugin out of tree (find_package(wcmps) and wcmps_add_plugin).
#include "wcmps/base/errors.hpp"
#include "wcmps/base/real.hpp"
#include "wcmps/models/boundary_model.hpp"
#include "wcmps/models/effective_pressure_model.hpp"
#include "wcmps/models/field_use.hpp"
#include "wcmps/models/ghost_extrapolation.hpp"
#include "wcmps/models/ghost_layout.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/models/model_setup.hpp"
#include "wcmps/models/rheology_model.hpp"
#include "wcmps/models/step_hook.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/mps/lattice.hpp"
#include "wcmps/mps/operators.hpp"
#include "wcmps/particles/field_handle.hpp"
#include "wcmps/particles/field_names.hpp"
#include "wcmps/particles/particle_set.hpp"
#include "wcmps/plugin/parameters.hpp"
#include "wcmps/plugin/plugin_api.hpp"
#include "wcmps/plugin/registry.hpp"

#include <fmt/format.h>
