// Maps a texture description from the scene to its implementation.
#pragma once

#include <memory>

#include "renderer/scene/scene_desc.h"
#include "textures/texture.h"
#include "textures/texture_filter.h"

namespace mapray {

// Builds the texture `desc` describes (reading image files). Throws SceneError pointing into the
// scene file when the file cannot be read or a setting is not implemented.
std::shared_ptr<Texture> make_texture(const TextureDesc& desc);

}  // namespace mapray
