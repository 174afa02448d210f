#include "renderer/textures/texture_keys.h"

#include <optional>

#include "renderer/scene/value_checks.h"

namespace mapray {

glm::vec2 read_uv_scale(TableReader& r) {
  return r.vec2("uv_scale", glm::vec2(1.0f), Range::non_zero());
}

SolidPlacement read_placement(TableReader& r) {
  SolidPlacement placement;
  placement.space = r.choice("space", placement.space, solid_space_names());
  placement.texture_from_space = glm::mat4(1.0f);
  if (std::optional<TableReader> table = r.table("transform")) {
    const TransformDesc transform = read_transform_keys(*table);
    table->finish();
    placement.texture_from_space = glm::inverse(transform.world_from_object());
  }
  return placement;
}

}  // namespace mapray
