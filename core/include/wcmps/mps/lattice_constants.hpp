#pragma once
// The MPS normalisation constants n0 and lambda (paper Sec. 3.1), taken from the initial particle
// lattice as the code computes them, not from the continuous integrals (docs/paper_notes.md, "Lattice constants").
#include "wcmps/base/real.hpp"
#include "wcmps/mps/kernel.hpp"

namespace wcmps::mps {

/// n0: the number density of a particle with a full neighbourhood on the initial lattice;
/// lambda: the Laplacian's correction parameter, a length squared.
struct LatticeConstants {
  Real n0;
  Real lambda;
};

/// n0 = sum_{j != i} W(r_ij) and lambda = sum_{j != i} W(r_ij) r_ij^2 / sum_{j != i} W(r_ij)
/// (Eq. (n) and the paper's lambda equation), both summed over a perfect square (D = 2) or cubic
/// (D = 3) lattice of the given spacing around one particle. Throws std::invalid_argument for an
/// invalid kernel, a spacing that is not finite and > 0, or r_e <= spacing (no neighbour: n0 = 0).
template <int D>
LatticeConstants lattice_constants(const Kernel& kernel, Real spacing);

extern template LatticeConstants lattice_constants<2>(const Kernel&, Real);
extern template LatticeConstants lattice_constants<3>(const Kernel&, Real);

}  // namespace wcmps::mps
