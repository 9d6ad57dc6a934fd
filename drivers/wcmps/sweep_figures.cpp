// A run's figures for `wcmps sweep` (see sweep_figures.hpp).
#include "sweep_figures.hpp"

#include "wcmps/scene/json_text.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace wcmps::cli {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A CSV file written by wcmps: its header and rows, split at commas (no field holds one).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return static_cast<int>(c);
    return -1;
  }
  double number(std::size_t row, const std::string& name) const {
    const int c = column(name);
    if (c < 0 || row >= rows.size() || static_cast<std::size_t>(c) >= rows[row].size()) return nan;
    const std::string& text = rows[row][static_cast<std::size_t>(c)];
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    return end && *end == '\0' && !text.empty() ? v : nan;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Csv read_csv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line)) return csv;
  csv.header = split(line);
  while (std::getline(in, line))
    if (!line.empty()) csv.rows.push_back(split(line));
  return csv;
}

Json read_json_or_null(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return nullptr;
  try {
    return read_json_file(path);
  } catch (const std::exception&) {
    return nullptr;
  }
}

double json_number(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : nan;
}

}  // namespace

const std::vector<std::string>& run_figure_names() {
  static const std::vector<std::string> names{"phase_particles",
                                              "wall_particles",
                                              "steps",
                                              "t_reached",
                                              "max_mach",
                                              "max_density_error",
                                              "runout",
                                              "L",
                                              "H",
                                              "area_ratio",
                                              "T_stop",
                                              "T_front_stop",
                                              "rmse_u_over_u0",
                                              "max_rmse_last_half"};
  return names;
}

const std::vector<std::string>& accuracy_figure_names() {
  static const std::vector<std::string> names{"runout", "L", "H", "area_ratio", "T_stop", "T_front_stop"};
  return names;
}

RunFigures::RunFigures() {
  for (const std::string& name : run_figure_names()) values[name] = nan;
}

RunFigures read_run_figures(const std::filesystem::path& run) {
  RunFigures f;
  const Json summary = read_json_or_null(run / "summary.json");
  if (summary.is_object()) {
    f.values["phase_particles"] = json_number(summary, "phase_particles");
    f.values["wall_particles"] = json_number(summary, "wall_particles");
    f.values["steps"] = json_number(summary, "steps");
    f.values["t_reached"] = json_number(summary, "time");
    f.values["max_mach"] = json_number(summary, "max_mach");
    f.values["max_density_error"] = json_number(summary, "max_density_error");
    if (summary.contains("stopped_by") && summary["stopped_by"].is_string())
      f.stopped_by = summary["stopped_by"].get<std::string>();
  } else {  // a run that failed: its size from the resolved scene, its extent from the diagnostics
    const Json resolved = read_json_or_null(run / "resolved_scene.json");
    if (resolved.is_object() && resolved.contains("run")) {
      f.values["phase_particles"] = json_number(resolved["run"], "phase_particles");
      f.values["wall_particles"] = json_number(resolved["run"], "wall_particles");
    }
    const Csv diagnostics = read_csv(run / "diagnostics.csv");
    if (!diagnostics.rows.empty()) {
      f.values["steps"] = diagnostics.number(diagnostics.rows.size() - 1, "step");
      f.values["t_reached"] = diagnostics.number(diagnostics.rows.size() - 1, "t");
    }
  }
  const Csv deposit = read_csv(run / "deposit.csv");
  if (!deposit.rows.empty())
    for (const char* name : {"runout", "L", "H", "area_ratio", "T_stop", "T_front_stop"})
      f.values[name] = deposit.number(deposit.rows.size() - 1, name);
  const Json profile = read_json_or_null(run / "profile_summary.json");
  f.values["rmse_u_over_u0"] = json_number(profile, "rmse_u_over_u0");
  f.values["max_rmse_last_half"] = json_number(profile, "max_rmse_last_half");
  const Csv index = read_csv(run / "profiles" / "index.csv");
  if (!index.rows.empty() && index.column("file") >= 0 && !deposit.rows.empty()) {
    const std::string file = index.rows.back()[static_cast<std::size_t>(index.column("file"))];
    const Csv surface = read_csv(run / "profiles" / file);
    for (std::size_t r = 0; r < surface.rows.size(); ++r) {
      const double x = surface.number(r, "x"), h = surface.number(r, "h_smooth");
      if (std::isfinite(x) && std::isfinite(h)) f.surface.push_back({x, h});
    }
  }
  return f;
}

}  // namespace wcmps::cli
