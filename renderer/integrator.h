// Direct lighting plus perfect-mirror bounces, one pixel at a time.
//
// Every pixel sample draws from its own deterministic stream (sampling.h) and the pixel's
// samples are summed in a fixed order, so a pixel's value never depends on threads or tiles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/core/ray.h"
#include "renderer/core/shape.h"
#include "renderer/core/surface_hit.h"
#include "renderer/materials/material.h"
#include "renderer/scene/build.h"
#include "shadows/shadow_technique.h"

namespace mapray {

struct RayCounts {
  uint64_t camera = 0;
  uint64_t shadow = 0;
  uint64_t reflection = 0;
  // Samples whose radiance came out NaN (a defect): they count as black, so the pixel stays
  // finite.
  uint64_t nan_samples = 0;
  void add(const RayCounts& o) {
    camera += o.camera;
    shadow += o.shadow;
    reflection += o.reflection;
    nan_samples += o.nan_samples;
  }
};

// A ray exactly as the renderer traced it, for replaying through raw Embree (bench).
struct RecordedRay {
  Ray ray;
  bool occlusion = false;  // rtcOccluded1 (shadow) rather than rtcIntersect1
};

// Film channel layout shared by the integrator, compare and bench.
// After the fixed channels: vis.NAME for every light (mean visibility over the light samples
// that can reach the pixel's shading points, 0 when none can), then reach.NAME for every light
// (the fraction of light samples that can: outside a spot cone or facing away it is 0).
// kLod: the mean mip level of the textured albedo lookups at the pixel's camera-ray hits (mirror
// reflections' lookups are not included).
enum FilmChannel : int {
  kR,
  kG,
  kB,
  kCoverage,
  kDepth,
  kNormalX,
  kNormalY,
  kNormalZ,
  kLod,
  kFirstLight
};

// The film's channels for a scene with `lights` lights: the fixed ones, then vis and reach.
inline int film_channel_count(size_t lights) { return kFirstLight + 2 * static_cast<int>(lights); }

// What a shadow technique is told about a hit.
ShadingPoint shading_point(const SurfaceHit& hit);

class Integrator {
 public:
  explicit Integrator(const BuiltScene& scene);

  std::vector<std::string> channel_names() const;
  int channel_count() const { return film_channel_count(scene_.lights.size()); }

  // Renders every sample of pixel (x, y) and writes the pixel's channels to out.
  // log, when given, receives every ray traced, in order.
  void render_pixel(int x, int y, float* out, RayCounts& counts,
                    std::vector<RecordedRay>* log) const;

  // Closest hit with its differential geometry; false on a miss. The footprint comes from diff
  // when it is valid, else from cone when that is; with neither there is none.
  bool intersect(const Ray& ray, const RayDifferential& diff, const RayCone& cone,
                 SurfaceHit& hit) const;

 private:
  // The camera ray's footprint: one stratum of the pixel, as a differential or a cone.
  void camera_footprint(const Ray& ray, glm::vec2 film, glm::vec2 stratum, RayDifferential& diff,
                        RayCone& cone) const;
  // The centre of a camera cone's footprint at hit, in steps of its two axes; `centre` is the
  // film position of the sample's stratum centre.
  glm::vec2 cone_footprint_centre(const SurfaceHit& hit, glm::vec2 centre) const;
  glm::vec3 direct_light(const SurfaceHit& hit, const glm::vec3& albedo, class Rng& rng,
                         float* visibility_out, RayCounts& counts,
                         std::vector<RecordedRay>* log) const;

  const BuiltScene& scene_;
  glm::ivec2 strata_;
  // Ray differentials cost a third of a camera ray's shading; only footprint filters read
  // them, so a scene without any (or a reference, whose lookups are point samples) skips them.
  bool needs_footprint_ = false;
  std::vector<const Light*> visible_lights_;  // lights camera and mirror rays can see
  // What a pixel's samples found at their first hits, for its means.
  struct PixelTally {
    int primary_hits = 0, shaded = 0, textured = 0;
  };
  // One sample's radiance along its camera ray and mirror bounces; its first hit's AOVs are
  // added to out and tally.
  glm::vec3 trace_sample(int x, int y, int s, float* out, PixelTally& tally, RayCounts& counts,
                         std::vector<RecordedRay>* log) const;
  void tally_primary_hit(const SurfaceHit& hit, const Shading& shading, float* out,
                         PixelTally& tally) const;
  // The mirror-reflected ray leaving hit, with its differential or cone.
  void reflect_ray(const SurfaceHit& hit, Ray& ray, RayDifferential& diff, RayCone& cone) const;
  // The sums in out become the pixel's means.
  void finish_pixel(const glm::dvec3& sum, const PixelTally& tally, float* out) const;
  // The same for a ray that carries its footprint; its record receives Embree's hit.
  bool intersect(TracedRay& traced, SurfaceHit& hit) const;
  // The emitting surface a ray meets before tmax (a rect light's front face), if any.
  bool nearest_emission(const Ray& ray, float tmax, glm::vec3& radiance) const;

  std::vector<HitFields> hit_fields_;  // by material: what its shading reads from a hit
};

}  // namespace mapray
