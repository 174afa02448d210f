// `type = "directional"`, keys `direction` and `irradiance`.
// A directional light: parallel rays travelling along `direction`, irradiance E (W/m^2) on a
// surface facing it, from infinitely far (no falloff).
#pragma once

#include "renderer/lights/light.h"
#include "renderer/lights/light_desc.h"

namespace mapray {

struct DirectionalLightDesc final : LightDesc {
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // the way the light travels
  glm::vec3 irradiance{1.0f};              // W/m^2 on a surface facing the light

  std::unique_ptr<Light> make() const override;
  std::shared_ptr<LightDesc> clone() const override;
  static std::shared_ptr<LightDesc> read(LightReading& reading);
};

class DirectionalLight final : public Light {
 public:
  DirectionalLight(std::string name, const glm::vec3& direction, const glm::vec3& irradiance);

  void sample(std::span<const LightQuery> queries, std::span<LightAnswer> answers) const override;
  ShadowLight shadow_light() const override;

 private:
  glm::vec3 travel_, irradiance_;
};

}  // namespace mapray
