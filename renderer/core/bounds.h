// Axis-aligned boxes: their corners and their bounds after a transform (fitting a light's
// orthographic map or frustum around the scene).
#pragma once

#include <glm/glm.hpp>

#include "renderer/core/ray.h"

namespace mapray {

// Corner k (0..7) of the box [lower, upper]: bit 0 picks upper x, bit 1 upper y, bit 2 upper z.
inline glm::vec3 box_corner(const glm::vec3& lower, const glm::vec3& upper, int k) {
  return {(k & 1) ? upper.x : lower.x, (k & 2) ? upper.y : lower.y, (k & 4) ? upper.z : lower.z};
}

struct Bounds {
  glm::vec3 lower{kInfinity}, upper{-kInfinity};
};

// The bounds of the box [lower, upper] after the affine transform m.
inline Bounds transformed_bounds(const glm::mat4& m, const glm::vec3& lower,
                                 const glm::vec3& upper) {
  Bounds out;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 p = glm::vec3(m * glm::vec4(box_corner(lower, upper, k), 1.0f));
    out.lower = glm::min(out.lower, p);
    out.upper = glm::max(out.upper, p);
  }
  return out;
}

}  // namespace mapray
