// Checkpoints of a run (see checkpoint.hpp; docs/robustness.md, "Checkpoints").
#include "wcmps/simulation/checkpoint.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/base/version.hpp"
#include "wcmps/output/checkpoint_file.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <utility>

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
std::uint64_t checkpoint_size_limit(const Simulation<D>& sim) {
  const ParticleSet<D>& ps = sim.particles();
  std::uint64_t bytes = 8 + 4 + 4 + 8 + (std::uint64_t{256} << 20);
  for (const auto& f : ps.fields()) bytes += 4 + 6 + f->name().size() + 8 + ps.size() * f->value_bytes();
  return bytes;
}

namespace {

// The checkpoint's particle fields, copied into the simulation's, then checked against what the
// scene generated (the particles were just laid by it): the same count of each kind and phase (a
// phase index out of range crashed the run), the same ids, every double finite, every phase
// particle inside the domain. The particles' order is the checkpoint's own (the next sort starts
// from it), so the comparison is by counts and sorted ids, not particle by particle.
template <int D>
void restore_fields(const Json& meta, const std::vector<output::CheckpointSection>& sections, const fs::path& file,
                    Simulation<D>& sim) {
  const std::string src = file.string();
  ParticleSet<D>& ps = sim.particles();
  const std::size_t n = ps.size();
  if (n == 0) return;  // no scene generates none (bodies are required); nothing to restore
  std::map<std::pair<int, std::int32_t>, std::size_t> generated;
  for (std::size_t i = 0; i < n; ++i) ++generated[{ps.kind()[i], ps.phase()[i]}];
  std::vector<Index> generated_ids = ps.id();
  std::sort(generated_ids.begin(), generated_ids.end());

  const Json& fields = meta.at("fields");
  if (!fields.is_array() || fields.size() != ps.fields().size())
    throw InputError(fmt::format("checkpoint {}: section 'meta': fields: {} particle fields, this run has {}", src,
                                 fields.is_array() ? fields.size() : 0, ps.fields().size()));
  std::set<std::string> restored;
  for (const Json& f : fields) {
    const std::string name = f.at("name").get<std::string>();
    FieldBase* target = nullptr;
    for (const auto& g : ps.fields())
      if (g->name() == name) target = g.get();
    if (!target || f.at("type").get<std::string>() != field_type_name(target->type()) ||
        f.at("components").get<int>() != target->components() ||
        f.at("value_bytes").get<std::size_t>() != target->value_bytes())
      throw InputError(
          fmt::format("checkpoint {}: section 'meta': particle field '{}' is not one of this run's, or "
                      "of another type",
                      src, name));
    if (!restored.insert(name).second)
      throw InputError(fmt::format("checkpoint {}: section 'meta': particle field '{}' is listed twice", src, name));
    const std::string& bytes = output::checkpoint_section(sections, "field:" + name, file).bytes;
    if (bytes.size() != n * target->value_bytes())
      throw InputError(
          fmt::format("checkpoint {}: section 'field:{}' holds {} bytes, expected {} ({} particles of {} "
                      "bytes)",
                      src, name, bytes.size(), n * target->value_bytes(), n, target->value_bytes()));
    std::memcpy(target->raw_mutable(), bytes.data(), bytes.size());
  }

  auto refuse = [&](const std::string& field, std::size_t i, const std::string& what) {
    throw InputError(fmt::format("checkpoint {}: section 'field:{}': particle {} {}", src, field, i, what));
  };
  for (std::size_t i = 0; i < n; ++i)
    if (ps.kind()[i] > static_cast<std::uint8_t>(ParticleKind::wall))
      refuse("kind", i, fmt::format("has kind {}, expected 0 (phase) or 1 (wall)", ps.kind()[i]));
  std::map<std::pair<int, std::int32_t>, std::size_t> found;
  for (std::size_t i = 0; i < n; ++i) {
    const auto key = std::pair<int, std::int32_t>{ps.kind()[i], ps.phase()[i]};
    if (!generated.contains(key))
      refuse("phase", i,
             fmt::format("is a {} particle of {} {}, which the scene has not", ps.is_wall(i) ? "wall" : "phase",
                         ps.is_wall(i) ? "boundary" : "phase", ps.phase()[i]));
    ++found[key];
  }
  for (const auto& [key, count] : generated)
    if (found[key] != count)
      throw InputError(fmt::format(
          "checkpoint {}: sections 'field:kind' and 'field:phase': {} {} particles of {} {}, "
          "the scene generates {}",
          src, found[key], key.first ? "wall" : "phase", key.first ? "boundary" : "phase", key.second, count));
  std::vector<Index> ids = ps.id();
  std::sort(ids.begin(), ids.end());
  if (const auto d = std::mismatch(ids.begin(), ids.end(), generated_ids.begin()); d.first != ids.end())
    throw InputError(fmt::format(
        "checkpoint {}: section 'field:id': the ids are not the scene's particles' (id {} "
        "where the scene has {}{})",
        src, *d.first, *d.second, d.first != ids.begin() && *d.first == *(d.first - 1) ? ", a repeated id" : ""));
  // The core's state finite where the guards require it (positions and velocities of every
  // particle; pressure, number density, density of the phase particles). A model's own fields are
  // the model's: a wall law's friction may be infinite on purpose.
  auto finite = [&](const std::string& field, const Real* v, std::size_t per, bool phase_only) {
    for (std::size_t k = 0; k < n * per; ++k)
      if (!(phase_only && ps.is_wall(k / per)) && !std::isfinite(v[k]))
        refuse(field, k / per, fmt::format("holds {}: the value must be finite", v[k]));
  };
  finite("position", ps.position().front().data(), D, false);
  finite("velocity", ps.velocity().front().data(), D, false);
  finite("pressure", ps.pressure().data(), 1, true);
  finite("number_density", ps.number_density().data(), 1, true);
  finite("density", ps.density().data(), 1, true);
  const auto& context = sim.context();
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.is_wall(i)) continue;
    for (int a = 0; a < D; ++a)
      if (!context.periodic[static_cast<std::size_t>(a)] &&
          (ps.position()[i][a] < context.domain_min[a] || ps.position()[i][a] > context.domain_max[a]))
        refuse("position", i,
               fmt::format("lies at {} on axis {}, outside the domain [{}, {}]", ps.position()[i][a], a,
                           context.domain_min[a], context.domain_max[a]));
  }
}

// The run loop's progress: every figure finite, the output number a count.
RunProgress run_progress(const Json& run, const std::string& src) {
  const RunProgress p{run.at("output_index").get<Index>(), run.at("next_output").get<Real>(),
                      run.at("last_output_time").get<Real>(), run.at("mach_warned").get<Real>(),
                      run.at("density_warned").get<Real>()};
  if (p.output_index < 0)
    throw InputError(
        fmt::format("checkpoint {}: section 'run': output_index is {}, expected a count (>= 0)", src, p.output_index));
  for (const auto& [key, v] :
       {std::pair{"next_output", p.next_output}, std::pair{"last_output_time", p.last_output_time},
        std::pair{"mach_warned", p.mach_warned}, std::pair{"density_warned", p.density_warned}})
    if (!std::isfinite(v))
      throw InputError(fmt::format("checkpoint {}: section 'run': {} is {}, expected a finite number", src, key, v));
  return p;
}

// Reads and checks the file, restores the simulation (fields, then its own state) and checks the
// recorders' and the output's states against the run without touching the folder.
template <int D>
RestoredCheckpoint restore_from(const fs::path& file, const std::vector<output::CheckpointSection>& sections,
                                const fs::path& out_dir, Simulation<D>& sim) {
  const std::string src = file.string();
  auto json_of = [&](const char* name) {
    try {
      return Json::parse(output::checkpoint_section(sections, name, file).bytes);
    } catch (const Json::exception& e) {
      throw InputError(fmt::format("checkpoint {}: section '{}' is malformed: {}", src, name, e.what()));
    }
  };
  const char* section = "meta";
  try {
    const Json meta = json_of("meta");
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
    if (n != sim.particles().size())
      throw InputError(
          fmt::format("checkpoint {}: {} particles, the scene generates {}", src, n, sim.particles().size()));
    restore_fields(meta, sections, file, sim);
    section = "simulation";
    sim.restore_checkpoint_state(json_of("simulation"), src);
    section = "run";
    const Json run = json_of("run");
    RestoredCheckpoint r{file, run_progress(run, src), run.at("recorders"), run.at("output")};
    // The recorders' states, tried on recorders of their own (the run's are made by the run loop).
    auto recorders = make_recorders<D>(sim.scene(), sim.context());
    if (!r.recorders.is_array() || r.recorders.size() != recorders.size())
      throw InputError(fmt::format("checkpoint {}: section 'run': recorders: {} states, the scene names {} recorders",
                                   src, r.recorders.is_array() ? r.recorders.size() : 0, recorders.size()));
    for (std::size_t k = 0; k < recorders.size(); ++k) recorders[k]->restore_checkpoint_state(r.recorders[k]);
    try {
      output::RunOutput::check_checkpoint_state(r.output, out_dir, sim.scene().output.formats, r.progress.output_index);
    } catch (const InputError& e) {
      throw InputError(fmt::format("checkpoint {}: section 'run': {}", src, e.what()));
    }
    return r;
  } catch (const Json::exception& e) {
    throw InputError(fmt::format("checkpoint {}: section '{}' is malformed: {}", src, section, e.what()));
  } catch (const std::invalid_argument& e) {  // a recorder's or a table's own check
    throw InputError(fmt::format("checkpoint {}: section '{}': {}", src, section, e.what()));
  }
}

}  // namespace

template <int D>
RestoredCheckpoint restore_checkpoint(const fs::path& out_dir, const std::string& which, Simulation<D>& sim) {
  const std::uint64_t limit = checkpoint_size_limit(sim);
  if (which != "latest") return restore_from<D>(which, output::read_checkpoint_file(which, limit), out_dir, sim);
  const auto files = checkpoint_files(out_dir);
  if (files.empty())
    throw InputError(fmt::format("--restart latest: {} holds no checkpoint (checkpoints/checkpoint_NNNNNN.wcp)",
                                 (out_dir / "checkpoints").string()));
  for (const auto& f : files) {
    std::vector<output::CheckpointSection> sections;
    try {
      sections = output::read_checkpoint_file(f, limit);
    } catch (const InputError& e) {
      spdlog::warn("--restart latest: skipping {}", e.what());
      continue;
    }
    return restore_from<D>(f, sections, out_dir, sim);
  }
  throw InputError(fmt::format("--restart latest: none of the {} checkpoints in {} reads whole", files.size(),
                               (out_dir / "checkpoints").string()));
}

template fs::path write_checkpoint<2>(const Simulation<2>&, const output::RunOutput&, const Recorders<2>&,
                                      const RunProgress&, Index);
template fs::path write_checkpoint<3>(const Simulation<3>&, const output::RunOutput&, const Recorders<3>&,
                                      const RunProgress&, Index);
template RestoredCheckpoint restore_checkpoint<2>(const fs::path&, const std::string&, Simulation<2>&);
template RestoredCheckpoint restore_checkpoint<3>(const fs::path&, const std::string&, Simulation<3>&);
template std::uint64_t checkpoint_size_limit<2>(const Simulation<2>&);
template std::uint64_t checkpoint_size_limit<3>(const Simulation<3>&);

}  // namespace wcmps
