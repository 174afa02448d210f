// Procedural solid textures (the lecture's "solid textures: procedural textures, Perlin
// noise"): a value at every point of space, not of the surface's uv, so a surface cut from
// the solid shows its grain wherever the cut is. Patterns: fBm and turbulence (perlin_noise.h),
// marble (stripes along the texture's x bent by turbulence) and wood (rings around its y axis
// bent by fBm). Each gives a value in [0, 1] (a height, or a mask) and, through a colour ramp,
// a colour (an albedo).
//
// Method: the lookup point is the hit's object-space point (the texture moves with its
// object) or its world point (`space = "world"`), mapped by the inverse of the texture's own
// transform. The footprint's width there is the longer of the hit's two footprint vectors
// (TextureQuery::dp_object_dx and dp_object_dy, or dp_dx and dp_dy), mapped alike.
// - fbm: 0.5 + 0.5 fbm(p), clamped to [0, 1].
// - turbulence: turbulence(p), clamped to [0, 1].
// - marble: 0.5 + 0.5 sin(2 pi (bands x + distortion turbulence(p))).
// - wood: 0.5 + 0.5 sin(2 pi (rings r + distortion fbm(p))), r the distance from the y axis.
// Filtering (`clamp`): octaves fade under the footprint (perlin_noise.h), and marble's stripes
// and wood's rings fade to their mean (0.5) as an octave of their frequency would (bands or
// rings per unit), so a solid texture seen from afar tends to its average instead of
// aliasing. `point` evaluates everything (the exact function, the reference).
// Known failure modes: the stripes' and rings' fade uses their unbent frequency (the noise
// that bends them makes them locally finer); a footprint is a width, not an ellipse, so a
// grazing view blurs across the grain as much as along it.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/core/named_values.h"
#include "textures/solid/perlin_noise.h"
#include "textures/solid/solid_placement.h"
#include "textures/texture.h"

namespace mapray {

class ProceduralSolidTexture : public Texture {
 public:
  enum class Pattern { kFbm, kTurbulence, kMarble, kWood };
  enum class Filter { kClamp, kPoint };
  static constexpr Filter kReferenceFilter = Filter::kPoint;
  // Scene names, the defaults first.
  static const NamedValues<Pattern>& pattern_names();
  static const NamedValues<Filter>& filter_names();

  struct Params {
    Pattern pattern = Pattern::kFbm;
    SolidPlacement placement;
    uint32_t seed = 0;
    Octaves octaves;
    float bands = 4.0f;       // marble: stripes per unit along x
    float rings = 8.0f;       // wood: rings per unit of distance from the y axis
    float distortion = 1.0f;  // marble, wood: the noise's shift of stripes or rings, in periods
    std::vector<glm::vec3> colors;  // the ramp, evenly spaced over [0, 1]; empty: grey
  };
  ProceduralSolidTexture(Params params, Filter filter);

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override;
  void eval_float(std::span<const TextureQuery> queries, std::span<float> out) const override;
  bool uses_footprint() const override { return filter_ == Filter::kClamp; }
  bool uses_object_point() const override { return params_.placement.space == SolidSpace::kObject; }
  size_t memory_bytes() const override { return 0; }

  // The value in [0, 1] at a point of texture space under a footprint of width `width` there
  // (0: every octave, the exact function).
  float value_at(const glm::vec3& p, float width) const;
  // The ramp's colour for a value.
  glm::vec3 color(float value) const;
  const SolidPlacement& placement() const { return params_.placement; }

 private:
  float value(const TextureQuery& query) const;

  Params params_;
  Filter filter_;
  PerlinNoise noise_;
};

}  // namespace mapray
