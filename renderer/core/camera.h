// Perspective (vertical field of view) and orthographic cameras. Both generate a ray for a
// film position in pixels and its exact differential per pixel step (Igehy 1999).
#pragma once

#include <glm/glm.hpp>

#include "renderer/core/ray.h"

namespace mapray {

struct CameraFrame {
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
  glm::vec3 right{1.0f, 0.0f, 0.0f};     // unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit
  // Orthonormal frame looking from position to look_at; up must not be parallel to the view.
  static CameraFrame look_at(const glm::vec3& position, const glm::vec3& target,
                             const glm::vec3& up);
};

class Camera {
 public:
  enum class Projection { kPerspective, kOrthographic };

  // fov_or_height: vertical field of view in degrees (perspective) or view height in world
  // units (orthographic).
  Camera(Projection projection, const CameraFrame& frame, float fov_or_height, int width,
         int height);

  // (x, y) in pixels, (0, 0) the top-left corner of the film, y down. The renderer writes one
  // per path in place (a copy from the stack would stall on store forwarding).
  void generate(float x, float y, Ray& ray) const {
    ray.tmin = 0.0f;
    ray.tmax = kInfinity;
    if (projection_ == Projection::kPerspective) {
      ray.origin = frame_.position;
      ray.direction = glm::normalize(frame_.forward + film_vector(x, y));
    } else {
      ray.origin = frame_.position + film_vector(x, y);
      ray.direction = frame_.forward;
    }
  }
  Ray generate(float x, float y) const {
    Ray ray;
    generate(x, y, ray);
    return ray;
  }
  RayDifferential differential(float x, float y) const;
  // The cone of the pixel a ray goes through: a perspective camera's starts at the eye and
  // spreads by the angle the pixel subtends along the ray (one pixel at the centre, shrinking
  // by cos^1.5 of the angle off axis: the geometric mean of the tangential cos and radial cos^2
  // that a differential resolves separately); an orthographic camera's keeps one pixel's width.
  RayCone cone(const Ray& ray) const;

  const CameraFrame& frame() const { return frame_; }
  Projection projection() const { return projection_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The width of a pixel at `distance` from the eye on the view axis (world units; the same
  // at every distance for an orthographic camera).
  float pixel_size_at(float distance) const {
    return projection_ == Projection::kPerspective ? pixel_ * distance : pixel_;
  }
  // How many pixels the segment ab spans where it is nearest the eye, in view or not (shadow
  // and mirror rays see what the camera does not): what refinement measures edges with.
  float segment_pixels(const glm::vec3& a, const glm::vec3& b) const;
  // How many pixels the segment ab spans on the film: its ends projected (a segment seen end
  // on spans almost none). segment_pixels when an end is behind the eye.
  float projected_pixels(const glm::vec3& a, const glm::vec3& b) const;
  // False when the segment lies wholly beyond one side of the view (behind the eye, or past an
  // edge of the film widened by margin_pixels on every side): a conservative test, it may
  // say true for a segment that passes outside a corner.
  bool may_see_segment(const glm::vec3& a, const glm::vec3& b, float margin_pixels) const;

 private:
  // The unnormalised direction (perspective) or origin offset (orthographic) for a film point.
  glm::vec3 film_vector(float x, float y) const {
    return (x - 0.5f * width_) * step_x_ + (y - 0.5f * height_) * step_y_;
  }

  Projection projection_;
  CameraFrame frame_;
  int width_, height_;
  glm::vec3 step_x_;    // change of film_vector per pixel step in x
  glm::vec3 step_y_;    // ... in y
  float pixel_ = 0.0f;  // pixel size at unit distance (perspective) or in world units
};

}  // namespace mapray
