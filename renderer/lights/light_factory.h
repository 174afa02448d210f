// Maps a scene's light description to its implementation. Explicit, no self-registration.
#pragma once

#include <memory>

#include "renderer/lights/light.h"
#include "renderer/scene/scene_desc.h"

namespace mapray {

// The light `desc` describes, without its shadow technique (build.cpp adds it).
std::unique_ptr<Light> make_light(const LightDesc& desc);

}  // namespace mapray
