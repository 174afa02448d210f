#include "textures/linear/distance_texture.h"

#include <algorithm>
#include <cmath>

namespace mapray {

namespace {

// Footprint widths below this share of the interval count as none: a second difference over
// them would lose its digits.
constexpr double kPointWidth = 1e-6;

}  // namespace

const NamedValues<DistanceTexture::Filter>& DistanceTexture::filter_names() {
  static const NamedValues<Filter> names = {{"box", Filter::kBox}, {"point", Filter::kPoint}};
  return names;
}

DistanceTexture::DistanceTexture(const Params& params, Filter filter)
    : params_(params), filter_(filter) {}

float DistanceTexture::distance(const glm::vec3& p) const {
  switch (params_.from) {
    case From::kPlane:
      return glm::dot(glm::vec3(params_.plane), p) + params_.plane.w;
    case From::kObject:
      return object_ ? glm::length(p - object_->closest(p)) : 0.0f;
    case From::kPoint:
    default:
      return glm::length(p - params_.point);
  }
}

float DistanceTexture::distance(const glm::vec3& p, glm::vec3& gradient) const {
  if (params_.from == From::kPlane) {
    gradient = glm::vec3(params_.plane);
    return distance(p);
  }
  const glm::vec3 from =
      params_.from == From::kObject ? (object_ ? object_->closest(p) : p) : params_.point;
  const glm::vec3 v = p - from;
  const float length = glm::length(v);
  gradient = length > 0.0f ? v / length : glm::vec3(0.0f);
  return length;
}

glm::vec3 DistanceTexture::ramp(float d) const {
  const std::vector<glm::vec3>& colours = params_.ramp;
  if (colours.size() == 1) return colours[0];
  if (std::isnan(d)) d = params_.range.x;  // no distance: the ramp's start, not undefined
  const float span = params_.range.y - params_.range.x;
  const float x = std::clamp((d - params_.range.x) / span, 0.0f, 1.0f) * float(colours.size() - 1);
  const size_t i = std::min(size_t(x), colours.size() - 2);
  return glm::mix(colours[i], colours[i + 1], x - float(i));
}

double DistanceTexture::band_integral1(double d) const {
  // With x = d + w/2 the lines are [k I, k I + w) (x = n I + r): n whole bands and a part.
  const double period = params_.interval, width = params_.line_width;
  const double x = d + 0.5 * width;
  const double n = std::floor(x / period), r = x - n * period;
  return n * width + std::min(r, width);
}

double DistanceTexture::band_integral2(double d) const {
  // The integral of band_integral1: over period k it is k w I + w I - w^2 / 2, summed over the
  // n whole periods, plus the part of the last one.
  const double period = params_.interval, width = params_.line_width;
  const double x = d + 0.5 * width;
  const double n = std::floor(x / period), r = x - n * period;
  const double whole =
      width * period * n * (n - 1.0) / 2.0 + n * (width * period - 0.5 * width * width);
  const double part =
      n * width * r + (r < width ? 0.5 * r * r : 0.5 * width * width + width * (r - width));
  return whole + part;
}

double DistanceTexture::line_coverage(double d, double wx, double wy) const {
  if (!(params_.interval > 0.0f)) return 0.0;
  const double period = params_.interval;
  // An unbounded footprint (or distance) covers every line alike: their mean tint.
  if (std::isinf(wx) || std::isinf(wy) || !std::isfinite(d)) return params_.line_width / period;
  // Whole periods change nothing: keep d near zero, where the antiderivatives keep their digits.
  d -= period * std::round(d / period);
  // A NaN width counts as none, so a half-broken footprint keeps its valid part.
  const double x = std::isnan(wx) ? 0.0 : wx, y = std::isnan(wy) ? 0.0 : wy;
  const double a = std::max(x, y), b = std::min(x, y);
  if (!(a >= kPointWidth * period))  // a point: on a line or not
    return std::abs(d) < 0.5 * params_.line_width ? 1.0 : 0.0;
  double mean;
  // The second difference loses about eps a / b of its digits: narrow ones take one box.
  if (b < kPointWidth * std::max(a, period)) {  // one box: a first difference of F1
    mean = (band_integral1(d + 0.5 * a) - band_integral1(d - 0.5 * a)) / a;
  } else {  // two boxes' convolution: a second difference of the second antiderivative
    mean = (band_integral2(d + 0.5 * (a + b)) - band_integral2(d + 0.5 * (a - b)) -
            band_integral2(d - 0.5 * (a - b)) + band_integral2(d - 0.5 * (a + b))) /
           (a * b);
  }
  return std::clamp(mean, 0.0, 1.0);
}

void DistanceTexture::eval_rgb(std::span<const TextureQuery> queries,
                               std::span<glm::vec3> out) const {
  for (size_t i = 0; i < queries.size(); ++i) {
    const TextureQuery& q = queries[i];
    if (filter_ == Filter::kPoint) {
      const float d = distance(q.p);
      out[i] = glm::mix(ramp(d), params_.line_color, float(line_coverage(d, 0.0, 0.0)));
      continue;
    }
    glm::vec3 centre = q.p + q.to_footprint_centre.x * q.dp_dx + q.to_footprint_centre.y * q.dp_dy;
    if (!std::isfinite(centre.x + centre.y + centre.z)) centre = q.p;  // a broken footprint
    glm::vec3 g;
    const float d = distance(centre, g);
    const double coverage =
        line_coverage(d, std::abs(glm::dot(g, q.dp_dx)), std::abs(glm::dot(g, q.dp_dy)));
    out[i] = glm::mix(ramp(d), params_.line_color, float(coverage));
  }
}

}  // namespace mapray
