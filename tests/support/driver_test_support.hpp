#pragma once
// Runs the wcmps driver as a subprocess (fork + exec, no shell), with stdout and stderr captured
// to files, an optional working directory and environment, and a hard time limit. The child never
// sees the caller's WCMPS_PLUGIN_PATH unless the test sets it.
#include "support/csv_reader.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace wcmps::testing {

struct DriverResult {
  int exit_code = -1;  // the exit status; 128 + signal when killed
  std::string out;     // stdout
  std::string err;     // stderr
  bool timed_out = false;
  long peak_rss_kib = 0;  // the child's largest resident set size [KiB]
};

struct DriverOptions {
  std::filesystem::path cwd;                                            // empty: the test's
  std::vector<std::pair<std::string, std::optional<std::string>>> env;  // set (or unset: nullopt)
  double time_limit_s = 60;
  std::optional<rlim_t> file_size_limit = std::nullopt;  // RLIMIT_FSIZE [bytes] of the child (`ulimit -f`)
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `exe args...` (a driver of another build, say).
inline DriverResult run_executable(const std::string& exe, const std::vector<std::string>& args,
                                   const DriverOptions& options = {}) {
  static std::atomic<int> counter{0};
  const auto stem = std::filesystem::temp_directory_path() /
                    ("wcmps_driver_capture_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string out_file = stem.string() + ".out", err_file = stem.string() + ".err";

  std::vector<std::string> argv_strings{exe};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);

  // The child's environment, built before fork: the caller's minus WCMPS_PLUGIN_PATH and the
  // names the test sets or unsets, plus the ones it sets.
  std::vector<std::string> env_strings;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    bool drop = name == "WCMPS_PLUGIN_PATH";
    for (const auto& kv : options.env) drop = drop || kv.first == name;
    if (!drop) env_strings.push_back(entry);
  }
  for (const auto& [name, value] : options.env)
    if (value) env_strings.push_back(name + "=" + *value);
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);

  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (!options.cwd.empty() && ::chdir(options.cwd.c_str()) != 0) ::_exit(126);
    if (options.file_size_limit) {
      const rlimit limit{*options.file_size_limit, *options.file_size_limit};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(124);
    }
    const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || in < 0) ::_exit(125);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  DriverResult r;
  int status = 0;
  const auto start = std::chrono::steady_clock::now();
  rusage usage{};
  for (;;) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > options.time_limit_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  r.peak_rss_kib = usage.ru_maxrss;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  std::error_code ignored;
  std::filesystem::remove(out_file, ignored);
  std::filesystem::remove(err_file, ignored);
  INFO("driver timed out: " << args.front());
  CHECK_FALSE(r.timed_out);
  return r;
}

/// Runs `WCMPS_DRIVER_EXE args...`.
inline DriverResult run_driver(const std::vector<std::string>& args, const DriverOptions& options = {}) {
  return run_executable(WCMPS_DRIVER_EXE, args, options);
}

/// Starts `WCMPS_DRIVER_EXE args...` in the background, its output to /dev/null, for a test that
/// signals it; the caller waits for it (waitpid).
inline pid_t start_driver(const std::vector<std::string>& args) {
  std::vector<std::string> strings{WCMPS_DRIVER_EXE};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// A scene file of the test data.
inline std::filesystem::path test_scene(const std::string& name) {
  return std::filesystem::path(WCMPS_TEST_DATA_DIR) / "scenes" / name;
}
inline std::filesystem::path bad_scene(const std::string& name) {
  return std::filesystem::path(WCMPS_TEST_DATA_DIR) / "bad_scenes" / name;
}

/// Reads a JSON file (ordered).
inline nlohmann::ordered_json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open " << path.string());
  return nlohmann::ordered_json::parse(in);
}

/// Writes a JSON document to a file.
inline void write_json(const std::filesystem::path& path, const nlohmann::ordered_json& j) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  REQUIRE(out.good());
}

/// The names of the entries of a folder, sorted.
inline std::vector<std::string> folder_entries(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace wcmps::testing
