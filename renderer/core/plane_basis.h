// Least-squares coordinates in the plane of two vectors: a footprint in barycentric or uv
// steps, a point's offset in a footprint's axes.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace mapray {

// Coordinates (a, b) of vectors d = a e1 + b e2 in the plane of e1 and e2.
// Degenerate axes give zeros: no footprint rather than NaN.
class PlaneBasis {
 public:
  PlaneBasis(const glm::vec3& e1, const glm::vec3& e2) : e1_(e1), e2_(e2) {
    a11_ = glm::dot(e1, e1), a12_ = glm::dot(e1, e2), a22_ = glm::dot(e2, e2);
    float det = a11_ * a22_ - a12_ * a12_;
    if (std::abs(det) > 1e-20f * a11_ * a22_ && std::isfinite(det)) inv_det_ = 1.0f / det;
  }
  glm::vec2 coordinates(const glm::vec3& d) const {
    float r1 = glm::dot(e1_, d), r2 = glm::dot(e2_, d);
    return glm::vec2((a22_ * r1 - a12_ * r2) * inv_det_, (a11_ * r2 - a12_ * r1) * inv_det_);
  }

 private:
  glm::vec3 e1_, e2_;
  float a11_, a12_, a22_;
  float inv_det_ = 0.0f;
};

}  // namespace mapray
