// Reads an object's `lightmap` table (scene_desc.h's LightMapDesc, textures/lightmap/).
#pragma once

#include <map>
#include <string>

#include "renderer/scene/scene_desc.h"
#include "renderer/scene/toml_reader.h"

namespace mapray {

// Throws SceneError: neither or both of luxel_size and resolution, a light the scene does not
// have or that cannot be baked (a projector filters its slide per pixel), an analytic shape
// (its hits are on no triangle of a chart).
LightMapDesc read_lightmap(TableReader& r, const LightTable& lights,
                           const ShapeType& type);

}  // namespace mapray
