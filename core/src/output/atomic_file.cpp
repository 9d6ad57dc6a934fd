// Atomic file output: temporary file in the target's folder, checked writes, flush, fsync, rename.
#include "wcmps/output/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "wcmps/base/errors.hpp"

namespace wcmps::output {
namespace {

// Distinguishes temporary files of one process that target the same path from different threads.
std::atomic<unsigned long> temporary_counter{0};

// The temporary files being written now, for remove_temporary_files_now() in a signal handler: a
// fixed table of paths (nothing is allocated there). A slot is 0 free, 1 being filled, 2 holding a
// path the handler may remove.
constexpr std::size_t open_slots = 64, slot_chars = 4096;
char open_paths[open_slots][slot_chars];
std::atomic<int> open_state[open_slots];

int register_temporary(const std::filesystem::path& p) noexcept {
  const std::string& s = p.native();
  if (s.size() >= slot_chars) return -1;
  for (std::size_t k = 0; k < open_slots; ++k) {
    int expected = 0;
    if (!open_state[k].compare_exchange_strong(expected, 1)) continue;
    std::memcpy(open_paths[k], s.c_str(), s.size() + 1);
    open_state[k].store(2, std::memory_order_release);
    return static_cast<int>(k);
  }
  return -1;  // more than 64 at once (never in a run): a second signal leaves this one
}

void unregister_temporary(int slot) noexcept {
  if (slot >= 0) open_state[static_cast<std::size_t>(slot)].store(0, std::memory_order_release);
}

// The cause of a failed call: errno, or EIO where the library left errno at zero.
int failure_cause() { return errno != 0 ? errno : EIO; }

[[noreturn]] void throw_io_error(const std::string& action, const std::filesystem::path& path, int cause) {
  throw IoError(fmt::format("cannot {} '{}': {}", action, path.string(), std::strerror(cause)));
}

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  if (!path.has_filename()) {
    throw IoError(fmt::format("cannot write '{}': the path names no file", path.string()));
  }
  std::string name = path.filename().string();
  name += fmt::format(".tmp.{}.{}", static_cast<long>(::getpid()), temporary_counter.fetch_add(1));
  return path.parent_path() / name;
}

}  // namespace

void write_to_stream(std::FILE* stream, const void* data, std::size_t size, const std::filesystem::path& path) {
  if (size == 0) return;
  errno = 0;
  if (std::fwrite(data, 1, size, stream) != size) throw_io_error("write", path, failure_cause());
}

void flush_stream(std::FILE* stream, const std::filesystem::path& path) {
  errno = 0;
  if (std::fflush(stream) != 0) throw_io_error("write", path, failure_cause());
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), temporary_path_(temporary_path_for(path_)) {
  errno = 0;
  // "x": never reuse an existing file of that name (a leftover of a crashed run with the same pid).
  slot_ = register_temporary(temporary_path_);
  file_ = std::fopen(temporary_path_.c_str(), "wbx");
  if (file_ == nullptr) {
    unregister_temporary(slot_);
    slot_ = -1;
    throw_io_error(fmt::format("create a temporary file '{}' for", temporary_path_.string()), path_, failure_cause());
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
  unregister_temporary(slot_);
}

void AtomicFile::discard() noexcept {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  std::error_code ignored;
  std::filesystem::remove(temporary_path_, ignored);
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (file_ == nullptr) {
    throw std::logic_error(fmt::format("AtomicFile '{}': write after commit or failure", path_.string()));
  }
  try {
    write_to_stream(file_, data, size, path_);
  } catch (...) {
    discard();
    throw;
  }
}

void AtomicFile::write(std::string_view text) { write(text.data(), text.size()); }

void AtomicFile::commit() {
  if (file_ == nullptr) {
    throw std::logic_error(fmt::format("AtomicFile '{}': commit after commit or failure", path_.string()));
  }
  try {
    flush_stream(file_, path_);
    // fsync: without it a power loss after the rename can leave an empty file on some file
    // systems. File systems that cannot sync (EINVAL, ENOTSUP) are accepted as they are.
    errno = 0;
    if (::fsync(::fileno(file_)) != 0 && errno != EINVAL && errno != ENOTSUP) {
      throw_io_error("write", path_, failure_cause());
    }
  } catch (...) {
    discard();
    throw;
  }
  errno = 0;
  const int closed = std::fclose(file_);
  file_ = nullptr;  // the stream is gone even when fclose fails
  if (closed != 0) {
    const int cause = failure_cause();
    discard();
    throw_io_error("write", path_, cause);
  }
  errno = 0;
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0) {
    const int cause = failure_cause();
    discard();
    throw_io_error(fmt::format("rename '{}' to", temporary_path_.string()), path_, cause);
  }
  committed_ = true;
  unregister_temporary(slot_);
  slot_ = -1;
}

void remove_temporary_files_now() noexcept {
  for (std::size_t k = 0; k < open_slots; ++k)
    if (open_state[k].load(std::memory_order_acquire) == 2) ::unlink(open_paths[k]);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  file.write(content);
  file.commit();
}

}  // namespace wcmps::output
