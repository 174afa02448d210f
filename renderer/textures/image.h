// `type = "image"`: an image file looked up by uv (textures/image_texture.h), keys `file`,
// `colorspace`, `wrap`, `filter` (the approximation; level-0 bilinear is the reference),
// `max_anisotropy`, `lod_bias` and `uv_scale`.
#pragma once

#include <memory>
#include <string>

#include "renderer/textures/texture_desc.h"
#include "textures/color_space.h"
#include "textures/texture_filter.h"
#include "textures/wrap_mode.h"

namespace mapray {

struct ImageTextureDesc final : TextureDesc {
  std::string file;  // resolved against the scene file's folder
  FileLoc file_loc;  // where `file` was written: missing/unreadable files point here
  ColorSpace colorspace = ColorSpace::kAuto;  // auto: sRGB for 8-bit formats, linear for float
  WrapMode wrap = WrapMode::kRepeat;
  TextureFilter filter = TextureFilter::kTrilinear;  // image_filter_names() (texture_filter.h)
  float max_anisotropy = 8.0f;  // ewa: longest/shortest footprint axis kept
  float lod_bias = 0.0f;        // mip-mapped filters: added to the selected level
  glm::vec2 uv_scale{1.0f};

  std::shared_ptr<Texture> make(const TextureContext& context) const override;
  void declare_approximation(bool in_use, std::vector<Approximation>& out) const override;
  // Its mip pyramid in floats, from the file's header.
  std::optional<uint64_t> file_bytes() const override;
  bool is_uv_color() const override { return true; }
  static std::shared_ptr<TextureDesc> read(TextureReading& reading);
};

}  // namespace mapray
