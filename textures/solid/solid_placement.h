// What every solid texture shares (procedural_solid.h, baked_solid.h, vdb_texture.h): where
// its lookups read their point (the hit's object-space point, so the texture moves with its
// object, or its world point), the texture's own transform into its space, and the colour
// ramp that turns its value into an albedo.
#pragma once

#include <algorithm>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"
#include "textures/texture.h"

namespace mapray {

enum class SolidSpace { kObject, kWorld };

inline const NamedValues<SolidSpace>& solid_space_names() {  // the default (object) first
  static const NamedValues<SolidSpace> names = {{"object", SolidSpace::kObject},
                                                {"world", SolidSpace::kWorld}};
  return names;
}

struct SolidPlacement {
  SolidSpace space = SolidSpace::kObject;
  glm::mat4 texture_from_space{1.0f};  // the inverse of the texture's own transform

  // The query's point in texture space.
  glm::vec3 point(const TextureQuery& query) const {
    const glm::vec3& p = space == SolidSpace::kObject ? query.p_object : query.p;
    return glm::vec3(texture_from_space * glm::vec4(p, 1.0f));
  }
  // The query's footprint width in texture space: the longer of its two vectors, mapped.
  float footprint_width(const TextureQuery& query) const {
    const bool object = space == SolidSpace::kObject;
    const glm::mat3 linear(texture_from_space);
    const glm::vec3 dx = linear * (object ? query.dp_object_dx : query.dp_dx);
    const glm::vec3 dy = linear * (object ? query.dp_object_dy : query.dp_dy);
    return std::max(glm::length(dx), glm::length(dy));
  }
};

// The colour of `value` on a ramp of colours evenly spaced over [0, 1], linear between them
// (values outside [0, 1] take the ends); grey `value`, clamped to [0, 1], for an empty ramp.
inline glm::vec3 ramp_color(const std::vector<glm::vec3>& ramp, float value) {
  const float v = std::clamp(value, 0.0f, 1.0f);
  if (ramp.empty()) return glm::vec3(v);
  if (ramp.size() == 1) return ramp.front();
  const float at = v * float(ramp.size() - 1);
  const size_t i = std::min(size_t(at), ramp.size() - 2);
  return glm::mix(ramp[i], ramp[i + 1], at - float(i));
}

}  // namespace mapray
