// Maps a texture description from the scene to its implementation.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "renderer/scene/scene_desc.h"
#include "textures/texture.h"
#include "textures/texture_filter.h"

namespace mapray {

// What a texture that reads another texture or the camera needs from its scene.
struct TextureContext {
  // Another of the scene's textures, by name (the builder makes each once); a texgen's.
  std::function<std::shared_ptr<const Texture>(const std::string&)> named;
  glm::mat4 eye_from_world{1.0f};  // the camera's view: a texgen's eye space
};

// Builds the texture `desc` describes (reading image files). Throws SceneError pointing into the
// scene file when the file cannot be read or a setting is not implemented.
std::shared_ptr<Texture> make_texture(const TextureDesc& desc, const TextureContext& context = {});

}  // namespace mapray
