// `wcmps sweep SWEEP.json -o OUT`: checks every run's scene before any starts (bad input: exit 2,
// nothing written), then runs them, N at a time, each as `wcmps run` into OUT/runs/NAME, keeping
// OUT/sweep.csv and OUT/summary.md current after each; on the same OUT again it resumes (finished
// runs are kept, an interrupted one continues from its checkpoint). docs/sweep.md.
#include "cli.hpp"

#include "logging.hpp"
#include "signals.hpp"
#include "sweep_plan.hpp"
#include "sweep_process.hpp"
#include "sweep_table.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/run_lock.hpp"
#include "wcmps/scene/json_text.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <thread>

#ifndef WCMPS_SOURCE_SCRIPTS_DIR
#define WCMPS_SOURCE_SCRIPTS_DIR ""
#endif

namespace wcmps::cli {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

constexpr auto poll_interval = std::chrono::milliseconds(20);

std::string duration_text(double s) {
  if (!(s >= 0)) return "-";
  const auto t = static_cast<long long>(s + 0.5);
  if (t < 60) return fmt::format("{}s", t);
  if (t < 3600) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
}

// The first line of the last "wcmps: ..." message in a run's console output: why it stopped.
std::string failure_reason(const fs::path& console, int exit_code) {
  std::ifstream in(console);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("wcmps: ", 0) == 0 || line.rfind("wcmps sweep: ", 0) == 0) last = line;
  if (last.rfind("wcmps: ", 0) == 0) last = last.substr(7);
  if (last.empty()) {
    switch (exit_code) {
      case exit_bad_input: return "bad input (exit 2)";
      case exit_numerical: return "numerical failure (exit 3)";
      case exit_io: return "I/O failure (exit 4)";
      default: return fmt::format("exit {}", exit_code);
    }
  }
  return shorten(last, 300);
}

bool has_checkpoint(const fs::path& run) {
  std::error_code ec;
  if (!fs::is_directory(run / "checkpoints", ec)) return false;
  for (const auto& entry : fs::directory_iterator(run / "checkpoints", ec))
    if (entry.path().extension() == ".wcp") return true;
  return false;
}

// Every run's scene through the loader, the size check and the simulation's set-up (what only
// the models and the particles can tell: a plugin's own requirements, bodies in the domain), as
// `wcmps check` does, before any run starts; each run's estimated memory, in the plan's order.
std::vector<double> check_every_run(const Options& o, const SweepPlan& plan) {
  std::vector<double> bytes;
  for (const SweepRun& run : plan.runs) {
    try {
      Registry registry;
      PluginLoader loader(registry);
      const Scene scene = load_scene(plan.scene, run.overrides, registry, loader);
      bytes.push_back(check_run_size(o, scene, registry).size.bytes);
      if (scene.dimension == 2) {
        const Simulation<2> probe(scene, registry);
      } else {
        const Simulation<3> probe(scene, registry);
      }
    } catch (const InputError& e) {
      throw InputError(
          fmt::format("sweep file {}: {} (run {}): {}", plan.file.string(), run.origin, run.name, e.what()));
    }
  }
  return bytes;
}

// What the log says when the N largest runs would not fit together: the sweep then starts a run
// only beside running ones it fits with (docs/sweep.md, "Running").
void warn_if_jobs_do_not_fit(const std::vector<double>& bytes, int jobs, const std::optional<MemoryLimit>& limit) {
  if (!limit || jobs < 2) return;
  std::vector<double> largest = bytes;
  std::sort(largest.begin(), largest.end(), std::greater<>());
  largest.resize(std::min(largest.size(), static_cast<std::size_t>(jobs)));
  double together = 0;
  for (double b : largest) together += b;
  if (together > limit->bytes)
    spdlog::warn(
        "sweep: --jobs {}: the {} largest runs need about {} together, more than the {} of {}; a run starts "
        "only when its estimate fits beside those running, so fewer than {} may run at once",
        jobs, largest.size(), format_bytes(together), format_bytes(limit->bytes), limit->source, jobs);
}

// OUT for this sweep: new, empty, or the folder of this same sweep (then it resumes). InputError
// when it holds something else, before anything is written.
bool prepare_output(const fs::path& out, const SweepPlan& plan) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return false;
  if (!fs::is_directory(out, ec))
    throw InputError(fmt::format("output folder {}: exists and is not a folder", out.string()));
  const fs::path recorded = out / "sweep_plan.json";
  if (!fs::exists(recorded, ec)) {
    if (fs::is_empty(out, ec)) return false;
    throw InputError(
        fmt::format("output folder {}: is not empty and holds no sweep (no sweep_plan.json); choose "
                    "another folder",
                    out.string()));
  }
  const Json before = read_json_file(recorded);
  if (!before.is_object() || !before.contains("scene") || !before["scene"].is_string())
    throw InputError(fmt::format("{}: not the plan of a wcmps sweep; choose another folder", recorded.string()));
  const Json now = plan.as_json();
  if (before["scene"] != now["scene"])
    throw InputError(fmt::format("output folder {}: holds a sweep of another scene ({}); choose another folder",
                                 out.string(), before["scene"].get<std::string>()));
  if (!before.contains("runs") || before["runs"] != now["runs"] ||
      before.value("max_steps", Json()) != now["max_steps"]) {
    std::string which = "its list of runs";
    if (before.contains("runs") && before["runs"].is_array())
      for (std::size_t k = 0; k < now["runs"].size(); ++k)
        if (k >= before["runs"].size() || before["runs"][k] != now["runs"][k]) {
          which = fmt::format("run {}", now["runs"][k]["name"].get<std::string>());
          break;
        }
    throw InputError(
        fmt::format("output folder {}: holds another sweep ({} differs from this sweep file's); "
                    "choose another folder to run this one",
                    out.string(), which));
  }
  return true;
}

fs::path plot_script() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (const fs::path& candidate : {exe.parent_path().parent_path() / "share" / "wcmps" / "scripts" / "sweep_pareto.py",
                                    fs::path(WCMPS_SOURCE_SCRIPTS_DIR) / "sweep_pareto.py"})
    if (!candidate.empty() && fs::is_regular_file(candidate, ec)) return candidate;
  return {};
}

// pareto.png by scripts/sweep_pareto.py under Debian's Python (python3-matplotlib); what happened, for the summary.
std::string make_plot(const fs::path& out) {
  const fs::path script = plot_script();
  const fs::path python = "/usr/bin/python3";
  if (script.empty()) return "pareto.png not made: sweep_pareto.py not found beside this wcmps";
  const std::string by_hand = fmt::format("`{} {} {}`", python.string(), script.string(), out.string());
  std::error_code ec;
  if (!fs::exists(python, ec)) return "pareto.png not made: no " + python.string() + "; make it with " + by_hand;
  const pid_t pid = start_child(python, {script.string(), out.string()}, out / "pareto.log");
  for (;;) {
    if (const auto e = poll_children(); e && e->pid == pid) {
      if (e->exit_code == 0) return "`pareto.png` (" + by_hand + ")";
      return fmt::format("pareto.png not made ({} exited {}, see pareto.log); make it with {}",
                         script.filename().string(), e->exit_code, by_hand);
    }
    std::this_thread::sleep_for(poll_interval);
  }
}

}  // namespace

int sweep_command(const Options& o) {
  setup_console_logging(o.log_level, o.quiet);
  const SweepPlan plan = read_sweep_plan(o.scene);
  const std::vector<double> run_bytes = check_every_run(o, plan);
  if (o.check_only) {
    warn_if_jobs_do_not_fit(run_bytes, o.jobs.value_or(1), memory_limit(o));
    for (const SweepRun& run : plan.runs) {
      std::string set;
      for (const std::string& a : run.overrides) set += " --set '" + a + "'";
      fmt::print("{}:{}\n", run.name, set);
    }
    fmt::print(stderr, "{}: valid, {} runs of {}\n", plan.file.string(), plan.runs.size(), plan.scene.string());
    return exit_ok;
  }
  const fs::path out = o.output;
  const bool resuming = prepare_output(out, plan);

  const int jobs = o.jobs.value_or(1);
  const int threads = o.threads.value_or(std::max(1, omp_get_num_procs() / jobs));
  const std::optional<MemoryLimit> memory = memory_limit(o);  // for the runs running at once, together
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  if (ec) throw IoError(fmt::format("output folder {}: cannot be created: {}", (out / "runs").string(), ec.message()));
  // One sweep per folder, as one run per run folder (docs/robustness.md, "One run per output folder").
  const output::RunLock lock(out);
  output::write_file_atomically(out / "sweep_plan.json", plan.as_json().dump(2) + "\n");
  add_log_file(out / "sweep_log.txt", resuming);
  warn_if_jobs_do_not_fit(run_bytes, jobs, memory);
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw IoError(fmt::format("cannot find this program's file (/proc/self/exe): {}", ec.message()));
  const std::string run_as = fmt::format("{} at a time, {} thread{} each{}", jobs, threads, threads == 1 ? "" : "s",
                                         o.fixed_threads ? ", fixed" : "");
  const std::string machine = fmt::format("this machine: {} CPUs", omp_get_num_procs());

  // What is known of each run: finished ones are kept, the others run (again).
  std::vector<SweepRow> rows;
  std::deque<std::size_t> pending;
  for (std::size_t k = 0; k < plan.runs.size(); ++k) {
    SweepRow row{plan.runs[k], {}, {}};
    row.record.overrides = row.run.overrides;
    const fs::path record = out / "runs" / (row.run.name + ".json");
    if (fs::exists(record, ec)) {
      try {
        row.record = RunRecord::from_json(read_json_file(record));
      } catch (const std::exception& e) {
        throw InputError(fmt::format("{}: not a run record of wcmps sweep ({}); remove it to run {} again",
                                     record.string(), e.what(), row.run.name));
      }
    }
    if (row.record.status == "done" || row.record.status == "failed")
      row.figures = read_run_figures(out / "runs" / row.run.name);
    else
      pending.push_back(k);
    rows.push_back(std::move(row));
  }
  spdlog::info("sweep {}: {} runs of {} ({}, {}), {} to run{}", plan.file.string(), rows.size(), plan.scene.string(),
               run_as, machine, pending.size(),
               resuming ? fmt::format(", {} kept from before", rows.size() - pending.size()) : "");
  write_sweep_results(plan, rows, out, machine, "made when the sweep ends");

  install_stop_handlers();
  struct Running {
    std::size_t row;
    Clock::time_point started;
  };
  std::map<pid_t, Running> running;
  bool asked_to_stop = false;
  const auto sweep_start = Clock::now();
  double finished_wall = 0;
  int finished_here = 0;
  std::size_t done_count = rows.size() - pending.size();
  while (!pending.empty() || !running.empty()) {
    if (stop_signal().load() && !asked_to_stop) {
      asked_to_stop = true;
      spdlog::warn("sweep: {} received: asking the {} running run{} to stop after their step",
                   signal_name(stop_signal()), running.size(), running.size() == 1 ? "" : "s");
      for (const auto& [pid, r] : running) ask_to_stop(pid);
      pending.clear();
    }
    while (!asked_to_stop && static_cast<int>(running.size()) < jobs && !pending.empty()) {
      // The first pending run whose estimate fits beside the running ones' (any run when none runs).
      double in_use = 0;
      for (const auto& [pid, r] : running) in_use += run_bytes[r.row];
      const auto fits = std::find_if(pending.begin(), pending.end(), [&](std::size_t k) {
        return running.empty() || !memory || in_use + run_bytes[k] <= memory->bytes;
      });
      if (fits == pending.end()) break;
      const std::size_t k = *fits;
      pending.erase(fits);
      SweepRow& row = rows[k];
      const fs::path dir = out / "runs" / row.run.name;
      std::vector<std::string> args{"run",       plan.scene.string(),    "-o", dir.string(), "--quiet",
                                    "--threads", std::to_string(threads)};
      if (o.fixed_threads) args.emplace_back("--fixed-threads");
      if (o.max_memory) args.insert(args.end(), {"--max-memory", fmt::format("{:.0f}", *o.max_memory)});
      if (plan.max_steps) args.insert(args.end(), {"--max-steps", std::to_string(*plan.max_steps)});
      const bool restart = fs::exists(dir, ec) && has_checkpoint(dir);
      if (restart)
        args.insert(args.end(), {"--restart", "latest"});
      else if (fs::exists(dir, ec))
        args.emplace_back("--overwrite");  // begun, no checkpoint yet: from the start
      for (const std::string& a : row.run.overrides) args.insert(args.end(), {"--set", a});
      fs::remove(dir / "summary.json", ec);  // an earlier attempt's: this attempt's outcome only
      const pid_t pid = start_child(exe, args, out / "runs" / (row.run.name + ".console.txt"));
      running[pid] = {k, Clock::now()};
      row.record.status = "running";  // in sweep.csv while it runs; its record on disk keeps the last outcome
      spdlog::info("sweep: {} started{}", row.run.name, restart ? " (continues from its last checkpoint)" : "");
    }
    const auto ended = poll_children();
    if (!ended) {
      std::this_thread::sleep_for(poll_interval);
      continue;
    }
    const auto it = running.find(ended->pid);
    if (it == running.end()) continue;
    SweepRow& row = rows[it->second.row];
    const double wall = std::chrono::duration<double>(Clock::now() - it->second.started).count();
    running.erase(it);
    const fs::path dir = out / "runs" / row.run.name;
    RunRecord& rec = row.record;
    rec.exit_code = ended->exit_code;
    rec.signal = ended->signal;
    rec.wall_seconds += wall;
    rec.cpu_seconds += ended->cpu_seconds;
    rec.peak_rss_kib = std::max(rec.peak_rss_kib, ended->peak_rss_kib);
    ++rec.attempts;
    rec.run_as = run_as;
    row.figures = read_run_figures(dir);
    const bool graceful_stop = ended->exit_code == 129 || ended->exit_code == 130 || ended->exit_code == 143;
    if (ended->exit_code == 0) {
      rec.status = "done";
      rec.reason = row.figures.stopped_by;
    } else if (graceful_stop || (ended->signal && asked_to_stop)) {
      rec.status = "interrupted";
      rec.reason = fmt::format("stopped by a signal (exit {}); the sweep run again on this folder continues it",
                               ended->exit_code);
    } else {
      rec.status = "failed";
      rec.reason = ended->signal ? fmt::format("killed by signal {}", ended->signal)
                                 : failure_reason(out / "runs" / (row.run.name + ".console.txt"), ended->exit_code);
    }
    output::write_file_atomically(out / "runs" / (row.run.name + ".json"), rec.to_json().dump(2) + "\n");
    write_sweep_results(plan, rows, out, machine, "made when the sweep ends");
    if (rec.status != "interrupted") {
      ++done_count;
      ++finished_here;
      finished_wall += wall;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - sweep_start).count();
    const double eta = finished_here
                           ? finished_wall / finished_here * static_cast<double>(pending.size() + running.size()) / jobs
                           : -1;
    const std::string line = fmt::format("sweep: {}/{} finished, {} running; {} {} in {:.1f} s{}; elapsed {}, ETA {}",
                                         done_count, rows.size(), running.size(), row.run.name, rec.status, wall,
                                         rec.status == "done" ? "" : " (" + rec.reason + ")", duration_text(elapsed),
                                         asked_to_stop ? std::string("-") : duration_text(eta));
    spdlog::info("{}", line);
  }

  const std::string note = asked_to_stop ? std::string("not made: the sweep was stopped") : make_plot(out);
  write_sweep_results(plan, rows, out, machine, note);
  std::size_t failed = 0;
  for (const SweepRow& row : rows) failed += row.record.status == "failed" ? 1 : 0;
  if (asked_to_stop) {
    spdlog::warn("sweep stopped: {} of {} runs finished; continue with: wcmps sweep {} -o {}", done_count, rows.size(),
                 plan.file.string(), out.string());
    return 128 + stop_signal().load();
  }
  spdlog::info("sweep done: {} runs, {} failed; {} and {}", rows.size(), failed, (out / "sweep.csv").string(),
               (out / "summary.md").string());
  return exit_ok;
}

}  // namespace wcmps::cli
