// The output folder of a run (see run_output.hpp).
#include "wcmps/output/run_output.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/run_files.hpp"
#include "wcmps/output/vtu_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string_view>
#include <tuple>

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

RunOutput::RunOutput(fs::path dir, bool overwrite, std::vector<std::string> formats, bool resume)
    : dir_(std::move(dir)) {
  if (!resume) check_target(dir_, overwrite);
  vtu_ = std::find(formats.begin(), formats.end(), "vtu") != formats.end();
  csv_ = std::find(formats.begin(), formats.end(), "csv") != formats.end();
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw IoError(fmt::format("output folder {}: cannot be created: {}", dir_.string(), ec.message()));
  if (overwrite && !resume) remove_run_files(dir_);  // only what a run writes (run_files.hpp); a user's files stay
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

namespace {

Json cell_to_json(const CsvValue& v) {
  if (const auto* r = std::get_if<Real>(&v)) {
    if (std::isfinite(*r)) return *r;
    return Json{{"real", std::isnan(*r) ? "nan" : (*r > 0 ? "inf" : "-inf")}};
  }
  if (const auto* i = std::get_if<Index>(&v)) return *i;
  return std::get<std::string>(v);
}

CsvValue cell_from_json(const Json& j) {
  if (j.is_number_float()) return j.get<Real>();
  if (j.is_number_integer()) return j.get<Index>();
  if (j.is_string()) return j.get<std::string>();
  const std::string r = j.at("real").get<std::string>();
  if (r == "nan") return std::numeric_limits<Real>::quiet_NaN();
  return r == "inf" ? std::numeric_limits<Real>::infinity() : -std::numeric_limits<Real>::infinity();
}

// particles/particles_NNNNNN.vtu, snapshots/snapshot_NNNNNN.csv: the output's number, or -1.
Index output_number(const std::string& name, std::string_view prefix, std::string_view suffix) {
  if (name.size() < prefix.size() + suffix.size() + 6 || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return static_cast<Index>(std::stoll(digits));
}

}  // namespace

Json RunOutput::checkpoint_state() const {
  Json tables = Json::object();
  for (const auto& [file, t] : tables_) {
    Json rows = Json::array();
    for (const auto& row : t.rows()) {
      Json r = Json::array();
      for (const auto& c : row) r.push_back(cell_to_json(c));
      rows.push_back(std::move(r));
    }
    tables[file] = {{"columns", t.columns()}, {"rows", std::move(rows)}};
  }
  Json pvd = Json::array();
  if (pvd_)
    for (const auto& e : pvd_->entries()) pvd.push_back({e.time, e.file});
  return {{"tables", tables}, {"pvd", pvd}, {"outputs_written", outputs_written_}};
}

void RunOutput::restore_checkpoint_state(const Json& s) {
  tables_.clear();
  for (const auto& [file, t] : s.at("tables").items()) {
    CsvTable table(t.at("columns").get<std::vector<std::string>>(), file);
    for (const Json& row : t.at("rows")) {
      std::vector<CsvValue> r;
      for (const Json& c : row) r.push_back(cell_from_json(c));
      table.add_row(std::move(r));
    }
    tables_.emplace(file, std::move(table));
  }
  outputs_written_ = s.at("outputs_written").get<Index>();
  if (pvd_) {
    std::vector<PvdEntry> entries;
    for (const Json& e : s.at("pvd")) entries.push_back({e.at(0).get<Real>(), e.at(1).get<std::string>()});
    pvd_->restore(std::move(entries));
  }
  flush_tables();
  // The outputs numbered from the checkpoint's on are written again by the restarted run; those it
  // may not reach (a shorter t_end) must not stay behind as if this run had written them. (The
  // collapse recorder numbers its profiles by output too.)
  std::error_code ec;
  for (const auto& [sub, prefix, suffix] :
       {std::tuple{"particles", "particles_", ".vtu"}, std::tuple{"snapshots", "snapshot_", ".csv"},
        std::tuple{"profiles", "surface_", ".csv"}})
    for (const auto& e : fs::directory_iterator(dir_ / sub, ec))
      if (output_number(e.path().filename().string(), prefix, suffix) >= outputs_written_) fs::remove(e.path(), ec);
  for (const char* failure : {"particles/particles_failure.vtu", "snapshots/snapshot_failure.csv"})
    fs::remove(dir_ / failure, ec);
}

}  // namespace wcmps::output
