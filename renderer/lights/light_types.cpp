#include "renderer/lights/directional_light.h"
#include "renderer/lights/light_desc.h"
#include "renderer/lights/point_light.h"
#include "renderer/lights/projector_light.h"
#include "renderer/lights/rect_light.h"
#include "renderer/lights/spot_light.h"

namespace mapray {

// One line per type.
const NamedValues<const LightType*>& light_types() {
  static const LightType types[] = {
      {"point", &PointLightDesc::read},
      {"spot", &SpotLightDesc::read},
      {"directional", &DirectionalLightDesc::read},
      {"rect", &RectLightDesc::read},
      {"projector", &ProjectorLightDesc::read},
  };
  static const NamedValues<const LightType*> named = named_types(types);
  return named;
}

}  // namespace mapray
