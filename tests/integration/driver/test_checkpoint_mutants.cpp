// A checkpoint is input (docs/robustness.md, "Checkpoints"): mutants of a real checkpoint, each
// with a valid checksum so that the content itself meets the reader, restarted with `wcmps run
// --restart PATH`. Every section is mutated: the JSON documents (a value replaced by one of
// another type or an extreme size, a key removed or renamed to a path outside OUT, an element
// repeated or dropped, the text cut), the particle fields (an element set to NaN, inf, 1e308,
// -1, 255, 2^31 - 1, a byte flipped, the section cut or grown, two elements swapped) and the
// container (a section dropped, repeated, renamed or added). Each must end in exit 0 (it ran),
// 2 with "wcmps: error: checkpoint" and its output folder unchanged (refused), or 3 (a run-time
// fault it detected); never a signal, an internal error, a hang, or a file written outside OUT.
//
// In the suite: 1000 mutants, about 30 s here. A longer run, or the same mutants against another
// driver (a build from before the checkpoint was checked, for the figures in docs/robustness.md):
//   WCMPS_CHECKPOINT_MUTANTS=3000 [WCMPS_CHECKPOINT_MUTANTS_DRIVER=path/to/wcmps]
//     build/bin/wcmps_integration_tests -tc='checkpoint mutants*'   (one command line)
// prints the outcomes by class; WCMPS_CHECKPOINT_MUTANT_ONLY=K runs mutant K alone and keeps its folder;
// WCMPS_CHECKPOINT_MUTANT_SECONDS (120) is the time after which a restart counts as a hang.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/folder_manifest.hpp"
#include "support/output_test_folder.hpp"
#include "wcmps/output/checkpoint_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using wcmps::output::CheckpointSection;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::folder_manifest;
using wcmps::testing::manifest_difference;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::test_scene;

namespace {

using Rng = std::mt19937_64;

std::size_t pick(Rng& rng, std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }

std::size_t env_count(const char* name, std::size_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? static_cast<std::size_t>(std::stoull(v)) : fallback;
}

// Every JSON pointer in a document (the root excluded), containers included.
void pointers(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  if (j.is_object())
    for (const auto& [k, v] : j.items()) {
      out.push_back(at / k);
      pointers(v, at / k, out);
    }
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) {
      out.push_back(at / i);
      pointers(j[i], at / i, out);
    }
}

// Values of another type or of an extreme size; names that point outside the output folder.
std::vector<json> hostile_values(const fs::path& outside) {
  return {0,
          -1,
          1,
          2147483648LL,
          9223372036854775807LL,
          -9223372036854775807LL - 1,
          18446744073709551615ULL,
          1e308,
          -1e308,
          1e-320,
          0.5,
          "",
          "../../escaped.csv",
          (outside / "absolute.csv").string(),
          "particles/../../../escaped.vtu",
          std::string(20000, 'x'),
          nullptr,
          true,
          json::array(),
          json::object(),
          json::array({1, 2, 3}),
          json{{"real", "nan"}},
          json{{"real", "sideways"}}};
}

std::vector<std::string> hostile_names(const fs::path& outside) {
  return {"../../escaped.csv", (outside / "absolute.csv").string(), "particles/../../escaped.csv",      "",
          "log.txt",           "checkpoints/checkpoint_000099.wcp", "diagnostics.csv/../../escaped.csv"};
}

// One mutation of a JSON section's text; returns what it did.
std::string mutate_json(std::string& text, Rng& rng, const fs::path& outside) {
  json doc = json::parse(text);
  std::vector<json::json_pointer> all;
  pointers(doc, json::json_pointer(), all);
  // Half the time aim at the output's tables and collection, where names become paths.
  std::vector<json::json_pointer> output;
  for (const auto& p : all)
    if (p.to_string().rfind("/output", 0) == 0) output.push_back(p);
  const auto& pool = !output.empty() && pick(rng, 2) == 0 ? output : all;
  const json::json_pointer p = pool[pick(rng, pool.size())];
  const std::size_t op = pick(rng, 6);
  std::string what;
  if (op <= 1) {
    const auto values = hostile_values(outside);
    const json v = values[pick(rng, values.size())];
    doc[p] = v;
    what = "set " + p.to_string() + " = " + v.dump().substr(0, 60);
  } else if (op == 2) {
    json& parent = doc[p.parent_pointer()];
    if (parent.is_object())
      parent.erase(p.back());
    else
      parent.erase(static_cast<std::size_t>(std::stoull(p.back())));
    what = "removed " + p.to_string();
  } else if (op == 3) {
    json& parent = doc[p.parent_pointer()];
    const auto names = hostile_names(outside);
    const std::string name = names[pick(rng, names.size())];
    if (parent.is_object()) {
      json v = parent[p.back()];
      parent.erase(p.back());
      parent[name] = std::move(v);
      what = "renamed " + p.to_string() + " to " + name;
    } else {
      parent.push_back(parent[std::stoull(p.back())]);
      what = "repeated " + p.to_string();
    }
  } else if (op == 4) {
    json& parent = doc[p.parent_pointer()];
    if (parent.is_array()) {
      parent.push_back(parent[std::stoull(p.back())]);
      what = "repeated " + p.to_string();
    } else {
      parent[p.back() + "_extra"] = parent[p.back()];
      what = "added a key beside " + p.to_string();
    }
  } else {
    text = doc.dump();
    const std::size_t cut = pick(rng, text.size());
    text = pick(rng, 2) ? text.substr(0, cut) : text.substr(0, cut) + "\x01" + text.substr(cut);
    return "cut or broke the text at " + std::to_string(cut);
  }
  text = doc.dump();
  return what;
}

// One mutation of a field's bytes: an element of `value_bytes` set to a hostile pattern, a byte
// flipped, the section cut or grown, or two elements swapped.
std::string mutate_field(std::string& bytes, std::size_t value_bytes, Rng& rng) {
  if (bytes.empty()) return "empty field";
  const std::size_t n = bytes.size() / value_bytes;
  const std::size_t i = pick(rng, n);
  const std::size_t op = pick(rng, 5);
  if (op <= 1) {
    const double doubles[] = {std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              1e308,
                              -1e308,
                              1e-320};
    const std::int64_t integers[] = {-1, 255, 2147483647, -2147483648LL, 9223372036854775807LL, 1 << 20};
    std::string pattern(value_bytes, '\0');
    if (value_bytes == 8 && pick(rng, 2)) {
      const double d = doubles[pick(rng, std::size(doubles))];
      std::memcpy(pattern.data(), &d, 8);
    } else if (pick(rng, 3) == 0) {
      pattern.assign(value_bytes, '\xff');
    } else {
      const std::int64_t v = integers[pick(rng, std::size(integers))];
      std::memcpy(pattern.data(), &v, std::min<std::size_t>(value_bytes, 8));
    }
    // A Vec field's element is one component of one particle.
    const std::size_t component = value_bytes > 8 ? 8 * pick(rng, value_bytes / 8) : 0;
    const std::size_t width = value_bytes > 8 ? 8 : value_bytes;
    bytes.replace(i * value_bytes + component, width, pattern.substr(0, width));
    return fmt::format("element {} set to a hostile pattern", i);
  }
  if (op == 2) {
    const std::size_t b = pick(rng, bytes.size());
    bytes[b] = static_cast<char>(bytes[b] ^ (1 << pick(rng, 8)));
    return fmt::format("byte {} flipped", b);
  }
  if (op == 3) {
    if (pick(rng, 2))
      bytes.resize(bytes.size() - 1 - pick(rng, std::min<std::size_t>(bytes.size(), value_bytes)));
    else
      bytes.append(1 + pick(rng, 2 * value_bytes), '\x7f');
    return "section cut or grown";
  }
  const std::size_t j = pick(rng, n);
  std::string a = bytes.substr(i * value_bytes, value_bytes);
  bytes.replace(i * value_bytes, value_bytes, bytes.substr(j * value_bytes, value_bytes));
  bytes.replace(j * value_bytes, value_bytes, a);
  return fmt::format("elements {} and {} swapped", i, j);
}

// One mutant of the sections: a JSON section, a field, or the container's list of sections.
std::string mutate(std::vector<CheckpointSection>& sections, const json& meta, Rng& rng, const fs::path& outside) {
  const std::size_t op = pick(rng, 10);
  if (op < 4) {
    const char* names[] = {"meta", "simulation", "run", "run"};
    const std::string name = names[pick(rng, 4)];
    for (auto& s : sections)
      if (s.name == name) return name + ": " + mutate_json(s.bytes, rng, outside);
  }
  if (op < 8) {
    const json& fields = meta.at("fields");
    const json& f = fields[pick(rng, fields.size())];
    const std::string name = "field:" + f.at("name").get<std::string>();
    for (auto& s : sections)
      if (s.name == name) return name + ": " + mutate_field(s.bytes, f.at("value_bytes").get<std::size_t>(), rng);
  }
  const std::size_t k = pick(rng, sections.size());
  switch (pick(rng, 4)) {
    case 0: {
      const std::string name = sections[k].name;
      sections.erase(sections.begin() + static_cast<std::ptrdiff_t>(k));
      return "section " + name + " removed";
    }
    case 1: sections.push_back(sections[k]); return "section " + sections[k].name + " repeated";
    case 2: sections[k].name += "_renamed"; return "section " + sections[k].name + " renamed";
    default: sections.push_back({"field:unknown", std::string(64, '\x01')}); return "an unknown section added";
  }
}

}  // namespace

TEST_CASE("checkpoint mutants: restarts from mutated real checkpoints exit 0, 2 or 3, and write nothing outside OUT") {
  const std::size_t count = env_count("WCMPS_CHECKPOINT_MUTANTS", 1000);
  const std::size_t only = env_count("WCMPS_CHECKPOINT_MUTANT_ONLY", SIZE_MAX);
  const char* other_driver = std::getenv("WCMPS_CHECKPOINT_MUTANTS_DRIVER");
  const OutputTestFolder tmp("checkpoint_mutants");
  const fs::path base = tmp / "base", mutants = tmp / "mutants", outside = tmp / "outside";
  fs::create_directories(mutants);
  fs::create_directories(outside);
  // The granular collapse with a step hook, in VTU and CSV, six steps and three outputs.
  const std::string scene = test_scene("tiny_collapse.json").string();
  const std::vector<std::string> sets{"--quiet",
                                      "--set",
                                      "output.formats=[\"vtu\",\"csv\"]",
                                      "--set",
                                      "output.interval=0.0005",
                                      "--set",
                                      "hooks=[{\"model\":\"particle_collision\"}]",
                                      "--set",
                                      "output.checkpoint.at_end=true"};
  std::vector<std::string> first{"run", scene, "-o", base.string(), "--max-steps", "6"};
  first.insert(first.end(), sets.begin(), sets.end());
  const DriverResult made = run_driver(first);
  CAPTURE(made.err);
  REQUIRE(made.exit_code == 0);
  const fs::path checkpoint_rel = fs::path("checkpoints") / "checkpoint_000006.wcp";
  const auto sections = wcmps::output::read_checkpoint_file(base / checkpoint_rel);
  json meta;
  for (const auto& s : sections)
    if (s.name == "meta") meta = json::parse(s.bytes);
  REQUIRE(meta.contains("fields"));
  const auto outside_before = folder_manifest(tmp.path(), "mutants");  // what a mutant's run must leave as it is

  std::map<std::string, std::size_t> outcomes;
  std::size_t findings = 0;
  for (std::size_t k = 0; k < count; ++k) {
    Rng rng(0x5eedc0de + k);
    auto mutant = sections;
    const std::string what = mutate(mutant, meta, rng, outside);
    if (only != SIZE_MAX && k != only) continue;
    const fs::path dir = mutants / std::to_string(k);
    fs::copy(base, dir, fs::copy_options::recursive);
    wcmps::output::write_checkpoint_file(dir / checkpoint_rel, mutant);
    const auto before = folder_manifest(dir);
    std::vector<std::string> args{"run",         scene, "-o",        dir.string(),
                                  "--max-steps", "8",   "--restart", (dir / checkpoint_rel).string()};
    args.insert(args.end(), sets.begin(), sets.end());
    DriverOptions o;
    // Two steps of 144 grains: a fraction of a second unloaded; longer is a hang.
    o.time_limit_s = static_cast<double>(env_count("WCMPS_CHECKPOINT_MUTANT_SECONDS", 120));
    const DriverResult r = wcmps::testing::run_executable(other_driver ? other_driver : WCMPS_DRIVER_EXE, args, o);
    std::string outcome;
    bool finding = false;
    if (r.timed_out) {
      outcome = "hang", finding = true;
    } else if (r.exit_code >= 128) {
      outcome = fmt::format("signal {}", r.exit_code - 128), finding = true;
    } else if (r.err.find("internal error") != std::string::npos || r.exit_code == 1) {
      outcome = "internal error", finding = true;
    } else if (r.exit_code == 2) {
      outcome = "exit 2";
      if (r.err.find("wcmps: error: ") == std::string::npos) outcome += " without its message", finding = true;
      if (const auto d = manifest_difference(before, folder_manifest(dir)); !d.empty())
        outcome = "exit 2, OUT changed", finding = true;
    } else {
      outcome = fmt::format("exit {}", r.exit_code);
      finding = r.exit_code != 0 && r.exit_code != 3;
    }
    // Outside OUT: nothing new in the test's folder, and nothing but this mutant's folder in mutants/.
    const auto outside_after = folder_manifest(tmp.path(), "mutants");
    const bool alone = wcmps::testing::folder_entries(mutants) == std::vector<std::string>{std::to_string(k)};
    if (outside_after != outside_before || !alone) {
      outcome += ", wrote outside OUT";
      finding = true;
      MESSAGE(manifest_difference(outside_before, outside_after));
      for (const auto& e : fs::directory_iterator(mutants))
        if (e.path() != dir) fs::remove_all(e.path());
      for (const auto& e : fs::directory_iterator(tmp.path()))
        if (e.path() != base && e.path() != mutants && e.path() != outside) fs::remove_all(e.path());
      for (const auto& e : fs::directory_iterator(outside)) fs::remove_all(e.path());
    }
    ++outcomes[outcome];
    if (finding) {
      ++findings;
      MESSAGE(fmt::format("mutant {} ({}): {}\n{}", k, what, outcome, r.err.substr(0, 600)));
    }
    if (only == SIZE_MAX) fs::remove_all(dir);
  }
  std::string summary;
  for (const auto& [o, n] : outcomes) summary += fmt::format("  {}: {}\n", o, n);
  MESSAGE(fmt::format("{} checkpoint mutants{}:\n{}", count, other_driver ? fmt::format(" with {}", other_driver) : "",
                      summary));
  if (!other_driver) CHECK(findings == 0);
}
