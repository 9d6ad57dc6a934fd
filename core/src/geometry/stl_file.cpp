// Reading STL files (see stl_file.hpp; docs/geometry.md, "STL").
#include "wcmps/geometry/stl_file.hpp"

#include "wcmps/base/errors.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unordered_map>

namespace wcmps::geometry {

namespace {

// Welds vertices that coincide exactly (an STL writer repeats each corner's coordinates bit for bit).
class Welder {
 public:
  explicit Welder(TriangleMesh& mesh) : mesh_(mesh) {}
  std::size_t operator()(const Vec<3>& v) {
    Key k{};
    for (int a = 0; a < 3; ++a) k.bits[a] = v[a] == 0 ? 0.0 : v[a];  // -0 and +0 are one point
    const auto [it, fresh] = index_.try_emplace(k, mesh_.vertices.size());
    if (fresh) mesh_.vertices.push_back(v);
    return it->second;
  }

 private:
  struct Key {
    double bits[3];
    bool operator==(const Key& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 1469598103934665603ull, w[3];
      std::memcpy(w, k.bits, sizeof w);
      for (std::uint64_t x : w) h = (h ^ x) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  TriangleMesh& mesh_;
  std::unordered_map<Key, std::size_t, Hash> index_;
};

std::string read_whole(const std::filesystem::path& path, const std::string& key) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError(fmt::format("{}: {}: no such file; expected an STL file (binary or ASCII)", key, path.string()));
  if (!std::filesystem::is_regular_file(status))
    throw InputError(fmt::format("{}: {}: not a regular file; expected an STL file", key, path.string()));
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(fmt::format("{}: {}: cannot read its size: {}", key, path.string(), ec.message()));
  if (size > max_stl_bytes)
    throw InputError(fmt::format("{}: {}: {} bytes, more than the {} MiB an STL file may have here", key, path.string(),
                                 size, max_stl_bytes >> 20));
  std::ifstream in(path, std::ios::binary);
  std::string data(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(data.data(), static_cast<std::streamsize>(size)))
    throw InputError(fmt::format("{}: {}: cannot read the file", key, path.string()));
  return data;
}

void add_triangle(TriangleMesh& m, Welder& weld, const Vec<3>& n, const Vec<3> (&v)[3], const std::string& key,
                  std::size_t facet) {
  for (const Vec<3>& x : v)
    if (!x.allFinite())
      throw InputError(
          fmt::format("{}: {}: facet {} has a corner that is not a finite number; expected finite "
                      "coordinates",
                      key, m.source, facet));
  m.triangles.push_back({weld(v[0]), weld(v[1]), weld(v[2])});
  m.stored_normals.push_back(n.allFinite() ? n : Vec<3>::Zero());
}

TriangleMesh read_binary(const std::string& data, const std::string& source, const std::string& key) {
  TriangleMesh m;
  m.source = source;
  Welder weld(m);
  std::uint32_t count = 0;
  std::memcpy(&count, data.data() + 80, 4);
  const char* p = data.data() + 84;
  for (std::uint32_t t = 0; t < count; ++t, p += 50) {
    float f[12];
    std::memcpy(f, p, sizeof f);
    const Vec<3> n(f[0], f[1], f[2]);
    const Vec<3> v[3] = {Vec<3>(f[3], f[4], f[5]), Vec<3>(f[6], f[7], f[8]), Vec<3>(f[9], f[10], f[11])};
    add_triangle(m, weld, n, v, key, t + 1);
  }
  return m;
}

TriangleMesh read_ascii(const std::string& data, const std::string& source, const std::string& key) {
  TriangleMesh m;
  m.source = source;
  Welder weld(m);
  std::istringstream in(data);
  std::string line;
  std::size_t line_no = 0, facet = 0;
  int corners = -1;  // -1: outside a facet
  Vec<3> n = Vec<3>::Zero();
  Vec<3> v[3];
  bool ended = false;
  auto fail = [&](const std::string& what) {
    throw InputError(fmt::format("{}: {}:{}: {}", key, source, line_no, what));
  };
  auto numbers = [&](std::istringstream& words, const char* what) {
    Vec<3> x;
    std::string w[3], extra;
    if (!(words >> w[0] >> w[1] >> w[2]) || (words >> extra)) fail(fmt::format("expected '{} x y z'", what));
    for (int k = 0; k < 3; ++k) {
      std::size_t used = 0;
      try {
        x[k] = std::stod(w[k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != w[k].size() || !std::isfinite(x[k]))
        fail(fmt::format("'{}' is not a finite number; expected '{} x y z'", w[k], what));
    }
    return x;
  };
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string w;
    if (!(words >> w)) continue;
    if (ended) fail(fmt::format("'{}' after endsolid; expected the end of the file", w));
    if (line_no == 1 || w == "solid") {
      if (w != "solid") fail("expected 'solid NAME' on the first line of an ASCII STL file");
      continue;
    }
    if (w == "facet") {
      std::string normal;
      if (corners != -1) fail("'facet' inside a facet; expected 'endfacet' first");
      if (!(words >> normal) || normal != "normal") fail("expected 'facet normal nx ny nz'");
      n = numbers(words, "facet normal");
      corners = 0;
      ++facet;
    } else if (w == "outer" || w == "endloop") {
      if (corners < 0) fail(fmt::format("'{}' outside a facet", w));
    } else if (w == "vertex") {
      if (corners < 0 || corners > 2) fail("expected three 'vertex x y z' lines in each facet");
      v[corners++] = numbers(words, "vertex");
    } else if (w == "endfacet") {
      if (corners != 3) fail(fmt::format("facet {} has {} vertices; expected 3", facet, corners < 0 ? 0 : corners));
      add_triangle(m, weld, n, v, key, facet);
      corners = -1;
    } else if (w == "endsolid") {
      if (corners != -1) fail("'endsolid' inside a facet");
      ended = true;
    } else {
      fail(fmt::format("unknown word '{}'; expected facet, outer loop, vertex, endloop, endfacet or endsolid",
                       w.substr(0, 40)));
    }
  }
  if (!ended) fail("the file ends before 'endsolid'");
  return m;
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& path, const std::string& key) {
  const std::string data = read_whole(path, key);
  const std::string source = path.string();
  if (data.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() == 84 + 50 * std::uint64_t{count}) return read_binary(data, source, key);
  }
  if (data.compare(0, 5, "solid") == 0) return read_ascii(data, source, key);
  throw InputError(fmt::format(
      "{}: {}: neither a binary STL file ({} bytes, where a binary one of N triangles has 84 + 50 N) nor an ASCII one "
      "(which begins with 'solid')",
      key, source, data.size()));
}

}  // namespace wcmps::geometry
