// wcmps_bench: throughput of the solver on the dam break of configs/dam_break.json.
//
// For every particle count (the particle spacing is scaled, the geometry kept) and every OpenMP
// thread count it builds a fresh simulation, runs a few warm-up steps, then times a fixed number
// of steps as the run loop does them (time-step limit, step, guards) and prints:
//   - particles (phase + wall), steps, wall seconds, particle-steps per second;
//   - the split of the step time per phase from Simulation::timers() (StepTimers);
//   - the time to write one output (VTU + PVD through output::RunOutput, into a temporary folder);
//   - the thread speed-up (each thread count against the smallest one) measured in the same run.
// It asserts nothing: it is not a test. Usage: wcmps_bench --help.
#include "wcmps/base/errors.hpp"
#include "wcmps/base/version.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/json_text.hpp"
#include "wcmps/scene/scene.hpp"
#include "wcmps/simulation/simulation.hpp"
#include "wcmps/simulation/step_timers.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

using Clock = std::chrono::steady_clock;
constexpr int phase_count = static_cast<int>(Stage::count);

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CPU seconds of the whole process (every thread, spinning included) and the involuntary context
// switches so far: on a shared machine, cpu / wall tells how many cores the run actually got.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
// The process's peak resident set so far [bytes] (getrusage's ru_maxrss, in KiB on Linux).
double peak_rss_bytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return 1024.0 * static_cast<double>(ru.ru_maxrss);
}
long involuntary_switches() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_nivcsw;
}

// ---------------------------------------------------------------------------------------------
// Command line.

struct Options {
  fs::path scene = WCMPS_BENCH_DEFAULT_SCENE;
  std::vector<double> sizes;  // target phase-particle counts
  std::vector<int> threads;
  std::optional<long> steps;  // same for every size; else by size
  long warmup = 3;
  long repeat = 1;  // runs per case; the fastest is kept
  bool quick = false;
  bool write_output = true;
  fs::path json;
};

const char* usage =
    "usage: wcmps_bench [--sizes 1e4,1e5,1e6] [--threads 1,2] [--steps N] [--warmup N] [--repeat R]\n"
    "                   [--quick] [--no-output] [--scene FILE] [--json FILE]\n"
    "  --sizes    target numbers of phase particles (k and M suffixes allowed: 10k, 1M)\n"
    "  --threads  OpenMP thread counts; the speed-up is taken against the smallest\n"
    "  --steps    timed steps per case (default: 200 up to 20k particles, 50 up to 200k, 10 above)\n"
    "  --warmup   untimed steps before timing (default 3)\n"
    "  --repeat   runs of every case, thread counts interleaved; the fastest is reported (default 1)\n"
    "  --quick    CI-sized smoke: --sizes 1e4 --steps 20 --warmup 2 (explicit flags still win)\n"
    "  --no-output  skip the timing of one VTU output\n"
    "  --scene    scene file (default: the source tree's configs/dam_break.json)\n"
    "  --json     also write the figures as JSON to FILE\n";

[[noreturn]] void bad(const std::string& what) {
  fmt::print(stderr, "wcmps_bench: {}\n{}", what, usage);
  std::exit(1);
}

double parse_count(const std::string& flag, std::string text) {
  double scale = 1;
  if (!text.empty() && (text.back() == 'k' || text.back() == 'K'))
    scale = 1e3, text.pop_back();
  else if (!text.empty() && (text.back() == 'm' || text.back() == 'M'))
    scale = 1e6, text.pop_back();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(v > 0) || !std::isfinite(v))
    bad(fmt::format("{}: expected a positive number, found '{}'", flag, text));
  return v * scale;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  std::optional<std::vector<double>> sizes;
  std::optional<std::vector<int>> threads;
  std::optional<long> warmup;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) bad(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      fmt::print("{}", usage);
      std::exit(0);
    } else if (a == "--sizes") {
      sizes.emplace();
      for (const auto& s : split(value())) sizes->push_back(parse_count(a, s));
      if (sizes->empty()) bad("--sizes: no size given");
    } else if (a == "--threads") {
      threads.emplace();
      for (const auto& s : split(value())) {
        const double t = parse_count(a, s);
        if (t != std::floor(t) || t < 1 || t > 1024)
          bad(fmt::format("--threads: expected integers >= 1, found '{}'", s));
        threads->push_back(static_cast<int>(t));
      }
      if (threads->empty()) bad("--threads: no thread count given");
    } else if (a == "--steps") {
      const double s = parse_count(a, value());
      if (s != std::floor(s)) bad("--steps: expected an integer >= 1");
      o.steps = static_cast<long>(s);
    } else if (a == "--warmup") {
      const std::string v = value();
      const double s = v == "0" ? 0.0 : parse_count(a, v);
      if (s != std::floor(s)) bad("--warmup: expected an integer >= 0");
      warmup = static_cast<long>(s);
    } else if (a == "--repeat") {
      const double r = parse_count(a, value());
      if (r != std::floor(r)) bad("--repeat: expected an integer >= 1");
      o.repeat = static_cast<long>(r);
    } else if (a == "--quick") {
      o.quick = true;
    } else if (a == "--no-output") {
      o.write_output = false;
    } else if (a == "--scene") {
      o.scene = value();
    } else if (a == "--json") {
      o.json = value();
    } else {
      bad(fmt::format("unknown option '{}'", a));
    }
  }
  if (o.quick) {
    o.sizes = {1e4};
    if (!o.steps) o.steps = 20;
    o.warmup = 2;
  } else {
    o.sizes = {1e4, 1e5, 1e6};
  }
  o.threads = {1, 2};
  if (sizes) o.sizes = *sizes;
  if (threads) {
    o.threads = *threads;
    std::sort(o.threads.begin(), o.threads.end());
    o.threads.erase(std::unique(o.threads.begin(), o.threads.end()), o.threads.end());
  }
  if (warmup) o.warmup = *warmup;
  return o;
}

long default_steps(double size) {
  if (size <= 2e4) return 200;
  if (size <= 2e5) return 50;
  return 10;
}

// ---------------------------------------------------------------------------------------------
// Machine and run description.

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string m = line.substr(colon + 1);
        m.erase(0, m.find_first_not_of(" \t"));
        return m;
      }
    }
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// Scene scaling: the same geometry at another particle spacing.

// Phase particles the scene generates at its own spacing (a small simulation, built once).
std::size_t phase_particles_at(const Json& raw, const fs::path& source, const Registry& registry, Real spacing) {
  Json j = raw;
  j["particle_spacing"] = spacing;
  const Scene scene = validate_scene(j, source, registry);
  if (scene.dimension == 2) return Simulation<2>(scene, registry).generation().phase_particles;
  return Simulation<3>(scene, registry).generation().phase_particles;
}

// The spacing that gives about `target` phase particles: dl0 (N0 / target)^(1/D), rounded so that
// the first body's extent along x is a whole number of spacings (the lattice then fills it exactly).
Real spacing_for(double target, const Json& raw, Real dl0, std::size_t n0, int dim) {
  Real dl = dl0 * std::pow(static_cast<double>(n0) / target, 1.0 / dim);
  const Json& bodies = raw.at("bodies");
  if (!bodies.empty() && bodies[0].value("shape", std::string("box")) == "box" && bodies[0].contains("min") &&
      bodies[0].contains("max")) {
    const Real width = bodies[0]["max"][0].get<Real>() - bodies[0]["min"][0].get<Real>();
    if (width > 0) dl = width / std::max<Real>(1, std::round(width / dl));
  }
  return dl;
}

// ---------------------------------------------------------------------------------------------
// One case: a size and a thread count.

struct Case {
  double target = 0;
  Real spacing = 0;
  int threads = 0;
  std::size_t phase = 0, wall = 0;
  long warmup = 0, steps = 0;
  double setup_s = 0;   // building the simulation (particles, grid, initial state)
  double wall_s = 0;    // the timed steps: time-step limit + step + guards
  double step_s = 0;    // of which inside Simulation::step
  double extras_s = 0;  // of which time_step_limit() + check_guards() (the run loop's own passes)
  double cpu_s = 0;     // process CPU seconds over the timed steps
  long preempted = 0;   // involuntary context switches over the timed steps
  std::array<double, phase_count> phase_s{};
  double sim_time = 0;  // simulated time covered by the timed steps [s]
  double dt = 0;        // last time step [s]
  std::optional<double> output_s;
  std::uintmax_t output_bytes = 0;
  std::string fault;            // a guard's fault during the run, if any
  long cg_iterations = 0;       // implicit viscosity: CG iterations over the timed steps
  long cg_solves = 0;           // and solves
  std::size_t array_bytes = 0;  // the simulation's per-particle arrays (Simulation::memory_use)
  double peak_rss = 0;          // the process's peak RSS after this case [bytes]: cases run in order,
                                // so it is this case's only where it is the largest so far
  double neighbours = 0;        // mean neighbours within r_e of a phase particle, at the end
  std::vector<double> samples;  // wall seconds of every run of this case (--repeat)

  std::size_t total() const { return phase + wall; }
  double particle_steps_per_s() const { return wall_s > 0 ? static_cast<double>(steps) * total() / wall_s : 0; }
  double phase_particle_steps_per_s() const { return wall_s > 0 ? static_cast<double>(steps) * phase / wall_s : 0; }
  /// Neighbour pairs (i, j within r_e, i a phase particle) per second, counted once per step: the
  /// rate of one neighbour walk over the phase particles; the step walks several times.
  double neighbour_pairs_per_s() const { return phase_particle_steps_per_s() * neighbours; }
  double timers_total() const {
    double t = 0;
    for (double s : phase_s) t += s;
    return t;
  }
};

template <int D>
void run_case(const Scene& scene, const Registry& registry, const Options& o, const fs::path& tmp, Case& c) {
  omp_set_num_threads(c.threads);
  auto start = Clock::now();
  Simulation<D> sim(scene, registry);
  c.setup_s = seconds_since(start);
  c.phase = sim.generation().phase_particles;
  c.wall = sim.generation().wall_particles;
  const Real t_end = scene.time.t_end;

  auto one_step = [&](bool timed) {
    const auto t0 = Clock::now();
    (void)sim.time_step_limit();  // the run loop's dt-collapse check: one pass over the particles
    const auto t1 = Clock::now();
    sim.step(t_end - sim.time());
    const auto t2 = Clock::now();
    const auto fault = sim.check_guards();
    const auto t3 = Clock::now();
    if (fault && c.fault.empty())
      c.fault =
          fmt::format("{} at step {}: particle {}: {}", fault->cause, sim.steps(), fault->particle_id, fault->detail);
    if (timed) {
      c.extras_s += std::chrono::duration<double>((t1 - t0) + (t3 - t2)).count();
      c.step_s += std::chrono::duration<double>(t2 - t1).count();
    }
  };

  for (long k = 0; k < c.warmup && sim.time() < t_end; ++k) one_step(false);
  sim.timers().reset();
  (void)sim.take_solver_stats();
  const Real time0 = sim.time();
  const double cpu0 = process_cpu_seconds();
  const long switches0 = involuntary_switches();
  start = Clock::now();
  long done = 0;
  for (; done < c.steps && sim.time() < t_end; ++done) one_step(true);
  c.wall_s = seconds_since(start);
  c.cpu_s = process_cpu_seconds() - cpu0;
  c.preempted = involuntary_switches() - switches0;
  c.steps = done;
  for (int p = 0; p < phase_count; ++p)
    c.phase_s[static_cast<std::size_t>(p)] = sim.timers().seconds(static_cast<Stage>(p));
  c.sim_time = sim.time() - time0;
  c.dt = sim.last_time_step().dt;
  const auto solver = sim.take_solver_stats();
  c.cg_iterations = static_cast<long>(solver.iterations);
  c.cg_solves = static_cast<long>(solver.solves);
  for (const auto& a : sim.memory_use()) c.array_bytes += a.bytes;
  c.peak_rss = peak_rss_bytes();
  {  // neighbours within r_e at the end, on a copy of the grid rebuilt at the current positions
    mps::CellGrid<D> grid = sim.grid();
    const auto& x = sim.particles().position();
    grid.build(x);
    const Real re = sim.scene().resolved["numerics"]["re"].template get<Real>();
    std::size_t pairs = 0, targets = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (sim.particles().is_wall(i)) continue;
      ++targets;
      grid.for_each_neighbour(x, static_cast<Index>(i), re, [&](Index, const Vec<D>&, Real) { ++pairs; });
    }
    c.neighbours = targets ? static_cast<double>(pairs) / static_cast<double>(targets) : 0.0;
  }

  if (o.write_output) {
    const fs::path dir = tmp / fmt::format("case_{}_{}", c.phase, c.threads);
    output::RunOutput out(dir, true, {"vtu"});
    start = Clock::now();
    out.write_particles(0, sim.time(), sim.point_cloud());
    c.output_s = seconds_since(start);
    std::error_code ec;
    c.output_bytes = fs::file_size(dir / "particles" / "particles_000000.vtu", ec);
    fs::remove_all(dir, ec);
  }
}

// ---------------------------------------------------------------------------------------------
// Printing.

std::string si(double v) {
  if (v >= 1e9) return fmt::format("{:.2f} G", v / 1e9);
  if (v >= 1e6) return fmt::format("{:.2f} M", v / 1e6);
  if (v >= 1e3) return fmt::format("{:.1f} k", v / 1e3);
  return fmt::format("{:.0f}", v);
}

std::string size_label(double n) {
  if (n >= 1e6 && std::fmod(n, 1e6) == 0) return fmt::format("{:g}M", n / 1e6);
  if (n >= 1e3 && std::fmod(n, 1e3) == 0) return fmt::format("{:g}k", n / 1e3);
  return fmt::format("{:g}", n);
}

void print_tables(const std::vector<Case>& cases) {
  fmt::print("\n### Throughput\n\n");
  fmt::print(
      "| target | threads | phase + wall particles | dl [m] | steps | wall [s] | runs: min-max [s] | "
      "particle-steps/s | µs / particle-step | cores used | preempted | setup [s] | one VTU output [s] | "
      "VTU size [MB] |\n");
  fmt::print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Case& c : cases) {
    const double us = c.steps > 0 && c.total() > 0 ? 1e6 * c.wall_s / (static_cast<double>(c.steps) * c.total()) : 0;
    const auto [lo, hi] = std::minmax_element(c.samples.begin(), c.samples.end());
    const std::string spread = c.samples.size() > 1 ? fmt::format("{:.3f}-{:.3f}", *lo, *hi) : "-";
    fmt::print(
        "| {} | {} | {} + {} = {} | {:.4g} | {} | {:.3f} | {} | {}/s | {:.3f} | {:.2f} | {} | {:.2f} | {} | {} |\n",
        size_label(c.target), c.threads, c.phase, c.wall, c.total(), c.spacing, c.steps, c.wall_s, spread,
        si(c.particle_steps_per_s()), us, c.wall_s > 0 ? c.cpu_s / c.wall_s : 0.0, c.preempted, c.setup_s,
        c.output_s ? fmt::format("{:.3f}", *c.output_s) : "-",
        c.output_s ? fmt::format("{:.1f}", static_cast<double>(c.output_bytes) / 1e6) : "-");
  }

  fmt::print("\n### Implicit solve and memory\n\n");
  fmt::print(
      "| target | threads | CG solves | CG iterations per solve | predictor (CG) share | arrays held [B / particle] "
      "| peak RSS so far [MB] | peak RSS / particle [B] | neighbours per phase particle | neighbour pairs / s "
      "|\n");
  fmt::print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const Case& c : cases) {
    const double predictor = c.phase_s[static_cast<std::size_t>(Stage::predictor)];
    fmt::print(
        "| {} | {} | {} | {} | {:.1f}% | {:.0f} | {:.0f} | {:.0f} | {:.1f} | {} |\n", size_label(c.target), c.threads,
        c.cg_solves, c.cg_solves > 0 ? fmt::format("{:.1f}", static_cast<double>(c.cg_iterations) / c.cg_solves) : "-",
        c.wall_s > 0 ? 100 * predictor / c.wall_s : 0.0,
        c.total() > 0 ? static_cast<double>(c.array_bytes) / c.total() : 0.0, c.peak_rss / 1e6,
        c.total() > 0 ? c.peak_rss / static_cast<double>(c.total()) : 0.0, c.neighbours, si(c.neighbour_pairs_per_s()));
  }

  fmt::print("\n### Time per phase of the step (seconds over the timed steps, and percent of the wall time)\n\n");
  fmt::print("| target | threads |");
  for (int p = 0; p < phase_count; ++p) fmt::print(" {} |", stage_name(static_cast<Stage>(p)));
  fmt::print(" dt limit + guards | other |\n|---|---:|");
  for (int p = 0; p < phase_count + 2; ++p) fmt::print("---:|");
  fmt::print("\n");
  for (const Case& c : cases) {
    auto cell = [&](double s) { return fmt::format("{:.3f} ({:.1f}%)", s, c.wall_s > 0 ? 100 * s / c.wall_s : 0.0); };
    fmt::print("| {} | {} |", size_label(c.target), c.threads);
    for (double s : c.phase_s) fmt::print(" {} |", cell(s));
    // "other": inside step() but outside every timed phase (time-step limit inside step, loops'
    // set-up), plus the loop itself; small by construction.
    fmt::print(" {} | {} |\n", cell(c.extras_s), cell(std::max(0.0, c.wall_s - c.extras_s - c.timers_total())));
  }
}

struct Speedup {
  double target;
  int base_threads, threads;
  double wall;  // wall(base) / wall(threads)
  std::array<double, phase_count> phase{};
  double extras;
};

std::vector<Speedup> speedups(const std::vector<Case>& cases) {
  std::vector<Speedup> out;
  for (const Case& base : cases) {
    for (const Case& c : cases) {
      if (c.target != base.target || c.threads <= base.threads) continue;
      // Only against the smallest thread count of that size.
      bool smallest = true;
      for (const Case& other : cases)
        if (other.target == base.target && other.threads < base.threads) smallest = false;
      if (!smallest) continue;
      // Per step: the two cases may have run a different number of steps if t_end cut one short.
      auto per_step = [](double s, const Case& k) { return k.steps > 0 ? s / static_cast<double>(k.steps) : 0.0; };
      auto ratio = [&](double a, double b) { return per_step(b, c) > 0 ? per_step(a, base) / per_step(b, c) : 0.0; };
      Speedup s{
          base.target, base.threads, c.threads, ratio(base.wall_s, c.wall_s), {}, ratio(base.extras_s, c.extras_s)};
      for (std::size_t p = 0; p < s.phase.size(); ++p) s.phase[p] = ratio(base.phase_s[p], c.phase_s[p]);
      out.push_back(s);
    }
  }
  return out;
}

void print_speedups(const std::vector<Speedup>& sp) {
  if (sp.empty()) return;
  fmt::print("\n### Thread speed-up (same run; time per step at the base thread count / at N threads)\n\n");
  fmt::print("| target | threads | total | efficiency |");
  for (int p = 0; p < phase_count; ++p) fmt::print(" {} |", stage_name(static_cast<Stage>(p)));
  fmt::print(" dt limit + guards |\n|---|---|---:|---:|");
  for (int p = 0; p < phase_count + 1; ++p) fmt::print("---:|");
  fmt::print("\n");
  for (const Speedup& s : sp) {
    fmt::print("| {} | {} vs {} | {:.2f} | {:.0f}% |", size_label(s.target), s.threads, s.base_threads, s.wall,
               100 * s.wall * s.base_threads / s.threads);
    for (double r : s.phase) fmt::print(" {:.2f} |", r);
    fmt::print(" {:.2f} |\n", s.extras);
  }
}

Json to_json(const Options& o, const std::vector<Case>& cases, const std::vector<Speedup>& sp,
             const std::string& date) {
  Json j;
  j["benchmark"] = "wcmps_bench dam break";
  j["date"] = date;
  j["scene"] = fs::absolute(o.scene).string();
  j["version"] = version();
  j["git_revision"] = git_revision();
  j["compiler"] = compiler_description();
  j["cpu"] = cpu_model();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["omp_num_procs"] = omp_get_num_procs();
  Json arr = Json::array();
  for (const Case& c : cases) {
    Json k;
    k["target_phase_particles"] = c.target;
    k["particle_spacing"] = c.spacing;
    k["threads"] = c.threads;
    k["phase_particles"] = c.phase;
    k["wall_particles"] = c.wall;
    k["warmup_steps"] = c.warmup;
    k["steps"] = c.steps;
    k["setup_seconds"] = c.setup_s;
    k["wall_seconds"] = c.wall_s;
    k["wall_seconds_of_every_run"] = c.samples;
    k["step_seconds"] = c.step_s;
    k["dt_limit_and_guards_seconds"] = c.extras_s;
    k["process_cpu_seconds"] = c.cpu_s;
    k["involuntary_context_switches"] = c.preempted;
    k["particle_steps_per_second"] = c.particle_steps_per_s();
    k["phase_particle_steps_per_second"] = c.phase_particle_steps_per_s();
    Json ph;
    for (int p = 0; p < phase_count; ++p) {
      const double s = c.phase_s[static_cast<std::size_t>(p)];
      ph[std::string(stage_name(static_cast<Stage>(p)))] = {{"seconds", s},
                                                            {"percent", c.wall_s > 0 ? 100 * s / c.wall_s : 0.0}};
    }
    k["phases"] = ph;
    k["simulated_seconds"] = c.sim_time;
    k["last_dt"] = c.dt;
    k["cg_iterations"] = c.cg_iterations;
    k["cg_solves"] = c.cg_solves;
    k["array_bytes_per_particle"] = c.total() > 0 ? static_cast<double>(c.array_bytes) / c.total() : 0.0;
    k["peak_rss_bytes_so_far"] = c.peak_rss;
    k["neighbours_per_phase_particle"] = c.neighbours;
    k["neighbour_pairs_per_second"] = c.neighbour_pairs_per_s();
    if (c.output_s) {
      k["vtu_output_seconds"] = *c.output_s;
      k["vtu_output_bytes"] = c.output_bytes;
    }
    if (!c.fault.empty()) k["fault"] = c.fault;
    arr.push_back(k);
  }
  j["cases"] = arr;
  Json sj = Json::array();
  for (const Speedup& s : sp) {
    Json k;
    k["target_phase_particles"] = s.target;
    k["base_threads"] = s.base_threads;
    k["threads"] = s.threads;
    k["speedup"] = s.wall;
    Json ph;
    for (int p = 0; p < phase_count; ++p)
      ph[std::string(stage_name(static_cast<Stage>(p)))] = s.phase[static_cast<std::size_t>(p)];
    k["phases"] = ph;
    k["dt_limit_and_guards"] = s.extras;
    sj.push_back(k);
  }
  j["speedups"] = sj;
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  // The solver logs through spdlog; keep stdout for the tables.
  spdlog::set_default_logger(spdlog::stderr_logger_mt("wcmps_bench"));
  spdlog::set_level(spdlog::level::warn);
  try {
    Registry registry;
    PluginLoader loader(registry);
    const Json raw0 = read_json_file(o.scene);
    loader.load_search_path(plugin_search_path(scene_plugin_paths(raw0, o.scene)));
    const Real dl0 = raw0.at("particle_spacing").get<Real>();
    const int dim = raw0.value("dimension", 2);
    const std::size_t n0 = phase_particles_at(raw0, o.scene, registry, dl0);

    const std::string date = now_iso();
    fmt::print("## wcmps_bench: {}\n\n", o.scene.filename().string());
    fmt::print("- date: {}; wcmps {} (git {}), {}\n", date, version(), git_revision(), compiler_description());
    fmt::print("- CPU: {}; {} hardware threads (omp_get_num_procs = {})\n", cpu_model(),
               std::thread::hardware_concurrency(), omp_get_num_procs());
    fmt::print("- scene spacing {} m gives {} phase particles; sizes scaled by the spacing, geometry kept\n", dl0, n0);
    fmt::print(
        "- each case: fresh simulation, {} warm-up steps, then the timed steps (dt limit + step + guards); "
        "{}\n",
        o.warmup, o.repeat > 1 ? fmt::format("fastest of {} runs, thread counts interleaved", o.repeat) : "one run");
    for (int t : o.threads)
      if (t > omp_get_num_procs())
        fmt::print("- note: {} threads requested on {} processors: the figures are oversubscribed\n", t,
                   omp_get_num_procs());
    std::fflush(stdout);

    const fs::path tmp = fs::temp_directory_path() / fmt::format("wcmps_bench_{}", static_cast<long>(::getpid()));
    std::vector<Case> cases;
    for (double target : o.sizes) {
      const Real dl = spacing_for(target, raw0, dl0, n0, dim);
      Json raw = raw0;
      raw["particle_spacing"] = dl;
      const Scene scene = validate_scene(raw, o.scene, registry);
      const std::size_t first = cases.size();
      // Repeats interleave the thread counts (1, 2, 1, 2, ...) so that every count samples the
      // same load of a shared machine; the fastest run of each case is kept.
      for (long r = 0; r < o.repeat; ++r) {
        for (std::size_t k = 0; k < o.threads.size(); ++k) {
          Case c;
          c.target = target;
          c.spacing = dl;
          c.threads = o.threads[k];
          c.warmup = o.warmup;
          c.steps = o.steps.value_or(default_steps(target));
          fmt::print(stderr, "wcmps_bench: {} particles, {} thread(s), {} + {} steps, run {}/{} ...",
                     size_label(target), c.threads, c.warmup, c.steps, r + 1, o.repeat);
          std::fflush(stderr);
          if (dim == 2)
            run_case<2>(scene, registry, o, tmp, c);
          else
            run_case<3>(scene, registry, o, tmp, c);
          fmt::print(stderr, " {:.2f} s, {}/s particle-steps{}\n", c.wall_s, si(c.particle_steps_per_s()),
                     c.fault.empty() ? "" : " (FAULT: " + c.fault + ")");
          if (r == 0) {
            c.samples = {c.wall_s};
            cases.push_back(c);
            continue;
          }
          Case& best = cases[first + k];
          best.samples.push_back(c.wall_s);
          if (best.output_s && c.output_s) c.output_s = std::min(*best.output_s, *c.output_s);
          if (c.fault.empty()) c.fault = best.fault;
          if (c.wall_s / std::max<long>(c.steps, 1) < best.wall_s / std::max<long>(best.steps, 1)) {
            c.samples = std::move(best.samples);
            best = std::move(c);
          } else if (c.output_s) {
            best.output_s = c.output_s;
          }
        }
      }
    }
    std::error_code ec;
    fs::remove_all(tmp, ec);

    print_tables(cases);
    const auto sp = speedups(cases);
    print_speedups(sp);
    for (const Case& c : cases)
      if (!c.fault.empty())
        fmt::print("\nnote: {} particles, {} threads: {}\n", size_label(c.target), c.threads, c.fault);
    if (!o.json.empty()) {
      std::ofstream out(o.json);
      out << to_json(o, cases, sp, date).dump(2) << "\n";
      if (!out) throw IoError(fmt::format("cannot write {}", o.json.string()));
      fmt::print(stderr, "wcmps_bench: figures written to {}\n", o.json.string());
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "wcmps_bench: {}\n", e.what());
    return 2;
  }
  return 0;
}
