// CSV snapshots and tables: column order, names, labels, quoting and round-trip numbers.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/output_test_folder.hpp"
#include "support/vtu_reader.hpp"
#include "wcmps/output/csv_writer.hpp"

using wcmps::output::CsvTable;
using wcmps::output::make_field;
using wcmps::output::PointCloud;
using wcmps::testing::OutputTestFolder;

namespace {

using Rows = std::vector<std::vector<std::string>>;

// Parses RFC 4180 CSV text (quoted cells, doubled quotes, "\n" line ends) into rows of cells.
Rows parse_csv(const std::string& text) {
  Rows rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      row.push_back(cell);
      cell.clear();
      rows.push_back(row);
      row.clear();
    } else {
      cell += c;
    }
  }
  REQUIRE(row.empty());  // the text ends with a line end
  REQUIRE(cell.empty());
  return rows;
}

Rows read_csv(const std::filesystem::path& path) { return parse_csv(wcmps::testing::read_whole_file(path)); }

// strtod, not stod: stod refuses subnormal values (ERANGE), which the writer must still round-trip.
double parse_double(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  CHECK(end == text.c_str() + text.size());
  return value;
}

}  // namespace

TEST_CASE("a CSV snapshot orders its columns and writes names and labels and exact numbers") {
  const OutputTestFolder folder("csv_snapshot");
  const std::size_t n = 3;
  const std::vector<double> positions = {0.1, 0.2, 1.0 / 3.0, -2e-310, 1e300, 5.0};
  const std::vector<double> velocity = {1.0 / 7.0, -0.0, 2.5, 3.0, -1e-5, 0.1 + 0.2};
  const std::vector<double> pressure = {101325.0, 1.0 / 9.0, -7.0};
  const std::vector<std::int64_t> ids = {7, 8, std::numeric_limits<std::int64_t>::min()};
  const std::vector<std::uint8_t> phase = {0, 1, 9};  // 9 has no label: written as the number
  const std::vector<std::int32_t> neighbours = {12, 0, -1};
  const std::vector<double> stress = {1, 2, 3, 4, 5, 6};

  PointCloud cloud;
  cloud.count = n;
  cloud.dimension = 2;
  cloud.positions = positions.data();
  cloud.fields = {make_field("pressure", pressure),
                  make_field("velocity", velocity, 2, {"vx", "vy"}),
                  make_field("neighbours", neighbours),
                  make_field("phase", phase, 1, {}, {"grain", "water, clear"}),
                  make_field("id", ids),
                  make_field("stress", stress, 2)};
  const auto path = folder / "snapshot.csv";
  wcmps::output::write_csv_snapshot(path, cloud, {"id", "phase", "position", "velocity"});
  CHECK(folder.entries() == std::vector<std::string>{"snapshot.csv"});

  const Rows rows = read_csv(path);
  REQUIRE(rows.size() == n + 1);
  CHECK(rows[0] == std::vector<std::string>{"id", "phase", "x", "y", "vx", "vy", "pressure", "neighbours", "stress_0",
                                            "stress_1"});
  CHECK(rows[1][1] == "grain");
  CHECK(rows[2][1] == "water, clear");
  CHECK(rows[3][1] == "9");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& row = rows[i + 1];
    REQUIRE(row.size() == 10);
    CHECK(std::stoll(row[0]) == ids[i]);
    CHECK(parse_double(row[2]) == positions[2 * i]);
    CHECK(parse_double(row[3]) == positions[2 * i + 1]);
    CHECK(parse_double(row[4]) == velocity[2 * i]);
    CHECK(parse_double(row[5]) == velocity[2 * i + 1]);
    CHECK(parse_double(row[6]) == pressure[i]);
    CHECK(std::stoi(row[7]) == neighbours[i]);
    CHECK(parse_double(row[8]) == stress[2 * i]);
    CHECK(parse_double(row[9]) == stress[2 * i + 1]);
  }
  CHECK(std::signbit(parse_double(rows[1][5])));  // -0.0 keeps its sign
}

TEST_CASE("a CSV snapshot puts the positions first when they are not named and writes z in 3-D") {
  const OutputTestFolder folder("csv_snapshot_3d");
  const std::vector<double> positions = {1, 2, 3, 4, 5, 6};
  const std::vector<double> pressure = {10, 20};
  PointCloud cloud;
  cloud.count = 2;
  cloud.dimension = 3;
  cloud.positions = positions.data();
  cloud.fields = {make_field("pressure", pressure)};
  wcmps::output::write_csv_snapshot(folder / "s.csv", cloud, {});
  const Rows rows = read_csv(folder / "s.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] == std::vector<std::string>{"x", "y", "z", "pressure"});
  CHECK(rows[2] == std::vector<std::string>{"4", "5", "6", "20"});

  // An empty cloud gives the header alone.
  cloud.count = 0;
  wcmps::output::write_csv_snapshot(folder / "empty.csv", cloud, {"pressure", "position"});
  CHECK(read_csv(folder / "empty.csv") == Rows{{"pressure", "x", "y", "z"}});
}

TEST_CASE("a CSV snapshot skips preferred columns the cloud lacks and refuses clashing names") {
  const OutputTestFolder folder("csv_snapshot_bad");
  const std::vector<double> positions = {1, 2};
  const std::vector<double> values = {3};
  PointCloud cloud;
  cloud.count = 1;
  cloud.positions = positions.data();
  cloud.fields = {make_field("pressure", values)};
  // columns_first is a preferred order: absent names are skipped, repeated ones keep their first place.
  wcmps::output::write_csv_snapshot(folder / "a.csv", cloud, {"missing", "pressure", "position", "pressure"});
  CHECK(read_csv(folder / "a.csv") == Rows{{"pressure", "x", "y"}, {"3", "1", "2"}});
  std::filesystem::remove(folder / "a.csv");
  cloud.fields = {make_field("x", values)};
  CHECK_THROWS_AS(wcmps::output::write_csv_snapshot(folder / "a.csv", cloud, {}), std::invalid_argument);
  cloud.fields = {make_field("pair", positions, 1, {"a", "b"})};  // 2 names for 1 component
  CHECK_THROWS_AS(wcmps::output::write_csv_snapshot(folder / "a.csv", cloud, {}), std::invalid_argument);
  CHECK(folder.entries().empty());
}

TEST_CASE("a CsvTable writes its rows and rewrites the whole file on each write") {
  const OutputTestFolder folder("csv_table");
  const auto path = folder / "diagnostics.csv";
  CsvTable table({"time", "step", "note"}, "diagnostics");
  CHECK(table.columns() == std::vector<std::string>{"time", "step", "note"});
  CHECK(table.name() == "diagnostics");
  table.write(path);
  CHECK(read_csv(path) == Rows{{"time", "step", "note"}});

  table.add_row({0.1 + 0.2, wcmps::Index{0}, std::string("start")});
  table.write(path);
  CHECK(read_csv(path) == Rows{{"time", "step", "note"}, {"0.30000000000000004", "0", "start"}});

  table.add_row({1e-300, wcmps::Index{1} << 50, std::string("said \"hi\", then\nleft")});
  table.write(path);
  const Rows rows = read_csv(path);
  REQUIRE(rows.size() == 3);
  CHECK(rows[1] == std::vector<std::string>{"0.30000000000000004", "0", "start"});
  CHECK(parse_double(rows[2][0]) == 1e-300);
  CHECK(std::stoll(rows[2][1]) == (wcmps::Index{1} << 50));
  CHECK(rows[2][2] == "said \"hi\", then\nleft");
  CHECK(table.rows().size() == 2);
  CHECK(std::get<wcmps::Index>(table.rows()[1][1]) == (wcmps::Index{1} << 50));
  CHECK(folder.entries() == std::vector<std::string>{"diagnostics.csv"});
}

TEST_CASE("a CsvTable refuses a row of the wrong length and names the table") {
  CsvTable table({"time", "front"}, "front");
  try {
    table.add_row({1.0});
    FAIL("no exception for a short row");
  } catch (const std::invalid_argument& error) {
    CHECK(std::string(error.what()).find("front") != std::string::npos);
  }
  CHECK_THROWS_AS(table.add_row({1.0, 2.0, 3.0}), std::invalid_argument);
  CHECK(table.rows().empty());
  CHECK_THROWS_AS(CsvTable({}), std::invalid_argument);
  CHECK_THROWS_AS(CsvTable({"a", "a"}), std::invalid_argument);
  CsvTable unnamed({"a", "b"});  // the brief's form: columns only
  CHECK_THROWS_AS(unnamed.add_row({std::string("x")}), std::invalid_argument);
}

TEST_CASE("csv_quote quotes only what needs it") {
  CHECK(wcmps::output::csv_quote("plain") == "plain");
  CHECK(wcmps::output::csv_quote("a,b") == "\"a,b\"");
  CHECK(wcmps::output::csv_quote("say \"x\"") == "\"say \"\"x\"\"\"");
  CHECK(wcmps::output::csv_quote("two\nlines") == "\"two\nlines\"");
}
