#pragma once
// A terrain as a grid of heights (docs/geometry.md, "Height maps"): z = h(x, y) at the centres of
// nrows x ncols square cells, bilinear between them, constant beyond the outermost centres. Read
// from an ESRI ASCII grid, the text raster GIS tools write.
#include "wcmps/base/real.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcmps::geometry {

class HeightMap {
 public:
  /// Heights row by row from the southern (lowest y) row, `columns` per row; (x0, y0) the centre of
  /// the south-west cell.
  HeightMap(std::string source, Index columns, Index rows, Real x0, Real y0, Real cell_size, std::vector<Real> heights);

  /// h(x, y), bilinear between cell centres [m].
  Real height(Real x, Real y) const noexcept;
  /// The unit normal of the surface z = h(x, y) at (x, y), pointing up: (-h_x, -h_y, 1) / norm.
  Vec<3> normal(Real x, Real y) const noexcept;
  /// The largest |grad h| anywhere (each bilinear patch's slope along x is at most its steepest
  /// x-edge's, and along y its steepest y-edge's) [1]; computed on each call, over every cell.
  Real steepest_gradient() const noexcept;
  /// The grid's footprint: the cells' outer edges.
  Real x_min() const noexcept { return x0_ - cell_ / 2; }
  Real x_max() const noexcept { return x0_ + (static_cast<Real>(columns_) - 0.5) * cell_; }
  Real y_min() const noexcept { return y0_ - cell_ / 2; }
  Real y_max() const noexcept { return y0_ + (static_cast<Real>(rows_) - 0.5) * cell_; }
  Real lowest() const noexcept { return lowest_; }
  Real highest() const noexcept { return highest_; }
  const std::string& source() const noexcept { return source_; }
  /// Shifts the terrain by (dx, dy, dz).
  void shift(const Vec<3>& d) noexcept;

 private:
  // The cell-centre indices around (x, y) and the weights between them.
  void locate(Real x, Real y, Index& i, Index& j, Real& s, Real& t) const noexcept;
  Real at(Index i, Index j) const noexcept { return heights_[static_cast<std::size_t>(j * columns_ + i)]; }

  std::string source_;
  Index columns_ = 0, rows_ = 0;
  Real x0_ = 0, y0_ = 0, cell_ = 1;
  std::vector<Real> heights_;
  Real lowest_ = 0, highest_ = 0;
};

/// The largest grid read: 16 million cells.
inline constexpr Index max_height_map_cells = Index{1} << 24;

/// Reads an ESRI ASCII grid (ncols, nrows, xllcorner or xllcenter, yllcorner or yllcenter,
/// cellsize, optional NODATA_value, then nrows lines of ncols heights, the northern row first).
/// A NODATA cell is a hole: refused naming its row and column, as are a short or long grid, a
/// value that is not a finite number, and a file over 512 MiB. Errors are prefixed with `key`.
HeightMap read_esri_ascii_grid(const std::filesystem::path& path, const std::string& key);

}  // namespace wcmps::geometry
