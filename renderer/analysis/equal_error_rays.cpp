#include "renderer/analysis/equal_error_rays.h"

#include <cmath>

#include "renderer/integrator/light_queries.h"
#include "renderer/lights/light_desc.h"

namespace mapray {

namespace {

double rmse(const std::vector<float>& a, const std::vector<float>& b) {
  double squared = 0.0;
  for (size_t i = 0; i < a.size(); ++i) squared += double(a[i] - b[i]) * double(a[i] - b[i]);
  return a.empty() ? 0.0 : std::sqrt(squared / static_cast<double>(a.size()));
}

// A one-sample light is asked at the query's own sample: its centre, not the first stratum
// of the scene's light (more samples are drawn as the query runs).
std::vector<VisibilityQuery> single_sample_points(const Light& light,
                                                  const std::vector<VisibilityQuery>& points) {
  if (light.sample_count() != 1) return points;
  std::vector<VisibilityQuery> out = points;
  for (VisibilityQuery& q : out) {
    const LightAnswer answer = light.sample_one(q.point.position, 0, glm::vec2(0.5f));
    if (answer.reached) q.sample = answer.sample;
  }
  return out;
}

}  // namespace

std::vector<EqualErrorRays> equal_error_rays(const SceneDesc& desc, const BuiltScene& scene,
                                             int threads, int repeats) {
  std::vector<EqualErrorRays> out;
  std::vector<std::vector<VisibilityQuery>> queries;  // made once, for the first light searched
  size_t l = 0;  // scene.lights is built in desc.lights' order
  for (auto it = desc.lights.begin(); it != desc.lights.end(); ++it, ++l) {
    const LightDesc& light_desc = *it->second;
    const Light& light = *scene.lights[l];
    if (light.sample_count() <= 1 || light.shadow().is_reference()) continue;
    if (queries.empty()) queries = primary_hit_queries(scene);
    const std::vector<VisibilityQuery>& points = queries[l];
    EqualErrorRays result;
    result.light = light.name();
    result.truth_samples = kTruthSamples;
    const QueryAnswers truth =
        exact_answers(scene, *light_desc.make_with_samples(kTruthSamples), points, threads, 1);
    const QueryAnswers technique = answer_queries(light.shadow(), light, points, threads, repeats);
    result.technique_rmse = rmse(technique.visibility, truth.visibility);
    result.technique_s = technique.seconds;
    for (int samples : equal_error_sample_counts()) {
      const std::unique_ptr<Light> rays_light = light_desc.make_with_samples(samples);
      const QueryAnswers rays = exact_answers(
          scene, *rays_light, single_sample_points(*rays_light, points), threads, repeats);
      const RayBudgetPoint point{samples, rmse(rays.visibility, truth.visibility), rays.seconds};
      result.rays.push_back(point);
      if (result.rays_needed == 0 && point.rmse <= result.technique_rmse) {
        result.rays_needed = samples;
        result.speedup = technique.seconds > 0.0 ? rays.seconds / technique.seconds : 0.0;
      }
    }
    out.push_back(result);
  }
  return out;
}

}  // namespace mapray
