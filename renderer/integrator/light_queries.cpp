#include "renderer/integrator/light_queries.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/integrator/frame.h"
#include "renderer/integrator/integrator.h"
#include "renderer/lights/reaching_samples.h"
#include "shadows/ray_shadow.h"

namespace mapray {

std::vector<std::vector<VisibilityQuery>> primary_hit_queries(const BuiltScene& scene) {
  Integrator integrator(scene);
  std::vector<std::vector<VisibilityQuery>> queries(scene.lights.size());
  const int width = scene.render.width, height = scene.render.height;
  for (int tile = 0; tile < tile_count(width, height); ++tile) {
    const PixelRect t = frame_tile(tile, width, height);
    for (int y = t.y0; y < t.y1; ++y) {
      for (int x = t.x0; x < t.x1; ++x) {
        Ray ray = scene.camera->generate(x + 0.5f, y + 0.5f);
        SurfaceHit hit;
        if (!integrator.intersect(ray, RayDifferential{}, RayCone{}, hit)) continue;
        if (!scene.materials[hit.material]->lit_by_lights()) continue;
        const ShadingPoint point = shading_point(hit);
        for (size_t l = 0; l < scene.lights.size(); ++l) {
          const LightAnswer answer = scene.lights[l]->sample_one(hit.position, 0, glm::vec2(0.5f));
          if (!answer.reached) continue;
          if (glm::dot(hit.geometric_normal, answer.sample.wi) <= 0.0f) continue;
          queries[l].push_back({point, answer.sample});
        }
      }
    }
  }
  return queries;
}

namespace {

// Queries [first, end) of a single-sample light, a span of up to kSpan at a time.
void answer_in_spans(const ShadowTechnique& technique, const std::vector<VisibilityQuery>& queries,
                     size_t first, size_t end, std::vector<float>& visibility,
                     ShadowQueryStats& stats) {
  constexpr size_t kSpan = 256;
  ShadingPoint points[kSpan];
  LightSample samples[kSpan];
  for (size_t i0 = first; i0 < end; i0 += kSpan) {
    const size_t n = std::min(kSpan, end - i0);
    for (size_t k = 0; k < n; ++k) {
      points[k] = queries[i0 + k].point;
      samples[k] = queries[i0 + k].sample;
    }
    technique.visibility({points, n}, {samples, n}, {visibility.data() + i0, n}, stats);
  }
}

}  // namespace

QueryAnswers answer_queries(const ShadowTechnique& technique, const Light& light,
                            const std::vector<VisibilityQuery>& queries, int threads, int repeats) {
  QueryAnswers answers;
  answers.visibility.assign(queries.size(), 0.0f);
  const int samples = light.sample_count();
  tbb::task_arena arena(threads);
  double best = 1e300;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    tbb::combinable<uint64_t> rays([] { return uint64_t{0}; });
    tbb::combinable<uint64_t> asked([] { return uint64_t{0}; });
    auto start = std::chrono::steady_clock::now();
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, queries.size(), 1024),
          [&](const tbb::blocked_range<size_t>& range) {
            ShadowQueryStats stats;
            uint64_t local_asked = 0;
            if (samples == 1) {
              // In spans, as the renderer asks (exact rays as packets).
              answer_in_spans(technique, queries, range.begin(), range.end(),
                              answers.visibility, stats);
              rays.local() += stats.rays;
              asked.local() += range.size();
              return;
            }
            std::vector<LightSample> sample_list;
            std::vector<ShadingPoint> point_list;
            std::vector<float> visible_list;
            for (size_t i = range.begin(); i != range.end(); ++i) {
              const VisibilityQuery& q = queries[i];
              // Every stratum's centre that reaches the point, as the renderer asks: as one span
              // (exact rays as packets) summed in sample order, or only the first when the
              // technique ignores the sample.
              float sum = 0.0f;
              const glm::vec3& n = q.point.geometric_normal;
              sample_list.clear();
              const int reached = visit_reaching_samples(
                  light, q.point.position, n, n, [] { return glm::vec2(0.5f); },
                  [&](const LightAnswer& answer, float) {
                    sample_list.push_back(answer.sample);
                    return technique.uses_light_sample();
                  });
              if (!sample_list.empty()) {
                point_list.assign(sample_list.size(), q.point);
                visible_list.resize(sample_list.size());
                technique.visibility(point_list, sample_list, visible_list, stats);
                for (float v : visible_list) sum += v;
              }
              answers.visibility[i] = reached > 0 ? sum / static_cast<float>(reached) : 1.0f;
              local_asked += static_cast<uint64_t>(reached);
            }
            rays.local() += stats.rays;
            asked.local() += local_asked;
          });
    });
    best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    answers.rays = rays.combine(std::plus<uint64_t>());
    answers.samples = asked.combine(std::plus<uint64_t>());
  }
  answers.seconds = best;
  return answers;
}

QueryAnswers exact_answers(const BuiltScene& scene, const Light& light,
                           const std::vector<VisibilityQuery>& queries, int threads, int repeats) {
  RayShadow rays;
  rays.build(ShadowBuildContext{*scene.device, *scene.scene, scene.shapes, light.shadow_light(),
                                scene.scene->bounds_lower(), scene.scene->bounds_upper()});
  return answer_queries(rays, light, queries, threads, repeats);
}

std::vector<LightQueryStats> light_query_stats(const BuiltScene& scene, int threads, int repeats) {
  const auto queries = primary_hit_queries(scene);
  std::vector<LightQueryStats> out;
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    const Light& light = *scene.lights[l];
    const QueryAnswers technique =
        answer_queries(light.shadow(), light, queries[l], threads, repeats);
    const QueryAnswers exact = exact_answers(scene, light, queries[l], threads, repeats);
    LightQueryStats stats;
    stats.light = light.name();
    stats.queries = queries[l].size();
    stats.technique_s = technique.seconds;
    stats.ray_s = exact.seconds;
    size_t false_shadow = 0, false_lit = 0;
    double squared = 0.0;
    for (size_t i = 0; i < queries[l].size(); ++i) {
      const float a = technique.visibility[i], r = exact.visibility[i];
      squared += double(a - r) * double(a - r);
      if (shadowed(a) && !shadowed(r)) ++false_shadow;
      if (!shadowed(a) && shadowed(r)) ++false_lit;
    }
    if (!queries[l].empty()) {
      const double points = static_cast<double>(queries[l].size());
      // Of the light samples the renderer would test (all of them for exact rays).
      stats.traced_fraction = exact.samples ? double(technique.rays) / double(exact.samples) : 0.0;
      stats.false_shadow_fraction = static_cast<double>(false_shadow) / points;
      stats.false_lit_fraction = static_cast<double>(false_lit) / points;
      stats.mismatch_fraction = stats.false_shadow_fraction + stats.false_lit_fraction;
      stats.visibility_rmse = std::sqrt(squared / points);
    }
    out.push_back(stats);
  }
  return out;
}

}  // namespace mapray
