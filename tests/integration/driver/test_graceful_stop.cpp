// The graceful stop (docs/robustness.md, "Stopping a run"): SIGINT and SIGTERM (and SIGHUP) finish
// the current step, write the end-of-run files and a checkpoint, log the cause and exit 128 + the
// signal; a second signal stops at once. No temporary file is left behind by either.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::slurp;
using wcmps::testing::test_scene;

namespace {

// Starts the driver on a long run of the collapse, waits until it has written its first
// diagnostics, sends `signals` (spaced by `gap`), and returns the exit status (128 + signal when
// killed by it) and how long it took after the first signal. `held`: the signals are sent while the
// process is stopped (SIGSTOP) and it is continued after them, so that all of them are pending when
// it runs again and are delivered before it runs one more instruction of the step.
struct Stopped {
  int exit_code = -1;
  double seconds_after_signal = 0;
};

Stopped run_and_signal(const fs::path& out, const std::vector<int>& signals, std::chrono::milliseconds gap,
                       bool held = false) {
  const pid_t pid = wcmps::testing::start_driver(
      {"run", test_scene("tiny_collapse.json").string(), "-o", out.string(), "--quiet", "--threads", "1", "--set",
       "time.t_end=100", "--set", "output.interval=0.005", "--set", "output.front={\"phase\":\"beads\"}"});
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(out / "diagnostics.csv") && std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // well into the stepping
  const auto signalled = std::chrono::steady_clock::now();
  if (held) {
    ::kill(pid, SIGSTOP);
    int status = 0;
    REQUIRE(::waitpid(pid, &status, WUNTRACED) == pid);
    REQUIRE(WIFSTOPPED(status));
  }
  for (std::size_t k = 0; k < signals.size(); ++k) {
    if (k) std::this_thread::sleep_for(gap);
    ::kill(pid, signals[k]);
  }
  if (held) ::kill(pid, SIGCONT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Stopped s;
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  s.seconds_after_signal = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  return s;
}

void no_temporary_files(const fs::path& out) {
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    CAPTURE(e.path().string());
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
  }
}

}  // namespace

TEST_CASE("graceful stop: SIGINT and SIGTERM finish the step, write the end files and a checkpoint") {
  for (const auto& [sig, name] :
       std::vector<std::pair<int, std::string>>{{SIGINT, "SIGINT"}, {SIGTERM, "SIGTERM"}, {SIGHUP, "SIGHUP"}}) {
    CAPTURE(name);
    const OutputTestFolder tmp("graceful_stop");
    const fs::path out = tmp / "out";
    const Stopped s = run_and_signal(out, {sig}, std::chrono::milliseconds(0));
    CHECK(s.exit_code == 128 + sig);
    CHECK(s.seconds_after_signal < 30);
    // The end-of-run files: the collapse recorder's deposit, the last state, the diagnostics.
    CHECK(fs::exists(out / "deposit.csv"));
    CHECK(fs::exists(out / "diagnostics.csv"));
    const std::string log = slurp(out / "log.txt");
    WCMPS_CHECK_CONTAINS(log, "stopped by " + name);
    WCMPS_CHECK_CONTAINS(log, "--restart latest");
    std::vector<fs::path> checkpoints;
    for (const auto& e : fs::directory_iterator(out / "checkpoints"))
      if (e.path().extension() == ".wcp") checkpoints.push_back(e.path());
    REQUIRE(checkpoints.size() == 1);
    no_temporary_files(out);
    // And the run goes on from there, five steps more.
    const std::string stem = checkpoints[0].stem().string();  // checkpoint_NNNNNN
    const long steps = std::stol(stem.substr(stem.find('_') + 1));
    CHECK(steps > 0);
    const auto r = wcmps::testing::run_driver({"run", test_scene("tiny_collapse.json").string(), "-o", out.string(),
                                               "--quiet", "--threads", "1", "--set", "time.t_end=100", "--set",
                                               "output.interval=0.005", "--set", "output.front={\"phase\":\"beads\"}",
                                               "--restart", "latest", "--max-steps", std::to_string(steps + 5)});
    CAPTURE(r.err);
    CHECK(r.exit_code == 0);
  }
}

TEST_CASE("graceful stop: a second signal stops at once, leaving no temporary file") {
  const OutputTestFolder tmp("second_signal");
  const fs::path out = tmp / "out";
  const Stopped s = run_and_signal(out, {SIGINT, SIGINT}, std::chrono::milliseconds(1));
  CHECK((s.exit_code == 130));
  no_temporary_files(out);
}

TEST_CASE("graceful stop: a second signal stops before the step is finished (no checkpoint, no end files)") {
  // SIGINT and SIGTERM both pending when the stopped process continues: the first asks for the
  // graceful stop, the second ends the process inside its handler, before the step goes on. So
  // nothing of the graceful path may exist: no checkpoint, no deposit, no "stopped by" in the log.
  const OutputTestFolder tmp("second_signal_at_once");
  const fs::path out = tmp / "out";
  const Stopped s = run_and_signal(out, {SIGINT, SIGTERM}, std::chrono::milliseconds(0), true);
  CHECK((s.exit_code == 130 || s.exit_code == 143));
  CHECK_FALSE(fs::exists(out / "deposit.csv"));
  if (fs::exists(out / "checkpoints"))
    for (const auto& e : fs::directory_iterator(out / "checkpoints")) {
      CAPTURE(e.path().string());
      CHECK(e.path().extension() != ".wcp");
    }
  CHECK(slurp(out / "log.txt").find("stopped by") == std::string::npos);
  no_temporary_files(out);
}

TEST_CASE("I/O failure: a write that fails (as on a full disk) exits 4 and is logged in log.txt too") {
  // A file-size limit of 64 KiB stands in for a full disk: a write past it fails with EFBIG (the
  // SIGXFSZ it would raise is ignored, as a full disk raises none).
  const OutputTestFolder tmp("full_disk");
  const fs::path out = tmp / "out";
  const std::string command = fmt::format(
      "bash -c 'trap \"\" XFSZ; ulimit -f 64; exec \"{}\" run \"{}\" -o \"{}\" --quiet --threads 1 --set "
      "\"output.formats=[\\\"vtu\\\",\\\"csv\\\"]\" --set output.interval=0.001' > /dev/null 2>&1",
      WCMPS_DRIVER_EXE, test_scene("tiny_collapse.json").string(), out.string());
  const int status = std::system(command.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 4);
  const std::string log = slurp(out / "log.txt");
  WCMPS_CHECK_CONTAINS(log, "I/O failure: ");
  no_temporary_files(out);
}
