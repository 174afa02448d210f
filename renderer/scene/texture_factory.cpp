#include "renderer/scene/texture_factory.h"

#include "renderer/core/errors.h"
#include "textures/checkerboard.h"
#include "textures/constant_texture.h"
#include "textures/image_texture.h"

namespace mapray {

std::shared_ptr<Texture> make_texture(const TextureDesc& desc) {
  switch (desc.type) {
    case TextureType::kImage:
      // Only level-0 bilinear exists; refusing other names keeps a requested filter from
      // silently rendering as bilinear.
      if (desc.filter != "bilinear") {
        throw SceneError(desc.loc, "texture '" + desc.name + "': filter '" + desc.filter +
                                       "' is not implemented (expected 'bilinear')");
      }
      try {
        return load_image_texture(desc.file, desc.colorspace, desc.wrap, desc.uv_scale);
      } catch (const IoError& e) {
        throw SceneError(desc.file_loc, "cannot read texture '" + desc.file + "': " + e.message());
      }
    case TextureType::kCheckerboard:
      return std::make_shared<CheckerboardTexture>(desc.color_a, desc.color_b, desc.uv_scale);
    case TextureType::kConstant:
      return std::make_shared<ConstantTexture>(desc.value);
  }
  throw SceneError(desc.loc, "texture '" + desc.name + "': unknown texture type");
}

}  // namespace mapray
