#pragma once
// The parameters of the analytic Herschel-Bulkley (Bingham for beta = 1) Poiseuille flow a scene
// compares a velocity profile with (output.profile.reference; erratum 5 of docs/paper_notes.md).
// measure/herschel_bulkley_poiseuille.hpp evaluates the flow they define.
#include "wcmps/base/real.hpp"

namespace wcmps {

struct PoiseuilleReference {
  Real force = 0;         // f_p [N/m^3]
  Real eta_0 = 0;         // consistency eta_0 of Eq. (H-B) [Pa s^beta] (the plastic viscosity for beta = 1)
  Real yield_stress = 0;  // tau_y [Pa]
  Real half_width = 0;    // h [m]
  Real centre = 0;        // the channel's centre line [m]
  Real beta = 1;          // flow index of Eq. (H-B) (1: Bingham)
};

}  // namespace wcmps
