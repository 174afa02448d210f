// `type = "constant"`: one colour everywhere (textures/constant_texture.h), key `value`; exact.
#pragma once

#include <memory>

#include "renderer/textures/texture_desc.h"

namespace mapray {

struct ConstantTextureDesc final : TextureDesc {
  glm::vec3 value{0.5f};

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  bool is_uv_color() const override { return true; }
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
