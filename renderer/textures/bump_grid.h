// `type = "bump_grid"`: a height field of round bumps in a grid of cells
// (textures/bump_grid_texture.h), keys `amplitude`, `cells`, `radius`, `filter` (the
// approximation; the exact height is the reference) and `uv_scale`. A bump or displacement
// height, never a colour.
#pragma once

#include <memory>

#include "renderer/textures/texture_desc.h"
#include "textures/bump_grid_texture.h"

namespace mapray {

struct BumpGridTextureDesc final : TextureDesc {
  BumpGridTexture::Grid grid;
  BumpGridTexture::Filter filter = BumpGridTexture::Filter::kBox;
  glm::vec2 uv_scale{1.0f};

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  void declare_approximation(bool in_use, std::vector<Approximation>& out) const override;
  std::string_view height_field() const override { return "bump grid"; }
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
