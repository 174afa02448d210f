// Distance visualisation (the lecture's linear mapping "can be used to visualise distance from
// objects; mapping of distances from laser range data"): the distance d of each point from a
// reference point, plane or object, shown as a colour ramp over `range` with contour lines
// every `interval`.
//
// Method: d = |p - point|, n . p + c for a plane (signed; n unit), or |p - q| for an object,
// q the closest point of its surface (renderer/core/closest_point.h: an analytic sphere's own,
// else its triangles'). The ramp is piecewise
// linear over its colours, spread evenly over range, clamped outside it. A contour line is the
// band |d - k interval| < line_width / 2 for every integer k, drawn in line_color over the ramp.
//   point: ramp and lines at the sample (the reference, supersampled);
//   box:   the lines' coverage averaged over the pixel footprint, in closed form: the footprint
//          spans d +- (wx + wy) / 2 with wx = |grad d . dp_dx| and wy = |grad d . dp_dy|, and d
//          is spread over it as the convolution of two boxes of widths wx and wy; the mean of
//          the periodic band over that trapezoid is a second difference of the band's second
//          antiderivative. Far away (a footprint wider than the interval) the lines fade to their
//          mean tint, line_width / interval, instead of aliasing or vanishing. The ramp is read
//          at the footprint's centre.
// Known failure modes: d and grad d are taken at the footprint's centre, so a footprint across
// a point's neighbourhood (where d turns) is filtered as if d were linear over it; the ramp
// itself is not filtered (it is smooth).
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/closest_point.h"
#include "renderer/core/named_values.h"
#include "textures/texture.h"

namespace mapray {

class DistanceTexture final : public Texture {
 public:
  enum class Filter { kBox, kPoint };
  static constexpr Filter kReferenceFilter = Filter::kPoint;
  static const NamedValues<Filter>& filter_names();  // the default (box) first

  enum class From { kPoint, kPlane, kObject };
  struct Params {
    From from = From::kPoint;
    glm::vec3 point{0.0f};
    glm::vec4 plane{0.0f, 1.0f, 0.0f, 0.0f};  // n (unit) and c: d = n . p + c
    glm::vec2 range{0.0f, 10.0f};
    std::vector<glm::vec3> ramp;  // at least one colour
    float interval = 1.0f;        // 0: no lines
    float line_width = 0.05f;     // below interval
    glm::vec3 line_color{0.0f};
  };
  DistanceTexture(const Params& params, Filter filter);
  // From::kObject: the object's surface, once it is built (until then every distance is 0).
  void set_object(std::shared_ptr<const ClosestSurface> object) { object_ = std::move(object); }

  void eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const override;
  bool uses_footprint() const override { return filter_ == Filter::kBox; }
  size_t memory_bytes() const override { return object_ ? object_->memory_bytes() : 0; }

  float distance(const glm::vec3& p) const;
  glm::vec3 ramp(float d) const;
  // The share of the footprint the lines cover around d, for a footprint of widths wx and wy
  // in distance (0, 0: the band at d itself, 0 or 1).
  double line_coverage(double d, double wx, double wy) const;

 private:
  // distance(p) and its gradient there (unit, or zero where it has none).
  float distance(const glm::vec3& p, glm::vec3& gradient) const;
  // The first and second antiderivatives of the band (1 on the lines, 0 between), up to
  // constants (only their differences are read).
  double band_integral1(double d) const;
  double band_integral2(double d) const;

  Params params_;
  Filter filter_;
  std::shared_ptr<const ClosestSurface> object_;
};

}  // namespace mapray
