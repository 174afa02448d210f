// A float grid from a .vdb file as a texture; see vdb_texture.h.
#include "textures/solid/vdb_texture.h"

#include <utility>

namespace mapray {

VdbTexture::VdbTexture(VdbGrid grid, SolidPlacement placement, VdbGrid::Sampling sampling,
                       std::vector<glm::vec3> colors)
    : grid_(std::move(grid)),
      placement_(placement),
      sampling_(sampling),
      colors_(std::move(colors)) {}

float VdbTexture::value(const TextureQuery& query) const {
  const glm::vec3 p = placement_.point(query);
  if (!grid_.holds(p)) count_outside();
  return grid_.sample(p, sampling_);
}

void VdbTexture::eval_float(std::span<const TextureQuery> queries, std::span<float> out) const {
  count_lookups(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) out[i] = value(queries[i]);
}

void VdbTexture::eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const {
  count_lookups(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) out[i] = ramp_color(colors_, value(queries[i]));
}

}  // namespace mapray
