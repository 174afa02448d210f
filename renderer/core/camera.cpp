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

float Camera::segment_pixels(const glm::vec3& a, const glm::vec3& b) const {
  const glm::vec3 ab = b - a;
  const float length2 = glm::dot(ab, ab);
  const glm::vec3& eye = frame_.position;
  const float t = length2 > 0.0f ? std::clamp(glm::dot(eye - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
  // A floor keeps a segment through the eye finite.
  const float distance = std::max(glm::length(a + t * ab - eye), 1e-3f * std::sqrt(length2));
  return std::sqrt(length2) / pixel_size_at(distance);
}

}  // namespace mapray
