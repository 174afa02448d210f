// A float grid from a .vdb file as a texture; see vdb_texture.h.
#include "textures/solid/vdb_texture.h"

#include <cmath>
#include <utility>

namespace mapray {

VdbTexture::VdbTexture(VdbGrid grid, SolidPlacement placement, VdbGrid::Sampling sampling,
                       std::vector<glm::vec3> colors)
    : grid_(std::move(grid)),
      placement_(placement),
      sampling_(sampling),
      colors_(std::move(colors)) {}

std::optional<glm::vec3> VdbTexture::lookup_point(const TextureQuery& query) const {
  const glm::vec3 p = placement_.point(query);
  if (!std::isfinite(p.x + p.y + p.z)) return std::nullopt;
  return p;
}

float VdbTexture::value(const TextureQuery& query) const {
  const std::optional<glm::vec3> p = lookup_point(query);
  if (!p) return grid_.background();
  bool inside = false;
  const float v = grid_.sample(*p, sampling_, &inside);  // a vector grid's luminance
  if (!inside) count_outside();
  return v;
}

glm::vec3 VdbTexture::color(const TextureQuery& query) const {
  if (!grid_.is_vector()) return ramp_color(colors_, value(query));
  const std::optional<glm::vec3> p = lookup_point(query);
  if (!p) return glm::vec3(0.0f);
  bool inside = false;
  const glm::vec3 rgb = grid_.sample_rgb(*p, sampling_, &inside);
  if (!inside) count_outside();
  return glm::clamp(rgb, glm::vec3(0.0f), glm::vec3(1.0f));
}

void VdbTexture::eval_float(std::span<const TextureQuery> queries, std::span<float> out) const {
  count_lookups(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) out[i] = value(queries[i]);
}

void VdbTexture::eval_rgb(std::span<const TextureQuery> queries, std::span<glm::vec3> out) const {
  count_lookups(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) out[i] = color(queries[i]);
}

}  // namespace mapray
