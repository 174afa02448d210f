// Keys that several texture types read alike.
#pragma once

#include <glm/glm.hpp>

#include "renderer/scene/toml_reader.h"
#include "textures/solid/solid_placement.h"

namespace mapray {

// `uv_scale = [su, sv]` (tiling) of a texture looked up by uv; neither may be zero.
glm::vec2 read_uv_scale(TableReader& r);

// Where a solid texture reads its points: `space` and its own `transform = { translate,
// rotate, scale }`, read as the inverse (space to texture).
SolidPlacement read_placement(TableReader& r);

}  // namespace mapray
