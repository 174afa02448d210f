#include "renderer/core/camera.h"

#include <algorithm>
#include <cmath>

namespace mapray {

CameraFrame CameraFrame::look_at(const glm::vec3& position, const glm::vec3& target,
                                 const glm::vec3& up) {
  CameraFrame f;
  f.position = position;
  f.forward = glm::normalize(target - position);
  f.right = glm::normalize(glm::cross(f.forward, up));
  f.up = glm::cross(f.right, f.forward);
  return f;
}

Camera::Camera(Projection projection, const CameraFrame& frame, float fov_or_height, int width,
               int height)
    : projection_(projection), frame_(frame), width_(width), height_(height) {
  // The film spans [-half_w, half_w] x [-half_h, half_h] at unit distance (perspective) or in
  // world units (orthographic).
  float half_h = projection == Projection::kPerspective
                     ? std::tan(glm::radians(fov_or_height) * 0.5f)
                     : fov_or_height * 0.5f;
  pixel_ = 2.0f * half_h / static_cast<float>(height);
  step_x_ = frame.right * pixel_;
  step_y_ = -frame.up * pixel_;
}

RayCone Camera::cone(const Ray& ray) const {
  RayCone cone;
  cone.valid = true;
  if (projection_ == Projection::kPerspective) {
    const float cos_off_axis = std::max(glm::dot(ray.direction, frame_.forward), 0.0f);
    // Small-angle: atan(pixel) ~ pixel at these sizes.
    cone.spread = pixel_ * cos_off_axis * std::sqrt(cos_off_axis);
  } else {
    cone.width = pixel_;
  }
  return cone;
}

RayDifferential Camera::differential(float x, float y) const {
  RayDifferential diff;
  diff.valid = true;
  if (projection_ == Projection::kOrthographic) {
    diff.dorigin_dx = step_x_;
    diff.dorigin_dy = step_y_;
    return diff;
  }
  // d = D / |D|  =>  dd = (dD (D.D) - D (D.dD)) / |D|^3  (Igehy eq. 12).
  glm::vec3 unnormalised = frame_.forward + film_vector(x, y);
  float dd = glm::dot(unnormalised, unnormalised);
  float scale = 1.0f / (dd * std::sqrt(dd));
  auto derive = [&](const glm::vec3& step) {
    return (step * dd - unnormalised * glm::dot(unnormalised, step)) * scale;
  };
  diff.ddirection_dx = derive(step_x_);
  diff.ddirection_dy = derive(step_y_);
  return diff;
}

bool Camera::may_see_segment(const glm::vec3& a, const glm::vec3& b, float margin_pixels) const {
  const float half_w = (0.5f * float(width_) + margin_pixels) * pixel_;
  const float half_h = (0.5f * float(height_) + margin_pixels) * pixel_;
  auto outside = [&](const glm::vec3& p) {  // a bit per side: behind, -x, +x, -y, +y
    const glm::vec3 d = p - frame_.position;
    const float z = glm::dot(d, frame_.forward);
    const float scale = projection_ == Projection::kPerspective ? z : 1.0f;
    const float x = glm::dot(d, frame_.right), y = glm::dot(d, frame_.up);
    return (z <= 0.0f ? 1 : 0) | (x < -half_w * scale ? 2 : 0) | (x > half_w * scale ? 4 : 0) |
           (y < -half_h * scale ? 8 : 0) | (y > half_h * scale ? 16 : 0);
  };
  return (outside(a) & outside(b)) == 0;
}

float Camera::projected_pixels(const glm::vec3& a, const glm::vec3& b) const {
  const glm::vec3 da = a - frame_.position, db = b - frame_.position;
  const float za = glm::dot(da, frame_.forward), zb = glm::dot(db, frame_.forward);
  const bool perspective = projection_ == Projection::kPerspective;
  if (perspective && !(std::min(za, zb) > 0.0f)) return segment_pixels(a, b);
  auto film = [&](const glm::vec3& d, float z) {
    const glm::vec2 f(glm::dot(d, frame_.right), glm::dot(d, frame_.up));
    return perspective ? f / z : f;
  };
  return glm::length(film(da, za) - film(db, zb)) / pixel_;
}

float Camera::segment_pixels(const glm::vec3& a, const glm::vec3& b) const {
  const glm::vec3 ab = b - a;
  const float length2 = glm::dot(ab, ab);
  if (!(length2 > 0.0f)) return 0.0f;
  const glm::vec3& eye = frame_.position;
  const float t = length2 > 0.0f ? std::clamp(glm::dot(eye - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
  // A floor keeps a segment through the eye finite.
  const float distance = std::max(glm::length(a + t * ab - eye), 1e-3f * std::sqrt(length2));
  return std::sqrt(length2) / pixel_size_at(distance);
}

}  // namespace mapray
