// One light's technique against exact shadow rays over the same shading points (measured by
// light_query_stats() in light_queries.h).
#pragma once

#include <cstdint>
#include <string>

namespace mapray {

struct LightQueryStats {
  std::string light;
  uint64_t queries = 0;  // shading points: each one's visibility over all its light samples
  double technique_s = 0.0, ray_s = 0.0;  // all queries, best of the repeats
  double traced_fraction = 0.0;  // of the light samples, those the technique traced a ray for
  // Of the shading points (a point's visibility is its mean over the light's samples):
  double mismatch_fraction = 0.0, false_shadow_fraction = 0.0, false_lit_fraction = 0.0;
  double visibility_rmse = 0.0;

  double technique_ns_per_query() const { return per_query_ns(technique_s); }
  double ray_ns_per_query() const { return per_query_ns(ray_s); }

 private:
  double per_query_ns(double seconds) const {
    return queries > 0 ? seconds / static_cast<double>(queries) * 1e9 : 0.0;
  }
};

}  // namespace mapray
