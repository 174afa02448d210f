// Lights at render time: point (W/sr), spot (W/sr inside a smooth cone), directional
// (irradiance W/m^2) and one-sided rectangular area lights (radiance W/(m^2 sr)).
// Radiometry follows pbrt-v4 / Mitsuba 3: a Lambertian surface under a point light returns
// albedo/pi * I * cos(theta) / r^2.
#pragma once

#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "renderer/scene/scene_desc.h"
#include "shadows/shadow_technique.h"

namespace mapray {

class Light {
 public:
  explicit Light(const LightDesc& desc);

  const std::string& name() const { return name_; }
  LightType type() const { return type_; }
  // Shadow rays per shading point: 1, or the strata of an area light.
  int sample_count() const { return sample_count_; }
  ShadowLight shadow_light() const;

  // Sample `index` of sample_count(), jittered by u, as seen from p. Returns false when the
  // light cannot reach p (outside a spot cone, behind a rect light). Otherwise fills the
  // sample and the incident radiance weight such that the sample's contribution is
  // brdf * weight * cos(theta_p) * visibility, already divided by the sample count.
  bool sample(const glm::vec3& p, int index, glm::vec2 u, LightSample& sample,
              glm::vec3& weight) const;

  ShadowTechnique& shadow() const { return *shadow_; }
  void set_shadow(std::unique_ptr<ShadowTechnique> technique) { shadow_ = std::move(technique); }

 private:
  std::string name_;
  LightType type_;
  glm::vec3 position_{0.0f};
  glm::vec3 axis_{0.0f, -1.0f, 0.0f};  // spot axis, directional travel, rect normal (unit)
  glm::vec3 power_{0.0f};              // intensity, irradiance or radiance by type
  float cos_inner_ = 1.0f, cos_outer_ = 0.0f, outer_angle_rad_ = 0.0f;
  glm::vec3 edge_u_{0.0f}, edge_v_{0.0f};  // rect: full edge vectors
  float area_ = 0.0f;
  int sample_count_ = 1;
  glm::ivec2 strata_{1, 1};
  std::unique_ptr<ShadowTechnique> shadow_;
};

}  // namespace mapray
