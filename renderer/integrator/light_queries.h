// Each light's visibility queries alone, outside the frame: the technique against exact shadow
// rays over the same shading points (the frame's primary hits on diffuse surfaces, one camera
// ray through each pixel centre, in the renderer's tile order). bench times them; compare
// reports them per light; the homework report splits them by object.
//
// A light with one sample (point, spot, directional) is queried at its precomputed sample; a
// light with several (a rect light's strata) is sampled at every stratum's centre as the
// query runs, and the point's visibility is the mean over the samples that reach it: for exact
// rays that is the visible fraction of the light, the truth a soft-shadow technique is after.
// A point counts as shadowed when its visibility is below 0.5 (compare's rule).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/integrator/built_scene.h"
#include "renderer/scene/light_query_stats.h"
#include "shadows/shadow_technique.h"

namespace mapray {

struct VisibilityQuery {
  ShadingPoint point;
  LightSample sample;  // the light's first sample (all of it for single-sample lights)
};

// Per light (in scene.lights order): the queries where that light reaches the point.
std::vector<std::vector<VisibilityQuery>> primary_hit_queries(const BuiltScene& scene);

// Answers every query of `light` with `technique` (parallel, best time of `repeats`).
struct QueryAnswers {
  std::vector<float> visibility;
  double seconds = 0.0;
  uint64_t samples = 0;  // technique queries made: one per query and light sample
  uint64_t rays = 0;     // exact rays the technique traced (a hybrid's fallback), per repeat
};
QueryAnswers answer_queries(const ShadowTechnique& technique, const Light& light,
                            const std::vector<VisibilityQuery>& queries, int threads, int repeats);

// The light's exact shadow rays, for the same queries.
QueryAnswers exact_answers(const BuiltScene& scene, const Light& light,
                           const std::vector<VisibilityQuery>& queries, int threads, int repeats);

inline bool shadowed(float visibility) {
  return visibility < 0.5f;
}

// Every light's technique against exact rays over its queries.
std::vector<LightQueryStats> light_query_stats(const BuiltScene& scene, int threads, int repeats);

}  // namespace mapray
