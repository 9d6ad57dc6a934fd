#pragma once
// The output writers' view of particle data, independent of the solver's particle container: a
// count, the positions and a list of named fields, each a pointer to contiguous values owned by
// the caller (which must outlive the write call). Nothing is copied until a writer runs.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "wcmps/base/real.hpp"

namespace wcmps::output {

/// The element type of a field's values.
enum class ScalarType { Float64, Int64, Int32, UInt8 };

/// One named per-point quantity: `count * components` values, row per point.
struct PointField {
  std::string name;  // e.g. "velocity", "pressure", "phase"
  ScalarType type = ScalarType::Float64;
  int components = 1;                        // 1 for scalars, D for vectors
  const void* data = nullptr;                // count*components values, contiguous, row per point
  std::vector<std::string> component_names;  // CSV column names; empty -> name (scalar) or name_0, name_1...
  std::vector<std::string> labels;           // integer fields only: CSV writes labels[value] (phase names)
};

/// The particles as the writers see them.
struct PointCloud {
  std::size_t count = 0;
  int dimension = 2;                // 2 or 3
  const Real* positions = nullptr;  // count*dimension values, row per point
  std::vector<PointField> fields;
};

/// The size in bytes of one value of `type`.
constexpr std::size_t scalar_size(ScalarType type) {
  switch (type) {
    case ScalarType::Float64: return 8;
    case ScalarType::Int64: return 8;
    case ScalarType::Int32: return 4;
    case ScalarType::UInt8: return 1;
  }
  return 0;
}

/// Whether `type` is an integer type (labels apply, CSV writes integers).
constexpr bool is_integer(ScalarType type) { return type != ScalarType::Float64; }

/// The ScalarType of a C++ element type (double, int64_t, int32_t, uint8_t).
template <class T>
constexpr ScalarType scalar_type_of() {
  if constexpr (std::is_same_v<T, double>) {
    return ScalarType::Float64;
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return ScalarType::Int64;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return ScalarType::Int32;
  } else {
    static_assert(std::is_same_v<T, std::uint8_t>, "fields hold double, int64_t, int32_t or uint8_t");
    return ScalarType::UInt8;
  }
}

/// A field viewing `data` (count*components elements of T, row per point), which must outlive the write.
template <class T>
PointField make_field(std::string name, const T* data, int components = 1,
                      std::vector<std::string> component_names = {}, std::vector<std::string> labels = {}) {
  return PointField{std::move(name),  scalar_type_of<T>(), components, data, std::move(component_names),
                    std::move(labels)};
}

/// A field viewing `values` (count*components elements, row per point); the vector must outlive the write.
template <class T>
PointField make_field(std::string name, const std::vector<T>& values, int components = 1,
                      std::vector<std::string> component_names = {}, std::vector<std::string> labels = {}) {
  return make_field(std::move(name), values.data(), components, std::move(component_names), std::move(labels));
}

/// Refused: a field must not view a temporary vector, which is gone before the writer runs.
template <class T>
PointField make_field(std::string name, const std::vector<T>&& values, int components = 1,
                      std::vector<std::string> component_names = {}, std::vector<std::string> labels = {}) = delete;

/// Throws std::invalid_argument if `cloud` is malformed (dimension, missing data, bad component counts).
inline void check_point_cloud(const PointCloud& cloud) {
  if (cloud.dimension != 2 && cloud.dimension != 3) {
    throw std::invalid_argument("point cloud: dimension must be 2 or 3, not " + std::to_string(cloud.dimension));
  }
  if (cloud.count > 0 && cloud.positions == nullptr) {
    throw std::invalid_argument("point cloud: " + std::to_string(cloud.count) + " points but no positions");
  }
  for (const PointField& field : cloud.fields) {
    if (field.name.empty()) throw std::invalid_argument("point cloud: a field has no name");
    if (field.components < 1) {
      throw std::invalid_argument("point cloud: field '" + field.name + "' has " + std::to_string(field.components) +
                                  " components");
    }
    if (cloud.count > 0 && field.data == nullptr) {
      throw std::invalid_argument("point cloud: field '" + field.name + "' has no data");
    }
    if (!field.component_names.empty() && field.component_names.size() != static_cast<std::size_t>(field.components)) {
      throw std::invalid_argument("point cloud: field '" + field.name + "' has " + std::to_string(field.components) +
                                  " components but " + std::to_string(field.component_names.size()) +
                                  " component names");
    }
    if (!field.labels.empty() && !is_integer(field.type)) {
      throw std::invalid_argument("point cloud: field '" + field.name + "' has labels but is not an integer field");
    }
    for (const PointField& other : cloud.fields) {
      if (&other != &field && other.name == field.name) {
        throw std::invalid_argument("point cloud: two fields are named '" + field.name + "'");
      }
    }
  }
}

}  // namespace wcmps::output
