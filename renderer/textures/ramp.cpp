#include "renderer/textures/ramp.h"

#include "renderer/scene/toml_reader.h"
#include "renderer/textures/texture_keys.h"
#include "textures/ramp_texture.h"

namespace mapray {

std::shared_ptr<TextureDesc> RampTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<RampTextureDesc>();
  desc->colors = r.vec3_list("colors", 1, 64, Range::closed(0, 1));
  if (desc->colors.empty()) r.fail(r.loc(), "a ramp needs 'colors', a list of [r, g, b] in [0, 1]");
  desc->wrap = r.choice("wrap", WrapMode::kClamp,
                        {{"clamp", WrapMode::kClamp},
                         {"repeat", WrapMode::kRepeat},
                         {"mirror", WrapMode::kMirror}});
  desc->uv_scale = read_uv_scale(r);
  return desc;
}

std::shared_ptr<Texture> RampTextureDesc::make(const TextureContext&) const {
  return std::make_shared<RampTexture>(colors, wrap, uv_scale);
}

}  // namespace mapray
