// A sinusoidal height field, point-sampled or box-filtered; see sine_texture.h.
#include "textures/sine_texture.h"

#include <cmath>

namespace mapray {

SineTexture::SineTexture(const Wave& wave, glm::vec2 uv_scale, Filter filter)
    : wave_(wave), uv_scale_(uv_scale), filter_(filter) {}

const NamedValues<SineTexture::Filter>& SineTexture::filter_names() {
  static const NamedValues<Filter> names = {{"box", Filter::kBox}, {"point", Filter::kPoint}};
  return names;
}

const NamedValues<SineTexture::Axis>& SineTexture::axis_names() {
  static const NamedValues<Axis> names = {{"u", Axis::kU}, {"v", Axis::kV}};
  return names;
}

float SineTexture::coordinate(glm::vec2 uv) const {
  return wave_.axis == Axis::kU ? uv.x * uv_scale_.x : uv.y * uv_scale_.y;
}

float SineTexture::point(glm::vec2 uv) const {
  // The angle in double: k * s grows large on a tiled plane, and float would lose the phase
  // there (s itself is the float uv times the scale).
  const double angle = double(wave_.wavenumber) * double(coordinate(uv)) + double(wave_.phase);
  return static_cast<float>(double(wave_.amplitude) * std::sin(angle));
}

float SineTexture::box_filtered(glm::vec2 uv, float width) const {
  const float scale = wave_.axis == Axis::kU ? uv_scale_.x : uv_scale_.y;
  const double half = 0.5 * double(wave_.wavenumber) * double(width) * std::abs(double(scale));
  if (!std::isfinite(half)) return 0.0f;  // an unbounded footprint sees the mean
  const double sinc = half > 1e-6 ? std::sin(half) / half : 1.0;
  return static_cast<float>(double(point(uv)) * sinc);
}

float SineTexture::height(const TextureQuery& query) const {
  if (filter_ == Filter::kPoint) return point(query.uv);
  const glm::vec2 extent = glm::abs(query.duv_dx) + glm::abs(query.duv_dy);
  glm::vec2 centre = query.footprint_centre_uv();
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y)) centre = query.uv;
  return box_filtered(centre, wave_.axis == Axis::kU ? extent.x : extent.y);
}

}  // namespace mapray
