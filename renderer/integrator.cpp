#include "renderer/integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/constants.hpp>

#include "renderer/core/plane_basis.h"
#include "renderer/core/sampling.h"
#include "renderer/lights/reaching_samples.h"
#include "shadows/ray_shadow.h"

namespace mapray {

namespace {

constexpr float kInvPi = glm::one_over_pi<float>();
// Radiance a sample may carry: the largest finite float (lights, textures and the background
// are finite, but their products and sums may not be).
constexpr float kMaxRadiance = std::numeric_limits<float>::max();

// The texture lookup at a hit: its footprint, and its object-space point when asked for.
TextureQuery texture_query(const SurfaceHit& hit, HitFields fields, glm::vec2 to_footprint_centre) {
  TextureQuery query;
  query.to_footprint_centre = to_footprint_centre;
  query.uv = hit.uv;
  query.duv_dx = hit.duv_dx;
  query.duv_dy = hit.duv_dy;
  query.p = hit.position;
  query.dp_dx = hit.dp.dp_dx;
  query.dp_dy = hit.dp.dp_dy;
  if ((fields & kHitObjectPoint) && hit.shape) {
    const glm::mat3 object_from_world(hit.shape->object_from_world());
    query.p_object = hit.object_point;
    query.dp_object_dx = object_from_world * hit.dp.dp_dx;
    query.dp_object_dy = object_from_world * hit.dp.dp_dy;
  }
  return query;
}

}  // namespace

ShadingPoint shading_point(const SurfaceHit& hit) {
  ShadingPoint point;
  point.position = hit.position;
  point.geometric_normal = hit.geometric_normal;
  point.shading_normal = hit.shading_normal;
  point.dp_dx = hit.dp.dp_dx;
  point.dp_dy = hit.dp.dp_dy;
  point.geometry_id = hit.geometry_id;
  point.spawn_offset = spawn_offset(hit.position, hit.t);
  point.view_origin = hit.ray_origin;
  return point;
}

Integrator::Integrator(const BuiltScene& scene)
    : scene_(scene), strata_(strata_grid(scene.render.spp)) {
  for (const auto& material : scene.materials) {
    if (material->uses_footprint()) needs_footprint_ = true;
    hit_fields_.push_back(material->hit_fields());
  }
  for (const auto& light : scene.lights)
    if (light->visible()) visible_lights_.push_back(light.get());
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
  std::vector<std::string> names = {"R", "G", "B", "coverage", "depth", "N.x", "N.y", "N.z", "lod"};
  for (const auto& light : scene_.lights) names.push_back("vis." + light->name());
  for (const auto& light : scene_.lights) names.push_back("reach." + light->name());
  return names;
}

bool Integrator::intersect(const Ray& ray, const RayDifferential& diff, const RayCone& cone,
                           SurfaceHit& hit) const {
  TracedRay traced{ray, diff, cone, HitRecord{}};
  return intersect(traced, hit);
}

bool Integrator::intersect(TracedRay& traced, SurfaceHit& hit) const {
  if (!scene_.scene->intersect(traced.ray, traced.record)) return false;
  const unsigned id = traced.record.geom_id;
  hit.ray_origin = traced.ray.origin;
  hit.geometry_id = id;
  hit.material = scene_.geometry_material[id];
  scene_.shapes[id]->fill({&traced, 1}, hit_fields_[hit.material], {&hit, 1});
  return true;
}

glm::vec3 Integrator::direct_light(const SurfaceHit& hit, const glm::vec3& albedo, Rng& rng,
                                   float* visibility_out, RayCounts& counts,
                                   std::vector<RecordedRay>* log) const {
  const ShadingPoint point = shading_point(hit);
  glm::vec3 brdf = albedo * kInvPi;
  glm::vec3 radiance(0.0f);
  for (size_t l = 0; l < scene_.lights.size(); ++l) {
    const Light& light = *scene_.lights[l];
    const ShadowTechnique& shadow = light.shadow();
    float visible = 0.0f;
    float shared_visibility = -1.0f;  // set once by a technique that ignores the sample
    const int reachable = visit_reaching_samples(
        light, hit.position, hit.geometric_normal, hit.shading_normal,
        [&] { return rng.next_2d(); },
        [&](const LightAnswer& answer, float cos_shading) {
          const LightSample& sample = answer.sample;
          // A technique that ignores the sample answers once for all of the light's samples.
          float v = shared_visibility;
          if (v < 0.0f) {
            ShadowQueryStats query;
            v = shadow.visibility(point, sample, query);
            counts.shadow += query.rays;
            // A technique that traced, traced exactly this ray (ray_shadow.h).
            if (log && query.rays > 0) log->push_back({shadow_ray(point, sample), true});
            if (!shadow.uses_light_sample()) shared_visibility = v;
          }
          visible += v;
          if (v > 0.0f) radiance += brdf * answer.weight * (cos_shading * v);
          return true;
        });
    // Sums for now; render_pixel turns them into means.
    if (visibility_out) {
      visibility_out[l] += visible;
      visibility_out[scene_.lights.size() + l] += static_cast<float>(reachable);
    }
  }
  // Many samples near the float maximum could sum to infinity; a throughput of zero in one
  // channel would then make NaN of it.
  return glm::min(radiance, glm::vec3(kMaxRadiance));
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

void Integrator::render_pixel(int x, int y, float* out, RayCounts& counts,
                              std::vector<RecordedRay>* log) const {
  std::fill(out, out + channel_count(), 0.0f);
  PixelTally tally;
  // Each sample is clamped to the float maximum (a NaN one, a defect, counts as black); their
  // sum is taken in double so that even spp samples of that maximum do not overflow.
  glm::dvec3 sum(0.0);
  for (int s = 0; s < scene_.render.spp; ++s) {
    const glm::vec3 sample = trace_sample(x, y, s, out, tally, counts, log);
    if (glm::any(glm::isnan(sample))) {
      ++counts.nan_samples;
      continue;
    }
    sum += glm::dvec3(glm::min(sample, glm::vec3(kMaxRadiance)));
  }
  finish_pixel(sum, tally, out);
}

glm::vec3 Integrator::trace_sample(int x, int y, int s, float* out, PixelTally& tally,
                                   RayCounts& counts, std::vector<RecordedRay>* log) const {
  const uint64_t pixel_index = static_cast<uint64_t>(y) * scene_.render.width + x;
  Rng rng(pixel_index, static_cast<uint64_t>(s), scene_.render.seed);
  const glm::vec2 jitter = rng.next_2d();
  glm::vec2 film = glm::vec2(x, y) + stratified_sample(s, strata_, jitter);
  // Footprints are the sample's stratum, not the whole pixel (else N samples blur N-fold).
  const glm::vec2 stratum = 1.0f / glm::vec2(strata_);
  const glm::vec2 to_centre = glm::vec2(0.5f) - jitter;
  // The path's ray with its footprint, traced in place (no copy per bounce).
  TracedRay traced;
  Ray& ray = traced.ray;
  RayDifferential& diff = traced.diff;
  RayCone& cone = traced.cone;
  ray = scene_.camera->generate(film.x, film.y);
  if (needs_footprint_) camera_footprint(ray, film, stratum, diff, cone);
  glm::vec3 throughput(1.0f);
  glm::vec3 radiance(0.0f);
  for (int depth = 0;; ++depth) {
    if (depth == 0) {
      ++counts.camera;
    } else {
      ++counts.reflection;
    }
    if (log) log->push_back({ray, false});
    SurfaceHit hit;
    const bool found = intersect(traced, hit);
    glm::vec3 emitted(0.0f);
    if (nearest_emission(ray, found ? hit.t : kInfinity, emitted))
      return radiance + throughput * emitted;
    if (!found) return radiance + throughput * scene_.render.background;
    const Material& material = *scene_.materials[hit.material];
    const HitFields fields = hit_fields_[hit.material];
    // A differential's steps follow the pixel's axes, so the sample's offset in the
    // stratum carries over to the footprint; a cone's must be found (camera rays only:
    // after a bounce the cone is centred on the sample).
    glm::vec2 offset(0.0f);
    if (diff.valid) offset = to_centre;
    if (cone.valid && depth == 0 && (fields & kHitUv)) {
      glm::vec2 centre = glm::vec2(x, y) + stratified_sample(s, strata_, glm::vec2(0.5f));
      offset = cone_footprint_centre(hit, centre);
    }
    Shading shading;
    if (fields) {
      const TextureQuery query = texture_query(hit, fields, offset);
      material.shade({&hit, 1}, {&query, 1}, depth == 0, {&shading, 1});
    } else {
      material.shade({&hit, 1}, {}, depth == 0, {&shading, 1});
    }
    if (depth == 0) tally_primary_hit(hit, shading, out, tally);
    if (shading.scattering == Scattering::kDiffuse) {
      float* visibility = depth == 0 ? out + kFirstLight : nullptr;
      return radiance +
             throughput * direct_light(hit, shading.albedo, rng, visibility, counts, log);
    }
    // Perfect mirror.
    if (depth >= scene_.render.max_depth) return radiance;
    throughput *= shading.reflectance;
    if (throughput == glm::vec3(0.0f)) return radiance;
    reflect_ray(hit, ray, diff, cone);
  }
}

void Integrator::tally_primary_hit(const SurfaceHit& hit, const Shading& shading, float* out,
                                   PixelTally& tally) const {
  ++tally.primary_hits;
  out[kDepth] += hit.t;
  out[kNormalX] += hit.shading_normal.x;
  out[kNormalY] += hit.shading_normal.y;
  out[kNormalZ] += hit.shading_normal.z;
  if (shading.scattering != Scattering::kDiffuse) return;
  ++tally.shaded;
  if (shading.textured) {
    ++tally.textured;
    out[kLod] += shading.level;
  }
}

void Integrator::reflect_ray(const SurfaceHit& hit, Ray& ray, RayDifferential& diff,
                             RayCone& cone) const {
  Ray reflected;
  reflected.direction = glm::normalize(reflect(ray.direction, hit.shading_normal));
  reflected.origin = spawn_origin(hit.position, hit.geometric_normal, reflected.direction,
                                  spawn_offset(hit.position, hit.t));
  if (diff.valid)
    diff = reflect_differential(ray, diff, hit.dp, hit.shading_normal, hit.dn_dx, hit.dn_dy);
  if (cone.valid) {
    // The normal's turn per unit length across the footprint's minor axis, signed: it
    // turns with the step on a convex surface, against it on a concave one.
    float across = glm::length(hit.dp.dp_dy);
    float curvature = across > 0.0f ? glm::length(hit.dn_dy) / across : 0.0f;
    if (glm::dot(hit.dn_dy, hit.dp.dp_dy) < 0.0f) curvature = -curvature;
    cone = reflect_cone(cone, hit.t, curvature);
  }
  ray = reflected;
}

void Integrator::finish_pixel(const glm::dvec3& sum, const PixelTally& tally, float* out) const {
  const int spp = scene_.render.spp;
  float inv_spp = 1.0f / static_cast<float>(spp);
  out[kR] = static_cast<float>(sum.x / spp);
  out[kG] = static_cast<float>(sum.y / spp);
  out[kB] = static_cast<float>(sum.z / spp);
  out[kCoverage] = static_cast<float>(tally.shaded) * inv_spp;
  if (tally.primary_hits > 0) {
    float inv_hits = 1.0f / static_cast<float>(tally.primary_hits);
    out[kDepth] *= inv_hits;
    glm::vec3 n(out[kNormalX], out[kNormalY], out[kNormalZ]);
    float length = glm::length(n);
    if (length > 0.0f) n /= length;
    out[kNormalX] = n.x;
    out[kNormalY] = n.y;
    out[kNormalZ] = n.z;
  }
  if (tally.shaded > 0) {
    float inv_shaded = 1.0f / static_cast<float>(tally.shaded);
    if (tally.textured > 0) out[kLod] /= static_cast<float>(tally.textured);
    const size_t lights = scene_.lights.size();
    float* visible = out + kFirstLight;
    float* reachable = visible + lights;
    for (size_t l = 0; l < lights; ++l) {
      visible[l] = reachable[l] > 0.0f ? visible[l] / reachable[l] : 0.0f;
      reachable[l] *= inv_shaded / static_cast<float>(scene_.lights[l]->sample_count());
    }
  }
}

}  // namespace mapray
