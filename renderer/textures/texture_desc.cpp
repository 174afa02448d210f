#include "renderer/textures/texture_desc.h"

#include "renderer/scene/approximation.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

void TextureDesc::declare_approximation(bool, std::vector<Approximation>&) const {}

std::string TextureDesc::measured_object(FileLoc*) const {
  return {};
}

void TextureDesc::check_textures(const TextureTable&) const {}

std::shared_ptr<const TextureDesc> read_texture(TableReader& table, const std::string& name,
                                                const std::string& scene_dir) {
  const TextureType* type = table.required_choice<const TextureType*>("type", texture_types());
  TextureReading reading{table, scene_dir};
  std::shared_ptr<TextureDesc> texture = type->read(reading);
  texture->name = name;
  texture->loc = table.loc();
  table.finish();
  return texture;
}

}  // namespace mapray
