// `type = "texgen"`: linear coordinates, two planes in object, world or eye space, feeding a
// uv colour texture of the scene (textures/linear/texgen_texture.h), keys `texture`, `space`,
// `s` and `t`. Exact: what it feeds declares its own approximation.
#pragma once

#include <memory>
#include <string>

#include "renderer/textures/texture_desc.h"
#include "textures/linear/texgen_texture.h"

namespace mapray {

struct TexgenTextureDesc final : TextureDesc {
  std::string texture;  // the texture it feeds
  FileLoc texture_loc;
  TexgenTexture::Space space = TexgenTexture::Space::kObject;
  glm::vec4 plane_s{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec4 plane_t{0.0f, 1.0f, 0.0f, 0.0f};

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  std::string fed_texture() const override { return texture; }
  // It feeds a uv colour texture of the scene (an image, checkerboard, constant or ramp): not
  // itself, another texgen or a 3D one.
  void check_textures(const TextureTable& textures) const override;
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
