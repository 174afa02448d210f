#include "renderer/scene/lightmap_bake.h"

#include <atomic>
#include <chrono>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/core/sampling.h"
#include "renderer/lights/reaching_samples.h"
#include "shadows/shadow_technique.h"

namespace mapray {

namespace {

// The seed of every luxel's streams (a bake does not depend on the scene's render seed, so that
// a frame sequence that changes it keeps its maps).
constexpr uint64_t kLuxelSeed = 0x6c75786c;

// A light's own stream in every luxel, by its name (FNV-1a): what one light draws never shifts
// another's draws, so a light whose sample count changes leaves the others' contributions as
// they were.
uint64_t light_stream(const std::string& name) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  return h | 1u;  // never stream 0, the points'
}

struct LuxelRow {
  uint32_t chart;
  int y;
};

class LuxelBaker {
 public:
  LuxelBaker(const LightMap& map, std::span<const Light* const> lights,
             const LightMapBakeSettings& settings)
      : map_(map), lights_(lights), settings_(settings) {}

  // Luxel (x, y) of `chart`'s points: one jittered in each of its samples^2 strata, clamped
  // onto the chart.
  void points(const LightMapChart& chart, int x, int y, std::vector<glm::vec3>& out) const {
    const int n = settings_.samples;
    Rng rng(map_.index(chart, x, y), 0, kLuxelSeed);
    out.resize(size_t(n) * size_t(n));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const glm::vec2 jitter = rng.next_2d();
        const glm::vec2 cell = (glm::vec2(x, y) + (glm::vec2(i, j) + jitter) / float(n));
        out[size_t(j) * n + i] = map_.atlas().surface_point(chart, cell * chart.luxel_size);
      }
    }
  }

  // The mean irradiance over the luxel's points.
  glm::vec3 irradiance(const LightMapChart& chart, size_t luxel, std::span<const glm::vec3> at,
                       ShadowQueryStats& stats) const {
    const glm::vec3 n = chart.normal;
    std::vector<Rng> streams(lights_.size());
    for (size_t l = 0; l < lights_.size(); ++l)
      streams[l] = Rng(luxel, light_stream(lights_[l]->name()), kLuxelSeed);
    glm::vec3 sum(0.0f);
    for (const glm::vec3& q : at) {
      ShadingPoint point;
      point.position = q;
      point.geometric_normal = point.shading_normal = n;
      point.geometry_id = settings_.geometry_id;
      point.spawn_offset = spawn_offset(q, 0.0f);
      point.view_origin = settings_.view_origin;
      for (size_t l = 0; l < lights_.size(); ++l) {
        const Light* light = lights_[l];
        Rng& rng = streams[l];
        const ShadowTechnique& shadow = light->shadow();
        visit_reaching_samples(
            *light, q, n, n, [&] { return rng.next_2d(); },
            [&](const LightAnswer& answer, float cosine) {
              const float v = shadow.visibility(point, answer.sample, stats);
              if (v > 0.0f) sum += answer.weight * (cosine * v);
              return true;
            });
      }
    }
    return sum / float(at.size());
  }

 private:
  const LightMap& map_;
  std::span<const Light* const> lights_;
  const LightMapBakeSettings& settings_;
};

// Whether `light` may add anything at q on a surface facing n. A light of one sample (point,
// spot, direction) reaches q from one direction whatever the jitter; an area light's reach is
// whether q lies in front of it, which no jitter changes either.
bool may_light(const Light& light, const glm::vec3& q, const glm::vec3& n) {
  const LightAnswer answer = light.sample_one(q, 0, glm::vec2(0.5f));
  if (!answer.reached) return false;
  return light.sample_count() > 1 || glm::dot(n, answer.sample.wi) > 0.0f;
}

bool may_change(const LightMapRebake& rebake, const glm::vec3& n,
                std::span<const glm::vec3> points) {
  for (const glm::vec3& q : points) {
    for (const Light* light : rebake.before)
      if (may_light(*light, q, n)) return true;
    for (const Light* light : rebake.after)
      if (may_light(*light, q, n)) return true;
  }
  return false;
}

}  // namespace

LightMapBakeStats bake_light_map(LightMap& map, std::span<const Light* const> lights,
                                 const LightMapBakeSettings& settings,
                                 const LightMapRebake* rebake) {
  const auto start = std::chrono::steady_clock::now();
  constexpr int g = LightMapAtlas::kGutter;
  const std::vector<LightMapChart>& charts = map.atlas().charts();
  std::vector<LuxelRow> rows;
  LightMapBakeStats stats;
  for (uint32_t c = 0; c < charts.size(); ++c) {
    for (int y = -g; y < charts[c].luxels.y + g; ++y) rows.push_back({c, y});
    stats.luxels += uint64_t(charts[c].luxels.x + 2 * g) * uint64_t(charts[c].luxels.y + 2 * g);
  }
  const LuxelBaker baker(map, lights, settings);
  std::atomic<uint64_t> baked{0}, rays{0};
  tbb::task_arena arena(settings.threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rows.size()), [&](const auto& range) {
      std::vector<glm::vec3> points;
      ShadowQueryStats shadow_stats;
      uint64_t baked_here = 0;
      for (size_t r = range.begin(); r != range.end(); ++r) {
        const LightMapChart& chart = charts[rows[r].chart];
        const int y = rows[r].y;
        for (int x = -g; x < chart.luxels.x + g; ++x) {
          const size_t luxel = map.index(chart, x, y);
          baker.points(chart, x, y, points);
          if (rebake && !may_change(*rebake, chart.normal, points)) {
            map.irradiance()[luxel] = rebake->previous->irradiance()[luxel];
            continue;
          }
          map.irradiance()[luxel] = baker.irradiance(chart, luxel, points, shadow_stats);
          ++baked_here;
        }
      }
      baked += baked_here;
      rays += shadow_stats.rays;
    });
  });
  stats.baked = baked;
  stats.shadow_rays = rays;
  stats.bake_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace mapray
