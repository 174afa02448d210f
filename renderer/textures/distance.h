// `type = "distance"`: a ramp and contour lines over the distance from a point, a plane or an
// object of the scene (textures/linear/distance_texture.h), keys `point`, `plane` or `object`,
// `range`, `ramp`, `interval`, `line_width`, `line_color` and `filter` (the approximation; the
// point-sampled ramp and lines are the reference).
#pragma once

#include <memory>
#include <string>

#include "renderer/textures/texture_desc.h"
#include "textures/linear/distance_texture.h"

namespace mapray {

struct DistanceTextureDesc final : TextureDesc {
  DistanceTexture::Params distance;
  std::string object;  // From::kObject: the object's name
  FileLoc object_loc;
  DistanceTexture::Filter filter = DistanceTexture::Filter::kBox;

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  void declare_approximation(bool in_use, std::vector<Approximation>& out) const override;
  std::string measured_object(FileLoc* where) const override;
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
