// `type = "sine"`: a height field of one sine wave along u or v (textures/sine_texture.h), keys
// `amplitude`, `wavenumber`, `phase`, `axis`, `filter` (the approximation; the exact height is
// the reference) and `uv_scale`. A bump or displacement height, never a colour.
#pragma once

#include <memory>

#include "renderer/textures/texture_desc.h"
#include "textures/sine_texture.h"

namespace mapray {

struct SineTextureDesc final : TextureDesc {
  SineTexture::Wave wave;
  SineTexture::Filter filter = SineTexture::Filter::kBox;
  glm::vec2 uv_scale{1.0f};

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  void declare_approximation(bool in_use, std::vector<Approximation>& out) const override;
  std::string_view height_field() const override { return "sine"; }
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
