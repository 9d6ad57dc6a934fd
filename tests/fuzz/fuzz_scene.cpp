// libFuzzer target: a scene file's text and --set assignments, the two ways a user hands wcmps a
// scene. Every input goes through both:
//   (a) the input as a scene file's text: parse_json_text, then (if it parses) scene_plugin_paths
//       and validate_scene against a registry holding every built-in model;
//   (b) the input cut into lines, the first at most max_overrides lines each one `--set` applied by
//       apply_override, in order, to configs/dam_break.json (read once), then validate_scene.
// wcmps::InputError is the expected refusal of bad input; any other exception (std::terminate),
// crash, sanitizer report or timeout is a finding. Built and run by tests/scripts/test_fuzz.sh.
// Environment: WCMPS_FUZZ_PLUGIN_DIR (the built-in plugins' folder) and WCMPS_FUZZ_SCENE (the
// scene of (b)) override the build tree's.
#include "wcmps/base/errors.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/json_text.hpp"
#include "wcmps/scene/scene.hpp"
#include "wcmps/scene/scene_override.hpp"

#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <string_view>

namespace {

constexpr std::size_t max_overrides = 8;

std::string setting(const char* variable, const char* fallback) {
  const char* v = std::getenv(variable);
  return v && *v ? std::string(v) : std::string(fallback);
}

// Loaded once per process: every built-in plugin (opened now, so that no iteration opens one and
// the coverage of the first iterations is not the loader's) and the scene of (b).
struct Fixture {
  wcmps::Registry registry;
  wcmps::PluginLoader loader{registry};
  wcmps::Json scene;

  Fixture() {
    const std::string plugins = setting("WCMPS_FUZZ_PLUGIN_DIR", WCMPS_FUZZ_PLUGIN_DIR);
    const std::string file = setting("WCMPS_FUZZ_SCENE", WCMPS_FUZZ_SCENE);
    try {
      if (loader.load_directory(plugins).empty()) throw wcmps::InputError("no plugin in " + plugins);
      scene = wcmps::read_json_file(file);
      (void)wcmps::validate_scene(scene, file, registry);  // the fixture itself must be valid
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz_scene: cannot set up (plugins %s, scene %s): %s\n", plugins.c_str(), file.c_str(),
                   e.what());
      std::abort();
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Nothing printed, but every message still formatted (a bad format string is a finding).
  auto logger = std::make_shared<spdlog::logger>("fuzz", std::make_shared<spdlog::sinks::null_sink_mt>());
  logger->set_level(spdlog::level::trace);
  spdlog::set_default_logger(logger);
  (void)fixture();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Fixture& f = fixture();

  // (a) The scene file's text.
  try {
    const wcmps::Json raw = wcmps::parse_json_text(text, "fuzz");
    (void)wcmps::scene_plugin_paths(raw, "fuzz.json");
    (void)wcmps::validate_scene(raw, "fuzz.json", f.registry);
  } catch (const wcmps::InputError&) {}

  // (b) The lines as --set assignments on the shipped scene (no newline: the whole input is one;
  // a final newline ends the last line).
  try {
    wcmps::Json scene = f.scene;
    std::size_t start = 0, n = 0;
    do {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      wcmps::apply_override(scene, std::string(text.substr(start, end - start)));
      start = end + 1;
    } while (start < text.size() && ++n < max_overrides);
    (void)wcmps::validate_scene(scene, "dam_break.json", f.registry);
  } catch (const wcmps::InputError&) {}
  return 0;
}
