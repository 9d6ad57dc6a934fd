// The plugin loader and the model registry, through real shared objects: the built-in plugins,
// the deliberately broken test plugins of tests/plugins/, junk files made at test time, and a
// user plugin named by a scene's plugin_paths.
#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "plugins/test_plugin_constants.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/plugin/fingerprint.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/plugin_api.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

namespace fs = std::filesystem;
using wcmps::InputError;
using wcmps::Json;
using wcmps::ModelEntry;
using wcmps::ModelKind;
using wcmps::ParameterTable;
using wcmps::PluginInfo;
using wcmps::PluginLoader;
using wcmps::Registry;
using wcmps::testing::builtin_plugin;
using wcmps::testing::canonical_string;
using wcmps::testing::input_error_of;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::ScopedEnv;
using wcmps::testing::test_plugin;
using wcmps::testing::test_plugin_dir;

namespace {

std::vector<std::string> names_of(const std::vector<PluginInfo>& infos) {
  std::vector<std::string> out;
  for (const auto& p : infos) out.push_back(p.name);
  return out;
}

// A bare registry entry (no factories) for the registry's own tests.
ModelEntry bare_entry(ModelKind kind, const std::string& name, const std::string& summary = "") {
  ModelEntry e;
  e.kind = kind;
  e.name = name;
  e.summary = summary;
  return e;
}

// The tiny test scene as JSON, to be edited by a test.
Json tiny_scene() {
  std::ifstream in(fs::path(WCMPS_TEST_DATA_DIR) / "scenes" / "tiny_tank.json");
  REQUIRE(in.good());
  return Json::parse(in);
}

void write_json(const fs::path& path, const Json& j) { wcmps::testing::write_text_file(path, j.dump(2)); }

// The built-in plugins, in the order of their files' names (the loader's order within a folder).
const std::vector<std::string> builtin_plugin_names{
    "artificial_viscosity", "effective_pressure", "gate",     "mu_i",         "newtonian",
    "particle_collision",   "particle_shifting",  "periodic", "viscoplastic", "wall"};

// A plugin found in an earlier search folder, then the built-in ones.
std::vector<std::string> with_first(const std::string& name) {
  std::vector<std::string> v{name};
  v.insert(v.end(), builtin_plugin_names.begin(), builtin_plugin_names.end());
  return v;
}

}  // namespace

TEST_CASE("plugin loader: the built-in plugins load from WCMPS_PLUGIN_DIR and register every built-in model") {
  Registry registry;
  PluginLoader loader(registry);
  const std::vector<PluginInfo> infos = loader.load_directory(WCMPS_PLUGIN_DIR);
  // In file-name order: libwcmps_effective_pressure, libwcmps_mu_i, libwcmps_newtonian, ...
  CHECK(names_of(infos) == builtin_plugin_names);
  REQUIRE(loader.loaded().size() == infos.size());
  for (std::size_t i = 0; i < infos.size(); ++i) {
    CHECK(loader.loaded()[i].path == infos[i].path);
    CHECK(infos[i].version == "1.0.0");
    CHECK(fs::path(infos[i].path).is_absolute());
    CHECK(infos[i].path == canonical_string(builtin_plugin(infos[i].name)));
  }
  CHECK(registry.shadowed().empty());
  CHECK(registry.names(ModelKind::rheology) ==
        std::vector<std::string>{"bingham", "herschel_bulkley", "mu_i", "newtonian"});
  CHECK(registry.names(ModelKind::boundary) == std::vector<std::string>{"gate", "periodic", "wall"});
  CHECK(registry.names(ModelKind::effective_pressure) ==
        std::vector<std::string>{"smoothed_dynamic", "static", "submerged_dynamic", "submerged_static"});
  CHECK(registry.names(ModelKind::step_hook) == std::vector<std::string>{"artificial_viscosity",
                                                                         "coulomb_wall_friction", "particle_collision",
                                                                         "particle_shifting"});

  const ModelEntry& newtonian = registry.find(ModelKind::rheology, "newtonian");
  CHECK(newtonian.kind == ModelKind::rheology);
  CHECK(newtonian.plugin.name == "newtonian");
  CHECK(newtonian.plugin.version == "1.0.0");
  CHECK(newtonian.plugin.path == canonical_string(builtin_plugin("newtonian")));
  REQUIRE(newtonian.parameters.find("viscosity") != nullptr);
  CHECK(newtonian.parameters.find("viscosity")->required());
  CHECK(newtonian.parameters.find("viscosity")->unit == "Pa s");
  REQUIRE(newtonian.factories);

  const ModelEntry& wall = registry.find(ModelKind::boundary, "wall");
  CHECK(wall.plugin.name == "wall");
  CHECK(wall.plugin.path == canonical_string(builtin_plugin("wall")));
  REQUIRE(wall.parameters.find("shape") != nullptr);
  const auto& shapes = wall.parameters.find("shape")->choices;
  CHECK(std::find(shapes.begin(), shapes.end(), "tank") != shapes.end());
  CHECK(std::find(shapes.begin(), shapes.end(), "box") != shapes.end());
  CHECK(wall.factories);
  CHECK_THROWS_AS((wall.create<ModelKind::rheology, 2>(wcmps::ParameterValues{}, wcmps::SceneContext<2>{})),
                  std::logic_error);                                 // a boundary is not built as a rheology
  CHECK(registry.try_find(ModelKind::rheology, "wall") == nullptr);  // names are per kind

  // The factory behind the dlopen'ed code works: a Newtonian model fills eta = viscosity.
  const auto values = newtonian.parameters.validate(Json{{"viscosity", 0.25}}, "phases[0].rheology", "test");
  const auto model = newtonian.create<ModelKind::rheology, 2>(values, wcmps::SceneContext<2>{});
  REQUIRE(model);
  std::vector<double> strain{0.0, 1.0, 100.0}, eta(3, -1.0);
  wcmps::RheologyBlock block;
  block.count = 3;
  block.strain_rate_norm = strain.data();
  block.viscosity = eta.data();
  model->evaluate(block);
  CHECK(eta == std::vector<double>{0.25, 0.25, 0.25});
  CHECK(model->viscosity_bound() == 0.25);
}

TEST_CASE("plugin loader: the search path is the scene folders then WCMPS_PLUGIN_PATH then the built-in folder") {
  const OutputTestFolder tmp("loader_search");
  fs::create_directories(tmp / "scene_plugins");
  fs::create_directories(tmp / "env_a");
  fs::create_directories(tmp / "env_b");
  CHECK(fs::equivalent(wcmps::builtin_plugin_dir(), WCMPS_PLUGIN_DIR));
  {
    // Empty entries are ignored, a missing environment folder is skipped.
    const ScopedEnv env("WCMPS_PLUGIN_PATH", (tmp / "env_a").string() + "::" + (tmp / "env_missing").string() + ":" +
                                                 (tmp / "env_b").string() + ":");
    const auto path = wcmps::plugin_search_path({tmp / "scene_plugins"});
    REQUIRE(path.size() == 4);
    CHECK(path[0] == tmp / "scene_plugins");
    CHECK(path[1] == tmp / "env_a");
    CHECK(path[2] == tmp / "env_b");
    CHECK(fs::equivalent(path[3], WCMPS_PLUGIN_DIR));
  }
  {
    const ScopedEnv env("WCMPS_PLUGIN_PATH", std::nullopt);
    const auto path = wcmps::plugin_search_path({});
    REQUIRE(path.size() == 1);
    CHECK(fs::equivalent(path[0], WCMPS_PLUGIN_DIR));
    // A scene folder must exist.
    const std::string msg = input_error_of([&] { (void)wcmps::plugin_search_path({tmp / "no_such_folder"}); });
    WCMPS_CHECK_CONTAINS(msg, "plugin_paths");
    WCMPS_CHECK_CONTAINS(msg, "no_such_folder");
    WCMPS_CHECK_CONTAINS(msg, "does not exist");
  }
}

TEST_CASE("plugin loader: refuses a plugin built for another plugin API version, naming both versions") {
  Registry registry;
  PluginLoader loader(registry);
  const fs::path file = test_plugin("bad_api_version_plugin");
  REQUIRE(fs::exists(file));
  const std::string msg = input_error_of([&] { loader.load_file(file); });
  WCMPS_CHECK_CONTAINS(msg, canonical_string(file));
  WCMPS_CHECK_CONTAINS(msg, fmt::format("API version {}", WCMPS_TEST_BAD_API_VERSION));
  WCMPS_CHECK_CONTAINS(msg, fmt::format("API version {}", WCMPS_PLUGIN_API_VERSION));
  WCMPS_CHECK_CONTAINS(msg, "rebuild");
  // Refused before register_models ran: nothing registered, nothing recorded as loaded.
  CHECK(registry.try_find(ModelKind::rheology, "bad_api_model") == nullptr);
  CHECK(registry.all().empty());
  CHECK(loader.loaded().empty());
  // Refused again on a second try (a refusal is not remembered as "already loaded").
  CHECK_THROWS_AS(loader.load_file(file), InputError);
  // The same plugin as the only file of a plugin folder: the folder is refused too.
  CHECK_THROWS_AS(loader.load_directory(test_plugin_dir("bad_api_version_plugin")), InputError);
}

TEST_CASE("plugin loader: refuses a plugin with another build fingerprint, naming both fingerprints") {
  // The host's fingerprint is the one this test (same compiler and libraries) expands.
  CHECK(std::string(wcmps::host_build_fingerprint()) == WCMPS_BUILD_FINGERPRINT);
  Registry registry;
  PluginLoader loader(registry);
  const fs::path file = test_plugin("bad_fingerprint_plugin");
  REQUIRE(fs::exists(file));
  const std::string msg = input_error_of([&] { loader.load_file(file); });
  WCMPS_CHECK_CONTAINS(msg, canonical_string(file));
  WCMPS_CHECK_CONTAINS(msg, fmt::format("'{}'", WCMPS_TEST_BAD_FINGERPRINT));
  WCMPS_CHECK_CONTAINS(msg, fmt::format("'{}'", wcmps::host_build_fingerprint()));
  WCMPS_CHECK_CONTAINS(msg, "fingerprint");
  CHECK(registry.try_find(ModelKind::rheology, "bad_fingerprint_model") == nullptr);
  CHECK(registry.all().empty());
  CHECK(loader.loaded().empty());
}

TEST_CASE("plugin loader: refuses a shared object without the entry symbol") {
  Registry registry;
  PluginLoader loader(registry);
  const fs::path file = test_plugin("no_entry_plugin");
  REQUIRE(fs::exists(file));
  const std::string msg = input_error_of([&] { loader.load_file(file); });
  WCMPS_CHECK_CONTAINS(msg, canonical_string(file));
  WCMPS_CHECK_CONTAINS(msg, "not a wcmps plugin");
  WCMPS_CHECK_CONTAINS(msg, WCMPS_PLUGIN_ENTRY_SYMBOL);
  CHECK(loader.loaded().empty());
  CHECK(registry.all().empty());
}

TEST_CASE("plugin loader: refuses junk files named lib-something.so and files that are not regular") {
  const OutputTestFolder tmp("loader_junk");
  wcmps::testing::write_text_file(tmp / "libjunk.so", wcmps::testing::garbage_bytes());
  wcmps::testing::write_text_file(tmp / "libempty.so", "");
  wcmps::testing::write_text_file(tmp / "libtruncated.so", std::string("\x7f"
                                                                       "ELF\x02\x01\x01",
                                                                       7));
  fs::create_directories(tmp / "libfolder.so");
  Registry registry;
  PluginLoader loader(registry);

  for (const char* name : {"libjunk.so", "libempty.so", "libtruncated.so"}) {
    CAPTURE(name);
    const std::string msg = input_error_of([&] { loader.load_file(tmp / name); });
    WCMPS_CHECK_CONTAINS(msg, name);
    WCMPS_CHECK_CONTAINS(msg, "plugin ");
    WCMPS_CHECK_CONTAINS(msg, "cannot be loaded");
  }
  {
    const std::string msg = input_error_of([&] { loader.load_file(tmp / "libfolder.so"); });
    WCMPS_CHECK_CONTAINS(msg, "libfolder.so");
    WCMPS_CHECK_CONTAINS(msg, "not a regular file");
  }
  // A folder holding a junk plugin is refused as a whole (folders named *.so are skipped).
  {
    const std::string msg = input_error_of([&] { loader.load_directory(tmp.path()); });
    WCMPS_CHECK_CONTAINS(msg, "cannot be loaded");
    WCMPS_CHECK_NOT_CONTAINS(msg, "libfolder.so");
  }
  // An unreadable file (only testable without root, which reads everything).
  if (::geteuid() != 0) {
    wcmps::testing::write_text_file(tmp / "libunreadable.so", wcmps::testing::garbage_bytes());
    fs::permissions(tmp / "libunreadable.so", fs::perms::none);
    const std::string msg = input_error_of([&] { loader.load_file(tmp / "libunreadable.so"); });
    WCMPS_CHECK_CONTAINS(msg, "libunreadable.so");
    WCMPS_CHECK_CONTAINS(msg, "cannot be read");
    fs::permissions(tmp / "libunreadable.so", fs::perms::owner_all);
  }
  CHECK(loader.loaded().empty());
  CHECK(registry.all().empty());
}

TEST_CASE("plugin loader: a missing plugin file or plugin folder is refused with its name") {
  const OutputTestFolder tmp("loader_missing");
  Registry registry;
  PluginLoader loader(registry);
  {
    const std::string msg = input_error_of([&] { loader.load_file(tmp / "libnosuch.so"); });
    WCMPS_CHECK_CONTAINS(msg, (tmp / "libnosuch.so").string());
    WCMPS_CHECK_CONTAINS(msg, "not found");
  }
  {
    const std::string msg = input_error_of([&] { loader.load_directory(tmp / "nosuchfolder"); });
    WCMPS_CHECK_CONTAINS(msg, "nosuchfolder");
    WCMPS_CHECK_CONTAINS(msg, "cannot be listed");
  }
  // An existing empty folder is fine: nothing to load.
  CHECK(loader.load_directory(tmp.path()).empty());
  CHECK(loader.loaded().empty());
}

TEST_CASE("plugin loader: loading the same file twice is a no-op, whatever the path spelling") {
  const OutputTestFolder tmp("loader_twice");
  Registry registry;
  PluginLoader loader(registry);
  const fs::path file = builtin_plugin("newtonian");
  const PluginInfo first = loader.load_file(file);
  CHECK(first.name == "newtonian");
  CHECK(first.version == "1.0.0");
  CHECK(first.path == canonical_string(file));

  const PluginInfo second = loader.load_file(file);
  CHECK(second.name == first.name);
  CHECK(second.version == first.version);
  CHECK(second.path == first.path);
  // Another spelling of the same file, and a symbolic link to it.
  const PluginInfo third = loader.load_file(file.parent_path() / "." / file.filename());
  CHECK(third.path == first.path);
  fs::create_symlink(fs::canonical(file), tmp / "libalias.so");
  const PluginInfo fourth = loader.load_file(tmp / "libalias.so");
  CHECK(fourth.path == first.path);

  CHECK(loader.loaded().size() == 1);
  CHECK(registry.shadowed().empty());  // registering again would have shadowed newtonian
  CHECK(registry.names(ModelKind::rheology) == std::vector<std::string>{"newtonian"});

  // Then the whole built-in folder: newtonian is not loaded a second time.
  loader.load_directory(WCMPS_PLUGIN_DIR);
  std::vector<std::string> expected{"newtonian"};
  for (const auto& name : builtin_plugin_names)
    if (name != "newtonian") expected.push_back(name);
  CHECK(names_of(loader.loaded()) == expected);
  CHECK(registry.shadowed().empty());
}

TEST_CASE("plugin loader: a plugin folder loads only its lib-prefixed .so files in name order") {
  const OutputTestFolder tmp("loader_folder");
  // liba_shadow.so sorts before libb_user.so, so the shadow plugin registers user_constant first.
  fs::copy_file(test_plugin("shadow_rheology_plugin"), tmp / "liba_shadow.so");
  fs::copy_file(test_plugin("user_rheology_plugin"), tmp / "libb_user.so");
  fs::copy_file(test_plugin("bad_api_version_plugin"), tmp / "bad_api.so");       // no lib prefix
  fs::copy_file(test_plugin("bad_api_version_plugin"), tmp / "libbad_api.so.1");  // not *.so
  fs::copy_file(test_plugin("bad_api_version_plugin"), tmp / "libbad_api.txt");   // not *.so
  wcmps::testing::write_text_file(tmp / "README.txt", "not a plugin\n");
  Registry registry;
  PluginLoader loader(registry);
  const auto infos = loader.load_directory(tmp.path());
  CHECK(names_of(infos) == std::vector<std::string>{"shadow_rheology", "user_rheology"});
  REQUIRE(infos.size() == 2);
  CHECK(infos[0].path == canonical_string(tmp / "liba_shadow.so"));
  CHECK(infos[1].path == canonical_string(tmp / "libb_user.so"));
  CHECK(infos[1].version == "2.3.4");
  CHECK(registry.find(ModelKind::rheology, "user_constant").plugin.name == "shadow_rheology");
  CHECK(registry.shadowed() ==
        std::vector<std::string>{"rheology/user_constant (" + canonical_string(tmp / "libb_user.so") + ")"});
}

TEST_CASE("registry: an unknown model name lists the sorted known names and suggests a near miss") {
  Registry registry;
  registry.set_current_plugin({"p", "1.0", "/plugins/libp.so"});
  for (const char* name : {"zeta", "alpha", "mid_model"}) CHECK(registry.add(bare_entry(ModelKind::rheology, name)));
  CHECK(registry.add(bare_entry(ModelKind::boundary, "beta")));
  CHECK(registry.names(ModelKind::rheology) == std::vector<std::string>{"alpha", "mid_model", "zeta"});
  CHECK(registry.find(ModelKind::rheology, "zeta").plugin.path == "/plugins/libp.so");

  {
    const std::string msg = input_error_of(
        [&] { (void)registry.find(ModelKind::rheology, "alpah", "scene.json: phases[0].rheology.model"); });
    CHECK(msg.rfind("scene.json: phases[0].rheology.model: ", 0) == 0);
    WCMPS_CHECK_CONTAINS(msg, "unknown rheology model 'alpah'");
    WCMPS_CHECK_CONTAINS(msg, "(did you mean 'alpha'?)");
    WCMPS_CHECK_CONTAINS(msg, "known rheology models: alpha, mid_model, zeta");
    WCMPS_CHECK_NOT_CONTAINS(msg, "beta");  // the other kind's names are not offered
  }
  {
    const std::string msg = input_error_of([&] { (void)registry.find(ModelKind::rheology, "qqqqqqqqqqqq"); });
    WCMPS_CHECK_CONTAINS(msg, "unknown rheology model 'qqqqqqqqqqqq'");
    WCMPS_CHECK_NOT_CONTAINS(msg, "did you mean");
    WCMPS_CHECK_CONTAINS(msg, "alpha, mid_model, zeta");
  }
  {
    const std::string msg = input_error_of([&] { (void)registry.find(ModelKind::effective_pressure, "mu_i"); });
    WCMPS_CHECK_CONTAINS(msg, "unknown effective_pressure model 'mu_i'");
    WCMPS_CHECK_CONTAINS(msg, "(none loaded)");
  }
  // The same through the real built-in plugins.
  Registry real;
  PluginLoader loader(real);
  loader.load_directory(WCMPS_PLUGIN_DIR);
  const std::string msg = input_error_of([&] { (void)real.find(ModelKind::boundary, "wal"); });
  WCMPS_CHECK_CONTAINS(msg, "(did you mean 'wall'?)");
  WCMPS_CHECK_CONTAINS(msg, "known boundary models: gate, periodic, wall");
}

TEST_CASE("registry: the first registration of a model name wins and later ones are recorded as shadowed") {
  Registry registry;
  registry.set_current_plugin({"first", "1.0", "/p/libfirst.so"});
  CHECK(registry.add(bare_entry(ModelKind::rheology, "alpha", "the first")));
  registry.set_current_plugin({"second", "2.0", "/p/libsecond.so"});
  CHECK_FALSE(registry.add(bare_entry(ModelKind::rheology, "alpha", "the second")));
  CHECK(registry.add(bare_entry(ModelKind::boundary, "alpha", "another kind")));  // names are per kind
  CHECK(registry.find(ModelKind::rheology, "alpha").summary == "the first");
  CHECK(registry.find(ModelKind::rheology, "alpha").plugin.name == "first");
  CHECK(registry.find(ModelKind::boundary, "alpha").plugin.name == "second");
  CHECK(registry.shadowed() == std::vector<std::string>{"rheology/alpha (/p/libsecond.so)"});
  CHECK(registry.all().size() == 2);

  SUBCASE("two test plugins loaded by file") {
    Registry r;
    PluginLoader loader(r);
    loader.load_file(test_plugin("user_rheology_plugin"));
    loader.load_file(test_plugin("shadow_rheology_plugin"));
    const ModelEntry& user = r.find(ModelKind::rheology, "user_constant");
    CHECK(user.plugin.name == "user_rheology");
    CHECK(user.plugin.version == "2.3.4");
    CHECK(user.plugin.path == canonical_string(test_plugin("user_rheology_plugin")));
    CHECK(user.parameters.find("factor") != nullptr);  // the user plugin's table, not the shadow's
    CHECK(r.find(ModelKind::rheology, "newtonian").plugin.name == "shadow_rheology");  // first newtonian here
    CHECK(r.shadowed() == std::vector<std::string>{"rheology/user_constant (" +
                                                   canonical_string(test_plugin("shadow_rheology_plugin")) + ")"});
  }
  SUBCASE("an earlier search folder takes precedence over the built-in folder") {
    Registry r;
    PluginLoader loader(r);
    loader.load_search_path({test_plugin_dir("shadow_rheology_plugin"), WCMPS_PLUGIN_DIR});
    CHECK(r.find(ModelKind::rheology, "newtonian").plugin.name == "shadow_rheology");
    CHECK(r.find(ModelKind::rheology, "newtonian").summary == "shadow copy of newtonian (test plugin)");
    CHECK(r.find(ModelKind::boundary, "wall").plugin.name == "wall");
    CHECK(r.shadowed() ==
          std::vector<std::string>{"rheology/newtonian (" + canonical_string(builtin_plugin("newtonian")) + ")"});
    CHECK(names_of(loader.loaded()) == with_first("shadow_rheology"));
  }
}

TEST_CASE(
    "plugin loader: a user plugin named by a scene's plugin_paths relative to the scene file is loaded and used") {
  const ScopedEnv env("WCMPS_PLUGIN_PATH", std::nullopt);
  const OutputTestFolder tmp("loader_user");
  const fs::path scene_dir = tmp / "scenes" / "deep";
  fs::create_directories(scene_dir);
  // Relative to the scene file's folder, not to the working directory (ctest runs elsewhere):
  // "../user_plugins" is a link to the test plugin's folder next to the scene's folder.
  fs::create_directory_symlink(test_plugin_dir("user_rheology_plugin"), tmp / "scenes" / "user_plugins");
  const fs::path relative = "../user_plugins";
  REQUIRE_FALSE(fs::exists(fs::current_path() / relative));
  Json scene = tiny_scene();
  scene["plugin_paths"] = Json::array({relative.string()});
  scene["phases"][0]["rheology"] = Json{{"model", "user_constant"}, {"factor", 2.5}};
  write_json(scene_dir / "scene.json", scene);

  Registry registry;
  PluginLoader loader(registry);
  const wcmps::Scene s = wcmps::load_scene(scene_dir / "scene.json", {}, registry, loader);

  const std::string user_path = canonical_string(test_plugin("user_rheology_plugin"));
  REQUIRE_FALSE(loader.loaded().empty());
  // The scene's folders come first in the search path.
  CHECK(loader.loaded().front().name == "user_rheology");
  CHECK(loader.loaded().front().version == "2.3.4");
  CHECK(loader.loaded().front().path == user_path);
  // The user's plugin has no manifest: it is opened to learn its models; of the built-in ones only
  // the wall's, which the scene names (its rheology is the user's).
  CHECK(names_of(loader.loaded()) == std::vector<std::string>{"user_rheology", "wall"});
  REQUIRE(s.plugin_paths.size() == 1);
  CHECK(s.plugin_paths[0].is_absolute());
  CHECK(fs::equivalent(s.plugin_paths[0], test_plugin_dir("user_rheology_plugin")));
  CHECK(registry.names(ModelKind::rheology) ==
        std::vector<std::string>{"bingham", "herschel_bulkley", "mu_i", "newtonian", "user_constant"});
  CHECK(registry.find(ModelKind::rheology, "user_constant").plugin.path == user_path);

  // The plugin's own table validated the phase's rheology and filled its defaults.
  REQUIRE(s.phases.size() == 1);
  CHECK(s.phases[0].rheology.model == "user_constant");
  CHECK(s.phases[0].rheology.parameters.real("viscosity") == 0.002);
  CHECK(s.phases[0].rheology.parameters.real("factor") == 2.5);
  CHECK(s.phases[0].rheology.parameters.string("flavour") == "plain");
  CHECK(s.resolved["phases"][0]["rheology"] ==
        Json{{"model", "user_constant"}, {"viscosity", 0.002}, {"factor", 2.5}, {"flavour", "plain"}});

  // The model runs: the simulation records the plugin and the viscosity is eta_0 * factor.
  wcmps::Simulation<2> sim(s, registry);
  const auto used = sim.plugins_used();
  CHECK(std::any_of(used.begin(), used.end(), [&](const PluginInfo& p) {
    return p.name == "user_rheology" && p.version == "2.3.4" && p.path == user_path;
  }));
  sim.step(1.0);
  const auto& eta = sim.particles().field<double>("viscosity");
  std::size_t checked = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) {
    if (sim.particles().is_wall(i)) continue;
    CHECK(eta[i] == doctest::Approx(0.005).epsilon(1e-12));
    ++checked;
  }
  CHECK(checked == sim.generation().phase_particles);

  SUBCASE("the plugin's table refuses a bad parameter, naming the path") {
    scene["phases"][0]["rheology"] = Json{{"model", "user_constant"}, {"factor", 20}};
    write_json(scene_dir / "bad.json", scene);
    Registry r;
    PluginLoader l(r);
    const std::string msg = input_error_of([&] { (void)wcmps::load_scene(scene_dir / "bad.json", {}, r, l); });
    WCMPS_CHECK_CONTAINS(msg, "phases[0].rheology.factor");
    WCMPS_CHECK_CONTAINS(msg, "(0, 10]");
    WCMPS_CHECK_CONTAINS(msg, "found 20");
    // An override of the plugin's parameter is validated by the same table.
    CHECK_NOTHROW((void)wcmps::load_scene(scene_dir / "bad.json", {"phases[0].rheology.factor=1"}, r, l).phases.size());
  }
}

TEST_CASE("plugin loader: the user plugin's choice typo is reported with a did-you-mean") {
  const ScopedEnv env("WCMPS_PLUGIN_PATH", std::nullopt);
  const OutputTestFolder tmp("loader_user_choice");
  Json scene = tiny_scene();
  scene["plugin_paths"] = Json::array({fs::relative(test_plugin_dir("user_rheology_plugin"), tmp.path()).string()});
  scene["phases"][0]["rheology"] = Json{{"model", "user_constant"}, {"flavour", "fancey"}};
  write_json(tmp / "scene.json", scene);
  Registry registry;
  PluginLoader loader(registry);
  const std::string msg = input_error_of([&] { (void)wcmps::load_scene(tmp / "scene.json", {}, registry, loader); });
  WCMPS_CHECK_CONTAINS(msg, "phases[0].rheology.flavour");
  WCMPS_CHECK_CONTAINS(msg, "one of: plain, fancy");
  WCMPS_CHECK_CONTAINS(msg, "(did you mean 'fancy'?)");
}

TEST_CASE("plugin loader: a plugin whose register function throws is refused as bad input naming the file") {
  Registry registry;
  PluginLoader loader(registry);
  const fs::path file = test_plugin("throwing_register_plugin");
  std::string msg;
  CHECK_THROWS_AS(
      [&] {
        try {
          loader.load_file(file);
        } catch (const InputError& e) {
          msg = e.what();
          throw;
        }
      }(),
      InputError);
  WCMPS_CHECK_CONTAINS(msg, canonical_string(file));
  WCMPS_CHECK_CONTAINS(msg, "register_models failed on purpose");
  CHECK(loader.loaded().empty());
  // A model registered afterwards is not attributed to the failed plugin.
  registry.add(bare_entry(ModelKind::boundary, "later"));
  CHECK(registry.find(ModelKind::boundary, "later").plugin.path.empty());
}
