// The preconditioners of the implicit viscous system (Eq. SS2 by backward Euler) on a real particle
// state: the scene is stepped a few times, then the system of the next step is solved by wcmps's
// CG with Jacobi and with block symmetric Gauss-Seidel (in turn, repeated), and by Eigen's
// ConjugateGradient with the diagonal and the IncompleteCholesky preconditioners. Prints
// iterations and seconds; asserts nothing.
//   wcmps_preconditioner_bench SCENE.json [--set PATH=JSON]... [--steps N] [--tolerance T] [--repeat R]
#include "wcmps/plugin/loader.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <fmt/format.h>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <array>

#include <chrono>
#include <string>
#include <vector>

using namespace wcmps;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Solver>
void run_eigen(const char* name, const Eigen::SparseMatrix<Real>& a, const std::vector<Eigen::VectorXd>& rhs,
               Real tol) {
  const auto t0 = std::chrono::steady_clock::now();
  Solver cg;
  cg.setTolerance(tol);
  cg.setMaxIterations(100000);
  cg.compute(a);
  const double setup = seconds_since(t0);
  int iterations = 0;
  Real error = 0;
  for (const auto& b : rhs) {
    Eigen::VectorXd x = cg.solve(b);
    iterations = std::max(iterations, static_cast<int>(cg.iterations()));
    error = std::max(error, cg.error());
  }
  fmt::print("| {} | {} | {:.3e} | {:.4f} | {:.4f} |\n", name, iterations, error, setup, seconds_since(t0));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(
        stderr,
        "usage: wcmps_preconditioner_bench SCENE.json [--set PATH=JSON]... [--steps N] [--tolerance T] [--repeat R]\n");
    return 2;
  }
  std::vector<std::string> overrides{"numerics.viscous_integration=implicit"};
  int steps = 5;
  Real tol = 1e-8;
  int repeat = 1;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--set")
      overrides.emplace_back(argv[i + 1]);
    else if (flag == "--steps")
      steps = std::stoi(argv[i + 1]);
    else if (flag == "--tolerance")
      tol = std::stod(argv[i + 1]);
    else if (flag == "--repeat")
      repeat = std::max(1, std::stoi(argv[i + 1]));
  }
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(argv[1], overrides, registry, loader);
  if (scene.dimension != 2) {
    fmt::print(stderr, "2-D scenes only\n");
    return 2;
  }
  Simulation<2> sim(scene, registry);
  for (int s = 0; s < steps; ++s) sim.step(1e300);
  // The system of the next step, from the current state (viscosity lagged from this step).
  auto& ps = sim.particles();
  std::vector<std::uint8_t> wall(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) wall[i] = ps.is_wall(i) ? 1 : 0;
  mps::CellGrid<2> grid = sim.grid();
  grid.build(ps.position());
  const ViscousInput<2> in{grid, ps.position(), ps.velocity(),    ps.field<Real>("viscosity"),
                           wall, sim.kernel(),  sim.context().n0, sim.context().lambda};
  const Real dt = sim.time_step_limit().dt;
  ImplicitViscousOperator<2> op;
  op.assemble(in, ps.density(), dt);
  std::vector<Eigen::VectorXd> rhs{op.right_hand_side(ps.velocity(), 0), op.right_hand_side(ps.velocity(), 1)};
  fmt::print("{} rows, {} non-zeros, dt = {:.3e} s, tolerance {:.0e}\n\n", op.rows(), op.matrix().nonZeros(), dt, tol);
  fmt::print(
      "| solver | iterations (max over components) | relative residual | setup [s] | total [s] "
      "|\n|---|---:|---:|---:|---:|\n");
  // wcmps's own CG, both preconditioners, in turn `repeat` times (a shared machine's load then
  // falls on both alike): the time is the mean over the repeats.
  const std::array<ImplicitPreconditioner, 2> kinds{ImplicitPreconditioner::jacobi, ImplicitPreconditioner::block_sgs};
  std::array<ImplicitSolveReport, 2> report;
  std::array<double, 2> seconds{0, 0};
  for (int k = 0; k < repeat; ++k)
    for (std::size_t c = 0; c < kinds.size(); ++c) {
      std::vector<Vec<2>> u(ps.size(), Vec<2>::Zero());
      const auto t0 = std::chrono::steady_clock::now();
      report[c] = op.solve(ps.velocity(), u, {tol, 100000, kinds[c]});
      seconds[c] += seconds_since(t0) / repeat;
    }
  for (std::size_t c = 0; c < kinds.size(); ++c)
    fmt::print(
        "| wcmps CG, {} (both components at once, cold start; {:.2f} us per iteration) | {} | {:.3e} | 0 | {:.4f} |\n",
        option_name(kinds[c]), 1e6 * seconds[c] / std::max<Index>(report[c].iterations, 1), report[c].iterations,
        report[c].relative_residual, seconds[c]);
  const Eigen::SparseMatrix<Real> a = op.matrix();
  run_eigen<Eigen::ConjugateGradient<Eigen::SparseMatrix<Real>, Eigen::Lower | Eigen::Upper,
                                     Eigen::DiagonalPreconditioner<Real>>>("Eigen CG, diagonal", a, rhs, tol);
  run_eigen<Eigen::ConjugateGradient<Eigen::SparseMatrix<Real>, Eigen::Lower | Eigen::Upper,
                                     Eigen::IncompleteCholesky<Real>>>("Eigen CG, incomplete Cholesky", a, rhs, tol);
  return 0;
}
