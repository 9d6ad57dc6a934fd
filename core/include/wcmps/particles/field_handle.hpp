#pragma once
// Typed names and handles of particle fields. A FieldName<T> names a field together with its
// element type (field_names.hpp lists the core's); a FieldHandle<T> is obtained once, at set-up,
// and reaches the field's data without a look-up by name. A handle stays valid for the particle
// set's life: permute() and resize() move a field's data, never the field. FieldHandle<const T>
// reads only; FieldHandle<T> also writes, and a model gets one only for a field it declared it
// writes (models/field_use.hpp).
#include "wcmps/particles/field.hpp"

#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace wcmps {

/// The name of a particle field and the type of its elements.
template <class T>
struct FieldName {
  std::string_view name;
  constexpr explicit FieldName(std::string_view n) : name(n) {}
};

/// A typed reference to one registered field (see the header comment); default: no field.
template <class T>
class FieldHandle {
 public:
  using Value = std::remove_const_t<T>;

  FieldHandle() = default;
  explicit FieldHandle(Field<Value>* field) noexcept : field_(field) {}
  /// A read-only handle from a writable one.
  template <class U = T, class = std::enable_if_t<!std::is_const_v<U>>>
  operator FieldHandle<const Value>() const noexcept {
    return FieldHandle<const Value>(field_);
  }

  /// Whether the handle refers to a field.
  bool valid() const noexcept { return field_ != nullptr; }
  explicit operator bool() const noexcept { return valid(); }
  /// The field's data, one entry per particle (empty for an invalid handle).
  std::span<T> span() const noexcept { return field_ ? std::span<T>(field_->data) : std::span<T>(); }
  /// Entry i (the handle must be valid and i < size).
  T& operator[](std::size_t i) const noexcept { return field_->data[i]; }
  /// The field's name ("" for an invalid handle).
  std::string_view name() const noexcept { return field_ ? std::string_view(field_->name()) : std::string_view(); }

 private:
  Field<Value>* field_ = nullptr;
};

}  // namespace wcmps
