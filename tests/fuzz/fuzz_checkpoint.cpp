// libFuzzer target: the checkpoint (output/checkpoint_file.hpp, simulation/checkpoint.hpp), the one
// binary file wcmps reads (`wcmps run --restart PATH`). Every input goes through these passes:
//   (a) the input as a checkpoint file, read by read_checkpoint_file;
//   (b) the input as the body of a file framed to pass the first checks: the magic number and
//       format version before it, its right FNV-1a checksum after it, so that the section parser
//       itself meets hostile bytes (section counts and lengths);
//   (c) the input cut into named sections (FuzzedDataProvider; names made distinct, as the reader
//       refuses a name twice), written by write_checkpoint_file and read back: the sections must
//       come back whole, in order (abort otherwise);
//   (d) where (a) or (b) reads, the sections restored by restore_checkpoint into a simulation of
//       WCMPS_FUZZ_RESTART_SCENE against the run folder WCMPS_FUZZ_RESTART_OUT, which
//       tests/scripts/test_fuzz.sh makes with the driver (its checkpoint is the seed that reaches
//       this pass): the checks of every value against the run. Skipped where the variable is unset.
// Where (a) or (b) reads a file, writing its sections again must give the same bytes (abort
// otherwise). wcmps::InputError is the expected refusal of a bad file; any other exception, crash,
// sanitizer report or timeout is a finding. The files live in one folder per process, under
// WCMPS_FUZZ_TMPDIR, else /dev/shm (no disk behind fsync), else the system's temporary folder.
#include "wcmps/base/errors.hpp"
#include "wcmps/output/checkpoint_file.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/checkpoint.hpp"

#include <fuzzer/FuzzedDataProvider.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;
using wcmps::output::CheckpointSection;

namespace {

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_checkpoint: %s\n", what);
  std::abort();
}

struct Folder {
  fs::path dir;
  Folder() {
    fs::path base;
    std::error_code ec;
    if (const char* v = std::getenv("WCMPS_FUZZ_TMPDIR"); v && *v)
      base = v;
    else if (fs::is_directory("/dev/shm", ec) && ::access("/dev/shm", W_OK) == 0)
      base = "/dev/shm";
    else
      base = fs::temp_directory_path();
    dir = base / ("wcmps_fuzz_checkpoint." + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const fs::path& folder() {
  static Folder f;
  return f.dir;
}

void write_bytes(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) finding("cannot write the input file");
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool same(const std::vector<CheckpointSection>& a, const std::vector<CheckpointSection>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].name != b[k].name || a[k].bytes != b[k].bytes) return false;
  return true;
}

// The FNV-1a checksum of the format (checkpoint_file.hpp), computed here independently.
std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

template <class T>
void append_integer(std::string& s, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);  // little-endian, as the format (the reader static_asserts it)
  s.append(b, sizeof v);
}

// Pass (d)'s run: the scene and the folder of the run whose checkpoint seeds the corpus, with
// every built-in plugin; absent where WCMPS_FUZZ_RESTART_OUT is unset.
struct RestartFixture {
  wcmps::Registry registry;
  wcmps::PluginLoader loader{registry};
  std::optional<wcmps::Scene> scene;
  fs::path out;

  RestartFixture() {
    const char* out_dir = std::getenv("WCMPS_FUZZ_RESTART_OUT");
    if (!out_dir || !*out_dir) return;
    out = out_dir;
    const char* plugins = std::getenv("WCMPS_FUZZ_PLUGIN_DIR");
    const char* file = std::getenv("WCMPS_FUZZ_RESTART_SCENE");
    try {
      if (loader.load_directory(plugins && *plugins ? plugins : WCMPS_FUZZ_PLUGIN_DIR).empty())
        throw wcmps::InputError("no plugin found");
      scene = wcmps::load_scene(file && *file ? file : WCMPS_FUZZ_RESTART_SCENE, {}, registry, loader);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz_checkpoint: cannot set up the restart pass: %s\n", e.what());
      std::abort();
    }
  }
};

RestartFixture& restart_fixture() {
  static RestartFixture f;
  return f;
}

// Pass (d): the file restored into a fresh simulation of the fixture's scene.
template <int D>
void restore_into_run(const fs::path& path) {
  RestartFixture& f = restart_fixture();
  wcmps::Simulation<D> sim(*f.scene, f.registry);
  try {
    (void)wcmps::restore_checkpoint<D>(f.out, path.string(), sim);
  } catch (const wcmps::InputError&) {}
}

// Reads `path`; a file that reads must be written back to the same bytes and read back the same,
// and is then restored into the fixture's run.
void read_and_rewrite(const fs::path& path, std::string_view bytes) {
  std::vector<CheckpointSection> sections;
  try {
    sections = wcmps::output::read_checkpoint_file(path);
  } catch (const wcmps::InputError&) {
    return;
  }
  const fs::path again = folder() / "rewritten.wcp";
  wcmps::output::write_checkpoint_file(again, sections);
  if (read_bytes(again) != bytes) finding("a checkpoint that reads is not written back to the same bytes");
  if (!same(wcmps::output::read_checkpoint_file(again), sections)) finding("a rewritten checkpoint reads differently");
  if (restart_fixture().scene) {
    if (restart_fixture().scene->dimension == 2)
      restore_into_run<2>(path);
    else
      restore_into_run<3>(path);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Nothing printed, but every message still formatted (a bad format string is a finding).
  auto logger = std::make_shared<spdlog::logger>("fuzz", std::make_shared<spdlog::sinks::null_sink_mt>());
  logger->set_level(spdlog::level::trace);
  spdlog::set_default_logger(logger);
  (void)folder();
  (void)restart_fixture();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const fs::path& dir = folder();

  // (a) The input as it comes.
  const fs::path raw = dir / "input.wcp";
  write_bytes(raw, input);
  read_and_rewrite(raw, input);

  // (b) Framed: magic, version, the input, its checksum.
  std::string framed = "WCMPSCKP";
  append_integer<std::uint32_t>(framed, wcmps::output::checkpoint_format_version);
  framed.append(input);
  append_integer<std::uint64_t>(framed, fnv1a(framed));
  const fs::path body = dir / "framed.wcp";
  write_bytes(body, framed);
  read_and_rewrite(body, framed);

  // (c) Sections cut from the input, written and read back.
  FuzzedDataProvider provider(data, size);
  std::vector<CheckpointSection> sections(provider.ConsumeIntegralInRange<std::size_t>(0, 16));
  std::set<std::string> names;
  for (std::size_t k = 0; k < sections.size(); ++k) {
    sections[k].name = provider.ConsumeRandomLengthString(64);
    while (!names.insert(sections[k].name).second) sections[k].name += "'";  // distinct names
    sections[k].bytes =
        k + 1 == sections.size() ? provider.ConsumeRemainingBytesAsString() : provider.ConsumeRandomLengthString(size);
  }
  const fs::path written = dir / "sections.wcp";
  wcmps::output::write_checkpoint_file(written, sections);
  const std::vector<CheckpointSection> back = wcmps::output::read_checkpoint_file(written);
  if (!same(back, sections)) finding("the sections written are not the sections read back");
  for (const auto& s : sections)
    if (wcmps::output::checkpoint_section(back, s.name, written).bytes != s.bytes)
      finding("checkpoint_section does not return the section of its name");
  return 0;
}
