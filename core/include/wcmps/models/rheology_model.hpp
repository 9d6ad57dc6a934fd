#pragma once
// Rheology models (Sec. 2.2): the effective viscosity eta(||E'||, p') of a phase. A model is
// called once per block of particles of its phase; the call is const and noexcept.
#include "wcmps/base/real.hpp"

#include <string>
#include <vector>

namespace wcmps {

/// A block of particles of one phase: inputs the core gathered, outputs the model fills.
struct RheologyBlock {
  std::size_t count = 0;
  const Real* strain_rate_norm = nullptr;    // ||E'|| [1/s] (Eq. srt, erratum 6); zeros unless "strain_rate" is required
  const Real* effective_pressure = nullptr;  // p' [Pa]; null unless the model requires "effective_pressure"
  Real* viscosity = nullptr;                 // out: eta [Pa s]
  Real* yield_stress = nullptr;              // out: tau_y [Pa]; may be null (not asked for)
};

class RheologyModel {
 public:
  virtual ~RheologyModel() = default;
  /// Fills viscosity (and yield_stress where asked) for every particle of the block.
  virtual void evaluate(const RheologyBlock& block) const noexcept = 0;
  /// Particle fields the model needs as input: "strain_rate" (the norm ||E'|| is computed only when
  /// some model asks for it) and "effective_pressure".
  virtual std::vector<std::string> required_fields() const { return {}; }
  /// Fields the model can write besides viscosity ("yield_stress").
  virtual std::vector<std::string> provided_fields() const { return {}; }
  /// An upper bound of eta over all inputs, or +inf when none is known (then the core uses the
  /// maximum of the field), for the viscous time-step limit.
  virtual Real viscosity_bound() const noexcept;
};

}  // namespace wcmps
