// An image texture with nearest, bilinear, trilinear (mip-mapped) or EWA lookups.
//
// Method: uv (times uv_scale) maps to continuous texel coordinates with texel centres at
// half-integers; every tap's texel index is wrapped per level (repeat, clamp or mirror). uv (0,0)
// is the top-left corner of the image and v grows downwards, as in glTF and most image files
// (row 0 is the top row), so no flip is applied anywhere. The footprint is the query's duv_dx and
// duv_dy (times uv_scale) in level-0 texels, a = duv_dx * size0 and b = duv_dy * size0.
//   nearest:   the level-0 texel under uv.
//   bilinear:  the four surrounding level-0 texels blended bilinearly.
//   trilinear: mip-mapping (Williams 1983; the lecture's mip-mapping slides: minified textures
//              alias, so store prefiltered levels of detail and interpolate in (u, v, level)).
//              level = log2(max(|a|, |b|)) + lod_bias clamped to [0, levels - 1]; bilinear on
//              the two levels around it, blended by its fraction, so the result is continuous
//              in the level. The pyramid is the box-filtered one of mip_pyramid.h.
//   ewa:       Heckbert's elliptical weighted average (Heckbert 1989; pbrt-v4's texture
//              filtering chapter for reference) over the ellipse spanned by a and b, minor axis
//              lengthened to major / max_anisotropy, on the level log2(minor) + lod_bias where
//              the minor radius is 1-2 texels; like trilinear it blends the two levels around
//              that level (continuous in the level, no bands where the level changes; the coarser
//              level has a quarter of the texels, so blending costs ~25% more than one level).
// Trilinear and EWA centre on the footprint (TextureQuery::footprint_centre_uv: a jittered
// sample's stratum), nearest and bilinear stay at the sample's uv. A zero footprint selects
// level 0, an infinite one the 1x1 level (the image mean); NaN derivatives count as zero (the
// unfiltered lookup) and a footprint centre that is not finite falls back to the sample's uv, so
// a broken footprint never makes NaN.
// A non-finite uv does give NaN, so a broken uv upstream shows up instead of a plausible colour.
//
// Memory: level 0 as linear RGB floats (12 bytes a texel, three times an 8-bit file), plus the
// coarser levels (1/3 more for a square power-of-two image) for trilinear and EWA only.
//
// Known failure modes: nearest and bilinear ignore the footprint, so a minified texture aliases
// (moire, sparkle) unless the pixel is supersampled; bilinear shows its grid as blocky diamonds
// under strong magnification. Trilinear is isotropic: the level follows the longer footprint
// axis, so anisotropic footprints (a floor at grazing angles) are overblurred along the shorter
// one; it also inherits the box pyramid's leaks and, on non-power-of-two sizes, a level whose
// texel is not exactly 2^l level-0 texels. EWA's cost grows with the anisotropy (about 4x
// trilinear's at 1:1, 20x at 8:1 in tests/bench/texture_bench.cpp), footprints beyond
// max_anisotropy are blurred across their minor axis like trilinear's, its Gaussian on a
// box-filtered level is ~15% wider than trilinear for isotropic footprints, and under
// magnification it is a radius-one-texel Gaussian, a little softer than bilinear. Both mip-mapped
// filters assume the footprint is an affine image of the pixel (first-order ray differentials),
// and a repeat texture that is not seamless bleeds its opposite edges together on coarse levels.
#pragma once

#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "renderer/core/image.h"
#include "textures/color_space.h"
#include "textures/ewa.h"
#include "textures/mip_pyramid.h"
#include "textures/texture.h"
#include "textures/texture_filter.h"
#include "textures/wrap_mode.h"

namespace mapray {

class ImageTexture : public Texture {
 public:
  // `linear` holds linear values: 1 channel is grey, 2 grey + alpha, 3 RGB, 4 or more RGB + extra
  // channels; alpha and extra channels are dropped. The pyramid is built only for kTrilinear and
  // kEwa. Throws std::invalid_argument when the image is empty, max_anisotropy is outside
  // [1, 64] or lod_bias is not finite.
  ImageTexture(const Image& linear, const ImageSampling& sampling);
  // Level-0 bilinear, as before mip-maps existed (the glTF loader's textures use it).
  ImageTexture(const Image& linear, WrapMode wrap, glm::vec2 uv_scale = glm::vec2(1.0f));

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override {
    for (size_t i = 0; i < queries.size(); ++i) out[i] = filtered(queries[i]);
  }
  // One query, with the texture's filter.
  glm::vec3 filtered(const TextureQuery& query) const;
  // The continuous level eval uses: 0 for nearest and bilinear, in [0, levels - 1] otherwise.
  float level(const TextureQuery& query) const override;
  // One texel of the level `level` selects (level 0 for nearest and bilinear), in uv.
  glm::vec2 difference_step(const TextureQuery& query) const override;
  bool uses_footprint() const override {
    return sampling_.filter == TextureFilter::kTrilinear || sampling_.filter == TextureFilter::kEwa;
  }
  // Level 0 plus the levels built; level 0 is held once.
  size_t memory_bytes() const override { return pyramid_.memory_bytes(); }

  // Bilinear lookup of level 0 at uv (uv_scale is applied first), footprint ignored.
  glm::vec3 lookup(glm::vec2 uv) const;
  // Trilinear lookup at a given continuous level (clamped to the pyramid); level 0 alone when
  // the pyramid was not built.
  glm::vec3 lookup_level(glm::vec2 uv, float level) const;

  int width() const { return pyramid_.width(0); }
  int height() const { return pyramid_.height(0); }
  WrapMode wrap() const { return sampling_.wrap; }
  const ImageSampling& sampling() const { return sampling_; }
  const MipPyramid& pyramid() const { return pyramid_; }
  // The stored level-0 texel; x and y must be inside the image.
  const glm::vec3& texel(int x, int y) const { return pyramid_.texel(0, x, y); }

 private:
  glm::vec3 nearest(glm::vec2 s) const;
  glm::vec3 bilinear(int level, glm::vec2 s) const;
  glm::vec3 trilinear(glm::vec2 s, float level) const;
  glm::vec3 ewa(glm::vec2 s, const TextureQuery& query) const;
  float trilinear_level(const TextureQuery& query) const;
  // The footprint ellipse in level-0 texels (lod_bias and the anisotropy clamp applied) and the
  // level EWA filters it on.
  EwaEllipse ewa_footprint(const TextureQuery& query) const;
  float ewa_level(const EwaEllipse& ellipse) const;
  // The footprint vectors in level-0 texels, NaN components zeroed.
  void footprint_texels(const TextureQuery& query, glm::vec2& a, glm::vec2& b) const;

  ImageSampling sampling_;
  MipPyramid pyramid_;
  float lod_scale_ = 1.0f;        // 2^lod_bias, EWA's footprint scale
  float ewa_clamp_reach_ = 1.0f;  // image sizes beyond an edge an EWA ellipse can reach
};

// Image textures are albedos: a texel that is not finite is an error (IoError naming the texel),
// and values outside 0..1 are clamped with one warning (renderer/core/warnings.h) per image.
void require_albedo_texels(Image& image, const std::string& path);

// Reads an image file into an ImageTexture, its texels checked by require_albedo_texels.
// Colour space: auto decodes sRGB from integer formats (8/16-bit PNG, JPEG, TIFF) and keeps
// float formats (EXR, HDR) linear; srgb or linear forces one. Throws IoError naming the path
// when the file cannot be read.
std::shared_ptr<ImageTexture> load_image_texture(const std::string& path, ColorSpace colorspace,
                                                 const ImageSampling& sampling);

}  // namespace mapray
