// The implicit viscous operator (Eq. SS2 by backward Euler): the assembled matrix is symmetric
// and positive definite on random particle sets, and conjugate gradients solve it to the asked
// tolerance (checked against a dense Cholesky solve of the same matrix), with either
// preconditioner (Jacobi; block Gauss-Seidel by Eisenstat's trick, implicit_block_sgs.cpp).
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/stepping/implicit_viscosity.hpp"

#include <doctest/doctest.h>

#include <Eigen/Dense>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace wcmps;

namespace {
struct RandomSet {
  std::vector<Vec<2>> x, u;
  std::vector<Real> eta, rho;
  std::vector<std::uint8_t> wall;
};

RandomSet random_set(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> pos(0.0, 1.0), vel(-1.0, 1.0), visc(0.01, 100.0);
  RandomSet s;
  for (std::size_t i = 0; i < n; ++i) {
    s.x.emplace_back(pos(gen), pos(gen));
    s.u.emplace_back(vel(gen), vel(gen));
    s.eta.push_back(visc(gen));  // four decades of viscosity, as at a yield surface
    s.rho.push_back(1000.0);
    s.wall.push_back(s.x.back()[1] < 0.1 ? 1 : 0);  // a band of wall particles at the bottom
  }
  return s;
}
/// The operator of Eq. (SS2) assembled on the set, with the spiky kernel of radius 3.1 dl.
ImplicitViscousOperator<2> assembled(const RandomSet& s, Real dl, Real dt) {
  const mps::Kernel kernel{mps::KernelType::spiky, 3.1 * dl};
  const auto lc = mps::lattice_constants<2>(kernel, dl);
  mps::CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), kernel.re);
  grid.build(s.x);
  const ViscousInput<2> in{grid, s.x, s.u, s.eta, s.wall, kernel, lc.n0, lc.lambda};
  ImplicitViscousOperator<2> op;
  op.assemble(in, s.rho, dt);
  return op;
}
}  // namespace

TEST_CASE("implicit viscosity: the matrix is symmetric positive definite and CG solves it") {
  for (unsigned seed : {1u, 2u, 3u}) {
    RandomSet s = random_set(400, seed);
    const mps::Kernel kernel{mps::KernelType::spiky, 0.155};
    const auto lc = mps::lattice_constants<2>(kernel, 0.05);
    mps::CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), kernel.re);
    grid.build(s.x);
    const ViscousInput<2> in{grid, s.x, s.u, s.eta, s.wall, kernel, lc.n0, lc.lambda};
    ImplicitViscousOperator<2> op;
    const Real dt = 1e-3;
    op.assemble(in, s.rho, dt);
    const std::size_t m = op.rows();
    REQUIRE(m > 300);
    Eigen::MatrixXd A(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    for (std::size_t r = 0; r < m; ++r)
      for (std::size_t c = 0; c < m; ++c)
        A(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = op.entry(r, c);
    // Symmetric exactly: c_ij is computed from the same pair in both rows.
    CHECK((A - A.transpose()).cwiseAbs().maxCoeff() == 0.0);
    // Positive definite: the Cholesky factorisation exists (and the matrix is diagonally dominant).
    Eigen::LLT<Eigen::MatrixXd> llt(A);
    CHECK(llt.info() == Eigen::Success);
    for (std::size_t r = 0; r < m; ++r) {
      const auto ri = static_cast<Eigen::Index>(r);
      CHECK(A(ri, ri) >= A.row(ri).cwiseAbs().sum() - A(ri, ri));
    }
    // Solve with CG and compare with the dense solution of the same system.
    for (const auto pc : {ImplicitPreconditioner::jacobi, ImplicitPreconditioner::block_sgs}) {
      CAPTURE(option_name(pc));
      std::vector<Vec<2>> b = s.u, u(s.u.size(), Vec<2>::Zero());
      ImplicitSolverSettings settings;
      settings.relative_tolerance = 1e-12;
      settings.max_iterations = 2000;
      settings.preconditioner = pc;
      const ImplicitSolveReport rep = op.solve(b, u, settings);
      CHECK(rep.converged);
      CHECK(rep.relative_residual <= 1e-12);
      // The right-hand side built independently of the operator: rho_i b_i / dt plus, for each
      // wall neighbour j, c_ij u_j with eta_j = eta_i (so eta_i eta_j / (eta_i + eta_j) = eta_i / 2).
      Eigen::MatrixXd rhs(static_cast<Eigen::Index>(m), 2);
      Eigen::MatrixXd sol(static_cast<Eigen::Index>(m), 2);
      const Real k = 4.0 * 2 / (lc.lambda * lc.n0);
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const Index r = op.row_of(i);
        if (r < 0) continue;
        Vec<2> row = s.rho[i] / dt * b[i];
        for (std::size_t j = 0; j < s.x.size(); ++j) {
          const Real dist = (s.x[j] - s.x[i]).norm();
          if (j != i && s.wall[j] && dist < kernel.re) row += k * (s.eta[i] / 2) * kernel(dist) * s.u[j];
        }
        rhs.row(r) = row.transpose();
        sol.row(r) = u[i].transpose();
      }
      const Eigen::MatrixXd dense = llt.solve(rhs);
      CHECK((dense - sol).cwiseAbs().maxCoeff() <= 1e-9 * sol.cwiseAbs().maxCoeff());
      // The reported residual is the true one of the returned solution, per component.
      const Eigen::MatrixXd residual = A * sol - rhs;
      for (int axis = 0; axis < 2; ++axis) CHECK(residual.col(axis).norm() <= 1e-12 * rhs.norm());
    }
  }
}

TEST_CASE("implicit viscosity: a uniform velocity with walls moving alike is a fixed point") {
  // With every particle (walls included) at velocity U, sum_j c_ij (u_j - u_i) = 0, so the
  // solution of rho u / dt - sum c (u_j - u_i) = rho U / dt is u = U, whatever the viscosities.
  RandomSet s = random_set(300, 7);
  for (auto& v : s.u) v = Vec<2>(0.3, -0.2);
  const mps::Kernel kernel{mps::KernelType::spiky, 0.155};
  const auto lc = mps::lattice_constants<2>(kernel, 0.05);
  mps::CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), kernel.re);
  grid.build(s.x);
  const ViscousInput<2> in{grid, s.x, s.u, s.eta, s.wall, kernel, lc.n0, lc.lambda};
  ImplicitViscousOperator<2> op;
  op.assemble(in, s.rho, 1.0);  // a huge dt: the viscous part dominates
  for (const auto pc : {ImplicitPreconditioner::jacobi, ImplicitPreconditioner::block_sgs}) {
    CAPTURE(option_name(pc));
    std::vector<Vec<2>> u(s.u.size(), Vec<2>::Zero());
    ImplicitSolverSettings settings;
    settings.relative_tolerance = 1e-13;
    settings.max_iterations = 5000;
    settings.preconditioner = pc;
    const ImplicitSolveReport rep = op.solve(s.u, u, settings);
    CHECK(rep.converged);
    for (std::size_t i = 0; i < u.size(); ++i)
      if (!s.wall[i]) CHECK((u[i] - Vec<2>(0.3, -0.2)).norm() <= 1e-9);
  }
}

TEST_CASE("implicit viscosity: CG on several blocks gives the same bits on 1, 2 and 3 threads, solve after solve") {
  // Both preconditioners: block Gauss-Seidel's blocks are the reduction blocks, each swept by one
  // thread, so its bits must not depend on the thread count either.
  for (const auto pc : {ImplicitPreconditioner::jacobi, ImplicitPreconditioner::block_sgs}) {
    CAPTURE(option_name(pc));
    // 12,000 particles: about 10,800 rows, eleven reduction blocks of 1024 and far above the rows
    // under which the solve runs on one thread, so that the parallel region, its per-block partial
    // sums and its barriers are what runs. Twenty solves per thread count: a race between one
    // thread reading the partial sums and another writing the next ones made the threads leave the
    // CG loop at different iterations and wait for each other for ever (a hang the test's time
    // limit catches) or, had it not hung, would make the bits differ.
    RandomSet s = random_set(12000, 11);
    ImplicitViscousOperator<2> op = assembled(s, 0.005, 1e-2);
    REQUIRE(op.rows() > 8 * 1024);
    ImplicitSolverSettings settings;
    settings.relative_tolerance = 1e-10;
    settings.max_iterations = 2000;
    settings.preconditioner = pc;
    const int saved = omp_get_max_threads();
    std::vector<Vec<2>> reference;
    ImplicitSolveReport first;
    for (const int threads : {1, 2, 3}) {
      CAPTURE(threads);
      omp_set_num_threads(threads);
      for (int repeat = 0; repeat < 20; ++repeat) {
        std::vector<Vec<2>> u(s.u.size(), Vec<2>::Zero());
        const ImplicitSolveReport rep = op.solve(s.u, u, settings);
        REQUIRE(rep.converged);
        if (reference.empty()) {
          reference = u;
          first = rep;
          CHECK(rep.iterations > 5);  // a real solve, not a fixed point
        }
        CHECK(rep.iterations == first.iterations);
        CHECK(std::memcmp(u.data(), reference.data(), u.size() * sizeof(Vec<2>)) == 0);
      }
    }
    omp_set_num_threads(saved);
    // And the solution is the system's: A u = rhs to the tolerance, by the operator's own product.
    std::vector<Vec<2>> compact(op.rows()), product(op.rows());
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (op.row_of(i) >= 0) compact[static_cast<std::size_t>(op.row_of(i))] = reference[i];
    op.multiply(compact, product);
    Real residual2 = 0, rhs2 = 0;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::VectorXd rhs = op.right_hand_side(s.u, axis);
      for (std::size_t k = 0; k < op.rows(); ++k) {
        residual2 += std::pow(product[k][axis] - rhs[static_cast<Eigen::Index>(k)], 2);
        rhs2 += std::pow(rhs[static_cast<Eigen::Index>(k)], 2);
      }
    }
    CHECK(std::sqrt(residual2 / rhs2) <= 2e-10);
  }
}

TEST_CASE("implicit viscosity: block Gauss-Seidel needs fewer iterations than Jacobi and reaches the same solution") {
  // The same system as above (eleven blocks); Eisenstat's form of symmetric Gauss-Seidel is the
  // same preconditioned CG as applying M = (D + L) D^-1 (D + U) to the residual, which on a
  // diagonally dominant matrix like this one converges in about half the iterations of Jacobi,
  // where the rows are in cell order, as the simulation keeps them (numerics.sort_interval): a
  // block's rows are then neighbours. In random order a block holds few couplings of its own and
  // Gauss-Seidel within it does little more than Jacobi (measured: 91 against 97 iterations).
  RandomSet random = random_set(12000, 11);
  const Real re = 3.1 * 0.005;
  std::vector<std::size_t> order(random.x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto cell_of = [&](std::size_t i) {
    return std::pair{std::floor(random.x[i][1] / re), std::floor(random.x[i][0] / re)};
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cell_of(a) < cell_of(b); });
  RandomSet s;
  for (const std::size_t i : order) {
    s.x.push_back(random.x[i]);
    s.u.push_back(random.u[i]);
    s.eta.push_back(random.eta[i]);
    s.rho.push_back(random.rho[i]);
    s.wall.push_back(random.wall[i]);
  }
  ImplicitViscousOperator<2> op = assembled(s, 0.005, 1e-2);
  std::vector<Vec<2>> jacobi(s.u.size(), Vec<2>::Zero()), sgs(s.u.size(), Vec<2>::Zero());
  ImplicitSolverSettings settings;
  settings.relative_tolerance = 1e-10;
  settings.max_iterations = 2000;
  settings.preconditioner = ImplicitPreconditioner::jacobi;
  const ImplicitSolveReport rj = op.solve(s.u, jacobi, settings);
  settings.preconditioner = ImplicitPreconditioner::block_sgs;
  const ImplicitSolveReport rs = op.solve(s.u, sgs, settings);
  REQUIRE(rj.converged);
  REQUIRE(rs.converged);
  MESSAGE("iterations: Jacobi " << rj.iterations << ", block Gauss-Seidel " << rs.iterations);
  CHECK(rs.iterations <= 0.7 * static_cast<double>(rj.iterations));
  Real diff = 0, scale = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (op.row_of(i) >= 0) {
      diff = std::max(diff, (jacobi[i] - sgs[i]).cwiseAbs().maxCoeff());
      scale = std::max(scale, jacobi[i].cwiseAbs().maxCoeff());
    }
  CHECK(diff <= 1e-8 * scale);
}
