// Parameter tables: defaults, required keys, types, ranges, choices, vectors, optional values,
// unknown keys with did-you-mean, the edit distance behind the suggestions, and describe().
#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/plugin_test_support.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/plugin/parameters.hpp"

using wcmps::closest_match;
using wcmps::edit_distance;
using wcmps::Json;
using wcmps::ParameterSpec;
using wcmps::ParameterTable;
using wcmps::ParameterType;
using wcmps::ParameterValues;
using wcmps::Range;
using wcmps::testing::input_error_of;

namespace {

// A table with one parameter of every kind, most with defaults.
ParameterTable full_table() {
  ParameterTable t;
  t.real("speed", "m/s", 2.5, Range::positive(), "a speed")
      .optional_real("bound", "Pa", Range::positive(), "an optional bound")
      .integer("count", 10, Range::closed(1, 100), "a count")
      .boolean("flag", true, "a flag")
      .string("label", std::string("none"), "a label")
      .choice("kernel", {"spiky", "koshizuka"}, std::string("spiky"), "a kernel")
      .vector("origin", "m", -1, std::vector<double>{0.0, 0.0}, Range::any(), "an origin")
      .vector("rgb", "-", 3, std::vector<double>{0.1, 0.2, 0.3}, Range::closed(0, 1), "a colour")
      .vector("anylen", "m", 0, std::vector<double>{}, Range::any(), "any length")
      .string_list("tags", std::vector<std::string>{"a", "b"}, "tags")
      .object("extra", false, "an optional object")
      .array("items", false, "an optional array");
  return t;
}

ParameterTable time_table() {
  ParameterTable t;
  t.real("t_end", "s", std::nullopt, Range::positive(), "end time")
      .real("cfl", "-", 0.2, Range::open_closed(0, 1), "CFL number")
      .optional_real("dt_max", "s", Range::positive(), "upper bound of the time step");
  return t;
}

// The message of validating `object` against `table` at path "sec" in file "scene.json".
std::string error_of(const ParameterTable& table, const Json& object, int dimension = 0) {
  return input_error_of([&] { (void)table.validate(object, "sec", "scene.json", dimension); });
}

}  // namespace

TEST_CASE("parameter tables: every default is filled in, in table order, and the accessors return it") {
  const ParameterTable t = full_table();
  const ParameterValues v = t.validate(Json::object(), "sec", "scene.json", 2);
  CHECK(v.path() == "sec");
  CHECK(v.real("speed") == 2.5);
  CHECK_FALSE(v.optional_real("bound").has_value());
  CHECK(v.json("bound").is_null());
  CHECK(v.integer("count") == 10);
  CHECK(v.boolean("flag") == true);
  CHECK(v.string("label") == "none");
  CHECK(v.string("kernel") == "spiky");
  CHECK(v.vector("origin") == std::vector<double>{0.0, 0.0});
  CHECK(v.vector("rgb") == std::vector<double>{0.1, 0.2, 0.3});
  CHECK(v.vector("anylen").empty());
  CHECK(v.string_list("tags") == std::vector<std::string>{"a", "b"});
  CHECK(v.json("extra") == Json::object());
  CHECK(v.json("items") == Json::array());
  // The resolved object records every parameter, in the table's order.
  std::vector<std::string> keys;
  for (auto it = v.resolved().begin(); it != v.resolved().end(); ++it) keys.push_back(it.key());
  CHECK(keys == std::vector<std::string>{"speed", "bound", "count", "flag", "label", "kernel", "origin", "rgb",
                                         "anylen", "tags", "extra", "items"});
  // A given value replaces the default; the others stay.
  const ParameterValues w = t.validate(Json{{"speed", 7}, {"kernel", "koshizuka"}}, "sec", "scene.json", 2);
  CHECK(w.real("speed") == 7.0);
  CHECK(w.string("kernel") == "koshizuka");
  CHECK(w.integer("count") == 10);
  CHECK(w.has("tags"));
  CHECK_FALSE(w.has("nosuch"));
  // Asking for a parameter that the table does not declare is a programming error.
  CHECK_THROWS_AS((void)w.real("nosuch"), std::logic_error);
}

TEST_CASE("parameter tables: a missing required key names the path, what was expected and the doc") {
  const ParameterTable t = time_table();
  const std::string msg = error_of(t, Json{{"cfl", 0.5}});
  CHECK(msg == "scene.json: sec.t_end: missing required key: expected a real number in (0, inf) [s] (end time)");
  // At the top level the path is the key itself.
  const std::string top = input_error_of([&] { (void)t.validate(Json::object(), "", "scene.json"); });
  CHECK(top.rfind("scene.json: t_end: missing required key", 0) == 0);
  // Not an object at all.
  const std::string not_object = input_error_of([&] { (void)t.validate(Json::array({1, 2}), "", "scene.json"); });
  CHECK(not_object == "scene.json: (top level): expected an object, found [1,2]");
  WCMPS_CHECK_CONTAINS(error_of(t, Json(3)), "sec: expected an object, found 3");
}

TEST_CASE("parameter tables: a value of the wrong type is refused with the expected type and the value found") {
  const ParameterTable t = full_table();
  CHECK(error_of(t, Json{{"speed", "fast"}}) ==
        "scene.json: sec.speed: expected a real number in (0, inf) [m/s], found \"fast\"");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"speed", true}}), "sec.speed: expected a real number");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"speed", Json::array({1})}}), "found [1]");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"speed", nullptr}}),
                       "sec.speed: expected a real number in (0, inf) [m/s], found null");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"count", 2.5}}), "sec.count: expected an integer in [1, 100], found 2.5");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"count", "3"}}), "sec.count: expected an integer");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"flag", 1}}), "sec.flag: expected true or false, found 1");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"label", 5}}), "sec.label: expected a string, found 5");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"kernel", 1}}), "sec.kernel: expected one of: spiky, koshizuka, found 1");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"rgb", Json::array({0.1, "x", 0.3})}}),
                       "sec.rgb: expected an array of 3 real numbers");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"rgb", 0.5}}),
                       "sec.rgb: expected an array of 3 real numbers in [0, 1] [-], found 0.5");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"tags", Json::array({"a", 2})}}), "sec.tags: expected an array of strings");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"tags", "a"}}), "sec.tags: expected an array of strings, found \"a\"");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"extra", Json::array()}}), "sec.extra: expected an object, found []");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"items", Json::object()}}), "sec.items: expected an array, found {}");
  // A whole number written as a real is an integer; it is recorded as an integer.
  const ParameterValues v = t.validate(Json{{"count", 3.0}}, "sec", "scene.json");
  CHECK(v.integer("count") == 3);
  CHECK(v.resolved()["count"].is_number_integer());
}

TEST_CASE("parameter tables: ranges with open and closed ends") {
  // Range::contains and describe.
  CHECK_FALSE(Range::positive().contains(0.0));
  CHECK(Range::positive().contains(1e-300));
  CHECK(Range::non_negative().contains(0.0));
  CHECK_FALSE(Range::non_negative().contains(-1e-300));
  CHECK(Range::closed(0, 1).contains(0.0));
  CHECK(Range::closed(0, 1).contains(1.0));
  CHECK_FALSE(Range::closed(0, 1).contains(1.0 + 1e-12));
  CHECK_FALSE(Range::open_closed(0, 1).contains(0.0));
  CHECK(Range::open_closed(0, 1).contains(1.0));
  CHECK(Range{0.0, 1.0, false, true}.contains(0.0));
  CHECK_FALSE(Range{0.0, 1.0, false, true}.contains(1.0));
  CHECK(Range::any().contains(-1e300));
  CHECK_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
  CHECK(Range::positive().describe() == "(0, inf)");
  CHECK(Range::non_negative().describe() == "[0, inf)");
  CHECK(Range::closed(1.5, 6).describe() == "[1.5, 6]");
  CHECK(Range::open_closed(0, 1).describe() == "(0, 1]");
  CHECK((Range{0.0, 1.0, false, true}.describe()) == "[0, 1)");
  CHECK(Range::any().describe() == "(-inf, inf)");

  // Through a table: each end is enforced as declared.
  const ParameterTable t = time_table();
  CHECK(error_of(t, Json{{"t_end", 1}, {"cfl", 0}}) ==
        "scene.json: sec.cfl: expected a real number in (0, 1] [-], found 0");
  CHECK(t.validate(Json{{"t_end", 1}, {"cfl", 1}}, "sec", "f").real("cfl") == 1.0);
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", 1}, {"cfl", 1.5}}), "found 1.5");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", 1}, {"cfl", -0.1}}), "sec.cfl: expected a real number in (0, 1]");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", 0}}), "sec.t_end: expected a real number in (0, inf) [s], found 0");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", -2}}), "found -2");
  CHECK(t.validate(Json{{"t_end", 1e-300}}, "sec", "f").real("t_end") == 1e-300);
  // Integers: closed ends.
  const ParameterTable full = full_table();
  CHECK(full.validate(Json{{"count", 1}}, "sec", "f").integer("count") == 1);
  CHECK(full.validate(Json{{"count", 100}}, "sec", "f").integer("count") == 100);
  WCMPS_CHECK_CONTAINS(error_of(full, Json{{"count", 0}}), "sec.count: expected an integer in [1, 100], found 0");
  WCMPS_CHECK_CONTAINS(error_of(full, Json{{"count", 101}}), "found 101");
  // Every element of a vector is range-checked.
  WCMPS_CHECK_CONTAINS(error_of(full, Json{{"rgb", Json::array({0.0, 1.0, 1.5})}}),
                       "sec.rgb: expected an array of 3 real numbers in [0, 1]");
  CHECK(full.validate(Json{{"rgb", Json::array({0.0, 1.0, 0.5})}}, "sec", "f").vector("rgb") ==
        std::vector<double>{0, 1, 0.5});
}

TEST_CASE("parameter tables: a choice not in the list is refused with the choices and a did-you-mean") {
  const ParameterTable t = full_table();
  CHECK(error_of(t, Json{{"kernel", "spikey"}}) ==
        "scene.json: sec.kernel: expected one of: spiky, koshizuka, found \"spikey\" (did you mean 'spiky'?)");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"kernel", "koshisuka"}}), "(did you mean 'koshizuka'?)");
  const std::string far = error_of(t, Json{{"kernel", "gaussian_wendland"}});
  WCMPS_CHECK_CONTAINS(far, "expected one of: spiky, koshizuka, found \"gaussian_wendland\"");
  WCMPS_CHECK_NOT_CONTAINS(far, "did you mean");
  // Choices are case-sensitive.
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"kernel", "Spiky"}}), "(did you mean 'spiky'?)");
}

TEST_CASE("parameter tables: vector lengths, fixed, any, and -1 for the scene's dimension") {
  const ParameterTable t = full_table();
  CHECK(error_of(t, Json{{"rgb", Json::array({0.1, 0.2})}}, 2) ==
        "scene.json: sec.rgb: expected an array of 3 real numbers [-], found [0.1,0.2] (2 values)");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"rgb", Json::array({0.1, 0.2, 0.3, 0.4})}}, 2), "(4 values)");
  // Length -1: the dimension.
  CHECK(error_of(t, Json{{"origin", Json::array({1, 2, 3})}}, 2) ==
        "scene.json: sec.origin: expected an array of 2 real numbers [m], found [1,2,3] (3 values)");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"origin", Json::array({1, 2})}}, 3),
                       "expected an array of 3 real numbers [m], found [1,2] (2 values)");
  CHECK(t.validate(Json{{"origin", Json::array({1, 2})}}, "sec", "f", 2).vector("origin") == std::vector<double>{1, 2});
  CHECK(t.validate(Json{{"origin", Json::array({1, 2, 3})}}, "sec", "f", 3).vector("origin") ==
        std::vector<double>{1, 2, 3});
  // Dimension not known yet (0): any length passes.
  CHECK(t.validate(Json{{"origin", Json::array({1, 2, 3, 4})}}, "sec", "f", 0).vector("origin").size() == 4);
  // Length 0: any length.
  CHECK(t.validate(Json{{"anylen", Json::array({1, 2, 3, 4, 5})}}, "sec", "f", 2).vector("anylen").size() == 5);
  // The expected() text says which length.
  CHECK(t.find("origin")->expected() == "an array of D real numbers [m]");
  CHECK(t.find("rgb")->expected() == "an array of 3 real numbers in [0, 1] [-]");
  CHECK(t.find("anylen")->expected() == "an array of real numbers [m]");
}

TEST_CASE("parameter tables: an optional real may be absent or null, and is range-checked when given") {
  const ParameterTable t = time_table();
  const ParameterSpec* spec = t.find("dt_max");
  REQUIRE(spec != nullptr);
  CHECK_FALSE(spec->required());
  CHECK(spec->default_value->is_null());
  const ParameterValues absent = t.validate(Json{{"t_end", 1}}, "sec", "f");
  CHECK_FALSE(absent.optional_real("dt_max").has_value());
  CHECK(absent.resolved().contains("dt_max"));
  CHECK(absent.resolved()["dt_max"].is_null());
  const ParameterValues null = t.validate(Json{{"t_end", 1}, {"dt_max", nullptr}}, "sec", "f");
  CHECK_FALSE(null.optional_real("dt_max").has_value());
  const ParameterValues given = t.validate(Json{{"t_end", 1}, {"dt_max", 0.001}}, "sec", "f");
  REQUIRE(given.optional_real("dt_max").has_value());
  CHECK(*given.optional_real("dt_max") == 0.001);
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", 1}, {"dt_max", 0}}),
                       "sec.dt_max: expected a real number in (0, inf) [s], found 0");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", 1}, {"dt_max", "small"}}), "found \"small\"");
  // A required real is not optional: null is refused.
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", nullptr}}),
                       "sec.t_end: expected a real number in (0, inf) [s], found null");
}

TEST_CASE("parameter tables: an unknown key is refused with a did-you-mean and the sorted allowed keys") {
  const ParameterTable t = time_table();
  // The typo is reported as a typo, before the required t_end it stands for is found missing.
  CHECK(error_of(t, Json{{"t_ned", 1}}) ==
        "scene.json: sec.t_ned: unknown key (did you mean 't_end'?); the keys allowed here are: cfl, dt_max, t_end");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"t_end", 1}, {"clf", 0.1}}), "sec.clf: unknown key (did you mean 'cfl'?)");
  const std::string far = error_of(t, Json{{"t_end", 1}, {"output_directory", "x"}});
  WCMPS_CHECK_CONTAINS(far, "sec.output_directory: unknown key; the keys allowed here are: cfl, dt_max, t_end");
  WCMPS_CHECK_NOT_CONTAINS(far, "did you mean");
  // At the top level the path is the key.
  CHECK(input_error_of([&] {
          (void)t.validate(Json{{"t_ned", 1}}, "", "f.json");
        }).rfind("f.json: t_ned: unknown key (did you mean 't_end'?)", 0) == 0);
  // Keys in `ignored` pass through into the resolved object.
  const ParameterValues v = t.validate(Json{{"t_end", 1}, {"model", "x"}}, "sec", "f", 0, {"model"});
  CHECK(v.resolved()["model"] == "x");
  CHECK(v.real("t_end") == 1.0);
  CHECK(t.names() == std::vector<std::string>{"cfl", "dt_max", "t_end"});
}

TEST_CASE("parameter tables: edit_distance and closest_match") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("abc", "") == 3);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("abc", "abc") == 0);
  CHECK(edit_distance("kitten", "sitting") == 3);
  CHECK(edit_distance("flaw", "lawn") == 2);
  CHECK(edit_distance("t_ned", "t_end") == 2);  // a transposition is two edits
  CHECK(edit_distance("wal", "wall") == 1);
  CHECK(edit_distance("newtonain", "newtonian") == 2);
  CHECK(edit_distance("sitting", "kitten") == edit_distance("kitten", "sitting"));

  const std::vector<std::string> time_keys{"cfl", "dt_max", "t_end"};
  CHECK(closest_match("t_ned", time_keys) == "t_end");
  CHECK(closest_match("dtmax", time_keys) == "dt_max");
  CHECK(closest_match("t_end", time_keys) == "t_end");  // an exact match is the closest
  CHECK(closest_match("output_directory", time_keys).empty());
  CHECK(closest_match("anything", {}).empty());
  CHECK(closest_match("newtonain", {"bingham", "newtonian", "mu_i"}) == "newtonian");
  // The closest of several candidates wins.
  CHECK(closest_match("viscosty", {"visibility", "viscosity", "velocity"}) == "viscosity");
  // Long words tolerate more edits (a third of the letters), short ones at most two.
  CHECK(closest_match("re_over_spacingg_x", {"re_over_spacing"}) == "re_over_spacing");  // 3 edits, 18 letters
  CHECK(closest_match("abcd", {"wxyz"}).empty());
}

TEST_CASE("parameter tables: describe lists every parameter with type, unit, default, range and doc") {
  const ParameterTable t = full_table();
  const std::string text = t.describe();
  std::istringstream lines(text);
  std::string header;
  std::getline(lines, header);
  WCMPS_CHECK_CONTAINS(header, "parameter");
  WCMPS_CHECK_CONTAINS(header, "default");
  WCMPS_CHECK_CONTAINS(header, "range");
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  REQUIRE(rows.size() == t.specs().size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& spec = t.specs()[i];
    CAPTURE(rows[i]);
    CHECK(rows[i].rfind("  " + spec.name + " ", 0) == 0);  // one row per parameter, in table order
    WCMPS_CHECK_CONTAINS(rows[i], spec.doc);
  }
  WCMPS_CHECK_CONTAINS(rows[0], "real");
  WCMPS_CHECK_CONTAINS(rows[0], "m/s");
  WCMPS_CHECK_CONTAINS(rows[0], "2.5");
  WCMPS_CHECK_CONTAINS(rows[0], "(0, inf)");
  WCMPS_CHECK_CONTAINS(rows[2], "[1, 100]");
  WCMPS_CHECK_CONTAINS(rows[5], "spiky|koshizuka");
  WCMPS_CHECK_CONTAINS(rows[5], "\"spiky\"");
  // A required parameter says so.
  const std::string time_text = time_table().describe();
  WCMPS_CHECK_CONTAINS(time_text, "t_end");
  WCMPS_CHECK_CONTAINS(time_text, "(required)");
  WCMPS_CHECK_CONTAINS(time_text, "(0, 1]");
  // The same table as JSON for the docs.
  const Json j = time_table().to_json();
  REQUIRE(j.size() == 3);
  CHECK(j[0]["name"] == "t_end");
  CHECK(j[0]["required"] == true);
  CHECK(j[1]["default"] == 0.2);
  CHECK(j[1]["range"] == "(0, 1]");
  CHECK(j[2]["required"] == false);
  CHECK(j[2]["default"].is_null());
}

TEST_CASE("parameter tables: expected, join and show_value texts") {
  const ParameterTable t = time_table();
  CHECK(t.find("cfl")->expected() == "a real number in (0, 1] [-]");
  CHECK(t.find("nosuch") == nullptr);
  ParameterTable u;
  u.real("x", "", std::nullopt, Range::any(), "unbounded, no unit");
  CHECK(u.find("x")->expected() == "a real number");
  CHECK(wcmps::join({"a", "b", "c"}) == "a, b, c");
  CHECK(wcmps::join({"a", "b"}, "|") == "a|b");
  CHECK(wcmps::join({}) == "");
  CHECK(wcmps::show_value(Json("abc")) == "\"abc\"");
  const std::string shown = wcmps::show_value(Json(std::string(200, 'x')));
  CHECK(shown.size() == 80);
  CHECK(shown.substr(77) == "...");
}

TEST_CASE("parameter tables: an integer that does not fit a 64-bit Index is refused") {
  ParameterTable t;
  t.integer("n", 0, Range::any(), "unbounded integer");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"n", 1e30}}), "sec.n: expected an integer");
  WCMPS_CHECK_CONTAINS(error_of(t, Json{{"n", std::numeric_limits<std::uint64_t>::max()}}),
                       "sec.n: expected an integer");
  // The largest values that fit are kept exactly.
  CHECK(t.validate(Json{{"n", std::numeric_limits<std::int64_t>::max()}}, "sec", "f").integer("n") ==
        std::numeric_limits<std::int64_t>::max());
  CHECK(t.validate(Json{{"n", -4}}, "sec", "f").integer("n") == -4);
}

namespace {

// A table with one rule of each kind: a gate-like motion (velocity or path), a regularisation
// whose parameter depends on it, and a coefficient with a list that needs it.
ParameterTable rule_table() {
  ParameterTable t;
  t.optional_vector("velocity", "m/s", -1, Range::any(), "a constant velocity")
      .array("path", false, "a piecewise-linear path")
      .choice("regularisation", {"exponential", "biviscous"}, std::string("exponential"), "a choice")
      .optional_real("m", "s", Range::positive(), "the exponential's parameter")
      .optional_real("friction", "-", Range::non_negative(), "a coefficient")
      .string_list("faces", std::vector<std::string>{}, "where the coefficient applies");
  t.one_of({"velocity", "path"}, false, "a constant velocity, or a path")
      .required_if("m", "regularisation", {"exponential"}, "Papanastasiou's m")
      .only_if("m", "regularisation", {"exponential"})
      .needs("faces", "friction", "the coefficient it applies");
  return t;
}

std::string rule_error(const Json& object) {
  return input_error_of([&] { (void)rule_table().validate(object, "model", "scene.json", 2); });
}

}  // namespace

TEST_CASE("parameter tables: rules across keys (one of, required if, only if, needs) name the key and the rule") {
  // Every rule met: nothing thrown, the values as given.
  const ParameterValues ok =
      rule_table().validate(Json{{"velocity", {1.0, 0.0}}, {"m", 50.0}}, "model", "scene.json", 2);
  CHECK(ok.real("m") == 50.0);
  CHECK_NOTHROW(rule_table().validate(Json{{"path", Json::array()}, {"regularisation", "biviscous"}}, "model", "s", 2));
  // one_of: both given.
  const std::string both = rule_error(Json{{"velocity", {1.0, 0.0}}, {"path", {{0, 0, 0}, {1, 0, 1}}}, {"m", 1.0}});
  WCMPS_CHECK_CONTAINS(both,
                       "scene.json: model.path: give either velocity or path, not both (a constant velocity, or a "
                       "path) (found velocity = [1.0,0.0], path = [[0,0,0],[1,0,1]])");
  // required_if: m missing with the exponential; the expected value with the scene's dimension.
  WCMPS_CHECK_CONTAINS(rule_error(Json::object()),
                       "scene.json: model.m: missing required key for regularisation \"exponential\": expected a real "
                       "number in (0, inf) [s] (Papanastasiou's m)");
  // only_if: m given with the bi-viscous law.
  WCMPS_CHECK_CONTAINS(
      rule_error(Json{{"regularisation", "biviscous"}, {"m", 5.0}}),
      "scene.json: model.m: not used by regularisation \"biviscous\" (only by \"exponential\"); remove "
      "it (found 5.0)");
  // needs: the list without the coefficient; an empty list counts as not given.
  WCMPS_CHECK_CONTAINS(rule_error(Json{{"m", 1.0}, {"faces", {"+x"}}}),
                       "scene.json: model.faces: given without friction (the coefficient it applies)");
  CHECK_NOTHROW(rule_table().validate(Json{{"m", 1.0}, {"faces", Json::array()}}, "model", "s", 2));
  CHECK_NOTHROW(rule_table().validate(Json{{"m", 1.0}, {"faces", {"+x"}}, {"friction", 0.3}}, "model", "s", 2));
  // A required one_of.
  ParameterTable t;
  t.optional_real("a", "-", Range::any(), "a").optional_real("b", "-", Range::any(), "b").one_of({"a", "b"}, true);
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)t.validate(Json::object(), "x", "s.json"); }),
                       "s.json: x: missing required key: give one of a, b");
  CHECK_NOTHROW(t.validate(Json{{"b", 1.0}}, "x", "s.json"));
  // A rule over an undeclared key is a bug of the table, found when it is declared.
  ParameterTable bad;
  bad.optional_real("a", "-", Range::any(), "a");
  CHECK_THROWS_AS(bad.needs("a", "nosuch"), std::logic_error);
  // The rules are part of `wcmps plugins NAME` and of the JSON for the docs.
  const std::string text = rule_table().describe();
  WCMPS_CHECK_CONTAINS(text, "rules:");
  WCMPS_CHECK_CONTAINS(text, "at most one of velocity, path (a constant velocity, or a path)");
  WCMPS_CHECK_CONTAINS(text, "m is required when regularisation is \"exponential\"");
  WCMPS_CHECK_CONTAINS(text, "m is used only when regularisation is \"exponential\"");
  WCMPS_CHECK_CONTAINS(text, "faces needs friction");
  CHECK(rule_table().to_json().back()["rule"] == "faces needs friction");
}
