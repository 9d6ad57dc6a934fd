#pragma once
// Rheology models (Sec. 2.2): the effective viscosity eta(||E'||, p') of a phase. A model is
// called once per block of particles of its phase; the call is const and noexcept.
#include "wcmps/base/real.hpp"
#include "wcmps/models/field_use.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wcmps {

/// A block of particles of one phase: inputs the core gathered, outputs the model fills.
struct RheologyBlock {
  std::size_t count = 0;
  const Real* strain_rate_norm =
      nullptr;  // ||E'|| [1/s] (Eq. srt, erratum 6); zeros unless the model reads "strain_rate"
  const Real* effective_pressure = nullptr;  // p' [Pa]; null unless the model reads "effective_pressure"
  Real* viscosity = nullptr;                 // out: eta [Pa s]
  Real* yield_stress = nullptr;     // out: tau_y [Pa]; null unless asked for (the core zeroes it before the call)
  std::uint8_t* yielded = nullptr;  // out: 1 where ||tau|| > tau_y; null unless asked for (zeroed before the call)
};

class RheologyModel {
 public:
  virtual ~RheologyModel();
  /// Fills viscosity (and yield_stress, yielded where asked) for every particle of the block.
  virtual void evaluate(const RheologyBlock& block) const noexcept = 0;
  /// The fields the model reads ("strain_rate": the norm ||E'|| is computed only when some model
  /// reads it; "effective_pressure") and the ones it can write besides the viscosity
  /// ("yield_stress", "yielded"; the core asks for them only when the scene needs them).
  virtual FieldUse fields() const { return {}; }
  /// An upper bound of eta over all inputs, or +inf when none is known (then the core uses the
  /// maximum of the field), for the viscous time-step limit.
  virtual Real viscosity_bound() const noexcept;
};

}  // namespace wcmps
