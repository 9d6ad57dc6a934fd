// The model registry (see registry.hpp).
#include "wcmps/plugin/registry.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/plugin/fingerprint.hpp"

#include <fmt/format.h>

#include <limits>

namespace wcmps {

const char* host_build_fingerprint() { return WCMPS_BUILD_FINGERPRINT; }

Real RheologyModel::viscosity_bound() const noexcept { return std::numeric_limits<Real>::infinity(); }

const char* kind_name(ModelKind kind) {
  switch (kind) {
    case ModelKind::rheology: return "rheology";
    case ModelKind::effective_pressure: return "effective_pressure";
    case ModelKind::boundary: return "boundary";
  }
  return "?";
}

bool Registry::add(ModelEntry entry) {
  entry.plugin = current_plugin_;
  auto key = std::make_pair(entry.kind, entry.name);
  if (entries_.count(key)) {
    shadowed_.push_back(fmt::format("{}/{} ({})", kind_name(entry.kind), entry.name, current_plugin_.path));
    return false;
  }
  entries_.emplace(std::move(key), std::move(entry));
  return true;
}

const ModelEntry* Registry::try_find(ModelKind kind, const std::string& name) const {
  auto it = entries_.find({kind, name});
  return it == entries_.end() ? nullptr : &it->second;
}

const ModelEntry& Registry::find(ModelKind kind, const std::string& name, const std::string& where) const {
  if (const ModelEntry* e = try_find(kind, name)) return *e;
  const auto known = names(kind);
  const std::string guess = closest_match(name, known);
  throw InputError(fmt::format("{}unknown {} model '{}'{}; known {} models: {}", where.empty() ? "" : where + ": ",
                               kind_name(kind), name, guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                               kind_name(kind), known.empty() ? "(none loaded)" : join(known)));
}

std::vector<std::string> Registry::names(ModelKind kind) const {
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (key.first == kind) out.push_back(key.second);
  return out;  // std::map keeps them sorted
}

std::vector<const ModelEntry*> Registry::all() const {
  std::vector<const ModelEntry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

}  // namespace wcmps
