#include "shadows/shadow_factory.h"

#include <stdexcept>
#include <type_traits>

#include "shadows/hybrid_shadow.h"
#include "shadows/no_shadow.h"
#include "shadows/planar_shadow.h"
#include "shadows/projective_shadow.h"
#include "shadows/ray_shadow.h"
#include "shadows/shadow_map.h"
#include "shadows/shadow_volume.h"

namespace mapray {

namespace {

template <typename Technique>
std::unique_ptr<ShadowTechnique> make(const ShadowSettings& settings) {
  if constexpr (std::is_constructible_v<Technique, const ShadowSettings&>) {
    return std::make_unique<Technique>(settings);
  } else {
    return std::make_unique<Technique>();
  }
}

// Exact rays store nothing; the geometry of volumes and planar shadows is of the order of the
// meshes', which are estimated with them.
uint64_t stores_nothing(const ShadowSettings&, bool) {
  return 0;
}

}  // namespace

// One line per technique, in the order the scene's names are listed in messages.
const std::vector<ShadowTechniqueType>& shadow_technique_types() {
  static const std::vector<ShadowTechniqueType> types = {
      {"ray", &make<RayShadow>, &stores_nothing},
      {"map", &make<ShadowMap>, &ShadowMap::estimated_bytes},
      {"hybrid", &make<HybridShadow>, &HybridShadow::estimated_bytes},
      {"volume", &make<ShadowVolume>, &stores_nothing},
      {"planar", &make<PlanarShadow>, &stores_nothing, &PlanarShadow::missing_keys},
      {"projective", &make<ProjectiveShadow>, &ProjectiveShadow::estimated_bytes,
       &ProjectiveShadow::missing_keys},
      {"none", &make<NoShadow>, &stores_nothing},
  };
  return types;
}

const NamedValues<ShadowMethod>& shadow_method_names() {
  static const NamedValues<ShadowMethod> names = [] {
    NamedValues<ShadowMethod> out;
    for (const ShadowTechniqueType& type : shadow_technique_types())
      out.emplace_back(type.name, &type);
    return out;
  }();
  return names;
}

ShadowMethod shadow_method(std::string_view name) {
  for (const ShadowTechniqueType& type : shadow_technique_types())
    if (type.name == name) return &type;
  throw std::logic_error("no shadow technique is named " + std::string(name));
}

ShadowMethod reference_shadow_method() {
  static const ShadowMethod ray = shadow_method("ray");
  return ray;
}

namespace {

const ShadowTechniqueType& type_of(ShadowMethod method) {
  if (!method) throw std::logic_error("a shadow setting without a technique");
  return *method;
}

}  // namespace

std::unique_ptr<ShadowTechnique> make_shadow_technique(const ShadowSettings& settings) {
  return type_of(settings.method).make(settings);
}

uint64_t estimated_shadow_bytes(const ShadowSettings& settings, bool omnidirectional) {
  return type_of(settings.method).estimated_bytes(settings, omnidirectional);
}

std::string missing_shadow_keys(const ShadowSettings& settings) {
  const ShadowTechniqueType& type = type_of(settings.method);
  return type.missing_keys ? type.missing_keys(settings) : std::string();
}

}  // namespace mapray
