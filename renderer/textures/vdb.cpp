#include "renderer/textures/vdb.h"

#include "renderer/scene/approximation.h"
#include "renderer/scene/value_checks.h"
#include "renderer/textures/texture_keys.h"
#include "textures/solid/grid_texture.h"
#include "textures/solid/vdb_texture.h"

namespace mapray {

std::shared_ptr<TextureDesc> VdbTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<VdbTextureDesc>();
  desc->file = read_asset_file(r, "file", "VDB file", reading.scene_dir, desc->file_loc);
  desc->grid = r.required_string("grid");
  desc->grid_loc = r.loc_of("grid");
  desc->sampling = r.choice("sampling", desc->sampling, grid_sampling_names());
  desc->placement = read_placement(r);
  desc->colors = r.vec3_list("colors", 1, 64, Range::closed(0, 1));
  return desc;
}

SceneError VdbTextureDesc::file_error(const VdbFileError& e) const {
  return SceneError(e.about_grid ? grid_loc : file_loc,
                    std::string("texture '") + name + "': " + e.what());
}

std::shared_ptr<Texture> VdbTextureDesc::make(const TextureContext&) const {
  try {
    return std::make_shared<VdbTexture>(VdbGrid::read(file, grid), placement, sampling, colors);
  } catch (const VdbFileError& e) {
    throw file_error(e);
  }
}

void VdbTextureDesc::declare_approximation(bool in_use, std::vector<Approximation>& out) const {
  const std::string setting = "grid = \"" + grid + "\"";
  Approximation a{texture_name(name), setting, setting, true, in_use, false, [](SceneDesc&) {}};
  a.has_grid = true;
  out.push_back(a);
}

std::optional<uint64_t> VdbTextureDesc::file_bytes() const {
  try {
    return VdbGrid::file_grid_bytes(file, grid);
  } catch (const VdbFileError& e) {
    throw file_error(e);
  }
}

}  // namespace mapray
