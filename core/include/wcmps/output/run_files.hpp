#pragma once
// The files a run writes into its output folder, by name: what `--overwrite` may remove. A file
// the run did not write (a user's plot, a script, notes) is never removed (docs/robustness.md,
// "Overwriting an output folder").
#include <filesystem>

namespace wcmps::output {

/// True when `relative` (a path inside an output folder) is a file a run writes: a known name
/// (resolved_scene.json, log.txt, diagnostics.csv, ...), a member of a numbered series
/// (particles/particles_NNNNNN.vtu, snapshots/snapshot_NNNNNN.csv, profiles/surface_NNNNNN.csv,
/// checkpoints/checkpoint_NNNNNN.wcp), a failure dump, or a temporary file of one of these
/// (NAME.tmp.PID.N) that a killed run left behind.
bool is_run_file(const std::filesystem::path& relative);

/// Removes the files of an earlier run from `dir` (is_run_file), and the run's subfolders that are
/// left empty; returns how many files were removed. Nothing else is touched.
std::size_t remove_run_files(const std::filesystem::path& dir);

}  // namespace wcmps::output
