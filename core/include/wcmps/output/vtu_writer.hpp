#pragma once
// VTK XML UnstructuredGrid (.vtu) snapshots of the particles, for ParaView.
//
// Layout (VTK XML file format, version 1.0): byte_order="LittleEndian", header_type="UInt64", every
// array as raw binary appended data: `<AppendedData encoding="raw">_` followed, for each array in
// the order of the header, by a UInt64 byte count and the bytes; each DataArray's `offset` counts
// from the byte after the underscore.
//  - FieldData: "TimeValue", one Float64 (ParaView reads it as the snapshot's time).
//  - Points: always 3 Float64 components; in 2-D the z component is written as 0.
//  - Cells: one VTK_VERTEX (type 1) per point: connectivity 0..n-1 and offsets 1..n (Int64),
//    types (UInt8), so that every ParaView filter sees the points as cells too.
//  - PointData: one DataArray per field, by name, with its type and NumberOfComponents. A field of
//    2 components (a 2-D vector) is padded to 3 with a zero third component, because ParaView's
//    glyphs and vector filters only take 3-component arrays; other counts are written as they are.
// The file is written through AtomicFile: a reader never sees a partial snapshot.
#include <filesystem>

#include "wcmps/base/real.hpp"
#include "wcmps/output/point_cloud.hpp"

namespace wcmps::output {

/// Writes `cloud` at simulated `time` to `path` as a .vtu file; throws IoError, or
/// std::invalid_argument for a malformed cloud.
void write_vtu(const std::filesystem::path& path, const PointCloud& cloud, Real time);

}  // namespace wcmps::output
