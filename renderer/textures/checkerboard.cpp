#include "renderer/textures/checkerboard.h"

#include "renderer/textures/filter_approximation.h"
#include "renderer/textures/texture_keys.h"

namespace mapray {

std::shared_ptr<TextureDesc> CheckerboardTextureDesc::read(TextureReading& reading) {
  TableReader& r = reading.table;
  auto desc = std::make_shared<CheckerboardTextureDesc>();
  desc->filter = r.choice("filter", desc->filter, CheckerboardTexture::filter_names());
  // Textures supply albedo, so they obey albedo's range.
  desc->color_a = r.vec3("color_a", desc->color_a, Range::closed(0, 1));
  desc->color_b = r.vec3("color_b", desc->color_b, Range::closed(0, 1));
  desc->uv_scale = read_uv_scale(r);
  return desc;
}

std::shared_ptr<Texture> CheckerboardTextureDesc::make(const TextureContext&) const {
  return std::make_shared<CheckerboardTexture>(color_a, color_b, uv_scale, filter);
}

void CheckerboardTextureDesc::declare_approximation(bool in_use,
                                                    std::vector<Approximation>& out) const {
  out.push_back(filter_approximation(*this, in_use, &CheckerboardTextureDesc::filter,
                                     CheckerboardTexture::filter_names(),
                                     CheckerboardTexture::kReferenceFilter));
}

}  // namespace mapray
