// Mutation test (docs/robustness.md, "Hostile input"): a few hundred mutants of the shipped scenes,
// made by a fixed-seed generator (values of other types and extreme sizes, keys removed or added,
// elements repeated, the text cut short or a byte changed), each through `wcmps check`. Every
// mutant ends in exit 0 (valid) or exit 2 with "wcmps: error: ", never in a signal, an internal
// error (exit 1) or a hang.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using Json = nlohmann::ordered_json;

namespace {

// mt19937's output is fixed by the standard; indices come from it by modulo (portable, unlike the
// standard distributions).
struct Dice {
  std::mt19937 engine{20261217u};
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(engine()) % n : 0; }
};

// Every node of a document, as a pointer (the document must outlive the list).
void nodes(Json& j, std::vector<Json*>& out) {
  out.push_back(&j);
  if (j.is_object() || j.is_array())
    for (auto& child : j) nodes(child, out);
}

Json replacement(Dice& dice) {
  const std::vector<Json> values{0,
                                 -1,
                                 1e308,
                                 -1e308,
                                 1e-320,
                                 3.5,
                                 1000000000,
                                 9223372036854775807LL,
                                 "x",
                                 "",
                                 nullptr,
                                 true,
                                 Json::array(),
                                 Json::object(),
                                 Json::array({1, 2, 3}),
                                 "nan",
                                 "-inf",
                                 0.5,
                                 2,
                                 1e-9};
  return values[dice.below(values.size())];
}

// One mutant of `scene` (the parsed document) or of its `text`.
std::string mutate(const Json& scene, const std::string& text, Dice& dice) {
  const std::size_t kind = dice.below(8);
  if (kind == 6) return text.substr(0, dice.below(text.size()));  // cut short
  if (kind == 7) {                                                // one byte changed
    std::string t = text;
    t[dice.below(t.size())] = static_cast<char>(dice.below(256));
    return t;
  }
  Json m = scene;
  std::vector<Json*> all;
  nodes(m, all);
  Json* node = all[1 + dice.below(all.size() - 1)];
  switch (kind) {
    case 0:
    case 1:
    case 2:
      *node = replacement(dice);  // another value, of another type or an extreme size
      break;
    case 3: {  // a key removed from an object
      std::vector<Json*> objects;
      for (Json* n : all)
        if (n->is_object() && !n->empty()) objects.push_back(n);
      if (objects.empty()) break;
      Json* o = objects[dice.below(objects.size())];
      auto it = o->begin();
      std::advance(it, static_cast<std::ptrdiff_t>(dice.below(o->size())));
      o->erase(it.key());
      break;
    }
    case 4: {  // an unknown key
      std::vector<Json*> objects;
      for (Json* n : all)
        if (n->is_object()) objects.push_back(n);
      (*objects[dice.below(objects.size())])["unexpected_key"] = replacement(dice);
      break;
    }
    default: {  // an array element repeated
      std::vector<Json*> arrays;
      for (Json* n : all)
        if (n->is_array() && !n->empty()) arrays.push_back(n);
      if (arrays.empty()) break;
      Json* a = arrays[dice.below(arrays.size())];
      a->push_back((*a)[dice.below(a->size())]);
      break;
    }
  }
  return m.dump(1);
}

}  // namespace

TEST_CASE("mutants: 300 mutants of the shipped scenes each end in exit 0 or 2, never a crash") {
  const OutputTestFolder tmp("mutants");
  // WCMPS_MUTANTS_DIR=D keeps the mutants that fail in D (the test folder goes with the test).
  const char* keep = std::getenv("WCMPS_MUTANTS_DIR");
  const fs::path folder = keep ? fs::path(keep) : tmp.path();
  fs::create_directories(folder);
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(fs::path(WCMPS_SOURCE_DIR) / "configs"))
    if (e.path().extension() == ".json") scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  REQUIRE(scenes.size() >= 5);
  Dice dice;
  DriverOptions options;
  options.time_limit_s = 120;
  int valid = 0, refused = 0;
  // WCMPS_MUTANTS=N runs more (docs/robustness.md has the longer run).
  const char* more = std::getenv("WCMPS_MUTANTS");
  const int total = more ? std::max(1, std::atoi(more)) : 300;
  for (int k = 0; k < total; ++k) {
    const fs::path& source = scenes[static_cast<std::size_t>(k) % scenes.size()];
    const std::string text = wcmps::testing::slurp(source);
    const std::string mutant = mutate(Json::parse(text), text, dice);
    const fs::path file = folder / fmt::format("mutant_{:03d}_{}", k, source.filename().string());
    wcmps::testing::write_text_file(file, mutant);
    // A bounded memory: a mutant that validates but would need more is refused, not built.
    const char* only = std::getenv("WCMPS_MUTANT_ONLY");  // one mutant by its number
    if (only && std::atoi(only) != k) {
      fs::remove(file);
      ++refused;
      continue;
    }
    const DriverResult r = run_driver({"check", file.string(), "--max-memory", "512M"}, options);
    CAPTURE(file.string());
    CAPTURE(r.err.substr(0, 1500));
    CHECK((r.exit_code == 0 || r.exit_code == 2));
    if (r.exit_code == 2) CHECK(r.err.rfind("wcmps: error: ", 0) == 0);
    valid += r.exit_code == 0;
    refused += r.exit_code == 2;
    if (r.exit_code == 0 || r.exit_code == 2) fs::remove(file);  // keep only the ones that failed
  }
  MESSAGE("mutants: " << valid << " valid, " << refused << " refused of " << total);
  CHECK(valid + refused == total);
  CHECK(refused > total / 3);  // the mutations do change what the scenes mean
}
