// `type = "sphere"`: an analytic sphere (Embree's point-sphere primitive) centred at the
// object's origin, key `radius`; the transform's scale must be uniform. The exact surface, exact
// normals and their change across the footprint. uv: u around the object's y axis from +x
// towards +z, v from the north pole (0) to the south (1); a seam at u = 0 and singular
// tangents at the poles. Key `tessellation = L` (1..9) makes it a smooth-shaded icosphere mesh of
// 20 * 4^L triangles instead (for benchmarks: a mesh that costs what a real model costs); such a
// mesh has no uv.
#pragma once

#include <memory>

#include "renderer/core/shape.h"
#include "renderer/shapes/shape_desc.h"

namespace mapray {

struct SphereDesc final : ShapeDesc {
  float radius = 1.0f;
  int tessellation = 0;  // 0: analytic; else the icosphere level

  void build(const ObjectDesc& object, ShapeSink& sink) const override;
  uint64_t estimated_bytes() const override;
  uint64_t estimated_cage_triangles() const override;
  static std::shared_ptr<const ShapeDesc> read(ShapeReading& reading);
};

class SphereShape final : public Shape {
 public:
  // Centred at the object's origin; world_radius is the radius times the transform's scale,
  // which must be uniform (the loader checks) so that the sphere stays a sphere.
  SphereShape(std::string object, const glm::mat4& world_from_object, float world_radius);

  const glm::vec3& center() const { return center_; }
  float radius() const { return radius_; }

  unsigned add_to(EmbreeScene& scene) const override;
  void fill(std::span<const TracedRay> rays, HitFields fields,
            std::span<SurfaceHit> hits) const override;
  // shadow_sphere() (mesh.h): within shadow_unit_sphere().tolerance * radius of the surface.
  std::shared_ptr<const TriangleMesh> triangles() const override;
  bool tessellated() const override { return true; }
  float tessellation_error() const override;
  // 32 rows in latitude of 64 quads around, halved towards each pole to 8 triangles around it,
  // with the hits' uv (vertices on the surface).
  std::shared_ptr<const TriangleMesh> uv_cage() const override;
  bool knows_self_shadowing() const override { return true; }
  bool faces_away(const glm::vec3& p, const glm::vec3& d) const override;
  size_t memory_bytes() const override { return 0; }
  std::shared_ptr<const ClosestSurface> exact_surface() const override;

 private:
  void fill_one(const TracedRay& traced, HitFields fields, SurfaceHit& hit) const;

  glm::vec3 center_;
  float radius_;
};

}  // namespace mapray
