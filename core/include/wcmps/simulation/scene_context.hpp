#pragma once
// The constants a model sees (SceneContext) made from a validated scene, and the scene's name put
// in front of a model's own input errors: shared by the set-up (setup.cpp) and by the run's size
// estimate, which builds the boundary models before anything is generated (run_size.cpp).
#include "wcmps/base/errors.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/scene/scene.hpp"

#include <fmt/format.h>

#include <string>

namespace wcmps {

/// Spacing, r_e, n0 and lambda of the lattice (docs/paper_notes.md, "Lattice constants"), gravity,
/// domain, phases, kernel, viscous operator and the scene's folder. The periodic axes are left
/// unset: they come from the boundary models, which are built with this context.
template <int D>
SceneContext<D> make_scene_context(const Scene& scene);

extern template SceneContext<2> make_scene_context<2>(const Scene&);
extern template SceneContext<3> make_scene_context<3>(const Scene&);

/// Runs a model's constructor or set-up; an InputError from it (cross-key rules its table cannot
/// state) gets the scene file's name in front, like the table's own errors.
template <class F>
auto with_scene_source(const std::string& src, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(src, 0) == 0) throw;
    throw InputError(fmt::format("{}: {}", src, what));
  }
}

}  // namespace wcmps
