// The one loop over a light's samples at a shading point, for the integrator and the light
// queries alike: sample k of sample_count(), jittered by next_u(), counts when it reaches the
// point and lies above both its geometric and its shading normal (a light below the geometric
// surface cannot reach it, whatever the shading normal says).
#pragma once

#include <algorithm>

#include "renderer/lights/light.h"

namespace mapray {

// Whether a light sample counts at a point with these normals; cos_shading receives the cosine
// at the shading normal.
inline bool sample_reaches(const LightAnswer& answer, const glm::vec3& geometric_n,
                           const glm::vec3& shading_n, float& cos_shading) {
  if (!answer.reached) return false;
  cos_shading = glm::dot(shading_n, answer.sample.wi);
  return cos_shading > 0.0f && glm::dot(geometric_n, answer.sample.wi) > 0.0f;
}

// Calls visit(answer, cos_shading) for every sample that reaches the point, in sample order,
// until visit returns false. next_u() is drawn for every sample in order, and a chunk's draws
// come before its visits, so visit must not draw from the same stream. Samples are asked of
// the light a chunk (one span) at a time. Returns the samples visited.
template <typename NextU, typename Visit>
int visit_reaching_samples(const Light& light, const glm::vec3& p, const glm::vec3& geometric_n,
                           const glm::vec3& shading_n, NextU&& next_u, Visit&& visit) {
  auto reaches = [&](const LightAnswer& answer, float& cos_shading) {
    return sample_reaches(answer, geometric_n, shading_n, cos_shading);
  };
  const int count = light.sample_count();
  float cos_shading = 0.0f;
  if (count == 1) {
    const LightAnswer answer = light.sample_one(p, 0, next_u());
    if (!reaches(answer, cos_shading)) return 0;
    visit(answer, cos_shading);
    return 1;
  }
  constexpr int kChunk = 16;
  LightQuery queries[kChunk];
  LightAnswer answers[kChunk];
  int reaching = 0;
  // The first sample alone: a caller that stops at the first reaching one (a technique that
  // ignores the sample, in the light queries' timing) asks for no more than it uses.
  for (int k0 = 0; k0 < count; k0 += k0 == 0 ? 1 : kChunk) {
    const int n = k0 == 0 ? 1 : std::min(kChunk, count - k0);
    for (int i = 0; i < n; ++i) queries[i] = {p, k0 + i, next_u()};
    light.sample({queries, size_t(n)}, {answers, size_t(n)});
    for (int i = 0; i < n; ++i) {
      if (!reaches(answers[i], cos_shading)) continue;
      ++reaching;
      if (!visit(answers[i], cos_shading)) return reaching;
    }
  }
  return reaching;
}

}  // namespace mapray
