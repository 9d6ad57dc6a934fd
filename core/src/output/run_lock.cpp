// The lock of an output folder (see run_lock.hpp).
#include "wcmps/output/run_lock.hpp"

#include "wcmps/base/errors.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <string>

namespace wcmps::output {

namespace {

// What the holder wrote into the lock file ("process 1234, started 2026-12-21T20:00:00Z"), at most a line.
std::string holder_of(int fd) {
  char buf[256] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  if (const auto eol = s.find('\n'); eol != std::string::npos) s.resize(eol);
  return s.empty() ? std::string("another process") : s;
}

}  // namespace

RunLock::RunLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / file_name;
  // O_NOFOLLOW: a link in the lock's place is refused like any link among the run's files.
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd_ < 0 && errno == ELOOP)
    throw InputError(
        fmt::format("output folder {}: its lock file {} is a symbolic link; a run follows no link in its "
                    "folder: remove it",
                    dir.string(), path.string()));
  if (fd_ < 0)
    throw IoError(fmt::format("output folder {}: cannot open its lock file {}: {}", dir.string(), path.string(),
                              std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int cause = errno;
    const std::string holder = holder_of(fd_);
    ::close(fd_);
    fd_ = -1;
    if (cause == EWOULDBLOCK)
      throw InputError(
          fmt::format("output folder {}: a run is writing it ({} holds {}); wait for it to end, stop it, "
                      "or choose another folder",
                      dir.string(), holder, path.string()));
    throw IoError(
        fmt::format("output folder {}: cannot lock {}: {}", dir.string(), path.string(), std::strerror(cause)));
  }
  const std::time_t t = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  const std::string line = fmt::format("process {}, started {}\n", static_cast<long>(::getpid()), when);
  // The holder's line is a courtesy for the message above: a failure to write it stops nothing.
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, line.data(), line.size(), 0);
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // drops the lock
}

}  // namespace wcmps::output
