#pragma once
// Surfaces for the geometry tests, written as STL files: an axis-aligned box (12 triangles, wound
// outward) and a faceted cylinder, in binary or ASCII.
#include "wcmps/base/real.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace wcmps::testing {

using Triangle = std::array<Vec<3>, 3>;

inline std::vector<Triangle> box_triangles(const Vec<3>& lo, const Vec<3>& hi) {
  const Vec<3> v[8] = {{lo[0], lo[1], lo[2]}, {hi[0], lo[1], lo[2]}, {hi[0], hi[1], lo[2]}, {lo[0], hi[1], lo[2]},
                       {lo[0], lo[1], hi[2]}, {hi[0], lo[1], hi[2]}, {hi[0], hi[1], hi[2]}, {lo[0], hi[1], hi[2]}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::vector<Triangle> out;
  for (const auto& t : f) out.push_back({v[t[0]], v[t[1]], v[t[2]]});
  return out;
}

/// A vertical cylinder (base centre c, radius r, height h) of n facets around, with its end discs.
inline std::vector<Triangle> cylinder_triangles(const Vec<3>& c, Real r, Real h, int n) {
  std::vector<Triangle> out;
  const Vec<3> top = c + Vec<3>(0, 0, h);
  for (int k = 0; k < n; ++k) {
    const Real a0 = 2 * std::numbers::pi * k / n, a1 = 2 * std::numbers::pi * ((k + 1) % n) / n;  // closes exactly
    const Vec<3> p0 = c + r * Vec<3>(std::cos(a0), std::sin(a0), 0), p1 = c + r * Vec<3>(std::cos(a1), std::sin(a1), 0);
    const Vec<3> q0 = p0 + Vec<3>(0, 0, h), q1 = p1 + Vec<3>(0, 0, h);
    out.push_back({c, p1, p0});
    out.push_back({top, q0, q1});
    out.push_back({p0, p1, q1});
    out.push_back({p0, q1, q0});
  }
  return out;
}

inline Vec<3> unit_normal(const Triangle& t) { return (t[1] - t[0]).cross(t[2] - t[0]).normalized(); }

inline void write_binary_stl(const std::filesystem::path& path, const std::vector<Triangle>& tris) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = "solid but binary: a header may begin with the ASCII keyword";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(tris.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const Triangle& t : tris) {
    float f[12];
    const Vec<3> nn = unit_normal(t);
    for (int a = 0; a < 3; ++a) f[a] = static_cast<float>(nn[a]);
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) f[3 + 3 * k + a] = static_cast<float>(t[static_cast<std::size_t>(k)][a]);
    out.write(reinterpret_cast<const char*>(f), sizeof f);
    out.write("\0\0", 2);
  }
}

inline void write_ascii_stl(const std::filesystem::path& path, const std::vector<Triangle>& tris) {
  std::ofstream out(path);
  out.precision(17);
  out << "solid test\n";
  for (const Triangle& t : tris) {
    const Vec<3> n = unit_normal(t);
    out << " facet normal " << n[0] << " " << n[1] << " " << n[2] << "\n  outer loop\n";
    for (const Vec<3>& v : t) out << "   vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid test\n";
}

}  // namespace wcmps::testing
