#pragma once
// Reading STL files (docs/geometry.md, "STL"): binary (an 80-byte header, a triangle count, 50
// bytes per triangle) or ASCII ("solid ... facet normal ... outer loop vertex ... endsolid"). The
// file is untrusted input: its size is checked before it is read, and every value must be finite.
#include "wcmps/geometry/triangle_mesh.hpp"

#include <cstdint>
#include <filesystem>

namespace wcmps::geometry {

/// The largest STL file read (5 million binary triangles): a larger one is refused by its size.
inline constexpr std::uintmax_t max_stl_bytes = std::uintmax_t{256} << 20;

/// Reads `path` (binary or ASCII, told apart by its size and first word); the vertices welded.
/// Throws InputError naming `key`, the file and the line or facet on any defect.
TriangleMesh read_stl(const std::filesystem::path& path, const std::string& key);

}  // namespace wcmps::geometry
