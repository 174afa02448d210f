#include "renderer/lights/light_factory.h"

#include "renderer/core/errors.h"
#include "renderer/core/image.h"
#include "renderer/lights/directional_light.h"
#include "renderer/lights/point_light.h"
#include "renderer/lights/projector_light.h"
#include "renderer/lights/rect_light.h"
#include "renderer/lights/spot_light.h"

namespace mapray {

namespace {

// A projector's image as linear RGB (read_linear_rgb), clamped at its edges (nothing is
// projected outside it), read with its filter.
std::shared_ptr<const ImageTexture> read_slide(const LightDesc& d) {
  Image image;
  try {
    image = read_linear_rgb(d.image);
  } catch (const IoError& e) {
    throw SceneError(d.image_loc,
                     "light '" + d.name + "': cannot read image '" + d.image + "': " + e.message());
  }
  ImageSampling sampling;
  sampling.filter = d.image_filter;
  sampling.wrap = WrapMode::kClamp;
  try {
    return std::make_shared<ImageTexture>(image, sampling);
  } catch (const std::invalid_argument& e) {
    throw SceneError(d.image_loc, "light '" + d.name + "': image '" + d.image + "': " + e.what());
  }
}

}  // namespace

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
    case LightType::kProjector:
      // Without a depth test the bare texture matrix also projects behind the projector.
      return std::make_unique<ProjectorLight>(d.name, d.position, d.look_at, d.up, d.fov_deg,
                                              read_slide(d), d.intensity,
                                              d.shadow.method == ShadowMethod::kNone);
  }
  throw SceneError(d.loc, "light '" + d.name + "': unknown light type");
}

}  // namespace mapray
