// libFuzzer target: the checkpoint container (output/checkpoint_file.hpp), the one binary file wcmps
// reads (`wcmps run --restart PATH`). Every input goes through three passes:
//   (a) the input as a checkpoint file, read by read_checkpoint_file;
//   (b) the input as the body of a file framed to pass the first checks: the magic number and
//       format version before it, its right FNV-1a checksum after it, so that the section parser
//       itself meets hostile bytes (section counts and lengths);
//   (c) the input cut into named sections (FuzzedDataProvider), written by write_checkpoint_file
//       and read back: the sections must come back whole, in order (abort otherwise).
// Where (a) or (b) reads a file, writing its sections again must give the same bytes (abort
// otherwise). wcmps::InputError is the expected refusal of a bad file; any other exception, crash,
// sanitizer report or timeout is a finding. The files live in one folder per process, under
// WCMPS_FUZZ_TMPDIR, else /dev/shm (no disk behind fsync), else the system's temporary folder.
#include "wcmps/base/errors.hpp"
#include "wcmps/output/checkpoint_file.hpp"

#include <fuzzer/FuzzedDataProvider.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// Reads `path`; a file that reads must be written back to the same bytes and read back the same.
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
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)folder();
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
  for (std::size_t k = 0; k < sections.size(); ++k) {
    sections[k].name = provider.ConsumeRandomLengthString(64);
    sections[k].bytes =
        k + 1 == sections.size() ? provider.ConsumeRemainingBytesAsString() : provider.ConsumeRandomLengthString(size);
  }
  const fs::path written = dir / "sections.wcp";
  wcmps::output::write_checkpoint_file(written, sections);
  const std::vector<CheckpointSection> back = wcmps::output::read_checkpoint_file(written);
  if (!same(back, sections)) finding("the sections written are not the sections read back");
  for (const auto& s : sections) {  // the first section of a name is the one looked up
    const CheckpointSection& found = wcmps::output::checkpoint_section(back, s.name, written);
    std::size_t first = 0;
    while (sections[first].name != s.name) ++first;
    if (found.bytes != sections[first].bytes) finding("checkpoint_section does not return the first of its name");
  }
  return 0;
}
