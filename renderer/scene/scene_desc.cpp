#include "renderer/scene/scene_desc.h"

#include <glm/gtc/matrix_transform.hpp>

namespace mapray {

// Scale first, then rotate about X, Y, Z (in that order), then translate.
glm::mat4 TransformDesc::world_from_object() const {
  const glm::vec3 angles = glm::radians(rotate_deg);
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  m = glm::rotate(m, angles.z, glm::vec3(0.0f, 0.0f, 1.0f));
  m = glm::rotate(m, angles.y, glm::vec3(0.0f, 1.0f, 0.0f));
  m = glm::rotate(m, angles.x, glm::vec3(1.0f, 0.0f, 0.0f));
  return glm::scale(m, scale);
}

std::vector<std::string> envmap_users(const SceneDesc& scene, const std::string& name) {
  std::vector<std::string> users;
  for (const auto& [object_name, object] : scene.objects) {
    const auto material = scene.materials.find(object.material);
    if (material != scene.materials.end() && material->second->reflection_map() == name)
      users.push_back(object_name);
  }
  return users;
}

}  // namespace mapray
