#pragma once
// The output folder of one run: resolved_scene.json, particles.pvd + particles/*.vtu,
// snapshots/*.csv, diagnostics.csv and the measurement tables. Every file is written to a
// temporary name and renamed, so a crash never leaves a truncated file behind.
#include "wcmps/output/csv_writer.hpp"
#include "wcmps/output/point_cloud.hpp"
#include "wcmps/output/pvd_writer.hpp"
#include "wcmps/output/run_lock.hpp"
#include "wcmps/plugin/parameters.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace wcmps::output {

class RunOutput {
 public:
  /// Checks, without touching anything, that `dir` may be used: it must not exist, be empty (but for
  /// its lock file), or `overwrite` must be set; and no run file or subfolder in it may be a
  /// symbolic link (links_in_run_folder). Throws InputError naming the folder (or the links).
  static void check_target(const std::filesystem::path& dir, bool overwrite);
  /// The same check for the folder a restart continues: it must be a folder, without links.
  static void check_resume_target(const std::filesystem::path& dir);

  /// Creates the folder and locks it for this run (RunLock: InputError when another run holds it),
  /// then removes the files of an earlier run when overwriting. IoError on failure.
  /// `resume`: the folder of the run a checkpoint continues; only the temporary files a killed run
  /// left are removed here.
  RunOutput(std::filesystem::path dir, bool overwrite, std::vector<std::string> formats, bool resume = false);

  const std::filesystem::path& dir() const { return dir_; }
  /// Writes a JSON document to dir/name atomically.
  void write_json(const std::string& name, const Json& document) const;
  /// Writes the particles at time t as output number `index` (VTU + PVD entry, and CSV if asked).
  void write_particles(Index index, Real time, const PointCloud& cloud);
  /// Writes the state at a run-time fault: particles/particles_failure.vtu (+ csv), also in the PVD.
  void write_failure_state(Real time, const PointCloud& cloud);
  /// A CSV table that is rewritten atomically by flush(); created on first use with these columns.
  CsvTable& table(const std::string& file, const std::vector<std::string>& columns);
  /// Rewrites every table.
  void flush_tables() const;
  Index outputs_written() const { return outputs_written_; }

  /// The tables, the collection's entries and the output count, for a checkpoint (exact: doubles
  /// round-trip through JSON, a non-finite one as {"real": "nan"}).
  Json checkpoint_state() const;
  /// Checks a checkpoint's output state, read from an untrusted file, against the run without
  /// writing anything: tables the run writes, each row as long as its columns, cells that are
  /// numbers, strings or {"real": "nan" | "inf" | "-inf"}; `output_index` outputs, each listed in
  /// the collection as particles/particles_NNNNNN.vtu at a finite time and each held by `dir` (a
  /// restart continues the run in the folder of its outputs). InputError naming what is wrong.
  static void check_checkpoint_state(const Json& state, const std::filesystem::path& dir,
                                     const std::vector<std::string>& formats, Index output_index);
  /// Takes back checkpoint_state() (checked by check_checkpoint_state) on a restart, rewrites the
  /// tables and the collection as they were at the checkpoint, and removes the numbered outputs the
  /// run wrote after it.
  void restore_checkpoint_state(const Json& state);

 private:
  void write_cloud(const std::string& stem, Real time, const PointCloud& cloud);
  std::filesystem::path dir_;
  std::unique_ptr<RunLock> lock_;
  bool vtu_ = true, csv_ = false;
  std::unique_ptr<PvdCollection> pvd_;
  std::map<std::string, CsvTable> tables_;
  Index outputs_written_ = 0;
};

/// The CSV snapshot's leading columns: id, phase, x, y[, z], velocity, pressure, number_density.
const std::vector<std::string>& snapshot_leading_columns();

}  // namespace wcmps::output
