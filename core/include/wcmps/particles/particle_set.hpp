#pragma once
// The particle set: structure of arrays with a named field registry ("there is no class of a
// single particle"). The core fields always exist; models ask for further fields by name
// (viscosity, effective_pressure, ...). Sorting particles permutes every registered field.
#include "wcmps/base/real.hpp"
#include "wcmps/particles/field.hpp"
#include "wcmps/particles/field_handle.hpp"

#include <fmt/format.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace wcmps {

/// What a particle is: a moving particle of a phase, or a fixed/prescribed ghost (wall) particle.
enum class ParticleKind : std::uint8_t { phase = 0, wall = 1 };

template <int D>
class ParticleSet {
 public:
  ParticleSet();
  ParticleSet(const ParticleSet&) = delete;
  ParticleSet& operator=(const ParticleSet&) = delete;

  std::size_t size() const { return id_->data.size(); }
  /// Resizes every field (new particles are zero-initialised).
  void resize(std::size_t n);
  /// Reorders every field: new[k] = old[order[k]].
  void permute(std::span<const Index> order);

  /// Adds a field (or returns the existing one of the same type); throws if the name is taken by another type.
  template <class T>
  std::vector<T>& add_field(const std::string& name);
  /// The field of that name; throws std::out_of_range naming it if absent or of another type.
  template <class T>
  std::vector<T>& field(const std::string& name);
  template <class T>
  const std::vector<T>& field(const std::string& name) const;
  bool has_field(const std::string& name) const;
  const std::vector<std::unique_ptr<FieldBase>>& fields() const { return fields_; }

  /// Typed handles (field_handle.hpp), for code that reaches a field every step: add() adds the
  /// field (or returns the existing one of the same type); handle() finds it and throws
  /// std::out_of_range naming it if absent; find() returns an invalid handle instead.
  template <class T>
  FieldHandle<T> add(FieldName<T> name) {
    return FieldHandle<T>(register_field<T>(std::string(name.name)));
  }
  template <class T>
  FieldHandle<T> handle(FieldName<T> name);
  template <class T>
  FieldHandle<const T> handle(FieldName<T> name) const;
  template <class T>
  FieldHandle<T> find(FieldName<T> name) noexcept;
  template <class T>
  FieldHandle<const T> find(FieldName<T> name) const noexcept;

  // Core fields (Eq. numbers refer to the paper).
  std::vector<Vec<D>>& position() { return position_->data; }
  std::vector<Vec<D>>& velocity() { return velocity_->data; }
  std::vector<Real>& pressure() { return pressure_->data; }
  std::vector<Real>& number_density() { return number_density_->data; }
  std::vector<Real>& density() { return density_->data; }
  std::vector<Index>& id() { return id_->data; }
  std::vector<std::int32_t>& phase() { return phase_->data; }  // phase index, or boundary index for walls
  std::vector<std::uint8_t>& kind() { return kind_->data; }    // ParticleKind
  const std::vector<Vec<D>>& position() const { return position_->data; }
  const std::vector<Vec<D>>& velocity() const { return velocity_->data; }
  const std::vector<Real>& pressure() const { return pressure_->data; }
  const std::vector<Real>& number_density() const { return number_density_->data; }
  const std::vector<Real>& density() const { return density_->data; }
  const std::vector<Index>& id() const { return id_->data; }
  const std::vector<std::int32_t>& phase() const { return phase_->data; }
  const std::vector<std::uint8_t>& kind() const { return kind_->data; }

  bool is_wall(std::size_t i) const { return kind_->data[i] == static_cast<std::uint8_t>(ParticleKind::wall); }

 private:
  template <class T>
  Field<T>* register_field(const std::string& name);
  std::vector<std::unique_ptr<FieldBase>> fields_;
  Field<Vec<D>>* position_;
  Field<Vec<D>>* velocity_;
  Field<Real>* pressure_;
  Field<Real>* number_density_;
  Field<Real>* density_;
  Field<Index>* id_;
  Field<std::int32_t>* phase_;
  Field<std::uint8_t>* kind_;
};

template <int D>
template <class T>
Field<T>* ParticleSet<D>::register_field(const std::string& name) {
  for (auto& f : fields_) {
    if (f->name() != name) continue;
    if (auto* typed = dynamic_cast<Field<T>*>(f.get())) return typed;
    throw std::logic_error(fmt::format("particle field '{}' exists with another type", name));
  }
  auto f = std::make_unique<Field<T>>(name);
  f->resize(fields_.empty() ? 0 : fields_.front()->size());
  Field<T>* out = f.get();
  fields_.push_back(std::move(f));
  return out;
}

template <int D>
template <class T>
std::vector<T>& ParticleSet<D>::add_field(const std::string& name) {
  return register_field<T>(name)->data;
}

template <int D>
template <class T>
std::vector<T>& ParticleSet<D>::field(const std::string& name) {
  for (auto& f : fields_)
    if (f->name() == name)
      if (auto* typed = dynamic_cast<Field<T>*>(f.get())) return typed->data;
  throw std::out_of_range(fmt::format("no particle field '{}' of the requested type", name));
}

template <int D>
template <class T>
const std::vector<T>& ParticleSet<D>::field(const std::string& name) const {
  return const_cast<ParticleSet*>(this)->field<T>(name);
}

template <int D>
template <class T>
FieldHandle<T> ParticleSet<D>::find(FieldName<T> name) noexcept {
  for (auto& f : fields_)
    if (f->name() == name.name)
      if (auto* typed = dynamic_cast<Field<T>*>(f.get())) return FieldHandle<T>(typed);
  return {};
}

template <int D>
template <class T>
FieldHandle<const T> ParticleSet<D>::find(FieldName<T> name) const noexcept {
  return const_cast<ParticleSet*>(this)->find<T>(name);
}

template <int D>
template <class T>
FieldHandle<T> ParticleSet<D>::handle(FieldName<T> name) {
  const FieldHandle<T> h = find<T>(name);
  if (!h) throw std::out_of_range(fmt::format("no particle field '{}' of the requested type", name.name));
  return h;
}

template <int D>
template <class T>
FieldHandle<const T> ParticleSet<D>::handle(FieldName<T> name) const {
  return const_cast<ParticleSet*>(this)->handle<T>(name);
}

extern template class ParticleSet<2>;
extern template class ParticleSet<3>;

}  // namespace wcmps
