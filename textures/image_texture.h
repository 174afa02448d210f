// An image texture: bilinear lookup of the full-resolution image (level 0).
//
// Method: the uv (times uv_scale) maps to continuous texel coordinates with texel centres at
// half-integers, the four surrounding texels are wrapped per index (repeat, clamp or mirror)
// and blended bilinearly. uv (0,0) is the top-left corner of the image and v grows downwards,
// as in glTF and most image files (row 0 is the top row), so no flip is applied anywhere.
//
// Known failure modes: the footprint in TextureQuery is ignored, so a texture minified on screen
// aliases (moire, sparkle) unless the pixel is supersampled; mip-maps and footprint filters are
// the fix and will live beside this class. Bilinear interpolation shows its grid as blocky
// diamonds under strong magnification. Colours are stored as linear RGB floats (12 bytes a
// texel), three times the memory of the 8-bit file.
#pragma once

#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/core/image.h"
#include "textures/color_space.h"
#include "textures/texture.h"
#include "textures/wrap_mode.h"

namespace mapray {

class ImageTexture : public Texture {
 public:
  // `image` holds linear values: 1 channel is grey, 2 grey + alpha, 3 RGB, 4 or more RGB + extra
  // channels; alpha and extra channels are dropped. Throws std::invalid_argument when empty.
  ImageTexture(const Image& image, WrapMode wrap, glm::vec2 uv_scale = glm::vec2(1.0f));

  glm::vec3 eval(const TextureQuery& query) const override;
  size_t memory_bytes() const override { return texels_.size() * sizeof(glm::vec3); }

  // Bilinear lookup at uv (uv_scale is applied first), footprint ignored.
  glm::vec3 lookup(glm::vec2 uv) const;

  int width() const { return width_; }
  int height() const { return height_; }
  WrapMode wrap() const { return wrap_; }
  // The stored texel; x and y must be inside the image.
  const glm::vec3& texel(int x, int y) const { return texels_[size_t(y) * width_ + x]; }

 private:
  int width_ = 0;
  int height_ = 0;
  WrapMode wrap_ = WrapMode::kRepeat;
  glm::vec2 uv_scale_{1.0f};
  std::vector<glm::vec3> texels_;  // row-major, row 0 at v = 0 (the image's top row)
};

// Reads an image file into an ImageTexture. Colour space: auto decodes sRGB from integer formats
// (8/16-bit PNG, JPEG, TIFF) and keeps float formats (EXR, HDR) linear; srgb or linear forces
// one. Throws IoError naming the path when the file cannot be read.
std::shared_ptr<ImageTexture> load_image_texture(const std::string& path, ColorSpace colorspace,
                                                 WrapMode wrap,
                                                 glm::vec2 uv_scale = glm::vec2(1.0f));

}  // namespace mapray
