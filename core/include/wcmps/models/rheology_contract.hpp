#pragma once
// The contract every rheology model must keep, checkable on any model built from any parameters:
// the core's own test runs it over every built-in rheology, and `wcmps plugins NAME --contract
// PARAMETERS` runs it on a user's (docs/plugins.md, "Testing a plugin"). Over a sweep of ||E'|| (0,
// 1e-300, ten points a decade from 1e-12 to 1e6, 1e300) and p' (0, 1e-300, 1, 1e3, 1e6):
// - the viscosity is finite and > 0 (the viscous operators and the time-step limit divide by it);
// - the simple-shear stress 2 eta s is non-decreasing in s at fixed p' (a decreasing flow curve is
//   ill-posed), to within a relative 1e-12 of rounding between neighbouring points of the sweep;
// - eta <= viscosity_bound() (the viscous time-step limit and the choice of implicit viscosity
//   rely on it), exactly;
// - where the model writes a yield stress and the yielded flag, the flag is 2 eta s > tau_y;
// - a block of N particles gives the N single-particle results bit for bit, with and without the
//   optional outputs, and without p' when the model does not read it (the core passes none then):
//   the core's block size must not change results;
// - blocks evaluated concurrently from 2 OpenMP threads give the serial results bit for bit.
#include "wcmps/models/rheology_model.hpp"

#include <string>
#include <vector>

namespace wcmps {

/// The contract's violations by this model (empty: it keeps the contract), each in one line with
/// the inputs where it failed. Checks in the order above; a failing check is reported once, at its
/// first failure.
std::vector<std::string> check_rheology_contract(const RheologyModel& model);

}  // namespace wcmps
