#pragma once
// Atomic file output. Every output file of the solver is written to a temporary file in the same
// folder ("<name>.tmp.<pid>.<n>") and renamed over the target only once every byte is on disk, so a
// crash or a full disk never leaves a truncated file behind: readers see the old file or the new one.
// Every failure (folder missing, permission, disk full) throws wcmps::IoError naming the path and
// the cause (std::strerror(errno)).
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string_view>

namespace wcmps::output {

/// Writes `content` to `path` atomically (temporary file, flush, fsync, rename); throws IoError.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// A file written in chunks and published atomically by commit(). Without commit() (an exception
/// on the way, an early return) the destructor removes the temporary file and the target is untouched.
class AtomicFile {
 public:
  /// Creates the temporary file beside `path`; throws IoError if it cannot be created.
  explicit AtomicFile(std::filesystem::path path);
  /// Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  AtomicFile(AtomicFile&&) = delete;
  AtomicFile& operator=(AtomicFile&&) = delete;

  /// Appends `size` bytes; throws IoError (and discards the temporary file) on a short write.
  void write(const void* data, std::size_t size);
  /// Appends the characters of `text`.
  void write(std::string_view text);
  /// Flushes, fsyncs and closes the temporary file, then renames it over the target; throws IoError.
  void commit();

  /// The file that commit() publishes.
  const std::filesystem::path& path() const { return path_; }
  /// The temporary file being written.
  const std::filesystem::path& temporary_path() const { return temporary_path_; }
  /// Whether commit() has succeeded.
  bool committed() const { return committed_; }

 private:
  /// Closes and removes the temporary file, ignoring errors (used on every failure path).
  void discard() noexcept;

  std::filesystem::path path_;
  std::filesystem::path temporary_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
  int slot_ = -1;  // its entry in the table remove_temporary_files_now() reads
};

/// Removes every temporary file an AtomicFile is writing now. Async-signal-safe (unlink only):
/// for a signal handler that ends the process at once, so that no temporary file is left behind.
void remove_temporary_files_now() noexcept;

/// Writes all `size` bytes to an open stream; throws IoError naming `path` if fwrite falls short.
void write_to_stream(std::FILE* stream, const void* data, std::size_t size, const std::filesystem::path& path);

/// Flushes an open stream's buffer (where a full disk usually shows); throws IoError naming `path`.
void flush_stream(std::FILE* stream, const std::filesystem::path& path);

}  // namespace wcmps::output
