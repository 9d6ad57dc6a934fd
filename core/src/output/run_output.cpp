// The output folder of a run (see run_output.hpp).
#include "wcmps/output/run_output.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/run_files.hpp"
#include "wcmps/output/vtu_writer.hpp"

#include <fmt/format.h>

namespace wcmps::output {

namespace fs = std::filesystem;

const std::vector<std::string>& snapshot_leading_columns() {
  static const std::vector<std::string> c{"id", "phase", "position", "velocity", "pressure", "number_density"};
  return c;
}

void RunOutput::check_target(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("output folder {}: exists and is not a folder", dir.string()));
  if (!overwrite && !fs::is_empty(dir, ec))
    throw InputError(
        fmt::format("output folder {}: is not empty; choose another folder or pass --overwrite", dir.string()));
}

RunOutput::RunOutput(fs::path dir, bool overwrite, std::vector<std::string> formats) : dir_(std::move(dir)) {
  check_target(dir_, overwrite);
  vtu_ = std::find(formats.begin(), formats.end(), "vtu") != formats.end();
  csv_ = std::find(formats.begin(), formats.end(), "csv") != formats.end();
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw IoError(fmt::format("output folder {}: cannot be created: {}", dir_.string(), ec.message()));
  if (overwrite) remove_run_files(dir_);  // only what a run writes (run_files.hpp); a user's files stay
  if (vtu_) {
    fs::create_directories(dir_ / "particles", ec);
    if (ec) throw IoError(fmt::format("{}: cannot be created: {}", (dir_ / "particles").string(), ec.message()));
    pvd_ = std::make_unique<PvdCollection>(dir_ / "particles.pvd");
  }
  if (csv_) {
    fs::create_directories(dir_ / "snapshots", ec);
    if (ec) throw IoError(fmt::format("{}: cannot be created: {}", (dir_ / "snapshots").string(), ec.message()));
  }
}

void RunOutput::write_json(const std::string& name, const Json& document) const {
  write_file_atomically(dir_ / name, document.dump(2) + "\n");
}

void RunOutput::write_cloud(const std::string& stem, Real time, const PointCloud& cloud) {
  if (vtu_) {
    const std::string rel = fmt::format("particles/particles_{}.vtu", stem);
    write_vtu(dir_ / rel, cloud, time);
    pvd_->add(time, rel);
    pvd_->write();
  }
  if (csv_)
    write_csv_snapshot(dir_ / fmt::format("snapshots/snapshot_{}.csv", stem), cloud, snapshot_leading_columns());
}

void RunOutput::write_particles(Index index, Real time, const PointCloud& cloud) {
  write_cloud(fmt::format("{:06d}", index), time, cloud);
  ++outputs_written_;
}

void RunOutput::write_failure_state(Real time, const PointCloud& cloud) { write_cloud("failure", time, cloud); }

CsvTable& RunOutput::table(const std::string& file, const std::vector<std::string>& columns) {
  auto it = tables_.find(file);
  if (it == tables_.end()) it = tables_.emplace(file, CsvTable(columns, file)).first;
  return it->second;
}

void RunOutput::flush_tables() const {
  for (const auto& [file, t] : tables_) t.write(dir_ / file);
}

}  // namespace wcmps::output
