#pragma once
// The lock of an output folder (docs/robustness.md, "One run per output folder"): an advisory
// lock (flock) on OUT/run.lock, held while a run writes OUT, so that a second run on the same
// folder (a --overwrite or a --restart while the first still runs) is refused instead of
// interleaving its files with the first's. The kernel drops the lock when the process ends, however
// it ends; the file stays (removing it would let a third run lock a new file while a second still
// holds the old one), and holds the holder's process id and start time for the refusal's message.
#include <filesystem>

namespace wcmps::output {

class RunLock {
 public:
  /// Locks dir/run.lock (creating it). InputError naming the folder and the process that holds it
  /// when another process does; IoError when the file cannot be created or locked.
  explicit RunLock(const std::filesystem::path& dir);
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();

  static constexpr const char* file_name = "run.lock";

 private:
  int fd_ = -1;
};

}  // namespace wcmps::output
