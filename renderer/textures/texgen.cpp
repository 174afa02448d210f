#include "renderer/textures/texgen.h"

#include "renderer/scene/toml_reader.h"

namespace mapray {

std::shared_ptr<TextureDesc> TexgenTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<TexgenTextureDesc>();
  desc->texture = r.required_string("texture");
  desc->texture_loc = r.loc_of("texture");
  desc->space = r.choice("space", desc->space, TexgenTexture::space_names());
  const Range coefficient = Range::closed(-1e6, 1e6);
  desc->plane_s = r.vec4("s", desc->plane_s, coefficient);
  desc->plane_t = r.vec4("t", desc->plane_t, coefficient);
  return desc;
}

void TexgenTextureDesc::check_textures(const TextureTable& textures) const {
  const auto found = textures.find(texture);
  if (found == textures.end()) {
    std::vector<std::string> names;
    for (const auto& [name, desc] : textures) names.push_back(name);
    throw SceneError(texture_loc, "no texture named '" + texture + "' in [textures]" +
                                      did_you_mean(texture, names));
  }
  if (!found->second->is_uv_color()) {
    throw SceneError(texture_loc, "texture '" + texture +
                                      "' is not a uv texture; a texgen feeds an image, "
                                      "checkerboard, constant or ramp texture");
  }
}

std::shared_ptr<Texture> TexgenTextureDesc::make(const TextureContext& context) const {
  if (!context.named) throw SceneError(loc, "texture '" + name + "': no scene");
  return std::make_shared<TexgenTexture>(context.named(texture), space, plane_s, plane_t,
                                         context.eye_from_world);
}

}  // namespace mapray
