// How an image texture is sampled: the reconstruction / minification filter, the wrap mode and
// the footprint controls, plus texel addressing shared by every filter.
//
// Filters, cheapest first (see image_texture.h for the method and failure modes of each):
//   kNearest    level 0, the texel under uv; aliases when minified, blocky when magnified.
//   kBilinear   level 0, four texels; aliases when minified (ignores the footprint).
//   kTrilinear  mip-map (Williams 1983): bilinear in the two levels bracketing the footprint's
//               level of detail, blended; isotropic, so it overblurs grazing footprints.
//   kEwa        elliptical weighted average (Heckbert 1989): a Gaussian over the footprint
//               ellipse on a mip level; anisotropic up to max_anisotropy.
#pragma once

#include <algorithm>

#include <glm/glm.hpp>

#include "renderer/core/named_values.h"
#include "textures/wrap_mode.h"

namespace mapray {

enum class TextureFilter { kNearest, kBilinear, kTrilinear, kEwa };
// Level 0 bilinear: what compare swaps every filter for (and supersamples at the reference spp).
inline constexpr TextureFilter kReferenceImageFilter = TextureFilter::kBilinear;
// Scene names, the default (trilinear) first.
const NamedValues<TextureFilter>& image_filter_names();

struct ImageSampling {
  TextureFilter filter = TextureFilter::kTrilinear;
  WrapMode wrap = WrapMode::kRepeat;
  glm::vec2 uv_scale{1.0f};
  // kEwa: the longest footprint axis over the shortest is capped here by lengthening the
  // shortest (which blurs across it) so the cost stays bounded. Must be in [1, 64].
  float max_anisotropy = 8.0f;
  // kTrilinear and kEwa: added to the selected level (log2 of the footprint); positive blurs,
  // negative sharpens (and aliases). For kEwa it scales the whole ellipse by 2^lod_bias, which
  // is the same level shift. Must be finite.
  float lod_bias = 0.0f;
};

// Texel index `i` folded into [0, n) by the wrap mode. Wrapping indices rather than uv makes the
// clamp and mirror seams exact on every level: a filter tap beyond an edge picks the texel the
// wrap mode names. Indices already inside (nearly every tap) return after one compare.
inline int wrap_texel_index(int i, int n, WrapMode mode) {
  if (static_cast<unsigned>(i) < static_cast<unsigned>(n)) return i;
  switch (mode) {
    case WrapMode::kClamp:
      return std::clamp(i, 0, n - 1);
    case WrapMode::kMirror: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
    case WrapMode::kRepeat:
    default: {
      const int m = i % n;
      return m < 0 ? m + n : m;
    }
  }
}

}  // namespace mapray
