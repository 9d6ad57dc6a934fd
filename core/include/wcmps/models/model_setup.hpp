#pragma once
// What a model gets at set-up, once the particles exist and before the first step: the scene's
// constants (with its typed numerics), c0, a read-only view of the particles, its own ghosts (a boundary), and
// typed handles to the fields it declared (models/field_use.hpp). A model takes its handles here
// and keeps them; in the step it looks nothing up by name. It may also add fields of its own
// (state that must move with the particles when they are sorted, and that a checkpoint keeps).
#include "wcmps/models/model_context.hpp"
#include "wcmps/particles/field_handle.hpp"
#include "wcmps/particles/particle_set.hpp"

#include <fmt/format.h>

#include <span>
#include <stdexcept>
#include <string>

namespace wcmps {

template <int D>
class ModelSetup {
 public:
  ModelSetup(const SceneContext<D>& scene, Real sound_speed, ParticleSet<D>& particles, std::string path,
             std::span<const Index> ghosts = {})
      : scene_(scene), sound_speed_(sound_speed), particles_(particles), path_(std::move(path)), ghosts_(ghosts) {}

  /// The scene's constants, with its kernel and viscous operator.
  const SceneContext<D>& scene() const { return scene_; }
  /// The numerical sound speed c0 [m/s] (given or derived).
  Real sound_speed() const { return sound_speed_; }
  /// The model's place in the scene, e.g. "hooks[0]" or "boundaries[1]" (for error messages).
  const std::string& path() const { return path_; }
  const ParticleSet<D>& particles() const { return particles_; }
  /// A boundary's own ghost particles (indices into the particle set now); empty for other kinds.
  std::span<const Index> ghosts() const { return ghosts_; }

  /// A field the model reads. The core allocated every declared field before set-up; a field that
  /// does not exist was not declared (std::logic_error, a bug of the model).
  template <class T>
  FieldHandle<const T> read(FieldName<T> name) const {
    return FieldHandle<const T>(require<T>(name));
  }
  /// A field the model writes (declared in its FieldUse::writes).
  template <class T>
  FieldHandle<T> write(FieldName<T> name) const {
    return require<T>(name);
  }
  /// A field the model reads if the scene has it (an invalid handle otherwise).
  template <class T>
  FieldHandle<const T> read_if_present(FieldName<T> name) const {
    return FieldHandle<const T>(particles_.find(name));
  }
  /// Adds a field of the model's own (zero-initialised), e.g. a boundary's ghost origins. Its name
  /// must be new: std::logic_error if any field has it.
  template <class T>
  FieldHandle<T> add_field(FieldName<T> name) {
    if (particles_.has_field(std::string(name.name)))
      throw std::logic_error(fmt::format("{}: the particle field '{}' exists already", path_, name.name));
    return particles_.add(name);
  }

 private:
  template <class T>
  FieldHandle<T> require(FieldName<T> name) const {
    const FieldHandle<T> h = particles_.find(name);
    if (!h)
      throw std::logic_error(
          fmt::format("{}: the particle field '{}' was not declared by the model (FieldUse) and "
                      "does not exist",
                      path_, name.name));
    return h;
  }

  const SceneContext<D>& scene_;
  Real sound_speed_;
  ParticleSet<D>& particles_;
  std::string path_;
  std::span<const Index> ghosts_;
};

extern template class ModelSetup<2>;
extern template class ModelSetup<3>;

}  // namespace wcmps
