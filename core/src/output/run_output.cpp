// The output folder of a run (see run_output.hpp).
#include "wcmps/output/run_output.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/run_files.hpp"
#include "wcmps/output/vtu_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <tuple>
#include <utility>

namespace wcmps::output {

namespace fs = std::filesystem;

const std::vector<std::string>& snapshot_leading_columns() {
  static const std::vector<std::string> c{"id", "phase", "position", "velocity", "pressure", "number_density"};
  return c;
}

namespace {

// A run writes through no link in its folder (run_files.hpp, links_in_run_folder).
void refuse_links(const fs::path& dir) {
  const auto links = links_in_run_folder(dir);
  if (links.empty()) return;
  std::vector<std::string> names;
  for (const auto& l : links) names.push_back(l.string());
  throw InputError(
      fmt::format("output folder {}: {} a symbolic link ({}); a run writes its files in the folder "
                  "itself and follows no link there: remove {} or choose another folder",
                  dir.string(), links.size() == 1 ? "a run file or subfolder is" : "run files or subfolders are",
                  fmt::join(names, ", "), links.size() == 1 ? "it" : "them"));
}

// Empty, but for the lock file an earlier run left.
bool empty_but_lock(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != RunLock::file_name) return false;
  return true;
}

}  // namespace

void RunOutput::check_target(const fs::path& dir, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir, ec))) return;
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("output folder {}: exists and is not a folder", dir.string()));
  if (!overwrite && !empty_but_lock(dir))
    throw InputError(
        fmt::format("output folder {}: is not empty; choose another folder or pass --overwrite", dir.string()));
  refuse_links(dir);
}

void RunOutput::check_resume_target(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("--restart: output folder {} {}; it is the folder of the run to continue",
                                 dir.string(),
                                 fs::exists(fs::symlink_status(dir, ec)) ? "is not a folder" : "does not exist"));
  refuse_links(dir);
}

RunOutput::RunOutput(fs::path dir, bool overwrite, std::vector<std::string> formats, bool resume)
    : dir_(std::move(dir)) {
  if (resume)
    check_resume_target(dir_);
  else
    check_target(dir_, overwrite);
  vtu_ = std::find(formats.begin(), formats.end(), "vtu") != formats.end();
  csv_ = std::find(formats.begin(), formats.end(), "csv") != formats.end();
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw IoError(fmt::format("output folder {}: cannot be created: {}", dir_.string(), ec.message()));
  lock_ = std::make_unique<RunLock>(dir_);           // InputError while another run writes the folder
  refuse_links(dir_);                                // again, now that no other run of ours may add one
  if (overwrite && !resume) remove_run_files(dir_);  // only what a run writes (run_files.hpp); a user's files stay
  if (resume) remove_temporary_files(dir_);          // a killed run's; the lock says none is being written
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

void RunOutput::check_checkpoint_state(const Json& s, const fs::path& dir, const std::vector<std::string>& formats,
                                       Index output_index) {
  const auto refuse = [](const std::string& what) { throw InputError(fmt::format("output: {}", what)); };
  const Index written = s.at("outputs_written").get<Index>();
  if (written != output_index)
    refuse(fmt::format("outputs_written is {}, the run loop's output_index {}: they count the same outputs", written,
                       output_index));
  for (const auto& [file, t] : s.at("tables").items()) {
    if (!is_run_table(file))
      refuse(
          fmt::format("tables: \"{}\" is not a table a run writes (expected diagnostics.csv, front.csv, "
                      "profiles/index.csv, profile_history.csv, ...)",
                      file));
    const auto columns = t.at("columns").get<std::vector<std::string>>();
    for (const Json& row : t.at("rows")) {
      if (!row.is_array() || row.size() != columns.size())
        refuse(fmt::format("tables: {}: a row of {} values for {} columns", file, row.is_array() ? row.size() : 0,
                           columns.size()));
      for (const Json& c : row)
        if (!c.is_number() && !c.is_string() &&
            !(c.is_object() && c.size() == 1 && c.contains("real") &&
              (c["real"] == "nan" || c["real"] == "inf" || c["real"] == "-inf")))
          refuse(
              fmt::format("tables: {}: a cell {} is not a number, a text or a non-finite number", file, show_value(c)));
    }
  }
  const bool vtu = std::find(formats.begin(), formats.end(), "vtu") != formats.end();
  const bool csv = std::find(formats.begin(), formats.end(), "csv") != formats.end();
  const Json& pvd = s.at("pvd");
  if (!pvd.is_array() || static_cast<Index>(pvd.size()) != (vtu ? written : 0))
    refuse(fmt::format("pvd: {} entries for {} outputs in VTU", pvd.is_array() ? pvd.size() : 0, vtu ? written : 0));
  for (std::size_t k = 0; k < pvd.size(); ++k) {
    const Json& e = pvd[k];
    const std::string expected = fmt::format("particles/particles_{:06d}.vtu", k);
    if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !std::isfinite(e[0].get<Real>()) || e[1] != expected)
      refuse(fmt::format("pvd[{}]: expected [t, \"{}\"] with a finite t, found {}", k, expected, show_value(e)));
  }
  // The outputs the checkpoint's collection and tables refer to must be there: a restart continues
  // the run in the folder of its outputs (a checkpoint copied into an empty folder left a
  // particles.pvd listing files that did not exist).
  std::error_code ec;
  for (Index k = 0; k < written; ++k)
    for (const auto& [on, name] : {std::pair{vtu, fmt::format("particles/particles_{:06d}.vtu", k)},
                                   std::pair{csv, fmt::format("snapshots/snapshot_{:06d}.csv", k)}})
      if (on && !fs::is_regular_file(fs::symlink_status(dir / name, ec)))
        throw InputError(
            fmt::format("output {} of the checkpoint's run is not in {}: a restart continues the run in "
                        "the folder that holds its outputs",
                        name, dir.string()));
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
