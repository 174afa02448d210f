// uv checkerboard, point-sampled or box-filtered; see checkerboard.h for the method and its
// failure modes.
#include "textures/checkerboard.h"

#include <cmath>
#include <cstdint>

namespace mapray {

namespace {

// The parity of floor(s), in a way that cannot overflow: fmod keeps huge values meaningful
// (all floats beyond 2^24 are even integers, so their parity is 0 as fmod says).
int floor_parity(float s) {
  const double f = std::floor(double(s));
  const double m = std::fmod(f, 2.0);  // -1, 0 or 1
  return m != 0.0 ? 1 : 0;
}

// Antiderivative of the square wave that is +1 where floor(x) is even and -1 where it is odd:
// a triangle wave of period 2 rising on [0, 1) and falling on [1, 2).
double square_wave_integral(double x) {
  const double f = x - 2.0 * std::floor(0.5 * x);
  return f < 1.0 ? f : 2.0 - f;
}

// Mean of that square wave over [x - w/2, x + w/2].
double square_wave_mean(double x, double w) {
  if (!(w > 1e-9)) return floor_parity(float(x)) == 0 ? 1.0 : -1.0;
  if (!std::isfinite(w)) return 0.0;  // an unbounded footprint sees the average
  return (square_wave_integral(x + 0.5 * w) - square_wave_integral(x - 0.5 * w)) / w;
}

}  // namespace

CheckerboardTexture::CheckerboardTexture(glm::vec3 color_a, glm::vec3 color_b, glm::vec2 uv_scale,
                                         Filter filter)
    : color_a_(color_a), color_b_(color_b), uv_scale_(uv_scale), filter_(filter) {}

const NamedValues<CheckerboardTexture::Filter>& CheckerboardTexture::filter_names() {
  static const NamedValues<Filter> names = {{"box", Filter::kBox}, {"point", Filter::kPoint}};
  return names;
}

glm::vec3 CheckerboardTexture::filtered(const TextureQuery& query) const {
  if (filter_ == Filter::kPoint) return lookup(query.uv);
  // The box bounding the footprint parallelogram spanned by the two pixel steps.
  const glm::vec2 width = glm::abs(query.duv_dx) + glm::abs(query.duv_dy);
  // An unbounded footprint has no finite centre; the sample stands in for it.
  glm::vec2 centre = query.footprint_centre_uv();
  if (!std::isfinite(centre.x) || !std::isfinite(centre.y)) centre = query.uv;
  return box_filtered(centre, width);
}

glm::vec3 CheckerboardTexture::box_filtered(glm::vec2 uv, glm::vec2 width) const {
  const glm::vec2 s = uv * uv_scale_;
  // A scaled uv past float's range has no square: it reads the board's mean.
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) return 0.5f * (color_a_ + color_b_);
  const glm::vec2 w = width * glm::abs(uv_scale_);
  const double product =
      square_wave_mean(double(s.x), double(w.x)) * square_wave_mean(double(s.y), double(w.y));
  // Inside one square the colour is exact, not a rounded blend.
  if (product >= 1.0) return color_a_;
  if (product <= -1.0) return color_b_;
  return 0.5f * (color_a_ + color_b_) + (0.5f * float(product)) * (color_a_ - color_b_);
}

glm::vec3 CheckerboardTexture::lookup(glm::vec2 uv) const {
  const glm::vec2 s = uv * uv_scale_;
  if (!std::isfinite(s.x) || !std::isfinite(s.y)) return 0.5f * (color_a_ + color_b_);
  return (floor_parity(s.x) ^ floor_parity(s.y)) == 0 ? color_a_ : color_b_;
}

}  // namespace mapray
