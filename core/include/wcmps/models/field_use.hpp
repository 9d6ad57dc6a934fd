#pragma once
// What a model declares about the particle fields it uses. The set-up stage collects the
// declarations of every model, hook and output of a scene, allocates exactly the fields they
// name, turns on the core's own passes only for the fields somebody reads (strain rate, volume
// fraction), and refuses a scene where a field is read that nothing in it computes, naming the
// model that reads it. Names are those of particles/field_names.hpp, or a plugin's own.
#include <string>
#include <vector>

namespace wcmps {

struct FieldUse {
  std::vector<std::string> reads;   // fields the model needs as input
  std::vector<std::string> writes;  // fields the model computes
};

}  // namespace wcmps
