#include "renderer/textures/bump_grid.h"

#include "renderer/textures/filter_approximation.h"
#include "renderer/textures/texture_keys.h"

namespace mapray {

std::shared_ptr<TextureDesc> BumpGridTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<BumpGridTextureDesc>();
  BumpGridTexture::Grid& grid = desc->grid;
  desc->filter = r.choice("filter", desc->filter, BumpGridTexture::filter_names());
  grid.amplitude =
      static_cast<float>(r.number("amplitude", grid.amplitude, Range::closed(-1e6, 1e6)));
  grid.cells = r.vec2("cells", grid.cells, Range::above_up_to(0, 1e6));
  grid.radius = static_cast<float>(r.number("radius", grid.radius, Range::above_up_to(0, 0.5)));
  desc->uv_scale = read_uv_scale(r);
  return desc;
}

std::shared_ptr<Texture> BumpGridTextureDesc::make(const TextureContext&) const {
  return std::make_shared<BumpGridTexture>(grid, uv_scale, filter);
}

void BumpGridTextureDesc::declare_approximation(bool in_use,
                                                std::vector<Approximation>& out) const {
  out.push_back(filter_approximation(*this, in_use, &BumpGridTextureDesc::filter,
                                     BumpGridTexture::filter_names(),
                                     BumpGridTexture::kReferenceFilter));
}

}  // namespace mapray
