// Reading an ESRI ASCII grid (see height_map.hpp; docs/geometry.md, "Height maps").
#include "wcmps/base/errors.hpp"
#include "wcmps/geometry/height_map.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>

namespace wcmps::geometry {

namespace {

constexpr std::uintmax_t max_grid_bytes = std::uintmax_t{512} << 20;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<Real> number(const std::string& w) {
  std::size_t used = 0;
  Real x = 0;
  try {
    x = std::stod(w, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != w.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace

HeightMap read_esri_ascii_grid(const std::filesystem::path& path, const std::string& key) {
  const std::string src = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError(fmt::format("{}: {}: no such file; expected an ESRI ASCII grid (ncols, nrows, ...)", key, src));
  if (!std::filesystem::is_regular_file(status))
    throw InputError(fmt::format("{}: {}: not a regular file; expected an ESRI ASCII grid", key, src));
  if (std::filesystem::file_size(path, ec) > max_grid_bytes || ec)
    throw InputError(
        fmt::format("{}: {}: larger than the {} MiB a height map may have here", key, src, max_grid_bytes >> 20));
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: {}: cannot read the file", key, src));

  // The header: "key value" lines until the first line that starts with a number.
  std::map<std::string, Real> header;
  std::string word;
  std::streampos data_start = in.tellg();
  while (in >> word) {
    if (number(word)) break;
    const std::string k = lower(word);
    std::string value;
    if (!(in >> value) || !number(value))
      throw InputError(fmt::format("{}: {}: header key '{}' has no number after it; expected '{} VALUE'", key, src,
                                   word.substr(0, 40), word.substr(0, 40)));
    static const char* known[] = {"ncols",     "nrows",     "xllcorner", "xllcenter",
                                  "yllcorner", "yllcenter", "cellsize",  "nodata_value"};
    if (std::find(std::begin(known), std::end(known), k) == std::end(known))
      throw InputError(
          fmt::format("{}: {}: unknown header key '{}'; expected ncols, nrows, xllcorner (or xllcenter), yllcorner (or "
                      "yllcenter), cellsize and an optional NODATA_value",
                      key, src, word.substr(0, 40)));
    if (!header.emplace(k, *number(value)).second)
      throw InputError(fmt::format("{}: {}: header key '{}' is given twice", key, src, word));
    data_start = in.tellg();
  }
  for (const char* k : {"ncols", "nrows", "cellsize"})
    if (!header.count(k)) throw InputError(fmt::format("{}: {}: missing header key '{}'", key, src, k));
  for (const auto& [a, b] : {std::pair{"xllcorner", "xllcenter"}, std::pair{"yllcorner", "yllcenter"}})
    if (header.count(a) == header.count(b))
      throw InputError(fmt::format("{}: {}: expected exactly one of the header keys '{}' and '{}'", key, src, a, b));
  const Real cols = header["ncols"], rows = header["nrows"], cell = header["cellsize"];
  if (!(cols >= 1 && rows >= 1 && cols == std::floor(cols) && rows == std::floor(rows)))
    throw InputError(fmt::format("{}: {}: ncols {} and nrows {}: expected whole numbers >= 1", key, src, cols, rows));
  if (cols * rows > static_cast<Real>(max_height_map_cells))
    throw InputError(fmt::format("{}: {}: {} x {} cells, more than the {} a height map may have here", key, src, cols,
                                 rows, max_height_map_cells));
  if (!(cell > 0)) throw InputError(fmt::format("{}: {}: cellsize {}: expected a positive size", key, src, cell));
  const auto nc = static_cast<Index>(cols), nr = static_cast<Index>(rows);
  const Real x0 = header.count("xllcenter") ? header["xllcenter"] : header["xllcorner"] + cell / 2;
  const Real y0 = header.count("yllcenter") ? header["yllcenter"] : header["yllcorner"] + cell / 2;
  const bool has_nodata = header.count("nodata_value") > 0;
  const Real nodata = has_nodata ? header["nodata_value"] : 0;

  // The heights, the northern row first; stored from the southern row up.
  in.clear();
  in.seekg(data_start);
  std::vector<Real> h(static_cast<std::size_t>(nc * nr));
  for (Index r = 0; r < nr; ++r)
    for (Index c = 0; c < nc; ++c) {
      const std::string where =
          fmt::format("row {}, column {} (counted from 1, row 1 the northern edge)", r + 1, c + 1);
      if (!(in >> word))
        throw InputError(
            fmt::format("{}: {}: the grid ends at {}; expected {} rows of {} heights", key, src, where, nr, nc));
      const auto z = number(word);
      if (!z)
        throw InputError(fmt::format("{}: {}: {}: '{}' is not a finite number; expected a height [m]", key, src, where,
                                     word.substr(0, 40)));
      if (has_nodata && *z == nodata)
        throw InputError(fmt::format(
            "{}: {}: {} is NODATA ({}): the terrain has a hole there; expected a height in every cell (fill the "
            "hole, or crop the grid to the cells that have data)",
            key, src, where, nodata));
      h[static_cast<std::size_t>((nr - 1 - r) * nc + c)] = *z;
    }
  if (in >> word)
    throw InputError(fmt::format("{}: {}: more values than the {} rows of {} the header gives ('{}' after them)", key,
                                 src, nr, nc, word.substr(0, 40)));
  return HeightMap(src, nc, nr, x0, y0, cell, std::move(h));
}

}  // namespace wcmps::geometry
