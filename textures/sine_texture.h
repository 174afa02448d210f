// A height field in uv: h = amplitude * sin(wavenumber * s + phase), where s is the scaled u
// (or v, with axis "v"): the lecture's sinusoidal bump, whose exact normal is known, so that
// bump mapping and displacement can be checked against it. Grey when read as a colour.
//
// Method: `point` evaluates the sine at the hit's uv (exact; the reference when supersampled).
// `box` is the sine's mean over the interval that bounds the pixel footprint along the axis,
// which is exact in closed form: the mean of sin over [s - w/2, s + w/2] is
// sin(k s + phase) * sin(k w / 2) / (k w / 2). So a bump map of it seen from afar fades to its
// mean (zero) instead of sparkling.
// Known failure modes: the box bounds a slanted footprint by an axis-aligned interval, so it
// overblurs footprints that are diagonal in uv, and its sinc response goes negative between
// zeros (a box filter's, not a pixel reconstruction filter's).
#pragma once

#include "renderer/core/named_values.h"
#include "textures/height_field.h"

namespace mapray {

class SineTexture : public HeightField {
 public:
  enum class Filter { kPoint, kBox };
  enum class Axis { kU, kV };
  static constexpr Filter kReferenceFilter = Filter::kPoint;
  // Scene names, the default (box) first.
  static const NamedValues<Filter>& filter_names();
  static const NamedValues<Axis>& axis_names();

  struct Wave {
    float amplitude = 1.0f;
    float wavenumber = 1.0f;  // radians per unit of scaled uv
    float phase = 0.0f;       // radians
    Axis axis = Axis::kU;
  };
  SineTexture(const Wave& wave, glm::vec2 uv_scale, Filter filter);

  bool uses_footprint() const override { return filter_ == Filter::kBox; }

  float height(const TextureQuery& query) const override;
  // The exact height at uv.
  float point(glm::vec2 uv) const;
  // The mean over the interval of full width `width` (in unscaled uv along the axis) around uv.
  float box_filtered(glm::vec2 uv, float width) const;

 private:
  float coordinate(glm::vec2 uv) const;  // s: the scaled uv along the axis

  Wave wave_;
  glm::vec2 uv_scale_;
  Filter filter_;
};

}  // namespace mapray
