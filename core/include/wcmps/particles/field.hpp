#pragma once
// One named per-particle field of the particle set (structure of arrays). Every field knows how
// to permute itself, so sorting particles by cell reorders all state together, and how to show
// itself to the output writers.
#include "wcmps/base/real.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace wcmps {

/// Element types of a field, as the output writers see them.
enum class FieldType { float64, int64, int32, uint8 };

/// Type-erased field: name, layout and the operations every field supports.
class FieldBase {
 public:
  FieldBase(std::string name, FieldType type, int components)
      : name_(std::move(name)), type_(type), components_(components) {}
  virtual ~FieldBase() = default;
  const std::string& name() const { return name_; }
  FieldType type() const { return type_; }
  int components() const { return components_; }
  virtual std::size_t size() const = 0;
  virtual void resize(std::size_t n) = 0;
  /// new[k] = old[order[k]] for every k (order is a permutation of 0..size-1).
  virtual void permute(std::span<const Index> order) = 0;
  /// Pointer to the first scalar (components values per particle, contiguous).
  virtual const void* raw() const = 0;
  /// The same, writable (a checkpoint's restore).
  virtual void* raw_mutable() = 0;
  /// Bytes of one particle's value (components scalars).
  virtual std::size_t value_bytes() const = 0;

 private:
  std::string name_;
  FieldType type_;
  int components_;
};

/// The zero of a field's element type (Eigen vectors are not zero-initialised by T{}).
template <class T>
T zero_value() {
  if constexpr (std::is_arithmetic_v<T>)
    return T{0};
  else
    return T::Zero();
}

template <class T>
struct FieldTraits;
template <>
struct FieldTraits<Real> {
  static constexpr FieldType type = FieldType::float64;
  static constexpr int components = 1;
};
template <>
struct FieldTraits<Index> {
  static constexpr FieldType type = FieldType::int64;
  static constexpr int components = 1;
};
template <>
struct FieldTraits<std::int32_t> {
  static constexpr FieldType type = FieldType::int32;
  static constexpr int components = 1;
};
template <>
struct FieldTraits<std::uint8_t> {
  static constexpr FieldType type = FieldType::uint8;
  static constexpr int components = 1;
};
template <int D>
struct FieldTraits<Vec<D>> {
  static constexpr FieldType type = FieldType::float64;
  static constexpr int components = D;
};

/// A typed field: a std::vector<T> with the FieldBase operations.
template <class T>
class Field final : public FieldBase {
 public:
  explicit Field(std::string name) : FieldBase(std::move(name), FieldTraits<T>::type, FieldTraits<T>::components) {}
  std::vector<T> data;
  std::size_t size() const override { return data.size(); }
  void resize(std::size_t n) override { data.resize(n, zero_value<T>()); }
  void permute(std::span<const Index> order) override {
    std::vector<T> out(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = data[static_cast<std::size_t>(order[k])];
    data.swap(out);
  }
  const void* raw() const override { return data.data(); }
  void* raw_mutable() override { return data.data(); }
  std::size_t value_bytes() const override { return sizeof(T); }
};

}  // namespace wcmps
