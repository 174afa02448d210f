#include "renderer/integrator/integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/core/plane_basis.h"
#include "renderer/core/sampling.h"

namespace mapray {

Integrator::Integrator(const BuiltScene& scene, bool time_stages, bool colour_only)
    : scene_(scene),
      rng_seed_(scene.render.seed),
      strata_(strata_grid(scene.render.spp)),
      time_stages_(time_stages),
      colour_only_(colour_only) {
  for (const auto& material : scene.materials) {
    if (material->uses_footprint()) needs_footprint_ = true;
    hit_fields_.push_back(material->hit_fields());
  }
  finish_.spp = scene.render.spp;
  finish_.mirror_channel = scene.mirror_channel;
  for (const auto& light : scene.lights) {
    finish_.light_samples.push_back(light->sample_count());
    if (light->visible()) visible_lights_.push_back(light.get());
    if (light->uses_footprint()) needs_footprint_ = true;
  }
  // A trilinear background reads the footprints of the rays that leave the scene.
  if (scene.environment && scene.environment->filter() == EnvironmentMap::Filter::kTrilinear)
    needs_footprint_ = true;
}

bool Integrator::nearest_emission(const Ray& ray, float tmax, glm::vec3& radiance) const {
  bool seen = false;
  for (const Light* light : visible_lights_) {
    float t;
    glm::vec3 emitted;
    if (!light->emission(ray, tmax, t, emitted)) continue;
    tmax = t;
    radiance = emitted;
    seen = true;
  }
  return seen;
}

std::vector<std::string> Integrator::channel_names() const {
  if (colour_only_) return {"R", "G", "B"};
  std::vector<std::string> names = {"R", "G", "B", "coverage", "depth", "N.x", "N.y", "N.z", "lod"};
  for (const auto& light : scene_.lights) names.push_back("vis." + light->name());
  for (const auto& light : scene_.lights) names.push_back("reach." + light->name());
  if (scene_.mirror_channel) names.push_back(kMirrorInMirrorChannel);
  return names;
}

bool Integrator::intersect(const Ray& ray, const RayDifferential& diff, const RayCone& cone,
                           SurfaceHit& hit) const {
  TracedRay traced{ray, diff, cone, HitRecord{}};
  if (!scene_.scene->intersect(traced.ray, traced.record)) return false;
  fill_hit(traced, hit);
  return true;
}

void Integrator::camera_footprint(const Ray& ray, glm::vec2 film, glm::vec2 stratum,
                                  RayDifferential& diff, RayCone& cone) const {
  if (scene_.render.lod == LodMethod::kCones) {
    cone = scene_.camera->cone(ray);
    const float scale = std::sqrt(stratum.x * stratum.y);
    cone.width *= scale;
    cone.spread *= scale;
    return;
  }
  diff = scene_.camera->differential(film.x, film.y);
  diff.dorigin_dx *= stratum.x;
  diff.ddirection_dx *= stratum.x;
  diff.dorigin_dy *= stratum.y;
  diff.ddirection_dy *= stratum.y;
}

glm::vec2 Integrator::cone_footprint_centre(const SurfaceHit& hit, glm::vec2 centre) const {
  // Where the stratum's central camera ray meets the hit's tangent plane, in the cone's axes.
  Ray central = scene_.camera->generate(centre.x, centre.y);
  float along = glm::dot(central.direction, hit.geometric_normal);
  if (!(std::abs(along) > 1e-6f)) return glm::vec2(0.0f);
  float t = glm::dot(hit.position - central.origin, hit.geometric_normal) / along;
  glm::vec3 delta = central.origin + t * central.direction - hit.position;
  return PlaneBasis(hit.dp.dp_dx, hit.dp.dp_dy).coordinates(delta);
}

}  // namespace mapray
