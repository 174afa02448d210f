// A light at render time: it samples itself as seen from shading points, says what a shadow
// technique may know about it (shadow_light()), and owns that technique. Each type is one
// file (point_light.h, spot_light.h, directional_light.h, rect_light.h); light_factory.h maps
// a scene's LightDesc to one.
//
// Radiometry follows pbrt-v4 / Mitsuba 3: a Lambertian surface under a point light returns
// albedo/pi * I * cos(theta) / r^2.
//
// Batches: sample() answers a span of queries; a plain loop inside is fine until the loops are
// SIMD. sample_one() is the same for one point.
#pragma once

#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "renderer/core/ray.h"
#include "renderer/core/simd_lanes.h"
#include "shadows/shadow_technique.h"

namespace mapray {

// Light sample `index` (of sample_count()), jittered by u, as seen from point p.
struct LightQuery {
  glm::vec3 p{0.0f};
  int index = 0;
  glm::vec2 u{0.5f};
};

// The pixel footprint of a query's shading point on its tangent plane, and the offset from the
// sample to the footprint's centre in steps of dp's two axes (what a filter centres on).
struct LightFootprint {
  HitDifferential dp;
  glm::vec2 to_centre{0.0f};
};

// reached is false when the light cannot reach p (outside a spot cone, behind a rect light).
// Otherwise weight is the incident radiance weight such that the sample's contribution is
// brdf * weight * cos(theta_p) * visibility, already divided by the sample count.
struct LightAnswer {
  LightSample sample;
  glm::vec3 weight{0.0f};
  bool reached = false;
};

// power * (numerator / denominator), at most the float maximum: a point almost touching the
// light gets the largest finite weight, not infinity (which a zero component of the power, or
// a zero throughput later, would turn into NaN).
inline glm::vec3 light_weight(const glm::vec3& power, float numerator, float denominator) {
  constexpr float kMax = std::numeric_limits<float>::max();
  const float scale = numerator / denominator;
  if (std::isfinite(scale)) return glm::min(power * scale, glm::vec3(kMax));
  return {power.x > 0.0f ? kMax : 0.0f, power.y > 0.0f ? kMax : 0.0f, power.z > 0.0f ? kMax : 0.0f};
}

// light_weight's one channel of `power` over W lanes of scale (numerator / denominator), for
// the lights' wide kernels: the same values lane by lane.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // always inlined into a wide kernel (simd_lanes.h)
template <typename F, typename I>
[[gnu::always_inline]] inline F light_weight_lanes(float power, const F& scale) {
  constexpr float kMax = std::numeric_limits<float>::max();
  const I finite = scale - scale == 0.0f;
  return finite ? min_of(power * scale, F{} + kMax) : F{} + (power > 0.0f ? kMax : 0.0f);
}
#pragma GCC diagnostic pop

class Light {
 public:
  Light(std::string name, int sample_count) : name_(std::move(name)), sample_count_(sample_count) {}
  virtual ~Light() = default;
  Light(const Light&) = delete;
  Light& operator=(const Light&) = delete;

  const std::string& name() const { return name_; }
  // Shadow rays per shading point: 1, or the strata of an area light.
  int sample_count() const { return sample_count_; }

  virtual void sample(std::span<const LightQuery> queries,
                      std::span<LightAnswer> answers) const = 0;
  // sample() with footprints[i], the footprint of queries[i]'s shading point, for a light that
  // filters what it projects (uses_footprint()); the others ignore them. Apart from sample()
  // so that lights that need none carry none.
  virtual void sample_with_footprints(std::span<const LightQuery> queries,
                                      std::span<const LightFootprint> /*footprints*/,
                                      std::span<LightAnswer> answers) const {
    sample(queries, answers);
  }
  LightAnswer sample_one(const glm::vec3& p, int index, glm::vec2 u) const {
    LightAnswer answer;
    const LightQuery query{p, index, u};
    sample({&query, 1}, {&answer, 1});
    return answer;
  }

  // What shadow techniques may know of the light's shape and placement.
  virtual ShadowLight shadow_light() const = 0;

  // Where a camera or mirror ray meets the light's emitting surface before tmax: its
  // distance and the radiance it carries back. Lights with no surface (points, spots,
  // directions) are never seen.
  virtual bool emission(const Ray& /*ray*/, float /*tmax*/, float& /*t*/,
                        glm::vec3& /*radiance*/) const {
    return false;
  }
  // Whether emission() can ever answer true (the integrator asks only lights that can).
  virtual bool visible() const { return false; }
  // Bytes it holds beside its shadow technique (a projector's slide).
  virtual size_t memory_bytes() const { return 0; }
  // Whether sample_with_footprints() reads the footprints (a projector filtering its slide):
  // the integrator then carries footprints with its rays and hands them over.
  virtual bool uses_footprint() const { return false; }

  ShadowTechnique& shadow() const { return *shadow_; }
  void set_shadow(std::unique_ptr<ShadowTechnique> technique) { shadow_ = std::move(technique); }

 private:
  std::string name_;
  int sample_count_;
  std::unique_ptr<ShadowTechnique> shadow_;
};

}  // namespace mapray
