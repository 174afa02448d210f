// A scene object's surface: it hands Embree its geometry and turns what Embree found into a
// SurfaceHit. The integrator and the shadow techniques ask the shape; none of them knows which
// kind it is. Implementations live in renderer/shapes/ (one file each, with their scene keys).
//
// Batches: fill() takes a span of traced rays (all hits on this shape) so that a packet tracer
// can hand over what it found together; a plain loop inside is fine until the loops are SIMD.
#pragma once

#include <memory>
#include <span>
#include <string>

#include <glm/glm.hpp>

#include "renderer/core/embree_scene.h"
#include "renderer/core/mesh.h"
#include "renderer/core/ray.h"
#include "renderer/core/surface_hit.h"

namespace mapray {

class ClosestSurface;  // closest_point.h

class Shape {
 public:
  Shape(std::string object, const glm::mat4& world_from_object);
  virtual ~Shape() = default;
  Shape(const Shape&) = delete;
  Shape& operator=(const Shape&) = delete;

  // The scene's object name (several shapes share it when a glTF file has several meshes).
  const std::string& object() const { return object_; }
  const glm::mat4& world_from_object() const { return world_from_object_; }
  const glm::mat4& object_from_world() const { return object_from_world_; }

  // Adds this shape's geometry to `scene` and returns its geometry ID.
  virtual unsigned add_to(EmbreeScene& scene) const = 0;
  // hits[i] from rays[i], a hit on this shape: point, normals facing the ray, the footprint
  // when the ray carries one, and the optional `fields`. hits[i].shape is set; geometry_id,
  // material and ray_origin are the caller's.
  virtual void fill(std::span<const TracedRay> rays, HitFields fields,
                    std::span<SurfaceHit> hits) const = 0;

  // The surface as world-space triangles, for techniques that extrude or project them: the
  // mesh itself, or a tessellation of a curved surface (tessellated() is then true).
  virtual std::shared_ptr<const TriangleMesh> triangles() const = 0;
  virtual bool tessellated() const = 0;
  // How far triangles() may lie from the surface rays hit (world units): 0 for a mesh, a
  // tessellation's own bound, infinite where there is none (a surface made inside Embree).
  virtual float tessellation_error() const { return 0.0f; }
  // The surface as world-space triangles with the shape's own uv, as a displacement map's
  // control cage (renderer/shapes/displaced_mesh.h): a mesh itself, a lat-long or tube
  // tessellation of an analytic surface; null when the shape has none.
  virtual std::shared_ptr<const TriangleMesh> uv_cage() const { return nullptr; }
  // Closed convex surfaces know exactly whether a point of theirs is in their own shadow: it
  // is when the surface at p faces away from the direction d towards the light. Lets a
  // technique that uses triangles() treat a tessellated surface's own points exactly. Others
  // (meshes, open surfaces) answer false to both.
  virtual bool knows_self_shadowing() const { return false; }
  virtual bool faces_away(const glm::vec3& /*p*/, const glm::vec3& /*d*/) const { return false; }
  // Bytes the shape holds beyond Embree's BVH (vertex arrays), for the memory report.
  virtual size_t memory_bytes() const = 0;
  // The surface itself for closest-point queries when the shape has an exact one (an analytic
  // sphere), else null: its triangles stand for it.
  virtual std::shared_ptr<const ClosestSurface> exact_surface() const { return nullptr; }

 protected:
  // The object point of a world point, when asked for.
  void fill_object_point(HitFields fields, SurfaceHit& hit) const {
    if (fields & kHitObjectPoint)
      hit.object_point = glm::vec3(object_from_world_ * glm::vec4(hit.position, 1.0f));
  }

 private:
  std::string object_;
  glm::mat4 world_from_object_, object_from_world_;
};

// The footprint on the tangent plane at distance t with unit normal n, from whichever the ray
// carries (the differential first).
HitDifferential hit_footprint(const TracedRay& traced, float t, const glm::vec3& n);

}  // namespace mapray
