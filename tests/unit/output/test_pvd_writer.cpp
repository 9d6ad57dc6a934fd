// .pvd collections: entries in order, exact times, rewritten after every add.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/output_test_folder.hpp"
#include "support/vtu_reader.hpp"
#include "wcmps/output/pvd_writer.hpp"

using wcmps::output::PvdCollection;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::read_pvd;

TEST_CASE("a PVD collection lists its snapshots in order with exact times") {
  const OutputTestFolder folder("pvd");
  const auto path = folder / "particles.pvd";
  PvdCollection collection(path);
  CHECK_FALSE(std::filesystem::exists(path));  // nothing before the first add
  const std::vector<double> times = {0.0, 0.1 + 0.2, 1.0 / 3.0};
  const std::vector<std::string> files = {"particles/particles_000000.vtu", "particles/particles_000001.vtu",
                                          "particles/particles_000002.vtu"};
  for (std::size_t i = 0; i < times.size(); ++i) {
    collection.add(times[i], files[i]);
    // Rewritten after every add: the file always holds every entry so far.
    const auto entries = read_pvd(path);
    REQUIRE(entries.size() == i + 1);
    CHECK(entries.back().timestep == times[i]);
    CHECK(entries.back().file == files[i]);
  }
  const auto entries = read_pvd(path);
  REQUIRE(entries.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(entries[i].timestep == times[i]);
    CHECK(entries[i].file == files[i]);
  }
  CHECK(collection.entries().size() == 3);
  CHECK(folder.entries() == std::vector<std::string>{"particles.pvd"});

  const std::string text = wcmps::testing::read_whole_file(path);
  CHECK(text.find("<VTKFile type=\"Collection\"") != std::string::npos);
  CHECK(text.find("<DataSet timestep=\"0.30000000000000004\" group=\"\" part=\"0\" "
                  "file=\"particles/particles_000001.vtu\"/>") != std::string::npos);
}

TEST_CASE("a PVD collection refuses a non-finite time and escapes file names") {
  const OutputTestFolder folder("pvd_odd");
  PvdCollection collection(folder / "c.pvd");
  CHECK_THROWS_AS(collection.add(std::nan(""), "a.vtu"), std::invalid_argument);
  CHECK_THROWS_AS(collection.add(HUGE_VAL, "a.vtu"), std::invalid_argument);
  CHECK(collection.entries().empty());
  collection.add(1e-12, "odd & <name>.vtu");
  const auto entries = read_pvd(folder / "c.pvd");
  REQUIRE(entries.size() == 1);
  CHECK(entries[0].timestep == 1e-12);
  CHECK(entries[0].file == "odd & <name>.vtu");
}
