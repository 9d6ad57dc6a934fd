#pragma once
// ParaView collection (.pvd): the list of snapshots with their times, so ParaView opens a run as
// one time series. The file is rewritten atomically after every add(), so it is always complete
// and lists every snapshot written so far, even if the run is killed.
#include <filesystem>
#include <string>
#include <vector>

#include "wcmps/base/real.hpp"

namespace wcmps::output {

/// One snapshot of a collection: its time and its file, relative to the .pvd's folder.
struct PvdEntry {
  Real time = 0;
  std::string file;
};

/// A .pvd collection being built up snapshot by snapshot.
class PvdCollection {
 public:
  /// A collection to be written to `pvd_path` (nothing is written before the first add()).
  explicit PvdCollection(std::filesystem::path pvd_path);

  /// Appends a snapshot (file relative to the .pvd's folder, e.g. "particles/particles_000000.vtu")
  /// and rewrites the file; throws IoError, or std::invalid_argument for a non-finite time.
  void add(Real time, const std::string& relative_file);

  /// Writes the collection atomically, times with round-trip precision; throws IoError.
  void write() const;

  /// Replaces the entries (a restarted run's, from its checkpoint) and rewrites the file; throws IoError.
  void restore(std::vector<PvdEntry> entries);
  /// The snapshots added so far, in order.
  const std::vector<PvdEntry>& entries() const { return entries_; }
  /// Where the collection is written.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<PvdEntry> entries_;
};

}  // namespace wcmps::output
