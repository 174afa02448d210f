// A texture evaluated at hits, filtered over each hit's footprint: an RGB colour (albedo) or
// one channel (heights, masks, roughness).
//
// Batches: eval_rgb / eval_float answer a span of queries; a plain loop inside is fine until
// the loops are SIMD. eval / eval_scalar are the same for one query.
#pragma once

#include <cstddef>
#include <span>

#include <glm/glm.hpp>

namespace mapray {

// The footprint is computed once per hit by the integrator (from ray differentials) and handed
// to every lookup; no texture recomputes it.
// The footprint is the area one pixel sample stands for (its stratum of the pixel), spanned
// by the two derivative vectors; the sample itself lies somewhere inside it.
struct TextureQuery {
  glm::vec2 uv{0.0f};                    // at the sample
  glm::vec2 duv_dx{0.0f}, duv_dy{0.0f};  // per stratum step in x and y
  glm::vec3 p{0.0f};
  glm::vec3 dp_dx{0.0f}, dp_dy{0.0f};
  // The point and its footprint in the hit object's own space, so that a solid texture
  // follows its object when the object moves; filled only for materials that ask for it
  // (kHitObjectPoint), else zero.
  glm::vec3 p_object{0.0f};
  glm::vec3 dp_object_dx{0.0f}, dp_object_dy{0.0f};
  // With p_object: the hit object's transform, to move a lookup along the surface (bump
  // mapping's differences, textures/bump.h). Null otherwise.
  const glm::mat4* object_from_world = nullptr;
  // From the sample to the centre of its footprint, in steps of (duv_dx, duv_dy). A filter
  // that integrates over the footprint centres on it; a point lookup stays at the sample, so
  // jittered samples still average point lookups correctly.
  glm::vec2 to_footprint_centre{0.0f};

  glm::vec2 footprint_centre_uv() const {
    return uv + to_footprint_centre.x * duv_dx + to_footprint_centre.y * duv_dy;
  }
};

// A point lookup (no footprint) at uv and the world point p, p_object in its object's space:
// what a displacement reads its heights with.
inline TextureQuery point_query(glm::vec2 uv, const glm::vec3& p, const glm::vec3& p_object) {
  TextureQuery query;
  query.uv = uv;
  query.p = p;
  query.p_object = p_object;
  return query;
}

class Texture {
 public:
  virtual ~Texture() = default;
  // Linear RGB at each query.
  virtual void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const = 0;
  // One channel at each query: an RGB texture gives its luminance (Rec. 709 weights).
  virtual void eval_float(std::span<const TextureQuery> queries, std::span<float> out) const;

  glm::vec3 eval(const TextureQuery& query) const {
    glm::vec3 value;
    eval_rgb({&query, 1}, {&value, 1});
    return value;
  }
  float eval_scalar(const TextureQuery& query) const {
    float value;
    eval_float({&query, 1}, {&value, 1});
    return value;
  }
  // The uv step at which the texture's value is differentiated (bump mapping's central
  // differences, bump.h): the spacing of the detail this lookup resolves. By default half the
  // box that bounds the footprint, at least kFinestDifferenceStep; images use one texel of the
  // mip level the lookup selects.
  virtual glm::vec2 difference_step(const TextureQuery& query) const;
  static constexpr float kFinestDifferenceStep = 1e-4f;
  // Whether eval reads the footprint; when no texture does, the integrator skips computing it.
  virtual bool uses_footprint() const { return false; }
  // Whether eval reads the object-space point (p_object and its footprint): solid textures
  // that follow their object.
  virtual bool uses_object_point() const { return false; }
  // The continuous mip level the lookup used (0 for unfiltered lookups), for the LOD AOV.
  virtual float level(const TextureQuery&) const { return 0.0f; }
  // Bytes held (pixels, pyramids), for the memory report.
  virtual size_t memory_bytes() const = 0;
};

}  // namespace mapray
