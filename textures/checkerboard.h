// A procedural checkerboard in uv: squares of size 1/uv_scale, color_a where
// floor(u * su) + floor(v * sv) is even, color_b where it is odd.
//
// Method: `point` samples at the hit's uv (exact, no stored data; the reference when
// supersampled). `box` integrates the checkerboard analytically over the axis-aligned box that
// bounds the pixel footprint in uv: the board is (a+b)/2 + (a-b)/2 s(u) s(v) with s a square
// wave, and the mean of a square wave over an interval is a difference of its antiderivative
// (a triangle wave), so the filtered value is exact for that box (pbrt-v3 8.3's checkerboard
// antialiasing works the same way).
// Known failure modes: point sampling aliases into moire where a pixel covers many squares.
// A uv scaled past float's range (a uv_scale near its maximum) reads the board's mean.
// The box filter bounds a slanted (anisotropic) footprint by an axis-aligned box, so it
// overblurs footprints that are diagonal in uv, and a box, unlike a pixel's reconstruction
// filter, leaves some aliasing at the Nyquist limit.
#pragma once

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"
#include "textures/texture.h"

namespace mapray {

class CheckerboardTexture : public Texture {
 public:
  enum class Filter { kPoint, kBox };
  // The exact board, supersampled at the reference spp.
  static constexpr Filter kReferenceFilter = Filter::kPoint;
  // Scene names, the default (box) first.
  static const NamedValues<Filter>& filter_names();

  CheckerboardTexture(glm::vec3 color_a, glm::vec3 color_b, glm::vec2 uv_scale = glm::vec2(1.0f),
                      Filter filter = Filter::kPoint);

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override {
    for (size_t i = 0; i < queries.size(); ++i) out[i] = filtered(queries[i]);
  }
  size_t memory_bytes() const override { return 0; }
  bool uses_footprint() const override { return filter_ == Filter::kBox; }

  // One query, with the texture's filter.
  glm::vec3 filtered(const TextureQuery& query) const;
  // Point sample at uv (uv_scale is applied first).
  glm::vec3 lookup(glm::vec2 uv) const;
  // Mean over the box centred at uv with full widths `width` in uv.
  glm::vec3 box_filtered(glm::vec2 uv, glm::vec2 width) const;

 private:
  glm::vec3 color_a_;
  glm::vec3 color_b_;
  glm::vec2 uv_scale_;
  Filter filter_;
};

}  // namespace mapray
