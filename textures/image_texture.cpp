// Nearest, bilinear, trilinear and EWA image lookups; see image_texture.h for the methods and
// their failure modes, mip_pyramid.h for the pyramid and ewa.h for the elliptical filter.
#include "textures/image_texture.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>


#include "renderer/core/errors.h"
#include "renderer/core/text.h"
#include "renderer/core/warnings.h"
#include "textures/ewa.h"

namespace mapray {

namespace {

constexpr float kMinAnisotropy = 1.0f;
constexpr float kMaxAnisotropy = 64.0f;

// How many image sizes beyond an edge an EWA ellipse can reach: on level l its major radius is
// below max_anisotropy 2^(l + 1) level-0 texels (the level comes from the minor radius), and
// 2^(l + 1) <= max(w, h) on every level but the 1x1 one (never walked), so it reaches at most
// max_anisotropy max(w, h) / min(w, h) image sizes, plus the one-texel floor (at most one image
// size); doubled for margin. Clamp coordinates farther out see only edge texels, so they may be
// pulled in to here, keeping texel indices small; a whole number of image sizes, so the pulled-in
// coordinate keeps its phase on every level's texel grid (the same weights).
float ewa_clamp_reach(int width, int height, float max_anisotropy) {
  const float aspect = float(std::max(width, height)) / float(std::min(width, height));
  return std::ceil(2.0f * max_anisotropy * aspect + 2.0f);
}

// Brings a texture coordinate into a small range with the same wrapped value, so the later
// float-to-int conversion cannot overflow and large tiling factors keep their precision.
// `clamp_reach`: how far outside [0, 1] a clamped coordinate must stay distinct (a bilinear tap
// reaches at most one texel, at most one image width, beyond its sample).
float reduce_coordinate(float s, WrapMode mode, float clamp_reach = 1.0f) {
  switch (mode) {
    case WrapMode::kClamp:
      return std::clamp(s, -clamp_reach, 1.0f + clamp_reach);
    case WrapMode::kMirror:
      return s - 2.0f * std::floor(0.5f * s);  // the mirror period is 2
    case WrapMode::kRepeat:
    default:
      return s - std::floor(s);
  }
}

// `level` clamped to [0, top]; NaN (an undefined footprint) gives 0, the unfiltered lookup.
float clamp_level(float level, int top) {
  if (!(level > 0.0f)) return 0.0f;
  return std::min(level, float(top));
}

// 0 for NaN, so a half-broken footprint keeps its valid part.
float finite_or_zero(float v) {
  return std::isnan(v) ? 0.0f : v;
}

bool uses_pyramid(TextureFilter filter) {
  return filter == TextureFilter::kTrilinear || filter == TextureFilter::kEwa;
}

const ImageSampling& validated(const ImageSampling& sampling) {
  if (!(sampling.max_anisotropy >= kMinAnisotropy && sampling.max_anisotropy <= kMaxAnisotropy)) {
    throw std::invalid_argument("ImageTexture: max_anisotropy must be in [1, 64]");
  }
  if (!std::isfinite(sampling.lod_bias)) {
    throw std::invalid_argument("ImageTexture: lod_bias must be finite");
  }
  return sampling;
}

}  // namespace

const NamedValues<TextureFilter>& image_filter_names() {
  static const NamedValues<TextureFilter> names = {{"trilinear", TextureFilter::kTrilinear},
                                                   {"bilinear", TextureFilter::kBilinear},
                                                   {"nearest", TextureFilter::kNearest},
                                                   {"ewa", TextureFilter::kEwa}};
  return names;
}

ImageTexture::ImageTexture(const Image& linear, const ImageSampling& sampling)
    : sampling_(validated(sampling)),
      pyramid_(linear, uses_pyramid(sampling.filter) ? MipPyramid::Levels::kAll
                                                     : MipPyramid::Levels::kBaseOnly),
      lod_scale_(std::exp2(sampling.lod_bias)),
      ewa_clamp_reach_(
          ewa_clamp_reach(pyramid_.width(0), pyramid_.height(0), sampling.max_anisotropy)) {}

ImageTexture::ImageTexture(const Image& linear, WrapMode wrap, glm::vec2 uv_scale)
    : ImageTexture(
          linear,
          ImageSampling{.filter = TextureFilter::kBilinear, .wrap = wrap, .uv_scale = uv_scale}) {}

glm::vec3 ImageTexture::filtered(const TextureQuery& query) const {
  // Footprint filters integrate over the footprint, so they centre on it; point lookups
  // (nearest, bilinear) stay at the sample. A broken footprint (NaN or infinite derivatives: the
  // centre is then not finite) stays at the sample too, so it never turns a valid uv into NaN.
  // A centre that the scale carries beyond the float range (a uv just past 1 times a scale near
  // the float maximum) falls back to the sample too.
  glm::vec2 s = query.uv * sampling_.uv_scale;
  if (uses_pyramid(sampling_.filter)) {
    const glm::vec2 centred = query.footprint_centre_uv() * sampling_.uv_scale;
    if (std::isfinite(centred.x) && std::isfinite(centred.y)) s = centred;
  }
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
    // A broken uv upstream shows up as NaN pixels instead of a plausible colour.
    return glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
  const WrapMode wrap = sampling_.wrap;
  switch (sampling_.filter) {
    case TextureFilter::kNearest:
      return nearest({reduce_coordinate(s.x, wrap), reduce_coordinate(s.y, wrap)});
    case TextureFilter::kBilinear:
      return bilinear(0, {reduce_coordinate(s.x, wrap), reduce_coordinate(s.y, wrap)});
    case TextureFilter::kTrilinear:
      return trilinear({reduce_coordinate(s.x, wrap), reduce_coordinate(s.y, wrap)},
                       trilinear_level(query));
    case TextureFilter::kEwa:
      return ewa({reduce_coordinate(s.x, wrap, ewa_clamp_reach_),
                  reduce_coordinate(s.y, wrap, ewa_clamp_reach_)},
                 query);
  }
  return bilinear(0, {reduce_coordinate(s.x, wrap), reduce_coordinate(s.y, wrap)});
}

glm::vec2 ImageTexture::difference_step(const TextureQuery& query) const {
  const float texels = std::exp2(level(query));
  const glm::vec2 size(static_cast<float>(width()), static_cast<float>(height()));
  return texels / (size * glm::abs(sampling_.uv_scale));
}

float ImageTexture::level(const TextureQuery& query) const {
  switch (sampling_.filter) {
    case TextureFilter::kTrilinear:
      return trilinear_level(query);
    case TextureFilter::kEwa:
      return ewa_level(ewa_footprint(query));
    case TextureFilter::kNearest:
    case TextureFilter::kBilinear:
      break;
  }
  return 0.0f;
}

glm::vec3 ImageTexture::lookup(glm::vec2 uv) const {
  const glm::vec2 s = uv * sampling_.uv_scale;
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
    return glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
  const WrapMode wrap = sampling_.wrap;
  return bilinear(0, {reduce_coordinate(s.x, wrap), reduce_coordinate(s.y, wrap)});
}

glm::vec3 ImageTexture::lookup_level(glm::vec2 uv, float level) const {
  const glm::vec2 s = uv * sampling_.uv_scale;
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
    return glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
  const WrapMode wrap = sampling_.wrap;
  return trilinear({reduce_coordinate(s.x, wrap), reduce_coordinate(s.y, wrap)},
                   clamp_level(level, pyramid_.levels() - 1));
}

void ImageTexture::footprint_texels(const TextureQuery& query, glm::vec2& a, glm::vec2& b) const {
  const glm::vec2 texels_per_uv =
      sampling_.uv_scale * glm::vec2(float(pyramid_.width(0)), float(pyramid_.height(0)));
  a = query.duv_dx * texels_per_uv;
  b = query.duv_dy * texels_per_uv;
  a = {finite_or_zero(a.x), finite_or_zero(a.y)};
  b = {finite_or_zero(b.x), finite_or_zero(b.y)};
}

float ImageTexture::trilinear_level(const TextureQuery& query) const {
  glm::vec2 a, b;
  footprint_texels(query, a, b);
  // log2 of the longer axis: squared lengths save the square roots (0.5 log2 of the square). A
  // length beyond float range squares to infinity, which clamps to the coarsest level.
  const float longest_sq = std::max(glm::dot(a, a), glm::dot(b, b));
  return clamp_level(0.5f * std::log2(longest_sq) + sampling_.lod_bias, pyramid_.levels() - 1);
}

glm::vec3 ImageTexture::nearest(glm::vec2 s) const {
  const TexelGrid grid = pyramid_.grid(0);
  const WrapMode wrap = sampling_.wrap;
  const int x = wrap_texel_index(int(std::floor(s.x * float(grid.width))), grid.width, wrap);
  const int y = wrap_texel_index(int(std::floor(s.y * float(grid.height))), grid.height, wrap);
  return grid.at(x, y);
}

glm::vec3 ImageTexture::bilinear(int level, glm::vec2 s) const {
  const TexelGrid grid = pyramid_.grid(level);
  const WrapMode wrap = sampling_.wrap;
  // Texel centres sit at half-integers: texel i covers [i, i + 1) in x = s * width.
  const float x = s.x * float(grid.width) - 0.5f;
  const float y = s.y * float(grid.height) - 0.5f;
  const float x_floor = std::floor(x);
  const float y_floor = std::floor(y);
  const float fx = x - x_floor;
  const float fy = y - y_floor;
  const int xi = int(x_floor);
  const int yi = int(y_floor);
  const int x0 = wrap_texel_index(xi, grid.width, wrap);
  const int x1 = wrap_texel_index(xi + 1, grid.width, wrap);
  const glm::vec3* row0 = grid.row(wrap_texel_index(yi, grid.height, wrap));
  const glm::vec3* row1 = grid.row(wrap_texel_index(yi + 1, grid.height, wrap));
  const glm::vec3 top = glm::mix(row0[x0], row0[x1], fx);
  const glm::vec3 bottom = glm::mix(row1[x0], row1[x1], fx);
  return glm::mix(top, bottom, fy);
}

glm::vec3 ImageTexture::trilinear(glm::vec2 s, float level) const {
  const int fine = int(level);  // level is clamped to [0, levels - 1]
  const float t = level - float(fine);
  const glm::vec3 c = bilinear(fine, s);
  if (t <= 0.0f || fine + 1 >= pyramid_.levels()) return c;
  return glm::mix(c, bilinear(fine + 1, s), t);
}

EwaEllipse ImageTexture::ewa_footprint(const TextureQuery& query) const {
  glm::vec2 a, b;
  footprint_texels(query, a, b);
  return ewa_ellipse(lod_scale_ * a, lod_scale_ * b, sampling_.max_anisotropy);
}

float ImageTexture::ewa_level(const EwaEllipse& e) const {
  // The level where the minor radius is 1 to 2 texels (a zero radius: log2 is -inf, level 0).
  return clamp_level(std::log2(e.minor_radius), pyramid_.levels() - 1);
}

glm::vec3 ImageTexture::ewa(glm::vec2 s, const TextureQuery& query) const {
  const EwaEllipse e = ewa_footprint(query);
  const int top = pyramid_.levels() - 1;
  const float level = ewa_level(e);
  // The coarsest level is 1x1 (the image mean): every filter over it returns that texel.
  if (level >= float(top)) return pyramid_.texel(top, 0, 0);
  const glm::vec2 size0(float(pyramid_.width(0)), float(pyramid_.height(0)));
  const auto on_level = [&](int l) {
    if (l == top) return pyramid_.texel(top, 0, 0);
    const TexelGrid grid = pyramid_.grid(l);
    const glm::vec2 scale = glm::vec2(float(grid.width), float(grid.height)) / size0;
    return ewa_average(grid, scale, s, e, sampling_.wrap);
  };
  const int fine = int(level);
  const float t = level - float(fine);
  const glm::vec3 c = on_level(fine);
  if (t <= 0.0f) return c;
  return glm::mix(c, on_level(fine + 1), t);
}

void require_albedo_texels(Image& image, const std::string& path) {
  const std::vector<std::string>& names = image.channel_names();
  const int channels = image.channels();
  size_t clamped = 0;
  float lowest = 0.0f, highest = 1.0f;
  std::vector<float>& data = image.data();
  for (size_t i = 0; i < data.size(); ++i) {
    float& v = data[i];
    if (!std::isfinite(v)) {
      const size_t texel = i / size_t(channels);
      throw IoError(path, "texel (" + std::to_string(texel % size_t(image.width())) + ", " +
                              std::to_string(texel / size_t(image.width())) + ") channel " +
                              names[i % size_t(channels)] + " is " + format_number(v) +
                              "; an albedo texture must hold finite values");
    }
    if (v >= 0.0f && v <= 1.0f) continue;
    ++clamped;
    lowest = std::min(lowest, v);
    highest = std::max(highest, v);
    v = std::clamp(v, 0.0f, 1.0f);
  }
  if (clamped == 0) return;
  report_warning("texture " + path + ": " + std::to_string(clamped) + " texel value" +
                 (clamped == 1 ? "" : "s") + " outside 0..1 (" + format_number(lowest) + " to " +
                 format_number(highest) + ") clamped to 0..1, as an albedo must be");
}

std::shared_ptr<ImageTexture> load_image_texture(const std::string& path, ColorSpace colorspace,
                                                 const ImageSampling& sampling) {
  bool float_samples = false;
  Image image = read_image(path, &float_samples);
  // Files with named colour channels may carry others (alpha, AOVs) in any position.
  if (image.channel_index("R") >= 0 && image.channel_index("G") >= 0 &&
      image.channel_index("B") >= 0) {
    image = image.select({"R", "G", "B"});
  }
  bool decode_srgb = false;
  switch (colorspace) {
    case ColorSpace::kAuto:
      decode_srgb = !float_samples;
      break;
    case ColorSpace::kSrgb:
      decode_srgb = true;
      break;
    case ColorSpace::kLinear:
      decode_srgb = false;
      break;
  }
  if (decode_srgb) {
    for (float& v : image.data()) v = srgb_to_linear(v);
  }
  require_albedo_texels(image, path);
  return std::make_shared<ImageTexture>(image, sampling);
}

}  // namespace mapray
