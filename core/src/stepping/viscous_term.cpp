// The three viscous operators of Sec. 3.3.2 (see viscous_term.hpp). Gather-only loops.
#include "wcmps/stepping/viscous_term.hpp"

#include <stdexcept>

namespace wcmps {

namespace {

// Eq. (SS2): 4D/(lambda n0) sum_j eta_i eta_j / (eta_i + eta_j) (u_j - u_i) W_ij (times the corrected
// Laplacian's pair factor where the scene asks for it).
template <int D>
void harmonic_mean_term(const ViscousInput<D>& in, std::span<Vec<D>> out) {
  const Real c = 4.0 * D / (in.lambda * in.n0);
  const auto n = static_cast<Index>(in.position.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    Vec<D> sum = Vec<D>::Zero();
    ScaledCoupling<D> scaled;
    if (!in.is_wall[ui]) {
      const Real eta_i = in.viscosity[ui];
      in.grid.for_each_neighbour(in.position, i, in.kernel.re, [&](Index j, const Vec<D>& d, Real r) {
        harmonic_mean_pair(in, ui, eta_i, static_cast<std::size_t>(j), d, r, in.kernel(r), c, sum, scaled);
      });
    }
    out[ui] = harmonic_mean_total(in, ui, sum, scaled, c);
  }
}

// Eq. (SS1): eta_i lap u_i + (grad u_i + grad u_i^T) grad eta_i - (div u_i) grad eta_i.
template <int D>
void target_viscosity_term(const ViscousInput<D>& in, std::span<Vec<D>> out) {
  const Real c_lap = 2.0 * D / (in.lambda * in.n0);
  const Real c_grad = Real(D) / in.n0;
  const auto n = static_cast<Index>(in.position.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (in.is_wall[ui]) {
      out[ui] = Vec<D>::Zero();
      continue;
    }
    const Real eta_i = in.viscosity[ui];
    Vec<D> lap = Vec<D>::Zero();
    Vec<D> grad_eta = Vec<D>::Zero();
    Mat<D> grad_u = Mat<D>::Zero();  // (grad u)_ab = d u_a / d x_b
    in.grid.for_each_neighbour(in.position, i, in.kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      const Real w = in.kernel(r);
      const Vec<D> du = in.velocity[uj] - in.velocity[ui];
      const Real eta_j = in.is_wall[uj] ? eta_i : in.viscosity[uj];
      lap += du * w;
      grad_eta += (eta_j - eta_i) / (r * r) * d * w;
      grad_u += du * d.transpose() * (w / (r * r));
    });
    lap *= c_lap;
    grad_eta *= c_grad;
    grad_u *= c_grad;
    out[ui] = eta_i * lap + (grad_u + grad_u.transpose()) * grad_eta - grad_u.trace() * grad_eta;
  }
}

// Eq. (SS3): the stress tensor first (harmonic-mean pair viscosity), then its divergence.
template <int D>
void stress_divergence_term(const ViscousInput<D>& in, std::span<Vec<D>> out, std::span<Mat<D>> tau) {
  const Real c = Real(D) / in.n0;
  const auto n = static_cast<Index>(in.position.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const bool wall_i = in.is_wall[ui];
    Mat<D> t = Mat<D>::Zero();
    in.grid.for_each_neighbour(in.position, i, in.kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      const auto uj = static_cast<std::size_t>(j);
      if (wall_i && in.is_wall[uj]) return;  // ghost-ghost pairs carry no stress
      const Real eta_i = wall_i ? in.viscosity[uj] : in.viscosity[ui];
      const Real eta_j = in.is_wall[uj] ? eta_i : in.viscosity[uj];
      const Vec<D> du = in.velocity[uj] - in.velocity[ui];
      // 2 eta_ij with eta_ij = 2 eta_i eta_j / (eta_i + eta_j): the pair viscosity of Eq. SS2.
      const Real eta_ij = 2.0 * pair_viscosity(eta_i, eta_j);
      t += eta_ij * in.kernel(r) / (r * r) * (du * d.transpose() + d * du.transpose());
    });
    tau[ui] = c * t;
  }
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    Vec<D> div = Vec<D>::Zero();
    if (!in.is_wall[ui]) {
      in.grid.for_each_neighbour(in.position, i, in.kernel.re, [&](Index j, const Vec<D>& d, Real r) {
        const auto uj = static_cast<std::size_t>(j);
        div += (tau[uj] - tau[ui]) * d * (in.kernel(r) / (r * r));
      });
    }
    out[ui] = c * div;
  }
}

}  // namespace

template <int D>
void viscous_term(ViscousOperator op, const ViscousInput<D>& in, std::span<Vec<D>> out, std::span<Mat<D>> stress) {
  if (in.wall_scale && op != ViscousOperator::harmonic_mean)
    throw std::invalid_argument("a scaled wall coupling needs the harmonic_mean viscous operator");
  if (!in.laplacian_correction.empty() && op != ViscousOperator::harmonic_mean)
    throw std::invalid_argument("the corrected viscous Laplacian needs the harmonic_mean viscous operator");
  switch (op) {
    case ViscousOperator::harmonic_mean: harmonic_mean_term(in, out); return;
    case ViscousOperator::target_viscosity: target_viscosity_term(in, out); return;
    case ViscousOperator::stress_divergence: stress_divergence_term(in, out, stress); return;
  }
}

template void viscous_term<2>(ViscousOperator, const ViscousInput<2>&, std::span<Vec<2>>, std::span<Mat<2>>);
template void viscous_term<3>(ViscousOperator, const ViscousInput<3>&, std::span<Vec<3>>, std::span<Mat<3>>);

}  // namespace wcmps
