// The closest point of a surface to any point (what a distance is measured from): of a
// triangle mesh by Embree's point query (rtcPointQuery) over a BVH of the triangles, each
// candidate answered by the closest point of its triangle (Ericson, "Real-Time Collision
// Detection", 5.1.5), the query's radius shrinking to the best distance found so far; of an
// analytic sphere exactly.
#pragma once

#include <embree3/rtcore.h>

#include <memory>

#include <glm/glm.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/core/mesh.h"

namespace mapray {

class ClosestSurface {
 public:
  virtual ~ClosestSurface() = default;
  virtual glm::vec3 closest(const glm::vec3& p) const = 0;
  virtual size_t memory_bytes() const = 0;
};

class ClosestPoint final : public ClosestSurface {
 public:
  // The mesh must have at least one triangle (std::invalid_argument otherwise); it is held.
  ClosestPoint(const EmbreeDevice& device, std::shared_ptr<const TriangleMesh> mesh);
  ~ClosestPoint();
  ClosestPoint(const ClosestPoint&) = delete;
  ClosestPoint& operator=(const ClosestPoint&) = delete;

  glm::vec3 closest(const glm::vec3& p) const override;
  size_t memory_bytes() const override { return mesh_->memory_bytes(); }

 private:
  std::shared_ptr<const TriangleMesh> mesh_;
  RTCScene scene_;
};

// A sphere's own surface: centre + radius towards p (straight up from the centre itself).
class SphereSurface final : public ClosestSurface {
 public:
  SphereSurface(const glm::vec3& centre, float radius) : centre_(centre), radius_(radius) {}
  glm::vec3 closest(const glm::vec3& p) const override {
    const glm::vec3 v = p - centre_;
    const float length = glm::length(v);
    return centre_ + radius_ * (length > 0.0f ? v / length : glm::vec3(0.0f, 1.0f, 0.0f));
  }
  size_t memory_bytes() const override { return 0; }

 private:
  glm::vec3 centre_;
  float radius_;
};

// The point of triangle (a, b, c) closest to p.
glm::vec3 closest_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c);

}  // namespace mapray
