// `type = "checkerboard"`: two colours in unit squares of scaled uv (textures/checkerboard.h),
// keys `color_a`, `color_b`, `filter` (the approximation; the exact board is the reference) and
// `uv_scale`.
#pragma once

#include <memory>

#include "renderer/textures/texture_desc.h"
#include "textures/checkerboard.h"

namespace mapray {

struct CheckerboardTextureDesc final : TextureDesc {
  glm::vec3 color_a{0.9f};
  glm::vec3 color_b{0.1f};
  CheckerboardTexture::Filter filter = CheckerboardTexture::Filter::kBox;
  glm::vec2 uv_scale{1.0f};

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  void declare_approximation(bool in_use, std::vector<Approximation>& out) const override;
  bool is_uv_color() const override { return true; }
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
