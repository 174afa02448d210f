#include "shadows/shadow_factory.h"

#include "shadows/ray_shadow.h"

namespace mapray {

const std::vector<std::string>& shadow_method_names() {
  static const std::vector<std::string> names = {"ray"};
  return names;
}

std::unique_ptr<ShadowTechnique> make_shadow_technique(const std::string& method) {
  if (method == "ray") return std::make_unique<RayShadow>();
  return nullptr;
}

}  // namespace mapray
