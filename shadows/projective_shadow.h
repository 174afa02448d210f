// Projective shadows: a black-and-white image of the occluders seen from the light, projected
// onto the receivers like a slide (lecture: "fake shadows using projective textures").
//
// Method (Segal et al. 1992, "Fast shadows and lighting effects using texture mapping"):
// build renders, with one Embree occlusion ray per texel centre against the occluders only,
// a resolution^2 image that is 1 where an occluder covers the texel. A receiver point is
// transformed by the light's 4x4 view-projection into the image and the coverage, bilinearly
// filtered like any projective texture, darkens it: visibility = 1 - coverage.
//
// Frusta: a spot light uses its cone (fov = 2 * outer angle); point and rect lights (centre)
// look at the occluders' bounding box with the narrowest square frustum that holds it
// (at most kMaxFieldOfView: occluders around the light are cut off, with a warning); a
// directional light uses an orthographic image fitted to the occluders' bounds.
//
// By design and measured, not hidden: no depth test, so a receiver between the light and the
// occluder is shadowed too (a false shadow), occluders never shadow themselves or each other
// (they are not receivers unless named as both, and then they shadow themselves everywhere),
// points behind the light get nothing (no anti-shadow), and the image's texels show as
// blocky or blurred edges (resolution artifacts).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shadows/shadow_settings.h"
#include "shadows/shadow_technique.h"

namespace mapray {

class ProjectiveShadow final : public ShadowTechnique {
 public:
  static constexpr float kMaxFieldOfView = 2.7925f;  // 160 degrees

  explicit ProjectiveShadow(const ShadowSettings& settings);
  // `occluders` is required.
  static std::string missing_keys(const ShadowSettings& settings);
  // One byte a texel of its image.
  static uint64_t estimated_bytes(const ShadowSettings& settings, bool omnidirectional);

  void build(const ShadowBuildContext& context) override;
  float visibility_at(const ShadingPoint& point, const LightSample& sample,
                      ShadowQueryStats& stats) const override;
  TechniqueStats stats() const override;
  bool is_reference() const override { return false; }
  bool uses_light_sample() const override { return false; }

 private:
  // build's steps. select_roles: sets receiver_ and returns the occluders, by geometry ID.
  std::vector<bool> select_roles(const std::vector<std::shared_ptr<const Shape>>& shapes);
  // A spot's cone, or the narrowest square frustum around the occluders' box (with a warning
  // when that is wider than kMaxFieldOfView): the light's view-projection.
  glm::mat4 perspective_frustum(const ShadowLight& light, glm::vec3 lower, glm::vec3 upper);
  float bounding_half_angle(const glm::vec3& eye, const glm::vec3& forward, glm::vec3 lower,
                            glm::vec3 upper);
  // One occlusion ray per texel centre, through clip_from_world_, into image_.
  void render_image(const EmbreeScene& occluders, const ShadowLight& light, glm::vec3 lower,
                    glm::vec3 upper);
  float coverage(float x, float y) const;  // bilinear, in texel units

  ShadowSettings settings_;
  int resolution_;
  std::vector<bool> receiver_;  // by geometry ID
  glm::mat4 clip_from_world_{1.0f};
  std::vector<uint8_t> image_;  // 1 where an occluder covers the texel; row 0 at ndc y = -1
  std::vector<std::string> warnings_;
  uint64_t light_view_rays_ = 0;
};

}  // namespace mapray
