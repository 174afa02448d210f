// Each light's visibility queries alone, outside the frame: the technique against exact shadow
// rays over the same shading points (the frame's primary hits on diffuse surfaces, one camera
// ray through each pixel centre, in the renderer's tile order). bench times them; compare
// reports them per light; the homework report splits them by object.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/light_query_stats.h"
#include "renderer/scene/build.h"
#include "shadows/shadow_technique.h"

namespace mapray {

struct VisibilityQuery {
  ShadingPoint point;
  LightSample sample;
};

// Per light (in scene.lights order): the queries where that light reaches the point.
std::vector<std::vector<VisibilityQuery>> primary_hit_queries(const BuiltScene& scene);

// Answers every query with `technique` (parallel, best time of `repeats`).
struct QueryAnswers {
  std::vector<float> visibility;
  double seconds = 0.0;
  uint64_t rays = 0;  // exact rays the technique traced (a hybrid's fallback), per repeat
};
QueryAnswers answer_queries(const ShadowTechnique& technique,
                            const std::vector<VisibilityQuery>& queries, int threads, int repeats);

// Every light's technique against exact rays over its queries.
std::vector<LightQueryStats> light_query_stats(const BuiltScene& scene, int threads, int repeats);

}  // namespace mapray
