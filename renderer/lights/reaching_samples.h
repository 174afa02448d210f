// The one loop over a light's samples at a shading point, for the integrator and the light
// queries alike: sample k of sample_count(), jittered by next_u(), counts when it reaches the
// point and lies above both its geometric and its shading normal (a light below the geometric
// surface cannot reach it, whatever the shading normal says).
#pragma once

#include "renderer/lights/light.h"

namespace mapray {

// Calls visit(answer, cos_shading) for every sample that reaches the point, until visit
// returns false; next_u() is drawn for every sample tried. Returns the samples visited.
template <typename NextU, typename Visit>
int visit_reaching_samples(const Light& light, const glm::vec3& p, const glm::vec3& geometric_n,
                           const glm::vec3& shading_n, NextU&& next_u, Visit&& visit) {
  int reaching = 0;
  for (int k = 0; k < light.sample_count(); ++k) {
    const glm::vec2 u = next_u();
    const LightAnswer answer = light.sample_one(p, k, u);
    if (!answer.reached) continue;
    const float cos_shading = glm::dot(shading_n, answer.sample.wi);
    if (cos_shading <= 0.0f || glm::dot(geometric_n, answer.sample.wi) <= 0.0f) continue;
    ++reaching;
    if (!visit(answer, cos_shading)) break;
  }
  return reaching;
}

}  // namespace mapray
