// The integrator's direct lighting over a wave: per light, every diffuse hit's light samples
// are drawn and asked of the light as one span, and the samples that reach their points are
// handed to the light's shadow technique as one span (integrator.h). A hit a light map covers
// reads the lights the map holds from it instead of sampling them.

#include "renderer/integrator/integrator.h"
#include "renderer/lights/reaching_samples.h"
#include "renderer/integrator/path_wave.h"
#include "textures/bump.h"

namespace mapray {

void Integrator::light_diffuse_paths(PathWave& wave, int depth, RayCounts& counts,
                                     RayLog* log) const {
  wave.lit.clear();
  for (const uint32_t i : wave.active)
    if (wave.found[i] && wave.shading[i].scattering == Scattering::kDiffuse) wave.lit.push_back(i);
  if (wave.lit.empty()) return;
  const size_t n = wave.lit.size();
  wave.points.resize(n);
  wave.direct.assign(n, glm::vec3(0.0f));
  for (size_t j = 0; j < n; ++j) set_shading_point(wave.hits[wave.lit[j]], wave.points[j]);
  const bool lightmapped = find_lightmaps(wave);
  if (lightmapped && depth == 0) clear_lightmapped_sums(wave);
  ShadowQueryStats stats;
  stats.log = log;
  for (size_t l = 0; l < scene_.lights.size(); ++l) {
    if (!lightmapped) {
      light_batch(wave, l, {}, depth, stats);
      continue;
    }
    wave.sampling.clear();
    for (uint32_t j = 0; j < n; ++j)
      if (!wave.lightmap[j] || !wave.lightmap[j]->holds_light[l]) wave.sampling.push_back(j);
    if (!wave.sampling.empty()) light_batch(wave, l, wave.sampling, depth, stats);
  }
  if (lightmapped) add_lightmaps(wave);
  counts.shadow += stats.rays;
  for (size_t j = 0; j < n; ++j) {
    PathWave::Path& path = wave.paths[wave.lit[j]];
    // Many samples near the float maximum could sum to infinity; a throughput of zero in one
    // channel would then make NaN of it.
    path.radiance =
        path.radiance + path.throughput * glm::min(wave.direct[j], glm::vec3(kMaxRadiance));
    path.tracing = false;
  }
  wave.laps.end(Stage::kLight);
}

bool Integrator::find_lightmaps(PathWave& wave) const {
  if (scene_.lightmaps.empty()) return false;
  const size_t n = wave.lit.size();
  wave.lightmap.assign(n, nullptr);
  bool any = false;
  for (size_t j = 0; j < n; ++j) {
    const SurfaceHit& hit = wave.hits[wave.lit[j]];
    const GeometryLightMap& map = scene_.lightmaps[hit.geometry_id];
    if (!map.map || !map.map->covers(wave.traced[wave.lit[j]].record.prim_id, hit.geometric_normal))
      continue;
    wave.lightmap[j] = &map;
    any = true;
  }
  return any;
}

void Integrator::clear_lightmapped_sums(PathWave& wave) const {
  const size_t lights = scene_.lights.size();
  for (size_t j = 0; j < wave.lit.size(); ++j) {
    const GeometryLightMap* map = wave.lightmap[j];
    if (!map) continue;
    float* sums = wave.light_sums.data() + wave.lit[j] * 2 * lights;
    for (size_t l = 0; l < lights; ++l) {
      if (map->holds_light[l]) sums[l] = sums[lights + l] = 0.0f;
    }
  }
}

void Integrator::add_lightmaps(PathWave& wave) const {
  for (size_t j = 0; j < wave.lit.size(); ++j) {
    const GeometryLightMap* map = wave.lightmap[j];
    if (!map) continue;
    const uint32_t i = wave.lit[j];
    const glm::vec3 irradiance =
        map->map->lookup(wave.traced[i].record.prim_id, wave.hits[i].position, map->filter);
    wave.direct[j] += wave.shading[i].brdf * irradiance;
  }
}

void Integrator::light_batch(PathWave& wave, size_t l, std::span<const uint32_t> subset, int depth,
                             ShadowQueryStats& stats) const {
  const Light& light = *scene_.lights[l];
  const ShadowTechnique& shadow = light.shadow();
  const bool all = subset.empty();
  const size_t n = all ? wave.lit.size() : subset.size();
  // The lit path (index into lit) of the batch's s-th point.
  const auto lit_index = [&](size_t s) { return all ? s : size_t(subset[s]); };
  const size_t count = static_cast<size_t>(light.sample_count());
  // Every path draws its samples in sample order from its own stream.
  wave.light_queries.resize(n * count);
  wave.answers.resize(n * count);
  for (size_t s = 0; s < n; ++s) {
    const size_t j = lit_index(s);
    PathWave::Path& path = wave.paths[wave.lit[j]];
    const glm::vec3& p = wave.points[j].position;
    for (size_t k = 0; k < count; ++k) {
      LightQuery& query = wave.light_queries[s * count + k];  // in place: no copy to stall on
      query.p = p;
      query.index = static_cast<int>(k);
      query.u = path.rng.next_2d();
    }
  }
  if (light.uses_footprint()) {
    wave.light_footprints.resize(n * count);
    for (size_t s = 0; s < n; ++s) {
      const size_t i = wave.lit[lit_index(s)];
      const LightFootprint footprint{wave.hits[i].dp, footprint_offset(wave, i, depth, true)};
      std::fill_n(wave.light_footprints.begin() + s * count, count, footprint);
    }
    light.sample_with_footprints(wave.light_queries, wave.light_footprints, wave.answers);
  } else {
    light.sample(wave.light_queries, wave.answers);
  }

  // The visibility requests: every reaching sample, or a point's first one for a technique
  // that ignores the sample (its answer then stands for all of the point's samples).
  wave.cos_shading.resize(n * count);
  wave.request.resize(n * count);
  wave.request_owner.resize(n * count);
  wave.request_samples.resize(n * count);
  size_t requests = 0;
  for (size_t s = 0; s < n; ++s) {
    const size_t j = lit_index(s);
    const ShadingPoint& point = wave.points[j];
    int32_t shared = -1;
    for (size_t k = 0; k < count; ++k) {
      const size_t q = s * count + k;
      wave.request[q] = -1;
      if (!sample_reaches(wave.answers[q], point.geometric_normal, point.shading_normal,
                          wave.cos_shading[q]))
        continue;
      if (shared >= 0) {
        wave.request[q] = shared;
        continue;
      }
      wave.request[q] = static_cast<int32_t>(requests);
      wave.request_owner[requests] = static_cast<uint32_t>(j);
      wave.request_samples[requests] = wave.answers[q].sample;
      ++requests;
      if (!shadow.uses_light_sample()) shared = wave.request[q];
    }
  }
  wave.visible.resize(requests);
  if (requests > 0) {
    // At most one request per point, and every point asked (a point light seen from every
    // point): the requests are the points themselves; otherwise a copy of each one's point.
    const bool one_per_point = count == 1 || !shadow.uses_light_sample();
    std::span<const ShadingPoint> points(wave.points);
    if (!(one_per_point && requests == n && all)) {
      wave.request_points.resize(requests);
      for (size_t r = 0; r < requests; ++r)
        wave.request_points[r] = wave.points[wave.request_owner[r]];
      points = wave.request_points;
    }
    wave.laps.end(Stage::kLight);
    shadow.visibility(points, {wave.request_samples.data(), requests}, wave.visible, stats);
    wave.laps.end(Stage::kShadow);
  }

  const size_t lights = scene_.lights.size();
  for (size_t s = 0; s < n; ++s) {
    const size_t j = lit_index(s);
    const Shading& shading = wave.shading[wave.lit[j]];
    const glm::vec3 brdf = shading.brdf;
    float visible = 0.0f;
    int reachable = 0;
    for (size_t k = 0; k < count; ++k) {
      const size_t q = s * count + k;
      if (wave.request[q] < 0) continue;
      const float v = wave.visible[static_cast<size_t>(wave.request[q])];
      ++reachable;
      visible += v;
      if (!(v > 0.0f)) continue;
      float cosine = wave.cos_shading[q];
      if (shading.bump_shadowing) {
        cosine *= bump_shadowing(shading.smooth_normal, wave.points[j].shading_normal,
                                 wave.answers[q].sample.wi);
      }
      wave.direct[j] += brdf * wave.answers[q].weight * (cosine * v);
    }
    if (depth == 0 && !colour_only_) {
      float* sums = wave.light_sums.data() + wave.lit[j] * 2 * lights;
      sums[l] = visible;
      sums[lights + l] = static_cast<float>(reachable);
    }
  }
}

}  // namespace mapray
