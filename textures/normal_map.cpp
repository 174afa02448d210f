// Tangent-space normal maps; see normal_map.h.
#include "textures/normal_map.h"

#include <algorithm>
#include <cmath>

namespace mapray {

glm::vec3 mapped_normal(const NormalMap& map, const SurfaceHit& hit, const TextureQuery& query) {
  const float outward = hit.front_face ? 1.0f : -1.0f;
  const glm::vec3 n = outward * hit.shading_normal;
  glm::vec3 t = glm::vec3(hit.tangent);
  t -= glm::dot(t, n) * n;
  const float t_length = glm::length(t);
  if (!(t_length > 0.0f) || !std::isfinite(t_length)) return hit.shading_normal;
  t /= t_length;
  const glm::vec3 b = (hit.tangent.w < 0.0f ? -1.0f : 1.0f) * glm::cross(n, t);
  glm::vec3 stored = 2.0f * map.texture->eval(query) - 1.0f;
  stored.x *= map.scale;
  stored.y *= map.scale;
  // A stored normal below the surface (blue under one half) is laid on it: the mapped normal
  // stays on the surface's side.
  stored.z = std::max(stored.z, 0.0f);
  const glm::vec3 mapped = stored.x * t + stored.y * b + stored.z * n;
  const float length = glm::length(mapped);
  if (!(length > 0.0f) || !std::isfinite(length)) return hit.shading_normal;
  return outward * (mapped / length);
}

}  // namespace mapray
