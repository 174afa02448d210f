// The shape behind one Embree geometry, in world space, as shading and shadow techniques see
// it. Indexed by the geometry's Embree ID.
#pragma once

#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "renderer/core/mesh.h"

namespace mapray {

struct SurfaceGeometry {
  enum class Kind { kTriangles, kSphere };
  Kind kind = Kind::kTriangles;
  std::string object;                        // the scene's object name
  std::shared_ptr<const TriangleMesh> mesh;  // world space (triangles)
  glm::vec3 center{0.0f};                    // sphere
  float radius = 0.0f;                       // sphere
};

}  // namespace mapray
