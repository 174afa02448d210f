#include "renderer/textures/constant.h"

#include "renderer/scene/toml_reader.h"
#include "renderer/textures/texture_keys.h"
#include "textures/constant_texture.h"

namespace mapray {

std::shared_ptr<TextureDesc> ConstantTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<ConstantTextureDesc>();
  desc->value = r.vec3("value", desc->value, Range::closed(0, 1));
  read_uv_scale(r);  // accepted, as by every uv texture; a constant has nothing to tile
  return desc;
}

std::shared_ptr<Texture> ConstantTextureDesc::make(const TextureContext&) const {
  return std::make_shared<ConstantTexture>(value);
}

}  // namespace mapray
