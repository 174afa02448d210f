// One light's technique against exact shadow rays over the same shading points (measured by
// light_query_stats() in light_queries.h).
#pragma once

#include <cstdint>
#include <string>

namespace mapray {

struct LightQueryStats {
  std::string light;
  uint64_t queries = 0;
  double technique_s = 0.0, ray_s = 0.0;  // all queries, best of the repeats
  double traced_fraction = 0.0;           // queries for which the technique traced an exact ray
  double mismatch_fraction = 0.0, false_shadow_fraction = 0.0, false_lit_fraction = 0.0;
  double visibility_rmse = 0.0;
};

}  // namespace mapray
