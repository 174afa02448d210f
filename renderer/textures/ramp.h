// `type = "ramp"`: colours spread evenly along u (textures/ramp_texture.h), keys `colors`,
// `wrap` (clamp by default) and `uv_scale`; exact.
#pragma once

#include <memory>
#include <vector>

#include "renderer/textures/texture_desc.h"
#include "textures/wrap_mode.h"

namespace mapray {

struct RampTextureDesc final : TextureDesc {
  std::vector<glm::vec3> colors;
  WrapMode wrap = WrapMode::kClamp;
  glm::vec2 uv_scale{1.0f};

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  bool is_uv_color() const override { return true; }
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
