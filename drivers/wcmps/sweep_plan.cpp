// The sweep file (see sweep_plan.hpp; its keys: docs/sweep.md).
#include "sweep_plan.hpp"

#include "sweep_figures.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/scene/json_text.hpp"
#include "wcmps/scene/scene_override.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace wcmps::cli {

namespace {

constexpr std::size_t max_runs = 10000;     // a sweep larger than this is a mistake in the file
constexpr std::size_t max_name_chars = 64;  // a run's folder name

struct Reader {
  std::filesystem::path file;
  [[noreturn]] void bad(const std::string& where, const std::string& what) const {
    throw InputError(fmt::format("sweep file {}: {}: {}", file.string(), where, what));
  }
};

// The label of a key: its last name without indices ("phases[0].rheology.m" -> "m").
std::string short_key(const std::string& path) {
  std::string last = path.substr(path.find_last_of('.') == std::string::npos ? 0 : path.find_last_of('.') + 1);
  if (const auto bracket = last.find('['); bracket != std::string::npos && bracket > 0) last.resize(bracket);
  return last;
}

// A value as a folder-name fragment: strings without their quotes; anything outside [A-Za-z0-9._+-] as '_'.
std::string label_of(const Json& value) {
  std::string text = value.is_string() ? value.get<std::string>() : value.dump();
  for (char& c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-')) c = '_';
  return text;
}

std::string sanitised_name(std::string text) {
  for (char& c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-' || c == '=' ||
          c == ','))
      c = '_';
  if (text.size() > max_name_chars) text.resize(max_name_chars);
  return text;
}

std::string assignment(const std::string& path, const Json& value) { return path + "=" + value.dump(); }

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The sweep's common overrides without those of `path` (a run's own value replaces them), then its own.
std::vector<std::string> with(std::vector<std::string> common, const std::string& path, const Json& value) {
  const std::string prefix = path + "=";
  std::erase_if(common, [&](const std::string& a) { return a.rfind(prefix, 0) == 0; });
  common.push_back(assignment(path, value));
  return common;
}

// The overrides of an object of PATH: VALUE pairs, checked for form.
std::vector<std::pair<std::string, Json>> settings(const Reader& r, const Json& object, const std::string& where) {
  if (!object.is_object()) r.bad(where, "expected an object of scene keys and values, e.g. {\"time.cfl\": 0.1}");
  std::vector<std::pair<std::string, Json>> out;
  for (const auto& [path, value] : object.items()) {
    if (path.empty()) r.bad(where, "a key is empty; expected a scene key such as time.cfl or phases[0].rheology.m");
    out.emplace_back(path, value);
  }
  return out;
}

// The values of a knob: a non-empty array.
const Json& knob_values(const Reader& r, const Json& values, const std::string& where) {
  if (!values.is_array() || values.empty()) r.bad(where, "expected a non-empty array of the key's values");
  return values;
}

}  // namespace

Json SweepPlan::as_json() const {
  Json runs_json = Json::array();
  for (const SweepRun& run : runs)
    runs_json.push_back({{"name", run.name}, {"knob", run.knob}, {"value", run.value}, {"overrides", run.overrides}});
  Json j = {{"sweep_file", std::filesystem::absolute(file).string()},
            {"scene", scene.string()},
            {"runs", runs_json},
            {"finest", finest},
            {"error", error}};
  j["max_steps"] = max_steps ? Json(*max_steps) : Json(nullptr);
  j["reference"] = reference;
  j["reference_source"] = reference_source;
  return j;
}

SweepPlan read_sweep_plan(const std::filesystem::path& file) {
  const Reader r{file};
  const Json doc = read_json_file(file);
  if (!doc.is_object())
    r.bad("the top level", "expected an object with \"scene\" and one of \"vary\", \"grid\", \"runs\"");
  static const std::set<std::string> known{
      "description", "scene",           "set", "vary", "grid", "runs", "max_steps", "finest", "reference",
      "error",       "reference_source"};
  for (const auto& [key, value] : doc.items())
    if (!known.count(key))
      r.bad(key,
            "unknown key; expected description, scene, set, vary, grid, runs, max_steps, reference, "
            "reference_source, finest or error");

  SweepPlan plan;
  plan.file = file;
  if (!doc.contains("scene") || !doc["scene"].is_string() || doc["scene"].get<std::string>().empty())
    r.bad("scene", "expected the base scene's file name (relative to the sweep file's folder)");
  std::filesystem::path scene = doc["scene"].get<std::string>();
  if (scene.is_relative()) scene = std::filesystem::absolute(file).parent_path() / scene;
  plan.scene = scene.lexically_normal();
  // What the path is, said as the scene reader says it (json_text.cpp): "no such file" for a
  // folder or a device sends the user looking for a file that is there.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(plan.scene, ec);
  if (ec || !std::filesystem::exists(status))
    r.bad("scene", fmt::format("{}: no such file (a path relative to the sweep file's folder)", plan.scene.string()));
  if (std::filesystem::is_directory(status))
    r.bad("scene", fmt::format("{}: is a folder; expected the base scene's file (JSON)", plan.scene.string()));
  if (!std::filesystem::is_regular_file(status))
    r.bad("scene", fmt::format("{}: is not a regular file (a FIFO, a device or a socket); expected the base scene's "
                               "file (JSON)",
                               plan.scene.string()));
  if (doc.contains("description")) {
    if (!doc["description"].is_string()) r.bad("description", "expected a string");
    plan.description = doc["description"].get<std::string>();
  }
  if (doc.contains("max_steps")) {
    const Json& m = doc["max_steps"];
    if (!m.is_number_integer() || m.get<long long>() < 0) r.bad("max_steps", "expected an integer >= 0");
    plan.max_steps = m.get<long long>();
  }
  if (doc.contains("reference")) {
    const Json& ref = doc["reference"];
    if (!ref.is_object()) r.bad("reference", "expected an object of figure names and values, e.g. {\"runout\": 1.2}");
    for (const auto& [name, value] : ref.items()) {
      const auto& figures = accuracy_figure_names();
      if (std::find(figures.begin(), figures.end(), name) == figures.end())
        r.bad("reference." + name, "not a figure a run gives; expected one of " + join_names(figures));
      if (!value.is_number() || !std::isfinite(value.get<double>()))
        r.bad("reference." + name, "expected a finite number");
      plan.reference[name] = value.get<double>();
    }
  }
  if (doc.contains("reference_source")) {
    if (!doc["reference_source"].is_string()) r.bad("reference_source", "expected a string");
    plan.reference_source = doc["reference_source"].get<std::string>();
  }
  for (const char* key : {"finest", "error"})
    if (doc.contains(key) && !doc[key].is_string()) r.bad(key, "expected a string");
  plan.finest = doc.value("finest", std::string());
  plan.error = doc.value("error", std::string());
  if (!plan.error.empty()) {  // a figure of sweep.csv: a run's own, or a comparison
    std::vector<std::string> errors = run_figure_names();
    for (const std::string& name : accuracy_figure_names()) errors.push_back(name + "_vs_finest");
    errors.push_back("surface_rmse_vs_finest");
    for (const auto& [name, value] : plan.reference) errors.push_back(name + "_vs_reference");
    if (std::find(errors.begin(), errors.end(), plan.error) == errors.end())
      r.bad("error",
            fmt::format("'{}' is not a figure of sweep.csv; expected one of {}", plan.error, join_names(errors)));
  }

  const auto common =
      doc.contains("set") ? settings(r, doc["set"], "set") : std::vector<std::pair<std::string, Json>>{};
  std::vector<std::string> base;
  for (const auto& [path, value] : common) base.push_back(assignment(path, value));

  const int forms = static_cast<int>(doc.contains("vary")) + static_cast<int>(doc.contains("grid")) +
                    static_cast<int>(doc.contains("runs"));
  if (forms != 1)
    r.bad("the top level",
          "expected exactly one of \"vary\" (one key at a time), \"grid\" (every combination) and "
          "\"runs\" (a list)");

  auto add = [&](std::string label, std::string knob, std::string value, std::vector<std::string> overrides,
                 std::string origin) {
    if (plan.runs.size() >= max_runs) r.bad(origin, fmt::format("more than {} runs", max_runs));
    SweepRun run;
    run.name = fmt::format("{:03d}_{}", plan.runs.size(), sanitised_name(std::move(label)));
    run.knob = std::move(knob);
    run.value = std::move(value);
    run.overrides = std::move(overrides);
    run.origin = std::move(origin);
    plan.runs.push_back(std::move(run));
  };

  if (doc.contains("vary")) {
    // The base run, then each key's values with the others at the base; a value that leaves the
    // scene as the base has it is the base run, not a second copy of it.
    Json base_scene = read_json_file(plan.scene);
    for (const std::string& a : base) apply_override(base_scene, a);
    add("base", "base", "", base, "set");
    for (const auto& [path, values] : settings(r, doc["vary"], "vary")) {
      const Json& list = knob_values(r, values, "vary." + path);
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string where = fmt::format("vary.{}[{}]", path, k);
        Json varied = base_scene;
        try {
          apply_override(varied, assignment(path, list[k]));
        } catch (const InputError& e) {
          r.bad(where, e.what());
        }
        if (varied == base_scene) continue;
        add(short_key(path) + "=" + label_of(list[k]), path, list[k].dump(), with(base, path, list[k]), where);
      }
    }
  } else if (doc.contains("grid")) {
    const auto keys = settings(r, doc["grid"], "grid");
    if (keys.empty()) r.bad("grid", "expected at least one key");
    std::size_t total = 1;
    for (const auto& [path, values] : keys) {
      total *= knob_values(r, values, "grid." + path).size();
      if (total > max_runs) r.bad("grid", fmt::format("more than {} combinations", max_runs));
    }
    for (std::size_t c = 0; c < total; ++c) {
      std::vector<std::string> o = base;
      std::string label, value;
      std::size_t rest = c;
      std::vector<std::size_t> index(keys.size());
      for (std::size_t k = keys.size(); k-- > 0;) {  // the last key varies fastest
        index[k] = rest % keys[k].second.size();
        rest /= keys[k].second.size();
      }
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const Json& v = keys[k].second[index[k]];
        o = with(std::move(o), keys[k].first, v);
        // Appended piecewise: `"," + std::string` here trips GCC 12's -Wrestrict (a false positive).
        if (k) {
          label += ",";
          value += ", ";
        }
        label += short_key(keys[k].first) + "=" + label_of(v);
        value += keys[k].first + "=" + v.dump();
      }
      add(label, "grid", value, std::move(o), fmt::format("grid (combination {})", c));
    }
  } else {
    const Json& list = doc["runs"];
    if (!list.is_array() || list.empty())
      r.bad("runs", "expected a non-empty array of {\"name\": ..., \"set\": {...}}");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string where = fmt::format("runs[{}]", k);
      const Json& item = list[k];
      if (!item.is_object()) r.bad(where, "expected an object {\"name\": ..., \"set\": {...}}");
      for (const auto& [key, value] : item.items())
        if (key != "name" && key != "set") r.bad(where + "." + key, "unknown key; expected name or set");
      std::string label = "run";
      if (item.contains("name")) {
        if (!item["name"].is_string() || item["name"].get<std::string>().empty())
          r.bad(where + ".name", "expected a non-empty string");
        label = item["name"].get<std::string>();
      }
      std::vector<std::string> o = base;
      std::string value;
      if (item.contains("set"))
        for (const auto& [path, v] : settings(r, item["set"], where + ".set")) {
          o = with(std::move(o), path, v);
          value += (value.empty() ? "" : ", ") + path + "=" + v.dump();
        }
      add(label, "list", value, std::move(o), where);
    }
  }
  if (!plan.finest.empty()) {
    bool found = false;
    for (const SweepRun& run : plan.runs) found = found || run.name == plan.finest;
    if (!found) {
      std::string names;
      for (const SweepRun& run : plan.runs) names += (names.empty() ? "" : ", ") + run.name;
      r.bad("finest", fmt::format("no run is named '{}'; the runs are {}", plan.finest, shorten(names, 400)));
    }
  }
  return plan;
}

}  // namespace wcmps::cli
