// The particle set: registration of the core fields, resize and permutation of all fields.
#include "wcmps/particles/particle_set.hpp"

namespace wcmps {

template <int D>
ParticleSet<D>::ParticleSet() {
  id_ = register_field<Index>("id");
  phase_ = register_field<std::int32_t>("phase");
  kind_ = register_field<std::uint8_t>("kind");
  position_ = register_field<Vec<D>>("position");
  velocity_ = register_field<Vec<D>>("velocity");
  pressure_ = register_field<Real>("pressure");
  number_density_ = register_field<Real>("number_density");
  density_ = register_field<Real>("density");
}

template <int D>
void ParticleSet<D>::resize(std::size_t n) {
  for (auto& f : fields_) f->resize(n);
}

template <int D>
void ParticleSet<D>::permute(std::span<const Index> order) {
  if (order.size() != size()) throw std::invalid_argument("ParticleSet::permute: order has the wrong length");
  for (auto& f : fields_) f->permute(order);
}

template <int D>
bool ParticleSet<D>::has_field(const std::string& name) const {
  for (const auto& f : fields_)
    if (f->name() == name) return true;
  return false;
}

template class ParticleSet<2>;
template class ParticleSet<3>;

}  // namespace wcmps
