// The closest point of a triangle mesh to any point: Embree's point query (rtcPointQuery)
// over a BVH of the triangles, each candidate answered by the closest point of its triangle
// (Ericson, "Real-Time Collision Detection", 5.1.5), the query's radius shrinking to the best
// distance found so far.
#pragma once

#include <embree3/rtcore.h>

#include <memory>

#include <glm/glm.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/core/mesh.h"

namespace mapray {

class ClosestPoint {
 public:
  // The mesh must have at least one triangle (std::invalid_argument otherwise); it is held.
  ClosestPoint(const EmbreeDevice& device, std::shared_ptr<const TriangleMesh> mesh);
  ~ClosestPoint();
  ClosestPoint(const ClosestPoint&) = delete;
  ClosestPoint& operator=(const ClosestPoint&) = delete;

  glm::vec3 closest(const glm::vec3& p) const;
  size_t memory_bytes() const { return mesh_->memory_bytes(); }

 private:
  std::shared_ptr<const TriangleMesh> mesh_;
  RTCScene scene_;
};

// The point of triangle (a, b, c) closest to p.
glm::vec3 closest_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c);

}  // namespace mapray
