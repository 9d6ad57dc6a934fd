// Hostile input through the real driver (issue «Reliability»'s reproductions; docs/robustness.md):
// each case once crashed, hung or ended in an internal error. Now each exits 2 with
// "wcmps: error: " naming the file, key or option and what was expected, in a message of bounded
// length, and never by a signal.
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::test_scene;
using Json = nlohmann::ordered_json;

namespace {

// `wcmps check args...`: exit 2, the message names every part, and is at most a few lines long.
DriverResult expect_refused(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
  std::vector<std::string> all{"check"};
  all.insert(all.end(), args.begin(), args.end());
  const DriverResult r = run_driver(all);
  CAPTURE(r.err.substr(0, 2000));
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("wcmps: error: ", 0) == 0);
  CHECK(r.err.size() < 5000);
  for (const auto& p : parts) WCMPS_CHECK_CONTAINS(r.err, p);
  return r;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

const std::string tiny = test_scene("tiny_tank.json").string();

}  // namespace

TEST_CASE("hostile input: nesting deeper than 64 levels is refused, not recursed into") {
  const OutputTestFolder tmp("hostile_nesting");
  write_text(tmp / "arrays.json", repeat("[", 60000) + repeat("]", 60000));
  expect_refused({(tmp / "arrays.json").string()}, {"arrays.json: arrays and objects nested deeper than 64 levels"});
  write_text(tmp / "objects.json", repeat("{\"a\":", 1000000) + "1" + repeat("}", 1000000));
  expect_refused({(tmp / "objects.json").string()}, {"objects.json: arrays and objects nested deeper than 64"});
  write_text(tmp / "description.json",
             "{\"description\": " + repeat("[", 100000) + repeat("]", 100000) + ", \"dimension\": 2}");
  expect_refused({(tmp / "description.json").string()}, {"nested deeper than 64 levels at line 1, column 80"});
  expect_refused({tiny, "--set", "time.t_end=" + repeat("[", 100) + repeat("]", 100)},
                 {"--set time.t_end: arrays and objects nested deeper than 64 levels"});
}

TEST_CASE("hostile input: --set paths and values have bounded lengths, and no regex recursion") {
  expect_refused({tiny, "--set", std::string(100000, 'a') + "=1"},
                 {"the path has 100000 characters, more than the 256 allowed"});
  expect_refused({tiny, "--set", "time.t_end=" + repeat("[", 50000) + repeat("]", 50000)},
                 {"--set time.t_end: the value has 100000 characters, more than the 65536 allowed"});
  // A long bare word is a string (accepted); with a character a bare word may not have, refused,
  // and the message shows the value cut short.
  const DriverResult ok = run_driver({"check", tiny, "--set", "description=" + std::string(30000, 'a')});
  CHECK(ok.exit_code == 0);
  const DriverResult r = expect_refused({tiny, "--set", "description=" + std::string(30000, 'a') + "!"},
                                        {"is neither JSON nor a bare word", "(30001 characters in all)"});
  CHECK(r.err.size() < 1000);
}

TEST_CASE("hostile input: an array index past the end or past any integer") {
  expect_refused({tiny, "--set", "phases[99999999999999999999999].density=1"},
                 {"--set phases[99999999999999999999999].density: index [99999999999999999999999] of 'phases' is "
                  "too large"});
  expect_refused({tiny, "--set", "phases[99999].density=1"}, {"'phases' has no element [99999]"});
}

TEST_CASE("hostile input: --threads within what the machine can run") {
  const OutputTestFolder tmp("hostile_threads");
  const DriverResult r =
      run_driver({"run", tiny, "-o", (tmp / "out").string(), "--threads", "100000", "--max-steps", "5"});
  CHECK(r.exit_code == 2);
  WCMPS_CHECK_CONTAINS(r.err, "--threads 100000: at most");
  CHECK_FALSE(fs::exists(tmp / "out"));
}

TEST_CASE("hostile input: the scene must be a regular file of bounded size") {
  const OutputTestFolder tmp("hostile_files");
  expect_refused({"/dev/zero"}, {"/dev/zero: is not a regular file (a FIFO, a device or a socket)"});
  expect_refused({"/dev/urandom"}, {"/dev/urandom: is not a regular file"});
  const fs::path fifo = tmp / "fifo.json";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  expect_refused({fifo.string()}, {"fifo.json: is not a regular file"});  // once it hung, waiting for a writer
  expect_refused({tmp.path().string()}, {": is a folder; expected a scene file (JSON)"});
  write_text(tmp / "nul.json", std::string(1000, '\0'));
  expect_refused({(tmp / "nul.json").string()}, {"nul.json: a NUL byte at line 1, column 1: not a JSON text"});
  write_text(tmp / "huge.json", std::string((std::size_t{16} << 20) + 1, ' '));
  expect_refused({(tmp / "huge.json").string()}, {"huge.json: 16777217 bytes, more than the 16 MiB a scene file"});
}

TEST_CASE("hostile input: a key given twice names the key and both lines") {
  const OutputTestFolder tmp("hostile_duplicates");
  write_text(tmp / "twice.json", "{\n  \"time\": {\n    \"t_end\": 0.02,\n    \"t_end\": 5.0\n  }\n}\n");
  expect_refused({(tmp / "twice.json").string()}, {"twice.json: key 'time.t_end' is given twice, at lines 3 and 4"});
  write_text(tmp / "escaped.json", "{\"bodies\": [{}, {\"phase\": 1, \"ph\\u0061se\": 2}]}");
  expect_refused({(tmp / "escaped.json").string()}, {"key 'bodies[1].phase' is given twice, at lines 1 and 1"});
}

TEST_CASE("hostile input: a key with a NUL in it is shown whole") {
  const OutputTestFolder tmp("hostile_nul_key");
  Json scene = wcmps::testing::read_json(tiny);
  scene[std::string("ti\0me", 5)] = 1;
  wcmps::testing::write_json(tmp / "scene.json", scene);
  expect_refused({(tmp / "scene.json").string()}, {"ti\\x00me: unknown key (did you mean 'time'?)"});
}

TEST_CASE("hostile input: a plugin path that is a file, not a folder") {
  const OutputTestFolder tmp("hostile_plugin_path");
  write_text(tmp / "hostname", "a file\n");
  expect_refused({tiny, "--set", "plugin_paths=[\"" + (tmp / "hostname").string() + "\"]"},
                 {"plugin_paths[0]: " + (tmp / "hostname").string() + " is not a folder"});
}
