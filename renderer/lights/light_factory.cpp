#include "renderer/lights/light_factory.h"

#include "renderer/lights/directional_light.h"
#include "renderer/lights/point_light.h"
#include "renderer/lights/rect_light.h"
#include "renderer/lights/spot_light.h"

namespace mapray {

std::unique_ptr<Light> make_light(const LightDesc& d) {
  switch (d.type) {
    case LightType::kPoint:
      return std::make_unique<PointLight>(d.name, d.position, d.intensity);
    case LightType::kSpot:
      return std::make_unique<SpotLight>(d.name, d.position, d.look_at, d.intensity,
                                         d.inner_angle_deg, d.outer_angle_deg);
    case LightType::kDirectional:
      return std::make_unique<DirectionalLight>(d.name, d.direction, d.irradiance);
    case LightType::kRect:
      return std::make_unique<RectLight>(d.name, d.position, d.look_at, d.size, d.radiance,
                                         d.samples);
  }
  throw SceneError(d.loc, "light '" + d.name + "': unknown light type");
}

}  // namespace mapray
