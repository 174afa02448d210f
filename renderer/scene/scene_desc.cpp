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

}  // namespace mapray
