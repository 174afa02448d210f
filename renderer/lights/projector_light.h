// A slide projector (`type = "projector"`, keys `position`, `look_at`, `up`, `fov`, `intensity`,
// `image` and `filter`, the approximation besides its shadow): a point light whose intensity in each direction is
// an image's colour there (the lecture: "generalise texture coordinates to a 4D homogeneous
// vector (u, v, r, q); a texture matrix computes the full 4x4 transform; the texture is
// projected independently of the viewing projection; applications: slide projector").
//
// Method: the texture matrix takes a world point p to homogeneous (u, v, r, q) =
//   T * P * light_from_world * (p, 1),
// light_from_world the projector's frame (x right, y up, z along its axis), P the perspective
// that keeps x, y and puts the depth along the axis in q (u = x / tan(fov_x / 2),
// v = y / tan(fov_y / 2), q = z), and T the bias to image coordinates
// (s, t) = (1/2 + u / 2q, 1/2 - v / 2q), row 0 at the top. The intensity towards p is
// `intensity` times the image's linear colour at (s, t), and 0 outside the image; the
// irradiance is that over the distance squared, as for a point light.
// The image is an ImageTexture (clamped at its edges) read with its filter: nearest or
// bilinear at (s, t), or trilinear / EWA over the shading point's footprint as the projector
// sees it, the Jacobian of (s, t) applied to the footprint's tangent vectors (the lecture: "its
// image is mip-mapped like any image texture"). Its reference is bilinear, supersampled.
// Points with q <= 0 lie behind the projector and are not lit, unless its shadow method is
// "none": the bare texture matrix then divides by the negative q too and projects the image,
// turned half a turn, behind the projector (the lecture's back projection), and those points
// are counted (ProjectorFigures).
// Known failure modes: bilinear and nearest alias a fine slide on a far or grazing wall;
// trilinear blurs it there (isotropic); without a depth test it lights every surface along its
// rays.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "renderer/lights/light.h"
#include "renderer/lights/light_desc.h"
#include "textures/image_texture.h"

namespace mapray {

struct ProjectorLightDesc final : LightDesc {
  glm::vec3 position{0.0f, 5.0f, 0.0f};
  glm::vec3 look_at{0.0f};         // along its axis
  glm::vec3 up{0.0f, 1.0f, 0.0f};  // the image's up
  float fov_deg = 30.0f;           // vertical field of view
  glm::vec3 intensity{10.0f};      // W/sr at white
  std::string image;               // the slide, resolved
  FileLoc image_loc;
  TextureFilter image_filter = TextureFilter::kTrilinear;  // how the slide is read

  std::unique_ptr<Light> make() const override;
  std::shared_ptr<LightDesc> clone() const override;
  void declare_approximation(std::vector<Approximation>& out) const override;
  // The slide's texels, 12 bytes each, with its pyramid for the mip-mapped filters.
  std::optional<uint64_t> file_bytes() const override;
  bool projects_slide() const override { return true; }
  static std::shared_ptr<LightDesc> read(LightReading& reading);
};

class ProjectorLight final : public Light {
 public:
  // fov_deg: the vertical field of view; the horizontal follows the image's aspect.
  // back_projection: light the points behind it too (no depth test).
  ProjectorLight(std::string name, const glm::vec3& position, const glm::vec3& look_at,
                 const glm::vec3& up, float fov_deg, std::shared_ptr<const ImageTexture> image,
                 const glm::vec3& intensity, bool back_projection);

  void sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const override;
  void sample_with_footprints(std::span<const LightQuery> queries,
                              std::span<const LightFootprint> footprints,
                              std::span<LightAnswer> answers) const override;
  ShadowLight shadow_light() const override;
  bool uses_footprint() const override { return image_->uses_footprint(); }
  size_t memory_bytes() const override { return image_->memory_bytes(); }

  // The image coordinates (s, t) of world point p and its q; false outside the image (or
  // behind the projector without back projection).
  bool project(const glm::vec3& p, glm::vec2& st, float& q) const;
  // The change of (s, t) along dp at p (whose q project() gave): the footprint as the
  // projector sees it.
  glm::vec2 image_differential(const glm::vec3& p, float q, const glm::vec3& dp) const;
  // Points sample() reached (before the shadow method's test and the facing test), and those
  // of them behind the projector, so far.
  uint64_t lit_points() const { return lit_.load(std::memory_order_relaxed); }
  uint64_t behind_points() const { return behind_.load(std::memory_order_relaxed); }

 private:
  // The image's colour at (s, t) of p, filtered over footprint (when known) as seen from here.
  glm::vec3 colour(const glm::vec3& p, glm::vec2 st, float q,
                   const LightFootprint* footprint) const;
  // sample() with footprints, or without them when the span is empty.
  void answer(std::span<const LightQuery> queries, std::span<const LightFootprint> footprints,
              std::span<LightAnswer> answers) const;

  glm::vec3 position_, right_, up_, forward_, intensity_;
  float tan_x_, tan_y_;
  std::shared_ptr<const ImageTexture> image_;
  bool back_projection_;
  mutable std::atomic<uint64_t> lit_{0}, behind_{0};
};

}  // namespace mapray
