// Checkpoints of a run (see checkpoint.hpp; docs/robustness.md, "Checkpoints").
#include "wcmps/simulation/checkpoint.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/base/version.hpp"
#include "wcmps/output/checkpoint_file.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>

namespace wcmps {

namespace fs = std::filesystem;

namespace {

// The step of checkpoints/checkpoint_NNNNNN.wcp, or -1.
Index checkpoint_step(const fs::path& p) {
  const std::string name = p.filename().string();
  const std::string prefix = "checkpoint_", suffix = ".wcp";
  if (name.size() < prefix.size() + suffix.size() + 6 || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 18) return -1;
  return static_cast<Index>(std::stoll(digits));
}

// The scene as a checkpoint compares it: the resolved scene without the keys a restart may change.
Json comparable_scene(Json scene) {
  scene.erase("run");
  if (scene.contains("time")) scene["time"].erase("t_end");
  if (scene.contains("output")) scene["output"].erase("checkpoint");
  return scene;
}

// The first key path where two JSON documents differ ("" when they are equal).
std::string first_difference(const Json& a, const Json& b, const std::string& path) {
  if (a.is_number() && b.is_number()) return a == b ? "" : path;  // 2 read back is unsigned, not integer
  if (a.type() != b.type()) return path.empty() ? "(top level)" : path;
  if (a.is_object()) {
    for (const auto& [k, v] : a.items()) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (!b.contains(k)) return p;
      if (auto d = first_difference(v, b.at(k), p); !d.empty()) return d;
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) return path.empty() ? k : path + "." + k;
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return path;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = first_difference(a[i], b[i], fmt::format("{}[{}]", path, i)); !d.empty()) return d;
    return "";
  }
  return a == b ? "" : (path.empty() ? "(top level)" : path);
}

std::string show(const Json& scene, const std::string& path) {
  // The value at a dotted path with [i] indices, shown short; "(absent)" when there is none.
  const Json* node = &scene;
  std::size_t start = 0;
  while (start < path.size()) {
    std::size_t end = path.find_first_of(".[", start);
    if (end == std::string::npos) end = path.size();
    const std::string key = path.substr(start, end - start);
    if (!key.empty()) {
      if (!node->is_object() || !node->contains(key)) return "(absent)";
      node = &node->at(key);
    }
    start = end;
    while (start < path.size() && path[start] == '[') {
      const std::size_t close = path.find(']', start);
      const std::size_t i = std::stoul(path.substr(start + 1, close - start - 1));
      if (!node->is_array() || i >= node->size()) return "(absent)";
      node = &node->at(i);
      start = close + 1;
    }
    if (start < path.size() && path[start] == '.') ++start;
  }
  return show_value(*node);
}

Json plugin_list(const std::vector<PluginInfo>& plugins) {
  Json list = Json::array();
  for (const auto& p : plugins) list.push_back({{"name", p.name}, {"version", p.version}});
  return list;
}

const char* field_type_name(FieldType t) {
  switch (t) {
    case FieldType::float64: return "float64";
    case FieldType::int64: return "int64";
    case FieldType::int32: return "int32";
    case FieldType::uint8: return "uint8";
  }
  return "?";
}

}  // namespace

std::vector<fs::path> checkpoint_files(const fs::path& out_dir) {
  std::vector<std::pair<Index, fs::path>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out_dir / "checkpoints", ec))
    if (const Index step = checkpoint_step(e.path()); step >= 0 && e.is_regular_file(ec))
      found.emplace_back(step, e.path());
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<fs::path> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

fs::path resolve_checkpoint(const fs::path& out_dir, const std::string& which) {
  if (which != "latest") return which;
  const auto files = checkpoint_files(out_dir);
  if (files.empty())
    throw InputError(fmt::format("--restart latest: {} holds no checkpoint (checkpoints/checkpoint_NNNNNN.wcp)",
                                 (out_dir / "checkpoints").string()));
  for (const auto& f : files) {
    try {
      (void)output::read_checkpoint_file(f);
      return f;
    } catch (const InputError& e) {
      spdlog::warn("--restart latest: skipping {}", e.what());
    }
  }
  throw InputError(fmt::format("--restart latest: none of the {} checkpoints in {} reads whole", files.size(),
                               (out_dir / "checkpoints").string()));
}

template <int D>
fs::path write_checkpoint(const Simulation<D>& sim, const output::RunOutput& out, const Recorders<D>& recorders,
                          const RunProgress& progress, Index keep) {
  std::vector<output::CheckpointSection> sections;
  const ParticleSet<D>& ps = sim.particles();
  Json fields = Json::array();
  for (const auto& f : ps.fields())
    fields.push_back({{"name", f->name()},
                      {"type", field_type_name(f->type())},
                      {"components", f->components()},
                      {"value_bytes", f->value_bytes()}});
  Json recorder_states = Json::array();
  for (const auto& r : recorders) recorder_states.push_back(r->checkpoint_state());
  const Json meta{{"wcmps_checkpoint", output::checkpoint_format_version},
                  {"wcmps_version", version()},
                  {"git_revision", git_revision()},
                  {"dimension", D},
                  {"particles", ps.size()},
                  {"time", sim.time()},
                  {"steps", sim.steps()},
                  {"scene", comparable_scene(sim.scene().resolved)},
                  {"plugins", plugin_list(sim.plugins_used())},
                  {"fields", fields}};
  const Json run{{"output_index", progress.output_index},
                 {"next_output", progress.next_output},
                 {"last_output_time", progress.last_output_time},
                 {"mach_warned", progress.mach_warned},
                 {"density_warned", progress.density_warned},
                 {"recorders", recorder_states},
                 {"output", out.checkpoint_state()}};
  sections.push_back({"meta", meta.dump()});
  sections.push_back({"simulation", sim.checkpoint_state().dump()});
  sections.push_back({"run", run.dump()});
  for (const auto& f : ps.fields())
    sections.push_back(
        {"field:" + f->name(), std::string(static_cast<const char*>(f->raw()), f->size() * f->value_bytes())});
  const fs::path dir = out.dir() / "checkpoints";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("{}: cannot be created: {}", dir.string(), ec.message()));
  const fs::path file = dir / fmt::format("checkpoint_{:06d}.wcp", sim.steps());
  output::write_checkpoint_file(file, sections);
  const auto files = checkpoint_files(out.dir());
  for (std::size_t k = static_cast<std::size_t>(std::max<Index>(keep, 1)); k < files.size(); ++k)
    fs::remove(files[k], ec);
  return file;
}

template <int D>
RunProgress restore_checkpoint(const fs::path& file, Simulation<D>& sim, output::RunOutput& out,
                               Recorders<D>& recorders) {
  const std::string src = file.string();
  const auto sections = output::read_checkpoint_file(file);
  auto json_of = [&](const char* name) {
    try {
      return Json::parse(output::checkpoint_section(sections, name, file).bytes);
    } catch (const Json::exception& e) {
      throw InputError(fmt::format("checkpoint {}: section '{}' is malformed: {}", src, name, e.what()));
    }
  };
  const Json meta = json_of("meta");
  ParticleSet<D>& ps = sim.particles();
  try {
    if (meta.at("dimension").get<int>() != D)
      throw InputError(
          fmt::format("checkpoint {}: a {}-D run, the scene is {}-D", src, meta.at("dimension").get<int>(), D));
    const Json here = comparable_scene(sim.scene().resolved);
    if (const std::string d = first_difference(meta.at("scene"), here, ""); !d.empty())
      throw InputError(
          fmt::format("checkpoint {}: written for another scene: {} is {} there, {} here (only time.t_end "
                      "and output.checkpoint may change on a restart)",
                      src, d, show(meta.at("scene"), d), show(here, d)));
    const Json plugins = plugin_list(sim.plugins_used());
    if (meta.at("plugins") != plugins)
      throw InputError(fmt::format("checkpoint {}: written with the plugins {}, this run has {}", src,
                                   show_value(meta.at("plugins")), show_value(plugins)));
    const auto n = meta.at("particles").get<std::size_t>();
    if (n != ps.size())
      throw InputError(fmt::format("checkpoint {}: {} particles, the scene generates {}", src, n, ps.size()));
    const Json& fields = meta.at("fields");
    if (fields.size() != ps.fields().size())
      throw InputError(
          fmt::format("checkpoint {}: {} particle fields, this run has {}", src, fields.size(), ps.fields().size()));
    for (const Json& f : fields) {
      const std::string name = f.at("name").get<std::string>();
      FieldBase* target = nullptr;
      for (const auto& g : ps.fields())
        if (g->name() == name) target = g.get();
      if (!target || f.at("type").get<std::string>() != field_type_name(target->type()) ||
          f.at("components").get<int>() != target->components() ||
          f.at("value_bytes").get<std::size_t>() != target->value_bytes())
        throw InputError(
            fmt::format("checkpoint {}: particle field '{}' is not one of this run's, or of another type", src, name));
      const std::string& bytes = output::checkpoint_section(sections, "field:" + name, file).bytes;
      if (bytes.size() != n * target->value_bytes())
        throw InputError(fmt::format("checkpoint {}: particle field '{}' holds {} bytes, expected {}", src, name,
                                     bytes.size(), n * target->value_bytes()));
      std::memcpy(target->raw_mutable(), bytes.data(), bytes.size());
    }
    sim.restore_checkpoint_state(json_of("simulation"), src);
    const Json run = json_of("run");
    const Json& states = run.at("recorders");
    if (states.size() != recorders.size())
      throw InputError(
          fmt::format("checkpoint {}: {} recorders, the scene names {}", src, states.size(), recorders.size()));
    for (std::size_t k = 0; k < recorders.size(); ++k) recorders[k]->restore_checkpoint_state(states[k]);
    out.restore_checkpoint_state(run.at("output"));
    return RunProgress{run.at("output_index").get<Index>(), run.at("next_output").get<Real>(),
                       run.at("last_output_time").get<Real>(), run.at("mach_warned").get<Real>(),
                       run.at("density_warned").get<Real>()};
  } catch (const Json::exception& e) {
    throw InputError(fmt::format("checkpoint {}: malformed: {}", src, e.what()));
  }
}

template fs::path write_checkpoint<2>(const Simulation<2>&, const output::RunOutput&, const Recorders<2>&,
                                      const RunProgress&, Index);
template fs::path write_checkpoint<3>(const Simulation<3>&, const output::RunOutput&, const Recorders<3>&,
                                      const RunProgress&, Index);
template RunProgress restore_checkpoint<2>(const fs::path&, Simulation<2>&, output::RunOutput&, Recorders<2>&);
template RunProgress restore_checkpoint<3>(const fs::path&, Simulation<3>&, output::RunOutput&, Recorders<3>&);

}  // namespace wcmps
