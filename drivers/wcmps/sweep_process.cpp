// The child processes of `wcmps sweep` (see sweep_process.hpp).
#include "sweep_process.hpp"

#include "wcmps/base/errors.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <csignal>
#include <cstring>

namespace wcmps::cli {

pid_t start_child(const std::filesystem::path& executable, const std::vector<std::string>& args,
                  const std::filesystem::path& console) {
  // Everything the child needs is made before fork: after it, only async-signal-safe calls.
  const int fd = ::open(console.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(fmt::format("cannot open {}: {}", console.string(), std::strerror(errno)));
  std::vector<std::string> strings{executable.string()};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : strings) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fd);
    throw IoError(fmt::format("cannot start a run ({}): {}", executable.string(), std::strerror(err)));
  }
  if (pid == 0) {
    ::setpgid(0, 0);  // its own group: a terminal's Ctrl-C reaches the sweep only
    // A sweep that dies (kill -9) stops its runs as a signal would (checkpoint, exit 143) rather
    // than leaving them running beside the sweep that resumes it.
    if (::prctl(PR_SET_PDEATHSIG, SIGTERM) != 0 || ::getppid() != parent) ::_exit(127);
    // The sweep's handlers are not the run's: the default dispositions until the run installs its own.
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL);
    if (::dup2(fd, STDOUT_FILENO) < 0 || ::dup2(fd, STDERR_FILENO) < 0) ::_exit(127);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::execv(argv[0], argv.data());
    const char message[] = "wcmps sweep: the run could not be started (execv failed)\n";
    [[maybe_unused]] const auto n = ::write(STDERR_FILENO, message, sizeof message - 1);
    ::_exit(127);
  }
  ::close(fd);
  return pid;
}

std::optional<ChildExit> poll_children() {
  int status = 0;
  struct rusage usage {};
  const pid_t pid = ::wait4(-1, &status, WNOHANG, &usage);
  if (pid <= 0) return std::nullopt;
  ChildExit e;
  e.pid = pid;
  if (WIFEXITED(status)) {
    e.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
    e.exit_code = 128 + e.signal;
  }
  e.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  e.peak_rss_kib = usage.ru_maxrss;
  return e;
}

void ask_to_stop(pid_t pid) { ::kill(pid, SIGTERM); }

}  // namespace wcmps::cli
